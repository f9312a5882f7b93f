"""Subprocess environments: same episodes as in-process, deterministic vectorised training, clean shutdown."""

from __future__ import annotations

import csv
import json
import os
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("libsumo")

from cps_lirl.experiments.subproc import SubprocEnvError, SubprocEnvs  # noqa: E402
from cps_lirl.experiments.rollout import run_episode, run_episodes  # noqa: E402
from cps_lirl.experiments.run import RunConfig, build_env, train  # noqa: E402

SCEN = "traffic/grid3x5"
OPTS = {"horizon": 120}


def rows(run_dir: Path) -> list[dict[str, str]]:
    with open(run_dir / "episodes.csv", newline="") as f:
        return list(csv.DictReader(f))


def learning(rs: list[dict[str, str]]) -> list[tuple]:
    keys = ("episode", "delay", "queue", "throughput", "violations", "charts/episodic_return", "charts/steps",
            "losses/critic")
    return [tuple(r[k] for k in keys) for r in rs]


def alive(pid: int) -> bool:
    return os.path.exists(f"/proc/{pid}")  # a reaped child has no /proc entry (a zombie still has one)


def latent(o, a):
    # a deterministic policy of the observation, so in- and out-of-process runs must agree
    v = np.tanh(np.asarray(o, np.float64)[:7] * 3.0 - 0.5)
    return v.astype(np.float32)


def test_subprocess_episodes_equal_in_process_ones():
    seeds = [11, 12]
    seen: list[tuple] = []
    with SubprocEnvs(SCEN, 2, options=OPTS) as envs:
        pids = envs.pids
        remote = run_episodes(envs, latent, seeds, observe=lambda t, s: seen.append(s))
    assert not any(alive(p) for p in pids)
    env = build_env(SCEN, **OPTS)
    try:
        local = [run_episode(env, latent, s) for s in seeds]
    finally:
        env.close()
    assert remote == local
    assert remote[0]["charts/episodic_return"] != remote[1]["charts/episodic_return"]
    assert {s[0] for s in seen} == {0, 1}  # transitions carry their env's stream


def test_vectorised_training_is_deterministic_and_resumes(tmp_path):
    cfg = lambda n: RunConfig(scenario=SCEN, agent="lirl-ddpg", episodes=n, seed=5, env_options=OPTS,  # noqa: E731
                              num_envs=2, checkpoint_every=2, agent_options={"learning_starts": 250, "batch_size": 16})
    a = train(cfg(4), tmp_path / "a", progress=False)
    ra = rows(a)
    assert [int(r["episode"]) for r in ra] == [0, 1, 2, 3]
    assert float(ra[-1]["charts/steps"]) > 250 and ra[-1]["losses/critic"]  # it learned from the transitions
    assert all(float(r["violations"]) == 0 for r in ra)
    # a second run with the same seed, stopped after one batch and resumed, repeats the first exactly
    first = train(cfg(2), tmp_path / "c", progress=False)
    assert json.loads((first / "checkpoints" / "latest.json").read_text())["episodes_done"] == 2
    resumed = train(cfg(4), tmp_path / "c", resume=True, progress=False)
    assert resumed == first and learning(rows(resumed)) == learning(ra)
    assert json.loads((a / "config.json").read_text())["run"]["num_envs"] == 2


def test_child_error_and_interrupt_leave_no_process():
    envs = SubprocEnvs(SCEN, 2, options=OPTS)
    pids = envs.pids
    try:
        envs.envs[0].send(("reset", 0))
        envs.envs[0].recv()
        envs.envs[0].send(("step", {}))  # a decision point without actions: the env raises in the child
        with pytest.raises(SubprocEnvError, match="process 0 failed: ValueError: agent .* got no action"):
            envs.envs[0].recv()
    finally:
        envs.close()
    assert not any(alive(p) for p in pids)
    with pytest.raises(KeyboardInterrupt):
        with SubprocEnvs(SCEN, 1, options=OPTS) as envs:
            pids = envs.pids
            envs.envs[0].send(("reset", 0))
            raise KeyboardInterrupt
    assert not any(alive(p) for p in pids)
    with pytest.raises(SubprocEnvError, match="failed to build"):
        SubprocEnvs(SCEN, 1, options={"horizon": -5})
