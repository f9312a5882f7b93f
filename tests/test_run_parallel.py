"""Parameter sharing over a PettingZoo ParallelEnv: an ignored action makes no transition (semi-Markov)."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from cps_lirl.experiments.rollout import run_episode


class TwoLights:
    """Agent 'a' decides every step, agent 'b' every other step; reward 1 per agent per step."""

    possible_agents = ["a", "b"]

    def __init__(self, steps: int = 5) -> None:
        self.steps = steps

    def observation_space(self, agent):
        return spaces.Box(0.0, 100.0, (1,), np.float32)

    def action_space(self, agent):
        return spaces.Box(-1.0, 1.0, (2,), np.float32)

    def reset(self, seed=None, options=None):
        self.t = 0
        self.agents = list(self.possible_agents)
        return {a: np.array([0.0], np.float32) for a in self.agents}, {a: {} for a in self.agents}

    def step(self, actions):
        self.t += 1
        done = self.t >= self.steps
        obs = {a: np.array([self.t], np.float32) for a in self.agents}
        infos = {"a": {"decision": True}, "b": {"decision": (self.t - 1) % 2 == 0}}
        if done:
            infos["a"]["episode_metrics"] = {"violations": 0.0}
        out = (obs, {a: 1.0 for a in self.agents}, {a: done for a in self.agents},
               {a: False for a in self.agents}, infos)
        if done:
            self.agents = []
        return out


def test_ignored_actions_fold_into_the_running_decision():
    seen = []
    run_episode(TwoLights(5), lambda o, a: np.zeros(2, np.float32), seed=0,
                observe=lambda t, agent: seen.append((agent, float(t.obs[0]), t.reward, float(t.next_obs[0]), t.terminated)))
    a = [s for s in seen if s[0] == "a"]
    b = [s for s in seen if s[0] == "b"]
    assert [(o, r, o2) for _, o, r, o2, _ in a] == [(0, 1, 1), (1, 1, 2), (2, 1, 3), (3, 1, 4), (4, 1, 5)]
    # b decides at t = 0, 2, 4: two-step decisions, the last one cut by the episode end
    assert [(o, r, o2) for _, o, r, o2, _ in b] == [(0, 2, 2), (2, 2, 4), (4, 1, 5)]
    assert b[-1][4] and a[-1][4] and not any(s[4] for s in a[:-1] + b[:-1])
