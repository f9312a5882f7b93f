"""The env contract in code: what every domain's environment shares.

A domain's env (Gymnasium ``Env`` or PettingZoo ``ParallelEnv``) mixes in :class:`ProjectedEnv` and
implements only its own part: the state, the candidates and blocks (in its spec), the simulation step
and the export. The mixin owns the rest, written once:

* the projection mode (``lirl``: actions are latents, projected onto the feasible set; ``raw``: actions
  are raw hybrid actions, executed or rejected by the plant and counted) and its validation;
* the dispatch of an action: a latent in ``lirl`` mode, a :class:`~cps_lirl.projection.Preference`
  (a controller's scores and set-points, projected the same way) in either mode, a raw action otherwise;
* ``last_projection``: the full :class:`~cps_lirl.projection.ProjectionResult` of the last projected
  decision (``None`` before the first and after a raw one), for tools and the projected critic; ``info``
  stays deterministic (no timings);
* the violation accounting by constraint name (:class:`ViolationLedger`) and the ``info`` keys every
  domain reports: ``cost`` (violations this step), ``violations`` (per constraint), ``projection``
  (status and residual of a projected decision).

Every domain also offers ``decision_state()``, ``episode_metrics()`` and ``export_record(directory)``.

The parameterised view (:class:`ParameterisedEnv`) is what the hybrid-action and safe-RL baselines act on
(PDQN, MP-DQN, HPPO, HyAR, SAC-Lagrangian, CPO, DDPG without the projection). At every decision point the
domain lists ``K`` candidate *slots* (padded to the scenario's maximum, the same slot meaning the same
choice from step to step) and, per slot, a box of ``P`` continuous parameters (:class:`ParamSlots`):

* observation: the env's own ``Dict`` plus ``slot_mask`` (``(K,)``, 1 where the slot is discretely feasible
  now); ``action_masks()`` returns it as booleans (sb3-contrib's convention);
* action: ``{"slot": k, "params": (K, P) in [-1, 1]}``; row ``k`` is mapped affinely onto slot ``k``'s box
  (its box, not its polytope) and executed *unprojected* through the env's raw mode: what the plant cannot
  run is rejected as the raw mode does, and every violation is counted by the same checker
  (``info["cost"]``, ``info["violations"]``);
* reward: the env's reward minus :data:`VIOLATION_PENALTY` per violation (``info["env_reward"]`` keeps the
  env's own), the same for every baseline.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cps_lirl.errors import ConfigError
from cps_lirl.logic.spec import Checker, HybridSpec
from cps_lirl.projection.projector import Preference, ProjectionResult, Projector

#: the projection modes of every env
PROJECTION_MODES = ("lirl", "raw")


def check_projection_mode(projection: Any) -> str:
    """``projection`` if it is one of :data:`PROJECTION_MODES`, else a one-line :class:`ConfigError`."""
    if projection not in PROJECTION_MODES:
        raise ConfigError("env", "projection", f"is {projection!r}", PROJECTION_MODES)
    return projection


def is_multiagent(env: Any) -> bool:
    """A PettingZoo ``ParallelEnv`` (per-agent spaces) rather than a Gymnasium ``Env``."""
    return hasattr(env, "possible_agents") and callable(getattr(env, "observation_space", None))


@dataclass
class ViolationLedger:
    """Violations counted by the independent checker over an episode, by constraint name.

    ``rejected`` counts raw actions (or parts of them) the plant refused to execute.
    """

    by_name: dict[str, int] = field(default_factory=dict)
    rejected: int = 0

    def add(self, violations: dict[str, int]) -> int:
        """Add one step's counts; returns the step's cost (their sum)."""
        for k, v in violations.items():
            self.by_name[k] = self.by_name.get(k, 0) + int(v)
        return int(sum(violations.values()))

    @property
    def total(self) -> int:
        return int(sum(self.by_name.values()))


def projection_info(res: ProjectionResult) -> dict[str, Any]:
    """The deterministic summary of a projection that goes into ``info["projection"]``."""
    return {"status": res.status, "residual": res.residual, "qp_status": [q.status for q in res.qp]}


class ProjectedEnv:
    """Mixin of every domain env: projection mode, action dispatch, ``last_projection``, the checker."""

    mode: str
    spec_logic: HybridSpec
    checker: Checker
    projector: Projector
    last_projection: ProjectionResult | None

    def _init_projection(self, spec: HybridSpec, projection: str, qp_backend: str = "osqp") -> None:
        """Validate the mode and build the checker and the projector of ``spec`` (call from ``__init__``)."""
        self.mode = check_projection_mode(projection)
        self.spec_logic = spec
        self.checker = Checker(spec)
        self.projector = Projector(spec, backend=qp_backend)
        self.last_projection = None

    def projects(self, action: Any) -> bool:
        """Whether ``action`` goes through the projection: a latent in ``lirl`` mode, a Preference always."""
        return self.mode == "lirl" or isinstance(action, Preference)

    def project(self, state: Any, action: Any, candidates: Any = None, feasible: Any = None) -> ProjectionResult:
        """Project a latent or a :class:`Preference` at ``state``; the result becomes ``last_projection``."""
        pref = action if isinstance(action, Preference) else None
        res = self.projector.project(state, None if pref is not None else action, candidates, feasible,
                                     preference=pref)
        self.last_projection = res
        return res

    # -- what each domain implements ------------------------------------------------------------------
    def decision_state(self, *args: Any) -> Any:
        """The state the spec reads at the current decision point."""
        raise NotImplementedError

    def episode_metrics(self) -> dict[str, float]:
        """The domain metrics of the episode so far (complete once it has ended)."""
        raise NotImplementedError

    def export_record(self, directory: str | Path) -> list[Path]:
        """Write the episode's checkable record (schedules, signal states, charging logs) into ``directory``."""
        raise NotImplementedError


