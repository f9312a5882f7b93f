"""The contract of the agents that act on the parameterised view (``cps_lirl.domains.base.ParameterisedEnv``).

The hybrid-action and safe-RL baselines (PDQN, MP-DQN, HPPO, HyAR, SAC-Lagrangian, CPO, DDPG without the
projection) choose a slot ``k`` out of ``K`` and, per slot, ``P`` parameters in ``[-1, 1]``; the view maps
row ``k`` onto the slot's box and executes it unprojected. An agent sees:

* ``obs``: the env's observation flattened *without* ``slot_mask`` (the loop takes the mask out by name);
* ``mask``: the ``(K,)`` boolean slot mask, or ``None`` where the env has none;

and returns a :class:`ParamAction`-shaped dict ``{"slot": int, "params": (K, P) float32}``. With
``mask=True`` in its config an agent never selects a masked slot, in acting, in its target max / loss and in
greedy evaluation; with ``mask=False`` it may choose an infeasible slot (rejected and counted by the env).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from cps_lirl.agents.base import Agent


class ParamTransition(NamedTuple):
    """One step of a parameterised-action agent (arrays float32 numpy, masks bool)."""

    obs: np.ndarray
    slot: int
    params: np.ndarray  #: (K, P), all slots' parameters as the agent output them (in [-1, 1])
    reward: float  #: the view's reward (the env's minus the violation penalty)
    next_obs: np.ndarray
    terminated: bool
    truncated: bool
    cost: float  #: violations this step (the checker's count)
    mask: np.ndarray | None = None  #: (K,) the slots that were feasible at ``obs``
    next_mask: np.ndarray | None = None  #: (K,) the slots feasible at ``next_obs``


def param_action(slot: int, params: np.ndarray) -> dict[str, Any]:
    """The action dict the parameterised view takes."""
    return {"slot": int(slot), "params": np.asarray(params, dtype=np.float32)}


def masked_argmax(values: np.ndarray, mask: np.ndarray | None) -> int:
    """``argmax`` over the slots the mask allows (all of them without a mask, or when none is allowed)."""
    v = np.asarray(values, dtype=np.float64)
    if mask is not None and np.any(mask):
        v = np.where(mask, v, -np.inf)
    return int(np.argmax(v))


class ParamAgent(Agent):
    """Base of the agents on the parameterised view: ``n_slots`` K, ``n_params`` P per slot."""

    #: what the run loops give this agent: the parameterised view, not the latent
    action_kind = "parameterised"

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, seed: int = 0, device: str = "auto") -> None:
        super().__init__(obs_dim, int(n_slots) * int(n_params), seed, device)
        self.n_slots, self.n_params = int(n_slots), int(n_params)

    def act(self, obs: np.ndarray, explore: bool = True, mask: np.ndarray | None = None) -> dict[str, Any]:
        raise NotImplementedError

    def observe(self, t: ParamTransition, stream: Any = 0) -> None:  # type: ignore[override]
        raise NotImplementedError
