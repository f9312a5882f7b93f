"""Assembly environment: API conformance, reward bookkeeping, bad input, exports."""

from __future__ import annotations

import json

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import cps_lirl
from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.domains.assembly.scenario import load_scenario, parse_scenario
from cps_lirl.errors import ConfigError, UserError
from cps_lirl.paths import scenario_file
from cps_lirl.registry import register_gymnasium, scenario_names


@pytest.mark.parametrize("name", scenario_names("assembly"))
def test_check_env_every_assembly_scenario(name):
    env = cps_lirl.make(name)
    check_env(env, skip_render_check=True)


def test_check_env_raw_mode():
    check_env(AssemblyEnv("assembly/J10R3", projection="raw"), skip_render_check=True)


def test_gymnasium_registration():
    register_gymnasium()
    env = gym.make("cps_lirl/assembly-J10R3")
    obs, _ = env.reset(seed=0)
    assert set(obs) == {"job_progress", "job_busy", "cell_busy", "cell_pose", "cell_available", "progress"}
    env.close()


def rollout(env: AssemblyEnv, seed: int) -> tuple[list[float], dict]:
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    rewards = []
    while True:
        _, r, term, trunc, info = env.step(rng.uniform(-1, 1, env.action_space.shape))
        rewards.append(r)
        if term or trunc:
            return rewards, info


@pytest.mark.parametrize("alpha", [0.0, 0.3, 1.0])
def test_rewards_sum_to_episode_objective(alpha):
    env = AssemblyEnv("assembly/J10R3", alpha=alpha)
    rewards, info = rollout(env, 4)
    m = info["episode_metrics"]
    assert sum(rewards) == pytest.approx(m["objective"], abs=1e-9)
    norm = env.sc.normalisation
    expect = -(alpha * (m["makespan"] - norm.makespan_mean) / norm.makespan_std
               + (1 - alpha) * (m["energy"] - norm.energy_mean) / norm.energy_std)
    assert m["objective"] == pytest.approx(expect, abs=1e-9)
    assert m["energy"] == pytest.approx(m["energy_ops"] + m["energy_holding"], rel=1e-12)


def test_normalisation_statistics_reproduce_within_tolerance():
    """The stored statistics come from random feasible rollouts (trajectories uniform over the whole box):
    40 fresh ones agree within 3 standard errors."""
    env = AssemblyEnv("assembly/J10R3", trajectory_decode="box")
    ms, es = [], []
    for seed in range(1000, 1040):
        _, info = rollout(env, seed)
        ms.append(info["episode_metrics"]["makespan"])
        es.append(info["episode_metrics"]["energy"])
    n = env.sc.normalisation
    assert abs(np.mean(ms) - n.makespan_mean) < 3 * n.makespan_std / np.sqrt(40)
    assert abs(np.mean(es) - n.energy_mean) < 3 * n.energy_std / np.sqrt(40)


def test_schedule_is_consistent_and_deterministic():
    env = AssemblyEnv("assembly/J10R3")
    r1, i1 = rollout(env, 7)
    recs1 = [(r.job, r.op, r.robot, r.start, r.end) for r in env.records]
    r2, i2 = rollout(env, 7)
    assert r1 == r2 and recs1 == [(r.job, r.op, r.robot, r.start, r.end) for r in env.records]
    # precedence and capacity hold in the executed schedule itself
    end = {}
    by_robot: dict[int, list] = {}
    for job, op, robot, start, stop in recs1:
        if op > 0:
            assert start >= end[(job, op - 1)] - 1e-12
        end[(job, op)] = stop
        by_robot.setdefault(robot, []).append((start, stop))
    for spans in by_robot.values():
        spans.sort()
        assert all(a[1] <= b[0] + 1e-12 for a, b in zip(spans, spans[1:]))
    assert len(recs1) == env.J * 5


