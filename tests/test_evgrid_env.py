"""EV station env: conformance, zero violations under the nonlinear check, a hand-worked limit, bad input,
an independent re-check of the export, and the baselines' feasibility."""

from __future__ import annotations

import copy
import csv
import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from scipy.optimize import linprog

from cps_lirl.cli import main
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.station import load_station, parse_station, read_sessions
from cps_lirl.errors import ConfigError
from cps_lirl.experiments.rollout import run_episode
from cps_lirl.paths import scenario_file
from cps_lirl.registry import POLICIES, make

SQRT3 = math.sqrt(3.0)


def day(env, policy, seed: int) -> dict[str, float]:
    policy.reset(env, seed)
    return run_episode(env, lambda o, a: policy.act(env, o, a), seed)


# -- conformance -------------------------------------------------------------------------------------
@pytest.mark.parametrize("mode", ["lirl", "raw"])
def test_check_env(mode):
    env = make("evgrid/default", projection=mode, horizon=120)
    check_env(env, skip_render_check=True)
    assert env.action_space.shape == ((12,) if mode == "lirl" else (env.Q + env.R,))


def test_same_seed_same_day():
    env = make("evgrid/default", horizon=144)
    pol = POLICIES.build("random")
    assert day(env, pol, 3) == day(env, pol, 3)


# -- zero violations under the exact flow ----------------------------------------------------------------
def hostile_latents(rng: np.random.Generator, dim: int):
    k = 0
    while True:
        k += 1
        z = rng.uniform(-1.0, 1.0, dim)
        if k % 5 == 1:
            z = z * 1e12
        elif k % 5 == 2:
            z[rng.integers(dim)] = np.nan
        elif k % 5 == 3:
            z = np.where(rng.uniform(size=dim) < 0.5, np.inf, -np.inf)
        elif k % 5 == 4:
            z = np.ones(dim)  # everyone at full power, every pair plugged in
        yield z


@pytest.mark.parametrize("scenario, horizon", [("evgrid/default", None), ("evgrid/large", 200)])
@pytest.mark.parametrize("hostile", [False, True])
def test_projected_days_have_no_violations_under_the_sweep(scenario, horizon, hostile):
    env = make(scenario, horizon=horizon)
    rng = np.random.default_rng(7)
    env.reset(seed=7)
    gen = hostile_latents(rng, env.action_space.shape[0]) if hostile else None
    grid = env.station.grid
    steps = 0
    while True:
        z = next(gen) if hostile else rng.uniform(-1.0, 1.0, env.action_space.shape[0])
        t = env.state.t
        _, _, term, _, info = env.step(z)
        steps += 1
        assert info["cost"] == 0, info["violations"]
        # an independent look at the exact flow of what was executed
        res = env.last_projection
        if res is not None and res.action.blocks:
            p = np.zeros(env.R)
            p[res.action.blocks[0].label["chargers"]] = res.action.x[0]
            chk = grid.check(t, p)
            assert chk.transformer_kva <= env.station.transformer_kva * (1 + 1e-9)
            assert chk.v_min >= env.station.v_band[0] * (1 - 1e-9)
            assert np.nanmax(np.append(chk.line_loading, 0.0)) <= 1 + 1e-9
        if term:
            break
    m = info["episode_metrics"]
    assert m["violations"] == 0 and m["energy_delivered_kwh"] > 0 and steps > 50
    assert m["peak_transformer_loading"] > 0.9  # the grid binds: the zero is not for want of load


