"""A PettingZoo ``ParallelEnv`` as a Stable-Baselines3 ``VecEnv``: one sub-env per agent (parameter sharing).

What supersuit's ``pettingzoo_env_to_vec_env_v1`` does, written for our envs: the sub-env ``i`` is agent
``possible_agents[i]``; ``step(actions)`` steps the one env with ``{agent_i: actions[i]}`` and returns every
agent's observation, reward, done flag and info, stacked in that order (a Dict observation as a dict of
stacked arrays). The episode ends for all agents at once (a step after which ``env.agents`` is empty); the
env is then reset with the run's seed of its next episode (as :class:`cps_lirl.agents.sb3.EpisodeSeeds`),
each agent's last observation is in its info as ``terminal_observation`` and ``TimeLimit.truncated`` says
whether it was cut (SB3 then bootstraps). An env whose agents leave one by one is refused in one line.

Unlike our own loop (:func:`cps_lirl.experiments.rollout._parallel_loop`) every step is a transition of
every agent, also where the env ignored an agent's action (``info["decision"]`` false): as supersuit, the
learner is not told which actions did nothing.

Imports Stable-Baselines3: import this module only where the ``sb3`` extra is known to be installed.
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from cps_lirl.errors import UserError


class ParallelVecEnv(VecEnv):
    """``env``'s agents as the sub-envs of one VecEnv; the ``k``-th reset (from ``first``) uses ``seed_of(k)``."""

    def __init__(self, env: Any, seed_of: Callable[[int], int], first: int) -> None:
        self.env, self.seed_of, self.next_episode = env, seed_of, int(first)
        self.names = list(env.possible_agents)
        a0 = self.names[0]
        super().__init__(len(self.names), env.observation_space(a0), env.action_space(a0))
        self._actions: np.ndarray | None = None

    def _stack(self, obs: dict[Any, Any]) -> Any:
        if isinstance(self.observation_space, spaces.Dict):
            return {k: np.stack([np.asarray(obs[a][k]) for a in self.names]) for k in self.observation_space.spaces}
        return np.stack([np.asarray(obs[a]) for a in self.names])

    def reset(self) -> Any:
        obs, infos = self.env.reset(seed=self.seed_of(self.next_episode))
        self.next_episode += 1
        self.reset_infos = [dict(infos.get(a, {})) for a in self.names]
        return self._stack(obs)

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self) -> Any:
        assert self._actions is not None, "step_wait before step_async"
        obs, rew, term, trunc, infos = self.env.step({a: self._actions[i] for i, a in enumerate(self.names)})
        self._actions = None
        left = set(self.env.agents)
        if left and left != set(self.names):
            raise UserError(f"sb3 agents share parameters over a fixed set of agents; {sorted(set(self.names) - left)} "
                            "left the episode before its end")
        done = not left
        rewards = np.array([float(rew.get(a, 0.0)) for a in self.names], dtype=np.float32)
        out_infos = [dict(infos.get(a, {})) for a in self.names]
        if done:
            for i, a in enumerate(self.names):
                out_infos[i]["terminal_observation"] = obs[a]
                out_infos[i]["TimeLimit.truncated"] = bool(trunc.get(a, False)) and not bool(term.get(a, False))
            stacked = self.reset()
        else:
            stacked = self._stack(obs)
        return stacked, rewards, np.full(self.num_envs, done), out_infos

    def close(self) -> None:
        self.env.close()

    def _count(self, indices: Any) -> int:
        return len(list(self._get_indices(indices)))

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        if attr_name == "render_mode":  # VecEnv's constructor asks; our envs do not render
            return [getattr(self.env, "render_mode", None)] * self._count(indices)
        return [getattr(self.env, attr_name)] * self._count(indices)

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        setattr(self.env, attr_name, value)

    def env_method(self, method_name: str, *method_args: Any, indices: Any = None, **method_kwargs: Any) -> list[Any]:
        return [getattr(self.env, method_name)(*method_args, **method_kwargs)] * self._count(indices)

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        return [False] * self._count(indices)


__all__ = ["ParallelVecEnv"]
