"""The elevator door-header lines (assembly/elevator-pilot, assembly/elevator-<N>): two lines of one
two-arm workcell with a machine each, three operations per workpiece, all on the workpiece's line."""

from __future__ import annotations

import json

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from cps_lirl.domains.assembly.env import AssemblyEnv, elevator_episodes, elevator_scenario
from cps_lirl.domains.assembly.motion import CellMotion
from cps_lirl.domains.assembly.scenario import parse_scenario
from cps_lirl.errors import ConfigError, UserError
from cps_lirl.experiments.run import evaluate
from cps_lirl.paths import scenario_file
from cps_lirl.domains.assembly.planners import LineFirstPolicy
from cps_lirl.registry import SCENARIOS, make

PILOT = "assembly/elevator-pilot"
TOL = 1e-6


def pilot_data(**changes):
    data = json.loads(scenario_file(PILOT).read_text())
    data.update(changes)
    return data


def run(env, policy=None, seed=0):
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    if policy is not None:
        policy.reset(env, seed)
    done, total_cost = False, 0
    while not done:
        a = policy.act(env, obs) if policy is not None else rng.uniform(-1, 1, env.action_space.shape)
        obs, _, term, trunc, info = env.step(a)
        total_cost += info["cost"]
        done = term or trunc
    return info["episode_metrics"], total_cost


def test_env_api_and_spaces():
    env = AssemblyEnv(PILOT)
    check_env(env, skip_render_check=True)
    assert env.K == 3 and env.R == 2 and env.J == 5
    # 7 scoring weights + per line (2 arms x 10 trajectory numbers)
    assert env.action_space.shape == (7 + 2 * 20,)
    assert isinstance(env.spec_logic.path(0, 0, 0), CellMotion)
    # each line reads its own 20 latent entries (different speeds on lines started together)
    assert [env.spec_logic.block(r, 0, 0).latent_offset for r in (0, 1)] == [0, 20]
    assert "routing" in env.checker.names


@pytest.mark.parametrize("who", ["random", "line0-first"])
def test_zero_violations_with_the_dense_checker(who):
    env = AssemblyEnv(PILOT, physical_check=True)
    for seed in range(2 if who == "random" else 1):
        m, cost = run(env, None if who == "random" else LineFirstPolicy(), seed)
        assert cost == 0 and m["violations"] == 0 and m["completed"] == 1.0
    # every workpiece ran all three operations on one line, one workpiece per line at a time
    line = {}
    for rec in env.records:
        assert line.setdefault(rec.job, rec.robot) == rec.robot
    for r in range(env.R):
        spans = {}
        for rec in env.records:
            if rec.robot == r:
                a, b = spans.get(rec.job, (np.inf, -np.inf))
                spans[rec.job] = (min(a, rec.start), max(b, rec.end))
        iv = sorted(spans.values())
        assert all(p[1] <= q[0] + TOL for p, q in zip(iv, iv[1:]))


def _nominal(seg):
    return seg.T_min + 0.5 * (seg.T_max - seg.T_min)


def _hand_durations(spec, r, first_pose):
    """The three operations of one workpiece on line r, by hand: each arm's two segments at the
    dispatcher's nominal speed, the operation = slowest arm + the machine step."""
    out, pose = [], first_pose
    for k in range(3):
        path = spec.path(r, pose, k)
        arms = [sum(_nominal(seg) for seg in m.segments) for m in path.motions]
        out.append(max(arms) + spec.sc.operations[k].machine_s)
        pose = k + 1
    return out


