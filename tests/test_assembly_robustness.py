"""Assembly perturbations: process-time noise and workcell breakdowns (env options, off by default)."""

from __future__ import annotations

import numpy as np
import pytest

from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.domains.assembly.scenario import N_OPS
from cps_lirl.errors import ConfigError
from cps_lirl.experiments.robustness import coverage, distribution


def rollout(env: AssemblyEnv, seed: int) -> tuple[list[float], dict, list[dict]]:
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    rewards, infos = [], []
    while True:
        _, r, term, trunc, info = env.step(rng.uniform(-1, 1, env.action_space.shape))
        rewards.append(r)
        infos.append(info)
        if term or trunc:
            return rewards, info["episode_metrics"], infos


def test_options_off_change_nothing():
    a, b = AssemblyEnv("assembly/J10R3"), AssemblyEnv("assembly/J10R3", time_noise=0.0, breakdown_p=0.0)
    ra, ma, _ = rollout(a, 3)
    rb, mb, _ = rollout(b, 3)
    assert ra == rb and ma == mb
    assert ma["breakdowns"] == 0 and ma["repair_time"] == 0 and ma["energy_dwell"] == 0


@pytest.mark.parametrize("opts", [{"time_noise": -0.1}, {"time_noise": float("nan")}, {"breakdown_p": 1.0},
                                  {"breakdown_p": -0.01}, {"max_breakdowns": -1}])
def test_bad_options_raise(opts):
    with pytest.raises(ConfigError):
        AssemblyEnv("assembly/J10R3", **opts)


def test_noise_is_a_nonnegative_dwell_with_holding_energy():
    env = AssemblyEnv("assembly/J10R3", time_noise=0.5)
    rewards, m, _ = rollout(env, 1)
    dwell = np.array([r.dwell for r in env.records])
    assert np.all(dwell >= 0) and np.count_nonzero(dwell) >= 0.3 * len(dwell)
    for rec in env.records:
        path = env.spec_logic.path(rec.robot, rec.pose_from, rec.op)
        assert rec.motion_duration == pytest.approx(path.duration(rec.x))  # the trajectory is unchanged
        assert rec.end - rec.start == pytest.approx(rec.motion_duration + rec.dwell)
        assert rec.energy == pytest.approx(path.energy(rec.x))
        assert rec.energy_dwell == pytest.approx(env.spec_logic.hold_w[rec.robot, rec.op + 1] * rec.dwell)
    # the mean of the clipped draws: half-normal, 0.399 sigma (sigma = 0.5 mu), within sampling error
    mus = []
    for rec in env.records:
        path = env.spec_logic.path(rec.robot, rec.pose_from, rec.op)
        mus.append(path.T_min + 0.5 * (path.T_max - path.T_min))
    ratio = dwell / (0.5 * np.array(mus))
    assert ratio.mean() == pytest.approx(1 / np.sqrt(2 * np.pi), abs=0.15)
    assert m["energy_dwell"] == pytest.approx(sum(r.energy_dwell for r in env.records))
    assert m["energy"] == pytest.approx(m["energy_ops"] + m["energy_holding"] + m["energy_dwell"], rel=1e-12)
    assert sum(rewards) == pytest.approx(m["objective"], abs=1e-9)
    assert m["noise"] == 0.5 and m["violations"] == 0 and m["completed"] == 1


def test_noise_lengthens_the_schedule_and_is_seeded():
    clean = [rollout(AssemblyEnv("assembly/J10R3"), s)[1]["makespan"] for s in range(3)]
    noisy = [rollout(AssemblyEnv("assembly/J10R3", time_noise=0.3), s)[1]["makespan"] for s in range(3)]
    again = [rollout(AssemblyEnv("assembly/J10R3", time_noise=0.3), s)[1]["makespan"] for s in range(3)]
    assert noisy == again
    assert np.mean(noisy) > np.mean(clean)


def check_breakdown_episode(env: AssemblyEnv, m: dict, infos: list[dict]) -> None:
    """Independent of the env's bookkeeping: read the records back."""
    assert m["violations"] == 0 and all(i["cost"] == 0 for i in infos)
    assert m["completed"] == 1
    assert m["breakdowns"] <= env.max_breakdowns
    recs = env.records
    broken = [r for r in recs if r.interrupted]
    assert len(broken) == m["breakdowns"]
    # every task finished exactly once, each interrupted attempt re-executed later
    done = sorted(r.job * N_OPS + r.op for r in recs if not r.interrupted)
    assert done == list(range(env.J * N_OPS))
    for b in broken:
        again = [r for r in recs if not r.interrupted and (r.job, r.op) == (b.job, b.op)]
        assert again[0].start >= b.end - 1e-12
        assert b.start <= b.end < b.start + b.motion_duration + b.dwell
        # nothing starts on the workcell while it is under repair
        d = b.motion_duration
        assert 1.5 * d - 1e-9 <= b.repair_until - b.end <= 3.0 * d + 1e-9
        for r in recs:
            if r.robot == b.robot and r is not b:
                assert not (b.end - 1e-12 < r.start < b.repair_until - 1e-12)
    assert m["repair_time"] == pytest.approx(sum(b.repair_until - b.end for b in broken))
    # per workcell, operations never overlap
    for res in range(env.R):
        rs = sorted((r.start, r.end) for r in recs if r.robot == res)
        assert all(e0 <= s1 + 1e-9 for (_, e0), (s1, _) in zip(rs, rs[1:]))
    # precedence within each job over the completed attempts
    for j in range(env.J):
        rs = sorted((r.op, r.start, r.end) for r in recs if r.job == j and not r.interrupted)
        assert all(e0 <= s1 + 1e-9 for (_, _, e0), (_, s1, _) in zip(rs, rs[1:]))
    assert m["energy"] == pytest.approx(m["energy_ops"] + m["energy_holding"] + m["energy_dwell"], rel=1e-9)


