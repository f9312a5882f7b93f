"""Agent mechanics that learning depends on: exploration noise, TD3's options, bad options."""

from __future__ import annotations

import numpy as np
import pytest

from cps_lirl.agents.base import Transition
from cps_lirl.agents.ddpg import DDPGAgent, TD3Agent
from cps_lirl.errors import ConfigError


def _draws(agent: DDPGAgent, n: int, episode_len: int | None = None) -> np.ndarray:
    out = []
    for i in range(n):
        out.append(agent._draw_noise().copy())
        if episode_len and (i + 1) % episode_len == 0:
            agent._noise_fresh = True
    return np.array(out)


def test_ou_noise_has_unit_stationary_std_and_is_correlated():
    agent = DDPGAgent(obs_dim=3, act_dim=4, seed=0, noise_type="ou", ou_theta=0.15)
    x = _draws(agent, 20000)
    assert np.std(x) == pytest.approx(1.0, abs=0.1)
    lag1 = np.mean([np.corrcoef(x[:-1, k], x[1:, k])[0, 1] for k in range(4)])
    assert lag1 == pytest.approx(0.85, abs=0.05)  # 1 - theta


def test_episode_noise_is_held_for_an_episode_then_redrawn():
    agent = DDPGAgent(obs_dim=3, act_dim=4, seed=0, noise_type="episode", learning_starts=1000, buffer_size=1000)
    obs = np.zeros(3, np.float32)
    first = agent._draw_noise().copy()
    assert np.array_equal(agent._draw_noise(), first)
    t = Transition(obs, np.zeros(4, np.float32), 0.0, obs, True, False, 0.0)
    agent.observe(t)  # the episode ends: the next draw is a new one
    assert not np.array_equal(agent._draw_noise(), first)


def test_td3_defaults_and_option_errors():
    agent = TD3Agent(obs_dim=3, act_dim=2, seed=0)
    assert agent.cfg.twin_critic and agent.cfg.policy_delay == 2 and agent.critic2 is not None
    assert DDPGAgent(obs_dim=3, act_dim=2, seed=0).critic2 is None
    with pytest.raises(ConfigError, match="noise_type"):
        DDPGAgent(obs_dim=3, act_dim=2, seed=0, noise_type="pink")
    with pytest.raises(ConfigError, match="policy_delay"):
        TD3Agent(obs_dim=3, act_dim=2, seed=0, policy_delay=0)


def test_fused_adam_and_one_call_polyak_average_agree_with_their_definitions():
    import torch

    from cps_lirl.agents.base import adam, soft_update

    torch.manual_seed(0)
    net, tgt = torch.nn.Linear(5, 3), torch.nn.Linear(5, 3)
    before = [p.detach().clone() for p in tgt.parameters()]
    soft_update([(net, tgt)], 0.25)
    for p, q, b in zip(net.parameters(), tgt.parameters(), before):
        assert torch.allclose(q, 0.75 * b + 0.25 * p, atol=1e-7)
    # fused on CPU, and its steps are Adam's (the per-tensor loop) to float32 rounding
    a, b = torch.nn.Linear(4, 2), torch.nn.Linear(4, 2)
    b.load_state_dict(a.state_dict())
    opt_a, opt_b = adam(a.parameters(), 1e-2), torch.optim.Adam(b.parameters(), lr=1e-2, foreach=False)
    assert opt_a.param_groups[0]["fused"] is True
    x = torch.randn(16, 4)
    for _ in range(20):
        for net_, opt in ((a, opt_a), (b, opt_b)):
            opt.zero_grad()
            net_(x).pow(2).sum().backward()
            opt.step()
    for p, q in zip(a.parameters(), b.parameters()):
        assert torch.allclose(p, q, atol=1e-6)