def test_lp_vertices_that_push_single_rows_to_their_bounds_are_safe():
    """For mid-day states, maximise each linear row alone over the block; the sweep must still accept it."""
    env = make("evgrid/large")
    rng = np.random.default_rng(1)
    env.reset(seed=1)
    checked = 0
    grid = env.station.grid
    while env.state.t < 200:
        env.step(rng.uniform(-1, 1, env.action_space.shape[0]))
        s = env.state
        if env.state.t % 20 or not np.any(s.car_at >= 0):
            continue
        blk = env.spec_logic.block_for(s, np.zeros((0, 2), dtype=np.int64))  # the cars plugged in now
        for k in range(blk.A.shape[0]):
            lp = linprog(-blk.A[k], A_ub=blk.A, b_ub=blk.b, bounds=list(zip(blk.lb, blk.ub)), method="highs")
            assert lp.status == 0
            p = np.zeros(env.R)
            p[blk.label["chargers"]] = lp.x
            counts = grid.check(s.t, p).counts
            assert sum(counts.values()) == 0, (s.t, grid.kind[k], counts)
            checked += 1
    assert checked > 20


def test_compiled_block_equals_its_numpy_definition():
    """The block kernel (packed constants, packed result, plain loops) against the definitions written with numpy:
    ``upper_bounds``, ``GridModel.rhs``, the columns of ``A_full``, a strictly feasible anchor, the features."""
    from cps_lirl.domains.evgrid.spec import cars_after
    from cps_lirl.projection.first_paths import FirstPaths, QPPath, first_paths
    from cps_lirl.projection.qp import QPProjector

    env = make("evgrid/large")
    spec, grid = env.spec_logic, env.station.grid
    qp = QPProjector()
    paths: set[QPPath] = set()
    rng = np.random.default_rng(3)
    env.reset(seed=3)
    checked = 0
    while env.state.t < 250:
        s = env.state
        waiting = np.flatnonzero(s.waiting)
        free = np.flatnonzero(s.car_at < 0)
        k = min(len(waiting), len(free))
        pairs = np.stack([rng.permutation(waiting)[:k], rng.permutation(free)[:k]], axis=1).astype(np.int64)
        blk = spec.block_for(s, pairs)
        car = cars_after(s, pairs)
        cols = np.flatnonzero(car >= 0)
        if blk is None:
            assert cols.size == 0
        else:
            ub_full = spec.upper_bounds(s, car)
            assert blk.label["chargers"].tolist() == cols.tolist() and blk.label["cars"].tolist() == car[cols].tolist()
            np.testing.assert_array_equal(blk.lb, 0.0)
            np.testing.assert_allclose(blk.ub, ub_full[cols], rtol=0, atol=0)
            np.testing.assert_array_equal(blk.A, grid.A_full[:, cols])
            np.testing.assert_allclose(blk.b, grid.rhs(s.t, ub_full), rtol=1e-12, atol=1e-14)
            assert blk.residual(blk.anchor) == 0.0 and np.all(blk.A @ blk.anchor < blk.b)
            c = car[cols]
            lax = (s.departure[c] - s.t) * s.dt_h - s.energy_rem[c] / np.maximum(blk.ub, 1e-9)
            price = spec.info.sell_price[cols]
            d = s.departure[c]
            rank = (np.ones(len(c)) if len(c) == 1 else
                    1.0 - ((d[None, :] < d[:, None]).sum(1) + 0.5 * ((d[None, :] == d[:, None]).sum(1) - 1)) / (len(c) - 1))
            phi = np.clip(np.stack([np.ones(len(c)), 1.0 - 2.0 * lax / spec.info.laxity_scale_h,
                                    2.0 * (price - s.tariff) / price - 1.0, 2.0 * s.energy_rem[c] / s.energy_req[c] - 1.0,
                                    rank], axis=1), -1.0, 1.0)
            np.testing.assert_allclose(blk.label["phi"], phi, rtol=1e-12, atol=1e-12)
            # the decoded point from the same kernel call: the block's own decoder, bit for bit
            z_c = rng.uniform(-1, 1, spec.n_continuous)
            (d2,) = spec.decoded_blocks(s, pairs, z_c)
            blk2, v, none = d2.block, d2.v, d2.first
            np.testing.assert_array_equal(blk2.b, blk.b)
            np.testing.assert_array_equal(v, blk2.decode(z_c))
            # and the QP's first paths in the same call: what first_paths and project give on their own
            (d3,) = spec.decoded_blocks(s, pairs, z_c, dual_iter=qp.dual_iter)
            blk3, v3, first = d3.block, d3.v, d3.first
            want = first_paths(v3, blk3.A, blk3.b, blk3.lb, blk3.ub, blk3.anchor, qp.dual_iter)
            assert none is None and isinstance(first, FirstPaths) and type(first.path) is QPPath
            assert (first.viol, first.certified, first.path, first.pull) == (want.viol, want.certified, want.path,
                                                                             want.pull)
            np.testing.assert_array_equal(first.x, want.x)
            alone, fused = qp.project(blk3, v3), qp.project(blk3, v3, first)
            assert (alone.status, alone.solver_status) == (fused.status, fused.solver_status)
            np.testing.assert_array_equal(alone.x, fused.x)
            paths.add(first.path)
            gain = spec.PRIORITY_GAIN * float(np.max(grid.p_limit_kw))
            np.testing.assert_allclose(v, np.clip(blk.ub + gain * (phi @ z_c), 0.0, blk.ub + gain), rtol=1e-12, atol=1e-9)
            checked += 1
        env.step(rng.uniform(-1, 1, env.action_space.shape[0]))
    assert checked > 100 and {QPPath.INTERIOR, QPPath.DUAL_EXACT} <= paths  # interior and the certified dual at least
    with pytest.raises(IndexError, match="outside the day"):
        spec.block_for(dataclasses.replace(env.state, t=grid.steps), np.zeros((0, 2), dtype=np.int64))