# ----------------------------------------------------------------------------------------------------
# the parameterised view (baselines act on raw hybrid actions)
# ----------------------------------------------------------------------------------------------------
#: reward penalty per violation given to every unprojected baseline (the env's reward is in info["env_reward"])
VIOLATION_PENALTY = 1.0


class ParamSlots(NamedTuple):
    """The candidate slots of one decision point: which are feasible, and each slot's parameter box."""

    mask: np.ndarray  #: (K,) bool, the slot is discretely feasible now
    lo: np.ndarray  #: (K, P) lower bounds of the slot's parameters (padding: lo = hi)
    hi: np.ndarray  #: (K, P) upper bounds


def slot_params(slots: ParamSlots, k: int, params: np.ndarray) -> np.ndarray:
    """Row ``k`` of ``params`` (in [-1, 1], NaN -> 0) mapped affinely onto slot ``k``'s box."""
    p = np.clip(np.nan_to_num(np.asarray(params, dtype=np.float64)[k], nan=0.0), -1.0, 1.0)
    lo, hi = slots.lo[k], slots.hi[k]
    return lo + 0.5 * (p + 1.0) * (hi - lo)


class ParameterisedEnv(gym.Wrapper):
    """The parameterised-action view of a single-agent domain env (see the module docstring).

    The wrapped env must run in ``raw`` mode and implement ``param_shape() -> (K, P)``, ``param_slots() ->
    ParamSlots`` (at the current decision point) and ``param_action(k, x)`` (the raw action that executes slot
    ``k`` with parameters ``x``).
    """

    action_view = "parameterised"

    def __init__(self, env: gym.Env, penalty: float = VIOLATION_PENALTY) -> None:
        super().__init__(env)
        base = env.unwrapped
        if getattr(base, "mode", None) != "raw":
            raise ConfigError("env", "projection", f"is {getattr(base, 'mode', None)!r} under the parameterised view",
                              ("raw",))
        self.n_slots, self.n_params = base.param_shape()
        self.penalty = float(penalty)
        self.observation_space = spaces.Dict({**env.observation_space.spaces,
                                              "slot_mask": spaces.Box(0.0, 1.0, (self.n_slots,), np.float32)})
        self.action_space = spaces.Dict({"slot": spaces.Discrete(self.n_slots),
                                         "params": spaces.Box(-1.0, 1.0, (self.n_slots, self.n_params), np.float32)})
        self._slots: ParamSlots | None = None

    def _view(self, obs: dict[str, Any], done: bool) -> dict[str, Any]:
        K, P = self.n_slots, self.n_params
        self._slots = (ParamSlots(np.zeros(K, bool), np.zeros((K, P)), np.zeros((K, P))) if done
                       else self.env.unwrapped.param_slots())
        return {**obs, "slot_mask": self._slots.mask.astype(np.float32)}

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        return self._view(obs, False), info

    def step(self, action: Any):
        assert self._slots is not None, "call reset() first"
        k = int(np.clip(int(action["slot"]), 0, self.n_slots - 1))
        x = slot_params(self._slots, k, action["params"])
        obs, reward, terminated, truncated, info = self.env.step(self.env.unwrapped.param_action(k, x))
        info = {**info, "env_reward": float(reward), "slot": k, "slot_feasible": bool(self._slots.mask[k])}
        reward = float(reward) - self.penalty * float(info.get("cost", 0))
        return self._view(obs, terminated or truncated), reward, terminated, truncated, info

    def action_masks(self) -> np.ndarray:
        """The feasible slots now (sb3-contrib's ``MaskablePPO`` convention)."""
        assert self._slots is not None, "call reset() first"
        return self._slots.mask.copy()