@pytest.mark.parametrize("p,noise", [(0.05, 0.0), (0.3, 0.0), (0.3, 0.5)])
def test_breakdowns_random_latents_zero_violations(p, noise):
    env = AssemblyEnv("assembly/J10R3", breakdown_p=p, time_noise=noise)
    seen = 0
    for seed in range(12):
        rewards, m, infos = rollout(env, seed)
        check_breakdown_episode(env, m, infos)
        assert sum(rewards) == pytest.approx(m["objective"], abs=1e-9)
        seen += m["breakdowns"]
        # a down workcell is never assigned: the state the checker saw said so at every step
    assert seen > 0
    if p == 0.3:
        assert seen >= 12 * 5  # the cap binds often at this rate
        assert max(rollout(env, s)[1]["breakdowns"] for s in range(3)) == env.max_breakdowns


def test_partial_energy_is_counted():
    env = AssemblyEnv("assembly/J10R3", breakdown_p=0.3)
    _, m, _ = rollout(env, 2)
    broken = [r for r in env.records if r.interrupted]
    assert broken
    for b in broken:
        frac = min((b.end - b.start) / b.motion_duration, 1.0)
        assert b.energy_partial == pytest.approx(b.energy * frac + b.dwell_power * max(b.end - b.start - b.motion_duration, 0.0))
    motion = sum(r.energy for r in env.records if not r.interrupted) + sum(
        b.energy * min((b.end - b.start) / b.motion_duration, 1.0) for b in broken)
    assert m["energy_ops"] == pytest.approx(motion, rel=1e-9)


def test_availability_masks_down_workcells():
    env = AssemblyEnv("assembly/J10R3", breakdown_p=0.3)
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    checked = 0
    while True:
        s = env.decision_state()
        cands, feas = env._cands
        down = ~s.available
        if down.any():
            assert not np.any(feas & down[cands.resources])
            checked += 1
        _, _, term, trunc, info = env.step(rng.uniform(-1, 1, env.action_space.shape))
        assert info["violations"]["availability"] == 0
        if term or trunc:
            break
    assert checked > 0


@pytest.mark.parametrize("policy", ["dispatch", "energy-opt"])
def test_planners_under_breakdowns(policy):
    from cps_lirl.registry import POLICIES

    pol = POLICIES.build(policy, **({"time_limit": 3.0} if policy != "dispatch" else {}))
    opts = dict(getattr(pol, "env_options", {}))
    env = AssemblyEnv("assembly/J10R3", breakdown_p=0.1, time_noise=0.3, **opts)
    total = 0
    for seed in range(4):
        obs, _ = env.reset(seed=seed)
        pol.reset(env, seed=seed)
        infos = []
        while True:
            obs, _, term, trunc, info = env.step(pol.act(env, obs))
            infos.append(info)
            if term or trunc:
                break
        m = info["episode_metrics"]
        check_breakdown_episode(env, m, infos)
        total += m["breakdowns"]
        if policy == "energy-opt":
            assert pol.episode_info()["planner/deviations"] >= m["breakdowns"]
    assert total > 0


def test_coverage_and_distribution():
    assert coverage([1.0, 2.0], [0.0, 3.0]) == 1.0
    assert coverage([0.0, 4.0], [2.0, 6.0]) == pytest.approx(0.5)
    assert coverage([0.0, 1.0], [2.0, 3.0]) == 0.0
    assert coverage([1.0, 1.0], [1.0, 1.0]) == 1.0
    d = distribution([1.0, 2.0, 3.0, 4.0])
    assert d["mean"] == 2.5 and d["q50"] == 2.5 and d["min"] == 1.0 and d["max"] == 4.0
    assert d["std"] == pytest.approx(np.std([1, 2, 3, 4], ddof=1))


def test_robustness_experiment_tiny_and_resumable(tmp_path):
    from cps_lirl.experiments.robustness import RobustnessConfig, run_robustness

    cfg = RobustnessConfig(scale="J10R3", noise=(0.5,), breakdown=(0.3,), episodes_train=2, eval_episodes=3, seeds=2)
    out = run_robustness(cfg, tmp_path / "rob", progress=False)
    cells = sorted(p.name for p in (out / "cells").glob("*.json"))
    assert cells == sorted([f"{lv}__{mode}__s{seed}.json" for lv in ("fail0.3", "noise0.5")
                            for mode in ("generalisation", "training") for seed in (0, 1)]
                           + ["clean__training__s0.json", "clean__training__s1.json"])
    import json

    for name in cells:
        row = json.loads((out / "cells" / name).read_text())
        assert len(row["episodes"]) == 3 and f"/s{row['seed']}/" in row["policy"] and all(e["violations"] == 0 and e["completed"] == 1 for e in row["episodes"])
        if name.startswith("clean"):
            assert row["env_options"] == {} and all(e["breakdowns"] == 0 and e["noise"] == 0 for e in row["episodes"])
        if name.startswith("fail"):
            assert sum(e["breakdowns"] for e in row["episodes"]) > 0
            assert "clean" in row["policy"] if "generalisation" in name else "fail0.3" in row["policy"]
    mtimes = {p: p.stat().st_mtime_ns for p in (out / "cells").glob("*.json")}
    run_robustness(cfg, out, progress=False)  # every cell done: nothing re-run
    assert mtimes == {p: p.stat().st_mtime_ns for p in (out / "cells").glob("*.json")}
    table = (out / "results.md").read_text()
    assert table.count("| fail0.3 |") == 3 and table.count("| noise0.5 |") == 3 and "(2 seeds)" in table
    assert table.count("| clean |") == 3
    assert (out / "distributions.png").stat().st_size > 10_000