def test_hand_worked_one_and_three_workpieces():
    env = AssemblyEnv(parse_scenario(pilot_data(jobs=1, name="assembly/elevator-1")), physical_check=True)
    m, cost = run(env, LineFirstPolicy())
    spec = env.spec_logic
    d = _hand_durations(spec, 0, 0)
    assert cost == 0
    assert [rec.robot for rec in env.records] == [0, 0, 0]  # a lone workpiece goes to line 0
    assert [rec.end - rec.start for rec in env.records] == pytest.approx(d, abs=TOL)
    assert m["makespan"] == pytest.approx(sum(d), abs=TOL)
    assert m["utilisation_0"] == pytest.approx(1.0) and m["utilisation_1"] == 0.0
    # energy: the three operations (arm motions, arms waiting, machine) + line 1 holding at home
    e_ops = sum(spec.path(0, p, k).energy(rec.x) for (p, k), rec in zip([(0, 0), (1, 1), (2, 2)], env.records))
    assert m["energy"] == pytest.approx(e_ops + spec.hold_w[1, 0] * sum(d), rel=1e-9)
    assert m["energy_machine"] == pytest.approx(500.0 * (10 + 14 + 3))

    env = AssemblyEnv(parse_scenario(pilot_data(jobs=3, name="assembly/elevator-3")), physical_check=True)
    m, cost = run(env, LineFirstPolicy())
    first = sum(_hand_durations(spec, 0, 0))  # workpieces 0 and 1 at once, on lines 0 and 1
    second = sum(_hand_durations(spec, 0, 3))  # workpiece 2 on line 0, its arms at the O3 pose
    assert cost == 0
    assert {rec.job: rec.robot for rec in env.records} == {0: 0, 1: 1, 2: 0}
    assert m["makespan"] == pytest.approx(first + second, abs=TOL)
    assert m["utilisation_0"] == pytest.approx(1.0)
    assert m["utilisation_1"] == pytest.approx(first / (first + second), abs=TOL)


def test_dispatcher_fills_line_0_first_and_exports_a_checkable_schedule(tmp_path):
    res = evaluate(PILOT, policy="line0-first", episodes=1, export=tmp_path, env_options={"physical_check": True})
    m = res.episodes[0]
    assert m["violations"] == 0 and m["utilisation_0"] == pytest.approx(1.0) and m["utilisation_1"] < 0.75
    sched = json.loads((tmp_path / "schedule.json").read_text())
    robot = json.loads((tmp_path / "robot.json").read_text())
    ops = sched["operations"]
    assert sorted({o["job"] for o in ops if o["robot"] == 0}) == [0, 2, 4]
    assert sorted({o["job"] for o in ops if o["robot"] == 1}) == [1, 3]
    vmax = {(w["robot"], a["arm"]): np.array(a["urdf_velocity_limits"]) * a["velocity_scale"]
            for w in robot["workcells"] for a in w["arms"]}
    assert robot["workcells"][0]["arms"][1]["urdf_file"] == "ur10_robot.urdf"
    last_q: dict[tuple[int, int], list] = {}
    for o in sorted(ops, key=lambda o: o["start"]):
        assert len(o["arms"]) == 2
        assert o["machine"]["start"] == pytest.approx(o["start"] + max(a["motion_duration"] for a in o["arms"]))
        assert o["end"] == pytest.approx(o["machine"]["end"])
        for a in o["arms"]:
            t, q, qd = (np.array(a["samples"][k]) for k in ("t", "q", "qd"))
            assert t[0] == pytest.approx(o["start"]) and t[-1] == pytest.approx(o["start"] + a["motion_duration"])
            assert a["motion_duration"] == pytest.approx(sum(s["T"] for s in a["trajectory"]["segments"]))
            assert np.all(np.abs(qd) <= vmax[o["robot"], a["arm"]] + 1e-9)
            key = (o["robot"], a["arm"])
            if key in last_q:  # each arm starts where it stood
                assert np.allclose(q[0], last_q[key])
            last_q[key] = a["q_goal"]
        assert o["energy"] == pytest.approx(sum(o["energy_parts"].values()))
    assert sched["makespan"] == pytest.approx(max(o["end"] for o in ops))


def test_planner_works_on_the_elevator_lines():
    res = evaluate(PILOT, policy="time-opt", episodes=1, env_options={"physical_check": True},
                   policy_options={"time_limit": 3.0})
    m = res.episodes[0]
    assert m["violations"] == 0 and m["completed"] == 1.0 and m["planner/deviations"] == 0


