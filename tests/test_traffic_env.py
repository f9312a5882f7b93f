"""Traffic env on the committed SUMO networks: conformance, zero violations when projected, raw mode
caught by the monitor, export re-checked independently, one simulation per process, bad input."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("libsumo")

from cps_lirl.domains.traffic.env import TrafficEnv, make_traffic  # noqa: E402
from cps_lirl.domains.traffic.spec import PhaseTable, SignalMonitor, SignalRules  # noqa: E402
from cps_lirl.domains.traffic.network import SumoInputError, read_network  # noqa: E402

NET = "sumo/grid3x5/grid3x5.net.xml"
ROU = "sumo/grid3x5/grid3x5.rou.xml"
ROOT = Path(__file__).resolve().parents[1]


def rollout(env, seed=0):
    rng = np.random.default_rng(seed)
    obs, infos = env.reset(seed=seed)
    last = {}
    steps = 0
    while env.agents:
        acts = {a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents}
        obs, rew, term, trunc, infos = env.step(acts)
        for a, o in obs.items():
            assert env.observation_space(a).contains(o), a
        last = infos
        steps += 1
    return steps, last[env.possible_agents[0]]


def test_parallel_api():
    from pettingzoo.test import parallel_api_test

    env = make_traffic(NET, ROU, horizon=120)
    try:
        parallel_api_test(env, num_cycles=200)
    finally:
        env.close()


def test_central_view_check_env():
    from gymnasium.utils.env_checker import check_env

    env = make_traffic(NET, ROU, horizon=60, central=True)
    try:
        check_env(env, skip_render_check=True)
    finally:
        env.close()


def test_random_latent_is_legal_and_export_rechecks(tmp_path):
    env = make_traffic(NET, ROU, horizon=300)
    try:
        steps, info = rollout(env)
        m = info["episode_metrics"]
        assert m["violations"] == 0 and info["cost"] == 0
        for k in ("delay", "trip_time", "waiting_time", "queue", "throughput", "violations/conflict"):
            assert k in m and np.isfinite(m[k])
        assert m["arrived"] > 50 and m["delay"] > 0 and m["throughput"] == m["arrived"] * 12
        assert m["decisions"] >= 15 * 300 / 65
        files = env.export_record(tmp_path)
        assert sorted(p.name for p in files) == ["grid3x5.net.xml", "lanedata.xml", "metrics.json", "signals.csv",
                                                 "timeseries.csv"]
    finally:
        env.close()
    rows = list(csv.DictReader((tmp_path / "signals.csv").open()))
    assert len(rows) == 300 * 15
    assert {r["tls_id"] for r in rows} == set(env.possible_agents)
    # independent re-check from the exported record alone: the copied network and the states
    net = read_network(tmp_path / "grid3x5.net.xml")
    tables = [PhaseTable(it, SignalRules()) for it in net.intersections]
    mon = SignalMonitor(tables, SignalRules())
    by_t: dict[int, dict[str, str]] = {}
    for r in rows:
        by_t.setdefault(int(r["time"]), {})[r["tls_id"]] = r["state"]
    for t in sorted(by_t):
        mon.observe(t, [by_t[t][tid] for tid in net.tls_ids])
    mon.check_running(300)
    assert mon.total() == 0
    # yellow really shown for >= 3 s before every red
    states = [by_t[t]["A0"] for t in sorted(by_t)]
    assert any("y" in s for s in states)


def test_raw_random_is_caught_by_the_monitor():
    env = make_traffic(NET, ROU, horizon=200, projection="raw")
    try:
        _, info = rollout(env, seed=1)
        m = info["episode_metrics"]
        assert m["violations/conflict"] > 0
        assert m["violations/yellow"] > 0
        assert m["violations"] == sum(m[k] for k in m if k.startswith("violations/"))
    finally:
        env.close()


def test_one_simulation_per_process():
    a = make_traffic(NET, ROU, horizon=30)
    b = make_traffic(NET, ROU, horizon=30)
    try:
        a.reset(seed=0)
        with pytest.raises(RuntimeError, match="one simulation per process"):
            b.reset(seed=0)
        a.close()
        b.reset(seed=0)  # free again once the first is closed
    finally:
        a.close()
        b.close()


def test_spider_all_red_and_program_modes():
    env = make_traffic("sumo/spider/spider.net.xml", "sumo/spider/spider.rou.xml", horizon=150)
    try:
        _, info = rollout(env, seed=2)
        assert info["episode_metrics"]["violations"] == 0
        shown = [states for _, states in env.signal_log]
        # an all-red second (after a yellow) appears somewhere on the five-leg centre
        a1 = [s[env.possible_agents.index("A1")] for s in shown]
        assert any(set(s) == {"r"} for s in a1[1:])
    finally:
        env.close()
    for signals in ("fixed-time", "actuated"):
        env = make_traffic(NET, ROU, horizon=120, signals=signals)
        try:
            _, info = rollout(env)
            assert info["episode_metrics"]["violations"] == 0
            assert info["episode_metrics"]["decisions"] == 0
        finally:
            env.close()


def test_bad_input_before_sumo_starts(tmp_path):
    with pytest.raises(SumoInputError, match="not found"):
        TrafficEnv(net=ROOT / "scenarios" / NET, routes=tmp_path / "missing.rou.xml")
    bad = tmp_path / "bad.rou.xml"
    bad.write_text("<routes><vehicle")
    with pytest.raises(SumoInputError, match="not well-formed"):
        TrafficEnv(net=ROOT / "scenarios" / NET, routes=bad)
    with pytest.raises(SumoInputError, match="above max_green"):
        make_traffic(NET, ROU, min_green=70)
    with pytest.raises(SumoInputError, match="shorter"):
        make_traffic(NET, ROU, yellow=2)
    with pytest.raises(ValueError, match="net"):
        make_traffic(None, ROU)


def test_sumo_error_mid_run_ends_the_run_with_a_message(monkeypatch):
    import libsumo

    from cps_lirl.domains.traffic.env import SumoRunError

    env = make_traffic(NET, ROU, horizon=60)
    try:
        env.reset(seed=0)
        env.step({a: np.zeros(7, np.float32) for a in env.agents})
        real_step = libsumo.simulationStep
        fail_at = env.now + 3
        failed = []

        def failing_step(*args):  # fails on the call that would simulate second fail_at
            target = args[0] if args else env.now + 1
            if target > fail_at:
                failed.append((env.now, target))
                raise libsumo.TraCIException("simulated SUMO failure")
            return real_step(*args)

        monkeypatch.setattr(libsumo, "simulationStep", failing_step)
        with pytest.raises(SumoRunError, match="SUMO failed at t=\\d+ s.*simulated SUMO failure") as err:
            while env.agents:
                env.step({a: np.zeros(7, np.float32) for a in env.agents})
        monkeypatch.undo()
        (t_fail, target), = failed
        target = int(target)
        assert t_fail <= fail_at < target and f"t={t_fail} s" in str(err.value)
        # the seconds shown so far, the failed run of seconds included, are kept for export
        assert [t for t, _ in env.signal_log] == list(range(target))
        assert not env._running  # the simulation is closed, the process can start another
        env.reset(seed=0)
        assert env._running
    finally:
        env.close()
