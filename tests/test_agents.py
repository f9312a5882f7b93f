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