def test_elevator_n_is_generated_from_the_pilot():
    assert "assembly/elevator-2" in SCENARIOS
    env = make("assembly/elevator-2")
    assert env.J == 2 and env.K == 3 and env.scenario_name == "assembly/elevator-2"
    norm = env.sc.normalisation
    assert norm.episodes == elevator_episodes(2) and norm.policy == "random" and norm.makespan_std > 0
    assert elevator_scenario(2) is elevator_scenario(2)  # built once per process
    assert make("assembly/elevator-20").sc.normalisation.episodes == 100  # the shipped file
    with pytest.raises(UserError, match="at least 1 workpiece"):
        SCENARIOS.entry("assembly/elevator-0")


def test_bad_inputs_name_the_field():
    with pytest.raises(ConfigError, match="'operations'.*exactly 4"):
        parse_scenario(pilot_data(operations_per_job=4))
    with pytest.raises(ConfigError, match="'operations_per_job'"):
        parse_scenario(pilot_data(operations_per_job=0))
    with pytest.raises(ConfigError, match="'routing'.*same_workcell"):
        parse_scenario(pilot_data(routing="line"))
    with pytest.raises(ConfigError, match="'latent'.*per_workcell"):
        parse_scenario(pilot_data(latent="separate"))
    bad = pilot_data()
    bad["operations"][1]["arms"] = bad["operations"][1]["arms"][:1]
    with pytest.raises(ConfigError, match=r"workcells\[0\].*'arms'.*operations\[1\]"):
        parse_scenario(bad)
    bad = pilot_data()
    bad["operations"][0]["machine_s"] = -1
    with pytest.raises(ConfigError, match=r"operations\[0\].*'machine_s'"):
        parse_scenario(bad)
    bad = pilot_data()
    bad["workcells"][1]["arms"][0]["robot"] = "kuka"
    with pytest.raises(ConfigError, match=r"arms\[0\].*'robot'"):
        parse_scenario(bad)
    bad = pilot_data()
    bad["workcells"][0]["machine_power_w"] = "a lot"
    with pytest.raises(ConfigError, match="'machine_power_w'"):
        parse_scenario(bad)
    with pytest.raises(ConfigError, match="'speed'.*nominal"):
        LineFirstPolicy(speed="fast")


def test_checker_catches_a_workpiece_leaving_its_line():
    from cps_lirl.logic.spec import HybridAction

    env = AssemblyEnv(PILOT, physical_check=True)
    env.reset(seed=0)
    z = np.zeros(env.action_space.shape)
    env.step(z)  # workpieces 0 and 1 start O1 on lines 0 and 1, at the same speed
    s = env.decision_state()
    assert list(s.reserved) == [0, 1] and np.all(s.running < 0) and list(s.job_next[:3]) == [1, 1, 0]
    x = [np.zeros(40)]
    for task, line in ((0 * 3 + 1, 1),  # workpiece 0's O2 on line 1: it is bound to line 0, line 1 holds 1
                       (2 * 3 + 0, 0)):  # a new workpiece onto line 0, which holds workpiece 0
        v = env.checker.violations(s, HybridAction(np.array([[task, line]]), x))
        assert v["routing"] >= 1
    ok = env.checker.violations(s, HybridAction(np.array([[1, 0]]), [env.spec_logic.block(0, 1, 1).anchor]))
    assert ok["routing"] == 0 and sum(ok.values()) == 0
    # the raw (unprojected) env runs the same checker and counts what a raw random policy breaks
    raw = AssemblyEnv(PILOT, projection="raw")
    raw.reset(seed=1)
    rng = np.random.default_rng(1)
    total = 0
    for _ in range(60):
        _, _, term, trunc, info = raw.step(rng.uniform(-1, 1, raw.action_space.shape))
        total += info["cost"]
        if term or trunc:
            break
    assert total > 0
