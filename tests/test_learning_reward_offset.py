"""The reward a learner gets (issue 21): the env's less ``info["reward_offset"]``, the part every episode gets.

At J10R3 the assembly reward's last step carries ``alpha m_C / s_C + (1 - alpha) m_E / s_E`` (+27.7 at alpha 0.5)
so that an episode's rewards sum to the standardised objective; the learners' transitions leave it out, the
episode's return and metrics keep it."""

from __future__ import annotations

import numpy as np
import pytest

from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.experiments.rollout import run_episode


@pytest.mark.parametrize("alpha", [0.2, 0.5])
def test_learner_rewards_leave_out_the_terminal_constant(alpha):
    env = AssemblyEnv("assembly/J10R3", alpha=alpha)
    rng = np.random.default_rng(0)
    seen = []
    m = run_episode(env, lambda _o, _a: rng.uniform(-1, 1, env.action_space.shape).astype(np.float32), 3,
                    lambda t, _s: seen.append(t))
    norm = env.sc.normalisation
    offset = alpha * norm.makespan_mean / norm.makespan_std + (1 - alpha) * norm.energy_mean / norm.energy_std
    assert m["charts/episodic_return"] == pytest.approx(m["objective"], abs=1e-9)  # the env's reward, unchanged
    assert sum(t.reward for t in seen) == pytest.approx(m["objective"] - offset, abs=1e-6)
    assert seen[-1].terminated and all(t.reward < 0 for t in seen)  # every decision costs; no spike at the end


def test_offset_only_where_every_episode_completes():
    env = AssemblyEnv("assembly/J10R3", projection="raw", max_steps=5)  # raw mode: an episode may be cut short
    env.reset(seed=0)
    for _ in range(5):
        _, _, term, trunc, info = env.step(np.zeros(env.action_space.shape, np.float32))
        assert "reward_offset" not in info
        if term or trunc:
            break