def test_export_schedule_format(tmp_path):
    env = AssemblyEnv("assembly/J10R3", physical_check=True)
    rollout(env, 1)
    files = env.export_record(tmp_path)
    assert {f.name for f in files} == {"schedule.json", "robot.json"}
    sched = json.loads((tmp_path / "schedule.json").read_text())
    robot = json.loads((tmp_path / "robot.json").read_text())
    assert sched["scenario"] == "assembly/J10R3" and len(sched["operations"]) == 50
    vmax = {w["robot"]: np.array(w["velocity_limits"]) for w in robot["workcells"]}
    for w in robot["workcells"]:  # the limits the trajectories respect: the URDF's times the arm's speed factor
        assert np.allclose(vmax[w["robot"]], np.array(w["urdf_velocity_limits"]) * w["velocity_scale"], rtol=1e-12)
    for op in sched["operations"]:
        for k in ("job", "op", "robot", "start", "end", "duration", "energy", "q_start", "q_goal", "trajectory", "samples"):
            assert k in op
        t = np.array(op["samples"]["t"])
        q = np.array(op["samples"]["q"])
        qd = np.array(op["samples"]["qd"])
        assert len(t) >= 25 and t[0] == pytest.approx(op["start"]) and t[-1] == pytest.approx(op["end"])
        assert np.allclose(q[0], op["q_start"]) and np.allclose(q[-1], op["q_goal"])
        assert np.all(np.abs(qd) <= vmax[op["robot"]] + 1e-9)
        assert op["duration"] == pytest.approx(sum(s["T"] for s in op["trajectory"]["segments"]))
    assert sched["makespan"] == pytest.approx(max(o["end"] for o in sched["operations"]))
    assert sched["energy"] == pytest.approx(sched["energy_ops"] + sched["energy_holding"])
    assert sum(o["energy"] for o in sched["operations"]) == pytest.approx(sched["energy_ops"])
    assert robot["workcells"][0]["urdf_file"] == "ur5_robot.urdf"


def test_energy_curve_is_u_shaped_for_most_operations():
    env = AssemblyEnv("assembly/J10R3")
    u_shaped = 0
    for k in range(5):
        Ts, E = env.spec_logic.path(0, k, k).transfer.energy_curve(15)
        i = int(np.argmin(E))
        if 0 < i < len(E) - 1 and E[0] > 1.02 * E[i] and E[-1] > 1.02 * E[i]:
            u_shaped += 1
    assert u_shaped >= 3


def test_bad_scenario_files(tmp_path):
    good = json.loads(scenario_file("assembly/J10R3").read_text())
    bad = dict(good, jobs=0)
    with pytest.raises(ConfigError, match="'jobs'"):
        parse_scenario(bad)
    bad = dict(good, operations=good["operations"][:4])
    with pytest.raises(ConfigError, match="'operations'.*exactly 5"):
        parse_scenario(bad)
    bad = json.loads(json.dumps(good))
    bad["workcells"][0]["robot"] = "kuka"
    with pytest.raises(ConfigError, match="'robot'.*ur3, ur5, ur10"):
        parse_scenario(bad)
    bad = json.loads(json.dumps(good))
    for c in bad["workcells"]:
        c["eligible_ops"] = [0, 1, 2, 3]
    with pytest.raises(ConfigError, match="operation 4"):
        parse_scenario(bad)
    p = tmp_path / "broken.json"
    p.write_text("{ not json")
    with pytest.raises(UserError, match="malformed JSON"):
        load_scenario(p)
    with pytest.raises(ConfigError, match="alpha"):
        AssemblyEnv("assembly/J10R3", alpha=1.5)


def test_eligibility_from_scenario_file_is_respected():
    data = json.loads(scenario_file("assembly/J10R3").read_text())
    data["workcells"][2]["eligible_ops"] = [4]  # the slow cell only moves finished reducers
    env = AssemblyEnv(parse_scenario(data))
    rollout(env, 3)
    assert all(r.op == 4 for r in env.records if r.robot == 2)
