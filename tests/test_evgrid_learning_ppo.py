"""lirl-ppo's anchor_penalty: the loss pulls the mean latent back to the start (issue 21's drift, docs/evgrid.md)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from cps_lirl.agents.base import Transition
from cps_lirl.agents.ppo import PPOAgent

OBS, ACT = 4, 3
START = np.array([0.4, -0.2, 0.1])


def _agent(anchor: float) -> PPOAgent:
    ag = PPOAgent(OBS, ACT, seed=0, hidden=(8,), rollout_steps=10_000, minibatch_size=16, epochs=5, lr=1e-2,
                  anchor_penalty=anchor)
    ag.start_at(START)
    with torch.no_grad():  # the mean displaced from the start by 0.5 in every entry
        [m for m in ag.mu.modules() if isinstance(m, torch.nn.Linear)][-1].bias.add_(0.5)
    return ag


def _rollout(ag: PPOAgent, rng: np.random.Generator) -> None:
    """One 64-step trajectory of random observations and rewards (advantages without a consistent direction)."""
    obs = rng.standard_normal((65, OBS)).astype(np.float32)
    for i in range(64):
        z = ag.act(obs[i])
        ag.observe(Transition(obs[i], z, float(rng.standard_normal()), obs[i + 1], i == 63, False, 0.0))
    ag.update()


def _distance(ag: PPOAgent, obs: np.ndarray) -> float:
    with torch.no_grad():
        return float((ag.mu(torch.as_tensor(obs)) - torch.as_tensor(START, dtype=torch.float32)).pow(2).sum(-1).mean())


def test_anchor_penalty_pulls_the_mean_to_the_start():
    obs = np.random.default_rng(1).standard_normal((200, OBS)).astype(np.float32)
    free, anchored = _agent(0.0), _agent(1.0)
    assert _distance(free, obs) == pytest.approx(_distance(anchored, obs)) == pytest.approx(0.75, abs=0.01)
    for ag in (free, anchored):
        _rollout(ag, np.random.default_rng(2))  # the same data for both
    assert _distance(anchored, obs) < 0.5 * _distance(free, obs)
    assert _distance(anchored, obs) < 0.75 * 0.5


def test_anchor_is_the_start_and_survives_a_checkpoint():
    ag = _agent(1.0)
    assert np.allclose(ag._anchor.numpy(), START)
    other = PPOAgent(OBS, ACT, seed=3, hidden=(8,), anchor_penalty=1.0)
    assert np.allclose(other._anchor.numpy(), 0.0)  # without a start: the zero latent (the domain's default)
    other.load_state_dict(ag.state_dict())
    assert np.allclose(other._anchor.numpy(), START)
    assert "anchor" not in other.__class__(OBS, ACT, seed=3, hidden=(8,)).state_dict()  # zero: not written
    legacy = {k: v for k, v in ag.state_dict().items() if k != "anchor"}  # a checkpoint from before the option
    fresh = PPOAgent(OBS, ACT, seed=3, hidden=(8,))
    fresh.load_state_dict(legacy)
    assert np.allclose(fresh._anchor.numpy(), 0.0)