def test_block_buffer_layout_is_one_definition():
    """The views of the block kernel's float buffer (``_unpack_block``, compiled in the kernel, plain Python in
    ``EVSpec._block``) cover it in order, without gaps or overlaps, and ``_block_buffer_size`` is their sum."""
    from cps_lirl.domains.evgrid.kernels import N_CONTINUOUS, _block_buffer_size, _unpack_block, _unpack_block_py

    for n, m in ((1, 0), (1, 3), (4, 1), (14, 40)):
        size = _block_buffer_size(n, m)
        buf = np.arange(size, dtype=np.float64)
        parts = _unpack_block(buf, n, m)
        shapes = [(n,), (n,), (n,), (m,), (m, n), (n, N_CONTINUOUS), (n,), (n,)]
        assert [p.shape for p in parts] == shapes
        assert np.array_equal(np.concatenate([p.ravel() for p in parts]), buf)
        for p, q in zip(parts, _unpack_block_py(buf, n, m)):
            assert (q.size == 0 or np.shares_memory(q, buf)) and np.array_equal(p, q)


def test_compiled_candidates_equal_their_numpy_definition():
    """``EVSpec.candidates`` (one compiled call) against ``candidates_reference`` bit for bit: pairs, features,
    free slots, on every step of a day with random actions (queues of every length, chargers coming free)."""
    env = make("evgrid/large")
    spec = env.spec_logic
    rng = np.random.default_rng(4)
    env.reset(seed=4)
    sizes = set()
    while True:
        s = env.state
        got, want = spec.candidates(s), spec.candidates_reference(s)
        np.testing.assert_array_equal(got.tasks, want.tasks)
        np.testing.assert_array_equal(got.resources, want.resources)
        np.testing.assert_array_equal(got.features, want.features)
        assert dict(got.slots) == dict(want.slots) and got.allow_unassigned == want.allow_unassigned
        sizes.add(len(got))
        _, _, term, trunc, _ = env.step(rng.uniform(-1, 1, env.action_space.shape[0]))
        if term or trunc:
            break
    assert 0 in sizes and len(sizes) > 5


def test_precompiled_margins_equal_the_long_way():
    grid = load_station(scenario_file("evgrid/large")).grid
    rng = np.random.default_rng(0)
    for t in range(0, grid.steps, 13):
        ub = grid.p_limit_kw * rng.uniform(0, 1, grid.R) * (rng.uniform(size=grid.R) < 0.6)
        np.testing.assert_allclose(grid.margins(t, ub), grid.margins_reference(t, ub), rtol=1e-12, atol=1e-15)


