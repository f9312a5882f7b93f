"""Non-learning policies shared by every domain, and the policy contract.

A *policy* is anything with ``reset(env, seed)`` and ``act(env, obs, agent=None)`` (``obs`` flat;
``agent`` the PettingZoo agent id in multi-agent envs, else None); ``act`` returns what the
environment's ``step`` takes: a latent (projected), a raw action (for a raw-mode env), or a
:class:`~cps_lirl.projection.Preference` (a baseline's wish, projected so it stays legal).
Domain baselines (dispatching rules, max-pressure, EDF, ...) live in the domain packages (:mod:`cps_lirl.domains`) and
follow the same contract.  A policy that needs the env built in a particular mode says so in
``env_options`` (e.g. ``{"projection": "raw"}``).
"""

from __future__ import annotations

from typing import Any

import numpy as np


class Policy:
    """Base class: a controller evaluated on the same simulator as the agents."""

    #: keyword options the environment must be created with for this policy
    env_options: dict[str, Any] = {}

    def reset(self, env: Any, seed: int | None = None) -> None:
        self.rng = np.random.default_rng(seed)

    def act(self, env: Any, obs: Any, agent: Any = None) -> Any:  # pragma: no cover - interface
        raise NotImplementedError


class RandomLatentPolicy(Policy):
    """Uniform random latent in the env's action box, executed through the projection (feasible)."""

    def act(self, env: Any, obs: Any, agent: Any = None) -> np.ndarray:
        space = env.action_space(agent) if agent is not None else env.action_space
        return self.rng.uniform(space.low, space.high).astype(space.dtype)


class ZeroLatentPolicy(Policy):
    """The latent 0 at every decision, through the projection: the domain's default decision (what an
    untrained policy whose output starts at 0 does; in evgrid an EDF-like default, in assembly the
    middle of every decode range)."""

    def act(self, env: Any, obs: Any, agent: Any = None) -> np.ndarray:
        space = env.action_space(agent) if agent is not None else env.action_space
        return np.zeros(space.shape, dtype=space.dtype)


class RawRandomPolicy(RandomLatentPolicy):
    """Uniform random *raw* actions, executed unprojected (or rejected) with violations counted.

    Shows that the checker can fail: a raw random policy produces violations > 0.
    """

    env_options = {"projection": "raw"}
