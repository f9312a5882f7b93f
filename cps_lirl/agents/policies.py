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

from cps_lirl.errors import UserError


class Policy:
    """Base class: a controller evaluated on the same simulator as the agents."""

    #: keyword options the environment must be created with for this policy
    env_options: dict[str, Any] = {}

    def reset(self, env: Any, seed: int | None = None) -> None:
        self.rng = np.random.default_rng(seed)

    def act(self, env: Any, obs: Any, agent: Any = None) -> Any:  # pragma: no cover - interface
        raise NotImplementedError


class RandomLatentPolicy(Policy):
    """Uniform random latent in the env's action box, executed through the projection (feasible).

    On a natively parameterised scenario (``platform/platform``: no latent, no projection) it draws a slot
    uniformly among those the slot mask allows and every parameter uniformly in ``[-1, 1]``.
    """

    def act(self, env: Any, obs: Any, agent: Any = None, mask: np.ndarray | None = None) -> Any:
        space = env.action_space(agent) if agent is not None else env.action_space
        if getattr(env, "action_view", None) == "parameterised":
            allowed = np.flatnonzero(mask) if mask is not None and np.any(mask) else np.arange(env.n_slots)
            params = self.rng.uniform(-1.0, 1.0, (env.n_slots, env.n_params)).astype(np.float32)
            return {"slot": int(self.rng.choice(allowed)), "params": params}
        return self.rng.uniform(space.low, space.high).astype(space.dtype)


class ZeroLatentPolicy(Policy):
    """The latent 0 at every decision, through the projection: the domain's default decision (what an
    untrained policy whose output starts at 0 does; in evgrid an EDF-like default, in assembly the
    middle of every decode range)."""

    def act(self, env: Any, obs: Any, agent: Any = None, mask: np.ndarray | None = None) -> np.ndarray:
        if getattr(env, "action_view", None) == "parameterised":
            raise UserError(f"zero-latent: {type(env).__name__} has no latent (a parameterised scenario); "
                            "use random or a learner")
        space = env.action_space(agent) if agent is not None else env.action_space
        return np.zeros(space.shape, dtype=space.dtype)


class RawRandomPolicy(RandomLatentPolicy):
    """Uniform random *raw* actions, executed unprojected (or rejected) with violations counted.

    Shows that the checker can fail: a raw random policy produces violations > 0.
    """

    env_options = {"projection": "raw"}