class ParameterisedParallelEnv:
    """The parameterised-action view of a PettingZoo ``ParallelEnv`` (one slot choice per agent and decision).

    The wrapped env runs in ``raw`` mode and implements ``param_shape() -> (K, P)``, ``param_slots(agent)`` and
    ``param_action(agent, k, x)``; agents not at a decision point (``at_decision``) need no action.
    """

    action_view = "parameterised"

    def __init__(self, env: Any, penalty: float = VIOLATION_PENALTY) -> None:
        if getattr(env, "mode", None) != "raw":
            raise ConfigError("env", "projection", f"is {getattr(env, 'mode', None)!r} under the parameterised view",
                              ("raw",))
        self.env = env
        self.n_slots, self.n_params = env.param_shape()
        self.penalty = float(penalty)
        self.possible_agents = list(env.possible_agents)
        self.metadata = getattr(env, "metadata", {})
        self._obs_spaces = {a: spaces.Dict({**env.observation_space(a).spaces,
                                            "slot_mask": spaces.Box(0.0, 1.0, (self.n_slots,), np.float32)})
                            for a in self.possible_agents}
        act = spaces.Dict({"slot": spaces.Discrete(self.n_slots),
                           "params": spaces.Box(-1.0, 1.0, (self.n_slots, self.n_params), np.float32)})
        self._act_spaces = {a: act for a in self.possible_agents}
        self._slots: dict[str, ParamSlots] = {}

    @property
    def agents(self) -> list[str]:
        return self.env.agents

    @property
    def unwrapped(self) -> Any:
        return self.env

    def observation_space(self, agent: str) -> spaces.Space:
        return self._obs_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space:
        return self._act_spaces[agent]

    def _view(self, obs: dict[str, Any]) -> dict[str, Any]:
        K, P = self.n_slots, self.n_params
        none = ParamSlots(np.zeros(K, bool), np.zeros((K, P)), np.zeros((K, P)))
        self._slots = {a: (self.env.param_slots(a) if self.env.at_decision(a) else none) for a in obs}
        return {a: {**o, "slot_mask": self._slots[a].mask.astype(np.float32)} for a, o in obs.items()}

    def reset(self, seed: int | None = None, options: dict | None = None):
        obs, infos = self.env.reset(seed=seed, options=options)
        return self._view(obs), infos

    def step(self, actions: dict[str, Any]):
        raw = {}
        for a, act in actions.items():
            if a in self._slots and self.env.at_decision(a):
                k = int(np.clip(int(act["slot"]), 0, self.n_slots - 1))
                raw[a] = self.env.param_action(a, k, slot_params(self._slots[a], k, act["params"]))
        obs, rew, term, trunc, infos = self.env.step(raw)
        env_rew = {a: float(r) for a, r in rew.items()}
        rew = {a: r - self.penalty * float(infos.get(a, {}).get("cost", 0)) for a, r in env_rew.items()}
        infos = {a: {**i, "env_reward": env_rew.get(a, 0.0)} for a, i in infos.items()}
        return self._view(obs), rew, term, trunc, infos

    def action_masks(self, agent: str) -> np.ndarray:
        return self._slots[agent].mask.copy()

    def close(self) -> None:
        self.env.close()