# -- the checker can fail ----------------------------------------------------------------------------------
def test_uncontrolled_raw_violates_the_limits():
    pol = POLICIES.build("uncontrolled")
    env = make("evgrid/default", **pol.env_options)
    m = day(env, pol, 0)
    assert m["violations"] > 0 and m["violation_rate"] > 0
    assert m["violations/transformer"] + m["violations/voltage"] + m["violations/line_ampacity"] > 0


# -- a hand-worked case ------------------------------------------------------------------------------------
def one_charger_station(**over) -> dict:
    """One 50 kW charger (pf 1, 80 A) on the LV bus of a 60 kVA transformer; 20 kW base load at 00:00-01:00."""
    st = {
        "name": "hand",
        "time": {"step_minutes": 5, "steps": 288},
        "grid": {"voltage_kv": 0.4, "base_kva": 1000.0, "slack_voltage_pu": 1.0, "voltage_band_pu": [0.95, 1.05],
                 "transformer": {"kva": 60.0, "uk_percent": 4.0, "r_percent": 1.1, "lv_bus": "lv"}, "lines": []},
        "chargers": [{"id": "DC1", "bus": "lv", "kind": "DC", "connectors": ["ccs"], "max_power_kw": 50.0,
                      "max_current_a": 80.0, "power_factor": 1.0}],
        "base_load": {"kw_by_hour": [20.0] + [0.0] * 23, "power_factor": 1.0, "bus_share": {"lv": 1.0}},
        "tariff": {"price_per_kwh_by_hour": [0.2] * 24},
        "selling_price_per_kwh": {"DC": 0.6},
        "connectors": {"ccs": ["ccs"]},
        "arrivals": {"rate_per_hour": [1.0] * 24, "max_wait_minutes": 15, "queue_size": 4,
                     "fleet": [{"name": "ccs", "share": 1.0, "connector": "ccs", "max_power_kw": [50.0],
                                "energy_kwh": [10.0, 40.0], "dwell_hours": [1.0, 3.0]}]},
    }
    for k, v in over.items():
        st[k] = v
    return st


def write_sessions(path: Path, rows: list[dict], columns=("session_id", "arrival", "departure", "energy_kwh",
                                                            "max_power_kw", "connector")) -> Path:
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(columns), extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    return path


def test_hand_worked_transformer_limit(tmp_path):
    """At 00:00 the transformer binds. By hand (1000 kVA base, pf 1 everywhere, so one exact facet):

    transformer z = uk * S_base / S_rated = 0.04 * 1000 / 60 = 0.666667 pu; its current cap is
    60 kVA / 1.0 pu = 0.06 pu, below (20 + 50) / 1000 / 0.95 = 0.0737 pu, so i_max = 0.06 and the
    loss margin is |z| i_max^2 = 0.0024 pu = 2.4 kW; the row is P_base + P <= S_rated - margin - 1e-6 pu:
    P <= 60 - 20 - 2.4 - 0.001 = 37.599 kW (the charger's own limit is min(50, sqrt3 0.4 0.95 80) = 50 kW;
    the voltage row allows 2 r (P_b + P) <= 1 - 0.95^2 - |z|^2 i_max^2, P <= 241 kW).
    """
    path = tmp_path / "hand.json"
    path.write_text(json.dumps(one_charger_station()))
    ses = write_sessions(tmp_path / "s.csv", [{"session_id": "car", "arrival": 0, "departure": 300,
                                               "energy_kwh": 100, "max_power_kw": 50, "connector": "ccs"}])
    env = EVGridEnv(path, sessions=ses, horizon=24)
    env.reset(seed=0)
    z_full = np.ones(env.action_space.shape[0])  # plug in, full power wished
    _, r, _, _, info = env.step(z_full)
    p = env.last_projection.action.x[0]
    z_pu = 0.04 * 1000.0 / 60.0
    expected = 60.0 - 20.0 - 1000.0 * z_pu * 0.06 ** 2 - 1000.0 * 1e-6
    assert expected == pytest.approx(37.599, abs=1e-9)
    assert p[0] == pytest.approx(expected, rel=1e-9)
    assert info["cost"] == 0
    chk = env.station.grid.check(0, p)
    assert chk.transformer_kva < 60.0  # the exact flow, losses included, is inside the rating
    assert r == pytest.approx(expected * (0.6 - 0.2) / 12.0, rel=1e-9)  # revenue of 5 minutes
    # after 01:00 (no base load) the charger's own 50 kW limit binds instead
    env.reset(seed=0)
    for _ in range(13):
        env.step(z_full)
    assert env.last_projection.action.x[0][0] == pytest.approx(50.0, rel=1e-12)


