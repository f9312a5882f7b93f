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
import torch

from cps_lirl.agents.base import Agent
from cps_lirl.agents.checkpoint import as_numpy


class ParamTransition(NamedTuple):
    """One step of a parameterised-action agent (arrays float32 numpy, masks bool)."""

    obs: np.ndarray
    slot: int
    params: np.ndarray  #: (K, P), all slots' parameters as the agent output them (the view clips them into [-1, 1])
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


class ParamBatch(NamedTuple):
    obs: torch.Tensor
    slot: torch.Tensor  #: (B,) int64
    params: torch.Tensor  #: (B, K * P)
    reward: torch.Tensor
    cost: torch.Tensor
    next_obs: torch.Tensor
    done: torch.Tensor
    mask: torch.Tensor  #: (B, K) bool, the slots the policy may choose at ``obs`` (all without ``mask=True``)
    next_mask: torch.Tensor  #: (B, K) bool, at ``next_obs``


class ParamReplayBuffer:
    """FIFO replay of parameterised transitions (saved with checkpoints as tensors)."""

    FIELDS = ("obs", "slot", "params", "reward", "cost", "next_obs", "done", "mask", "next_mask")

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, size: int) -> None:
        self.size = int(size)
        self.obs = np.zeros((self.size, obs_dim), np.float32)
        self.next_obs = np.zeros((self.size, obs_dim), np.float32)
        self.slot = np.zeros(self.size, np.int64)
        self.params = np.zeros((self.size, n_slots * n_params), np.float32)
        self.reward = np.zeros(self.size, np.float32)
        self.cost = np.zeros(self.size, np.float32)
        self.done = np.zeros(self.size, np.float32)
        self.mask = np.ones((self.size, n_slots), bool)
        self.next_mask = np.ones((self.size, n_slots), bool)
        self.ptr, self.full = 0, False

    def __len__(self) -> int:
        return self.size if self.full else self.ptr

    def add(self, t: ParamTransition) -> None:
        i = self.ptr
        self.obs[i], self.next_obs[i] = t.obs, t.next_obs
        self.slot[i], self.params[i] = int(t.slot), np.asarray(t.params, np.float32).reshape(-1)
        self.reward[i], self.cost[i], self.done[i] = t.reward, t.cost, float(t.terminated)  # truncation bootstraps
        self.mask[i] = True if t.mask is None else np.asarray(t.mask, bool)
        self.next_mask[i] = True if t.next_mask is None else np.asarray(t.next_mask, bool)
        self.ptr = (i + 1) % self.size
        self.full = self.full or self.ptr == 0

    def sample(self, n: int, rng: np.random.Generator, device: torch.device) -> ParamBatch:
        idx = rng.integers(0, len(self), size=n)
        return ParamBatch(*(torch.as_tensor(getattr(self, k)[idx], device=device) for k in self.FIELDS))

    def state(self) -> dict[str, Any]:
        n = len(self)
        return {**{k: torch.from_numpy(getattr(self, k)[:n].copy()) for k in self.FIELDS}, "ptr": self.ptr,
                "full": self.full}

    def load(self, st: dict[str, Any]) -> None:
        n = len(st["reward"])
        ptr, full = int(st["ptr"]), bool(st["full"])
        if n > self.size or not 0 <= ptr < self.size or n != (self.size if full else ptr):
            raise ValueError(f"replay buffer of {n} rows, ptr {ptr}, full {full} does not fit a buffer of {self.size}")
        for k in self.FIELDS:
            getattr(self, k)[:n] = as_numpy(st[k])
        self.ptr, self.full = ptr, full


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
