"""The time-of-day latent search of ``scripts/latent_ceiling.py --time-blocks`` (issue 21's headroom estimate)."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "latent_ceiling.py"


def _script():
    spec = importlib.util.spec_from_file_location("latent_ceiling", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


class _Clock:
    """An env of ``horizon`` decision steps that records the latent it is given at each step."""

    def __init__(self, horizon: int) -> None:
        self.horizon, self.t, self.seen = horizon, 0, []
        self.unwrapped = self

    def decision_state(self):
        return SimpleNamespace(t=self.t)

    def reset(self, seed=None):
        self.t, self.seen = 0, []
        return {}, {}

    def step(self, z):
        self.seen.append((self.t, np.array(z)))
        self.t += 1
        done = self.t >= self.horizon
        return {}, 0.0, done, False, {"episode_metrics": {"revenue": 0.0, "violations": 0}} if done else {}


def test_each_block_of_the_day_gets_its_own_latent():
    mod = _script()
    env = _Clock(12)
    z = np.repeat([0.0, 1.0, 2.0], 2)  # 3 blocks of a 2-entry latent, block k all k
    mod.episode(env, z, seed=0, blocks=3)
    assert [(t, list(zt)) for t, zt in env.seen] == [(t, [t // 4] * 2) for t in range(12)]  # steps 0-3, 4-7, 8-11
    mod.episode(env, np.full(2, 0.5), seed=0)  # one block: the same latent all day
    assert all(float(zt[0]) == 0.5 for _, zt in env.seen)


def test_time_blocks_search_runs_and_zero_is_the_constant_zero():
    run = subprocess.run([sys.executable, str(SCRIPT), "evgrid/default", "--env-opt", "horizon=24", "--time-blocks", "2",
                          "--iters", "1", "--pop", "3", "--elite", "2", "--train-seeds", "0", "--eval-seeds", "10000"],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    assert out["time_blocks"] == 2 and len(out["best_latent"]) == 2 * 12 and out["violations"] == 0
    flat = subprocess.run([sys.executable, str(SCRIPT), "evgrid/default", "--env-opt", "horizon=24", "--iters", "1",
                           "--pop", "2", "--elite", "1", "--train-seeds", "0", "--eval-seeds", "10000"],
                          capture_output=True, text=True, timeout=300)
    assert flat.returncode == 0, flat.stderr
    # every block at z = 0 is the one constant z = 0
    assert out["eval"]["zero"]["revenue"] == pytest.approx(json.loads(flat.stdout)["eval"]["zero"]["revenue"], rel=1e-12)


@pytest.mark.parametrize("args", [("assembly/J10R3", "--time-blocks", "2"), ("evgrid/default", "--time-blocks", "0")])
def test_time_blocks_bad_values_fail_clearly(args):
    run = subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True, timeout=300)
    assert run.returncode == 2 and "--time-blocks is" in run.stderr
