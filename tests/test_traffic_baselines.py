"""Traffic baselines through the registry and the shared evaluate loop (short horizon)."""

from __future__ import annotations

import json

import pytest

pytest.importorskip("libsumo")

from cps_lirl.experiments.run import evaluate  # noqa: E402
from cps_lirl.registry import POLICIES, SCENARIOS  # noqa: E402

H = {"horizon": 300}


def test_traffic_scenarios_and_policies_registered():
    assert {"traffic/grid3x5", "traffic/grid3x5-heavy", "traffic/spider", "traffic"} <= set(SCENARIOS.names("traffic"))
    assert {"fixed-time", "actuated", "max-pressure", "greedy"} <= set(POLICIES.names("traffic"))


@pytest.fixture(scope="module")
def results():
    out = {}
    for pol in ("fixed-time", "max-pressure", "greedy", "random", "raw-random"):
        out[pol] = evaluate("traffic/grid3x5", policy=pol, episodes=1, env_options=H).summary()["mean"]
    return out


def test_projected_and_program_controllers_are_legal(results):
    for pol in ("fixed-time", "max-pressure", "greedy", "random"):
        assert results[pol]["violations"] == 0, pol
    assert results["raw-random"]["violations"] > 0
    assert results["raw-random"]["violations/conflict"] > 0


def test_max_pressure_beats_random_and_fixed_time(results):
    assert results["max-pressure"]["delay"] < results["random"]["delay"]
    assert results["max-pressure"]["delay"] < results["fixed-time"]["delay"]
    assert results["greedy"]["delay"] < results["random"]["delay"]


def test_actuated_with_export(tmp_path):
    res = evaluate("traffic/grid3x5", policy="actuated", episodes=1, env_options={"horizon": 120}, export=tmp_path)
    names = sorted(p.rsplit("/", 1)[-1] for p in res.exported)
    assert names == ["grid3x5.net.xml", "lanedata.xml", "metrics.json", "signals.csv", "timeseries.csv"]
    meta = json.loads((tmp_path / "metrics.json").read_text())
    assert meta["signals"] == "actuated" and meta["metrics"]["violations"] == 0
    rows = (tmp_path / "signals.csv").read_text().splitlines()
    assert rows[0] == "time,tls_id,state" and len(rows) == 1 + 120 * 15


def test_the_greedy_prior_makes_the_zero_latent_the_greedy_controller():
    """``prior=greedy``: the zero latent through the projection shows, second by second, the signal states the
    ``greedy`` controller shows on the same seeded episode (the prior weighs the queue share, the greedy score
    divided by the same positive total, and asks for the minimum green); ``prior=none`` does not. A bad name is one
    line naming the field and the allowed values."""
    opts = {"horizon": 200}
    greedy = evaluate("traffic/spider", policy="greedy", episodes=1, seed=3, env_options=opts)
    zero = evaluate("traffic/spider", policy="zero-latent", episodes=1, seed=3, env_options={**opts, "prior": "greedy"})
    plain = evaluate("traffic/spider", policy="zero-latent", episodes=1, seed=3, env_options=opts)
    g, z, p = (r.summary()["mean"] for r in (greedy, zero, plain))
    for key in ("delay", "trip_time", "throughput", "queue", "waiting_time"):
        assert z[key] == pytest.approx(g[key], rel=1e-12, abs=1e-12), key
    assert z["violations"] == 0 and p["delay"] != pytest.approx(g["delay"], rel=1e-6)
    from cps_lirl.errors import UserError  # lazy: only this check needs it
    with pytest.raises(UserError, match=r"'prior' is 'max'.*allowed.*greedy"):
        SCENARIOS.parse("traffic/spider", {"prior": "max"})