# -- bad input --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("mutate, needles", [
    (lambda st: st["chargers"][0].__setitem__("max_power_kw", -22.0), ["chargers[0]", "max_power_kw"]),
    (lambda st: st["chargers"][0].__setitem__("max_current_a", -5.0), ["chargers[0]", "max_current_a"]),
    (lambda st: st["chargers"][0].update(max_power_kw=150.0, max_current_a=250.0),
     ["chargers[0]", "max_power_kw", "never carry"]),
    (lambda st: st["grid"]["transformer"].__setitem__("kva", -60.0), ["grid.transformer.kva"]),
    (lambda st: st["base_load"].__setitem__("kw_by_hour", [80.0] * 24), ["base_load", "no room"]),
])
def test_bad_station_names_the_field_and_writes_nothing(tmp_path, capsys, mutate, needles):
    st = one_charger_station()
    mutate(st)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(st))
    with pytest.raises(ConfigError) as e:
        parse_station(copy.deepcopy(st))
    for n in needles:
        assert n in str(e.value)
    out = tmp_path / "export"
    assert main(["evaluate", str(path), "--policy", "edf", "--episodes", "1", "--export", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needles[-1] in err
    assert not out.exists()


@pytest.mark.parametrize("rows, columns, needles", [
    ([{"arrival": 0, "departure": 60, "energy_kwh": 10, "max_power_kw": 50}],
     ("arrival", "departure", "energy_kwh", "max_power_kw"), ["connector", "missing"]),
    ([{"session_id": "a", "arrival": 0, "departure": 60, "energy_kwh": 10, "max_power_kw": 50, "connector": "ccs"},
      {"session_id": "late", "arrival": 120, "departure": 90, "energy_kwh": 10, "max_power_kw": 50, "connector": "ccs"}],
     None, ["row 3", "late", "departure"]),
    ([{"session_id": "a", "arrival": 0, "departure": 60, "energy_kwh": -1, "max_power_kw": 50, "connector": "ccs"}],
     None, ["row 2", "energy_kwh"]),
])
def test_bad_session_csv_names_the_column_or_row_and_writes_nothing(tmp_path, capsys, rows, columns, needles):
    station = tmp_path / "hand.json"
    station.write_text(json.dumps(one_charger_station()))
    kw = {} if columns is None else {"columns": columns}
    ses = write_sessions(tmp_path / "s.csv", rows, **kw)
    with pytest.raises(ConfigError) as e:
        read_sessions(ses, load_station(station))
    for n in needles:
        assert n in str(e.value)
    out = tmp_path / "export"
    assert main(["evaluate", str(station), "--policy", "edf", "--episodes", "1", "--export", str(out),
                 "--env-opt", f"sessions={ses}"]) == 2
    assert needles[-1] in capsys.readouterr().err
    assert not out.exists()


# -- the export, checked independently against limits.json ------------------------------------------------
def recheck(export: Path) -> dict[str, int]:
    """Count limit breaches in charging.csv / feeder.csv against limits.json (no project code)."""
    lim = json.loads((export / "limits.json").read_text())
    ch = {c["id"]: c for c in lim["chargers"]}
    lo, hi = lim["voltage_pu"]
    bad = {"charger_power": 0, "charger_current": 0, "transformer": 0, "voltage": 0, "line": 0}
    per_step: dict[int, float] = {}
    with (export / "charging.csv").open() as f:
        for row in csv.DictReader(f):
            c = ch[row["charger"]]
            p, i = float(row["power_kw"]), float(row["current_a"])
            bad["charger_power"] += p > c["max_power_kw"] * (1 + 1e-6)
            bad["charger_current"] += i > c["max_current_a"] * (1 + 1e-6)
            if p > 0:
                assert row["vehicle"], row
                # I = P / (sqrt3 V pf) at a bus voltage inside the band (or the breach is counted above)
                v_kv = lim["nominal_voltage_kv"]
                assert p / (SQRT3 * v_kv * hi * c["power_factor"]) * (1 - 1e-6) <= i
            per_step[int(row["step"])] = per_step.get(int(row["step"]), 0.0) + p
    with (export / "feeder.csv").open() as f:
        for row in csv.DictReader(f):
            s = math.hypot(float(row["transformer_kw"]), float(row["transformer_kvar"]))
            bad["transformer"] += s > lim["transformer_kva"] * (1 + 1e-6)
            bad["voltage"] += float(row["min_voltage_pu"]) < lo * (1 - 1e-6) or float(row["max_voltage_pu"]) > hi * (1 + 1e-6)
            bad["line"] += float(row["max_line_loading"]) > 1 + 1e-6
            # the transformer delivers the chargers plus base load plus losses
            assert float(row["transformer_kw"]) >= per_step[int(row["step"])] * (1 - 1e-9)
    return bad


@pytest.mark.parametrize("policy, clean", [("edf", True), ("uncontrolled", False)])
def test_export_agrees_with_limits(tmp_path, policy, clean):
    out = tmp_path / "export"
    assert main(["evaluate", "evgrid/default", "--policy", policy, "--episodes", "1", "--export", str(out)]) == 0
    names = {p.name for p in out.iterdir()}
    assert {"charging.csv", "feeder.csv", "limits.json", "metrics.json", "station.json"} <= names
    assert json.loads((out / "station.json").read_text()) == json.loads(scenario_file("evgrid/default").read_text())
    bad = recheck(out)
    m = json.loads((out / "metrics.json").read_text())["metrics"]
    with (out / "charging.csv").open() as f:
        energy = sum(float(r["power_kw"]) for r in csv.DictReader(f)) * 5 / 60
    assert energy == pytest.approx(m["energy_delivered_kwh"], rel=1e-5)
    if clean:
        assert sum(bad.values()) == 0 and m["violations"] == 0
    else:
        assert bad["transformer"] + bad["voltage"] + bad["line"] > 0 and m["violations"] > 0


# -- baselines ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["equal-share", "edf", "llf"])
def test_projected_baselines_are_feasible_and_serve_cars(name):
    pol = POLICIES.build(name)
    env = make("evgrid/default", **pol.env_options)
    m = day(env, pol, 0)
    assert m["violations"] == 0
    # started_rate is what success_rate meant before issue 20 (cars that started charging); success_rate now
    # counts the cars that got their energy, never more
    assert m["started_rate"] > 0.8 and m["energy_fraction"] > 0.7
    assert m["success_rate"] <= m["started_rate"]


def test_greedy_points_are_their_own_projection():
    """EDF's point is computed on the block's rows, so the projection executes it unchanged."""
    pol = POLICIES.build("edf")
    env = make("evgrid/default", horizon=200)
    pol.reset(env, 0)
    obs, _ = env.reset(seed=0)
    statuses = set()
    while True:
        obs, _, term, _, info = env.step(pol.act(env, obs))
        statuses.update(info["projection"]["qp_status"])
        if term:
            break
    assert statuses == {"interior"}


def test_offline_optimal_hand_worked_day(tmp_path):
    """One 50 kW DC charger, no base load, tariff 0.30 except 0.10 in 01:00-02:00, selling price 0.60.

    One car, 00:00-02:00, 20 kWh, 50 kW. By hand: the best is to plug it in at once and deliver all 20 kWh
    in the cheap hour (12 steps x 50 kW x 5 min = 50 kWh of room), revenue 20 (0.60 - 0.10) = 10.0;
    EDF charges at once, 20 (0.60 - 0.30) = 6.0. No integrality gap: the LP bound is the same 10.0.
    """
    st = one_charger_station(tariff={"price_per_kwh_by_hour": [0.3, 0.1] + [0.3] * 22},
                             base_load={"kw_by_hour": [0.0] * 24, "power_factor": 1.0, "bus_share": {"lv": 1.0}})
    st["grid"]["transformer"]["kva"] = 100.0
    path = tmp_path / "tou.json"
    path.write_text(json.dumps(st))
    ses = write_sessions(tmp_path / "s.csv", [{"session_id": "a", "arrival": 0, "departure": 120, "energy_kwh": 20,
                                               "max_power_kw": 50, "connector": "ccs"}])
    pol = POLICIES.build("offline-plan", time_limit=10)
    m = day(EVGridEnv(path, sessions=ses, horizon=36), pol, 0)
    plan = pol.plan
    assert plan.plug == {0: (0, 0)}
    assert m["violations"] == 0
    assert m["revenue"] == pytest.approx(10.0, abs=1e-6)
    assert plan.objective_revenue == pytest.approx(10.0, abs=1e-6)
    assert plan.bound_revenue == pytest.approx(10.0, abs=2e-3)  # + the start bonus
    assert all(p == pytest.approx(0.0, abs=1e-9) for (c, t), p in plan.power.items() if t < 12)
    edf = day(EVGridEnv(path, sessions=ses, horizon=36), POLICIES.build("edf"), 0)
    assert edf["revenue"] == pytest.approx(6.0, abs=1e-6)


def test_offline_optimal_is_feasible_and_bounds_its_plan(tmp_path):
    """Six cars, two 50 kW chargers behind an 80 kVA transformer: the plug-in schedule matters and the
    simulator's margins (they read the connected cars) differ from the relaxed model's."""
    st = one_charger_station()
    st["chargers"].append({"id": "DC2", "bus": "lv", "kind": "DC", "connectors": ["ccs"], "max_power_kw": 50.0,
                           "max_current_a": 80.0, "power_factor": 1.0})
    st["grid"]["transformer"]["kva"] = 80.0
    path = tmp_path / "two.json"
    path.write_text(json.dumps(st))
    rows = [{"session_id": f"c{k}", "arrival": 5 * k, "departure": 5 * k + 90, "energy_kwh": 20 + 3 * k,
             "max_power_kw": 50, "connector": "ccs"} for k in range(6)]
    ses = write_sessions(tmp_path / "s.csv", rows)
    env = EVGridEnv(path, sessions=ses, horizon=48)
    pol = POLICIES.build("offline-plan", time_limit=10)
    m = day(env, pol, 0)
    assert m["violations"] == 0
    plan = pol.plan
    # integral: each served car has one plug-in (group, step) inside its waiting window
    for c, (g, t) in plan.plug.items():
        assert 0 <= t - env.state.arrival[c] < env.station.max_wait_steps
    planned_kwh = sum(plan.power.values()) * 5 / 60
    assert planned_kwh <= sum(r["energy_kwh"] for r in rows) + 1e-6
    assert planned_kwh <= 80.0 * 48 * 5 / 60
    # the plan fits the simulator's rows, so its replay earns exactly the plan's revenue
    assert m["revenue"] == pytest.approx(plan.objective_revenue, rel=1e-7, abs=1e-7)
    assert m["energy_delivered_kwh"] == pytest.approx(planned_kwh, rel=1e-7)
    # the relaxed model bounds every controller; the plan starts from EDF's day, so it is not worse
    assert plan.lp_bound_revenue >= plan.bound_revenue - 1e-9 >= m["revenue"] - 1e-9
    assert 0.0 <= plan.gap < 1.0
    edf = day(EVGridEnv(path, sessions=ses, horizon=48), POLICIES.build("edf"), 0)
    assert edf["revenue"] <= plan.bound_revenue * (1 + 1e-9)
    assert m["revenue"] >= edf["revenue"] - 1e-6
    info = pol.episode_info()
    assert info["offline/plan_revenue"] == pytest.approx(plan.objective_revenue)


def test_default_latent_serves_the_earliest_departure_first(tmp_path):
    """Two 50 kW cars behind an 80 kVA transformer with 20 kW base load: the row binds (about 57 kW left).

    ``z = 0`` is the spec's default: both cars plugged in, full-power wishes with an overshoot for the
    earlier departure (``v = ub + K P 0.5 rank``), so the projection (``x_i = min(ub_i, v_i - lambda)``)
    gives the car leaving first its full 50 kW and the other the rest.
    """
    st = one_charger_station()
    st["chargers"].append({"id": "DC2", "bus": "lv", "kind": "DC", "connectors": ["ccs"], "max_power_kw": 50.0,
                           "max_current_a": 80.0, "power_factor": 1.0})
    st["grid"]["transformer"]["kva"] = 80.0
    path = tmp_path / "two.json"
    path.write_text(json.dumps(st))
    rows = [{"session_id": "late", "arrival": 0, "departure": 120, "energy_kwh": 40, "max_power_kw": 50,
             "connector": "ccs"},
            {"session_id": "early", "arrival": 0, "departure": 40, "energy_kwh": 30, "max_power_kw": 50,
             "connector": "ccs"}]
    env = EVGridEnv(path, sessions=write_sessions(tmp_path / "s.csv", rows), horizon=12)
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.zeros(env.action_space.shape, np.float32))
    assert info["cost"] == 0
    res = env.last_projection
    blk, x = res.action.blocks[0], res.action.x[0]
    power = {env.sessions.ids[c]: float(p) for c, p in zip(blk.label["cars"], x)}
    assert set(power) == {"late", "early"}
    assert power["early"] == pytest.approx(50.0, rel=1e-6)
    assert 0.0 < power["late"] < 10.0
    assert power["early"] + power["late"] == pytest.approx(float(np.min(blk.b / blk.A.max(axis=1))), rel=1e-3)


def test_a_day_does_not_depend_on_the_days_before():
    """The projection is exact, so an env that has run other days first replays a day to the last digit."""
    def day(env, seed):
        env.reset(seed=seed)
        z = np.zeros(env.action_space.shape, dtype=np.float32)
        while True:
            _, _, term, trunc, info = env.step(z)
            if term or trunc:
                return info["episode_metrics"]

    fresh = EVGridEnv("evgrid/default")
    used = EVGridEnv("evgrid/default")
    for s in range(6):
        day(used, s)
    assert day(used, 10000) == day(fresh, 10000)


def test_highs_banner_stays_off_standard_output():
    """``evaluate --json`` prints JSON only: HiGHS's banner (printed by the first constructor up to highspy 1.15,
    by ``run`` with the output on from 1.16) never reaches standard output."""
    import subprocess
    import sys

    def stdout_of(make: str) -> str:
        code = f"print('before'); h = {make}; h.run(); print('after')"
        return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout

    # the control: a plain Highs prints its banner on standard output (so the check below can fail)
    assert "HiGHS" in stdout_of("__import__('highspy').Highs()")
    assert stdout_of("__import__('cps_lirl.domains.evgrid._highs', fromlist=['x']).quiet_highs()") == "before\nafter\n"
