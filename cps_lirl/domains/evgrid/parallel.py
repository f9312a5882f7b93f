"""The EV station as a PettingZoo ``ParallelEnv``: one agent per charger, one joint projection.

Description:
    A view of :class:`~cps_lirl.domains.evgrid.env.EVGridEnv` (it wraps one and adds no simulation of its
    own): the same station, day, sessions, decision steps, limits, checker and export. Agents are
    ``charger_<id>`` for every charger of the station file, in its order (``possible_agents`` is
    fixed; an out-of-service charger is an agent whose charger never takes a car). Every agent acts
    at every decision step of the wrapped env.

Action (per agent):
    ``z in [-1, 1]^12``, the central latent's meaning applied to this charger only: the 7 discrete
    weights score the candidate pairs (waiting car, this charger), the 5 continuous weights decode
    the preliminary set-point of the car plugged into this charger (see
    :class:`~cps_lirl.domains.evgrid.spec.EVSpec`); each is added to ``EVSpec.LATENT_PRIOR`` first, as in
    the central env. The joint action becomes one :class:`~cps_lirl.projection.Preference` and
    goes through the station's single projection: one assignment over every pair and one QP over
    every set-point, so the rows the chargers share (transformer, cables, voltages) keep the
    joint action feasible, checked on the nonlinear power flow. When every agent gives the same
    latent, the step is exactly the central env's step with that latent.

Observation (per agent, ``Dict``, the same space for every agent):
    ``charger`` (5,) this charger's row of the central ``chargers`` part (plugged in, remaining
    energy, time to departure, the car's maximum power, last set-point); ``candidates`` (Q, 7) in
    [-1, 1]: the discrete features (``EVSpec.candidates``) of the pair (q-th waiting car, this
    charger), zero for an empty slot; ``feasible`` (Q,): that pair may be chosen now; and the
    shared parts of the central observation: ``queue`` (Q, 4), ``time`` (4,), ``grid`` (3,).

Reward:
    cooperative: every agent gets the step's station revenue (the central env's reward). A sum
    over agents counts it once per agent; ``episode_metrics["revenue"]`` is the station's.

Episode end:
    every agent is terminated at the end of the day (``horizon`` steps); there is no truncation.

Info (per agent):
    the central step's ``cost``, ``violations``, ``revenue``, ``power_kw``, ``step`` and
    ``projection``; ``charger_power_kw`` (this charger's set-point); ``decision``: whether this
    agent's latent was read this step (its charger had a car or a feasible candidate pair; an
    unread latent changes nothing; in ``reset``'s infos: whether it will be read at the first
    step); at the end ``episode_metrics``.

Arguments:
    as :class:`~cps_lirl.domains.evgrid.env.EVGridEnv` (``scenario``, ``qp_backend``, ``horizon``,
    ``sessions``, ``arrival_scale``, ``timezone``, ``station_map``, ``days``, ``station_opt``, ``pin``); the view is
    projected only (``projection="lirl"``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.station import Station
from cps_lirl.errors import ConfigError
from cps_lirl.domains.evgrid.kernels import N_FEATURES
from cps_lirl.domains.evgrid.spec import EVState, full_power
from cps_lirl.logic.spec import Block
from cps_lirl.projection.projector import Preference, sanitize_latent

AGENT_PREFIX = "charger_"
WHERE = "EVGridParallelEnv"


class EVGridParallelEnv(ParallelEnv):
    __doc__ = __doc__
    metadata = {"render_modes": [], "name": "cps_lirl_evgrid_v0"}

    def __init__(self, scenario: str | Path | Station = "evgrid/default", projection: str = "lirl",
                 qp_backend: str = "osqp", horizon: int | None = None, sessions: str | Path | None = None,
                 arrival_scale: float = 1.0, timezone: str | None = None, station_map: str | Path | None = None,
                 days: Any = "all", station_opt: Any = None, pin: bool = False, latent: str = "default") -> None:
        if latent != "default":
            raise ConfigError("env", "latent", f"is {latent!r}; the per-charger view reads the default latent only",
                              ("default",))
        if projection != "lirl":
            raise ConfigError("env", "projection", f"is {projection!r}; the per-charger view is projected only "
                              "(the raw mode is the central env's)", ("lirl",))
        self.central = EVGridEnv(scenario, projection="lirl", qp_backend=qp_backend, horizon=horizon,
                                 station_opt=station_opt,
                                 sessions=sessions, arrival_scale=arrival_scale, timezone=timezone,
                                 station_map=station_map, days=days, pin=pin)
        c = self.central
        if c.station.battery is not None:
            c.close()
            raise ConfigError(c.station.name, "battery", "is set: the per-charger view has one agent per charger and "
                              "none for the battery", "a station without a battery block, or the central env "
                              "(evgrid/<station> or the station file) that decides the battery with the cars")
        self.possible_agents = [AGENT_PREFIX + ch.id for ch in c.station.chargers]
        self.agents: list[str] = []
        self._idx = {a: i for i, a in enumerate(self.possible_agents)}
        self.latent_dim = c.spec_logic.latent_dim
        Q = c.Q
        cs = c.observation_space
        obs = spaces.Dict({
            "charger": spaces.Box(0.0, 1.0, (cs["chargers"].shape[1],), np.float32),
            "candidates": spaces.Box(-1.0, 1.0, (Q, N_FEATURES), np.float32),
            "feasible": spaces.Box(0.0, 1.0, (Q,), np.float32),
            "queue": cs["queue"],
            "time": cs["time"],
            "grid": cs["grid"],
        })
        act = spaces.Box(-1.0, 1.0, (self.latent_dim,), np.float32)
        self._obs_spaces = {a: obs for a in self.possible_agents}
        self._act_spaces = {a: act for a in self.possible_agents}

    # -- PettingZoo -------------------------------------------------------------------------------------
    def _agent(self, agent: Any, field: str = "agent") -> int:
        try:
            return self._idx[agent]
        except (KeyError, TypeError):
            raise ConfigError(WHERE, field, f"is {agent!r}, not an agent of this station", self.possible_agents) from None

    def observation_space(self, agent: str) -> spaces.Space:
        self._agent(agent)
        return self._obs_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space:
        self._agent(agent)
        return self._act_spaces[agent]

    # -- what the framework reads (docs/env-contract.md), from the central env ---------------------------
    @property
    def spec_logic(self):
        return self.central.spec_logic

    @property
    def checker(self):
        return self.central.checker

    @property
    def projector(self):
        return self.central.projector

    @property
    def station(self) -> Station:
        return self.central.station

    @property
    def last_projection(self):
        return self.central.last_projection

    def decision_state(self) -> EVState:
        return self.central.decision_state()

    def export_record(self, directory: str | Path) -> list[Path]:
        return self.central.export_record(directory)

    def episode_metrics(self) -> dict[str, float]:
        return self.central.episode_metrics()

    @property
    def n_days(self) -> int | None:
        return self.central.n_days

    # -- episode ------------------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        obs, info = self.central.reset(seed=seed, options=options)
        self.agents = list(self.possible_agents)
        used = self._used()
        infos = {a: {**info, "decision": bool(used[i])} for i, a in enumerate(self.possible_agents)}
        return self._split(obs), infos

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise RuntimeError("step() after the episode ended; call reset()")
        eff = self._latents(actions)
        used = self._used()
        pref = self._preference(eff)
        obs, reward, terminated, truncated, info = self.central.step(pref)
        res = self.central.last_projection
        R = len(self.possible_agents)
        p = np.zeros(R)  # this step's set-points (none in a day without a decision)
        if "projection" in info and res is not None and res.action.blocks:
            p = full_power(res.action.blocks[0], res.action.x[0], R)
        obs_a = self._split(obs)
        rew = {a: float(reward) for a in self.agents}
        infos = {a: {**info, "charger_power_kw": float(p[i]), "decision": bool(used[i])}
                 for i, a in enumerate(self.possible_agents)}
        term = {a: bool(terminated) for a in self.agents}
        trunc = {a: bool(truncated) for a in self.agents}
        if terminated or truncated:
            self.agents = []
        return obs_a, rew, term, trunc, infos

    def close(self) -> None:
        self.central.close()

    # -- the joint action ------------------------------------------------------------------------------
    def _latents(self, actions: Any) -> np.ndarray:
        """Every agent's effective latent (prior added), ``(R, latent_dim)``; errors name the agent."""
        if isinstance(actions, Preference):
            raise ConfigError(WHERE, "actions", "is a Preference; the per-charger view takes one latent per agent "
                              "(give a Preference to the central env, e.g. evgrid/default)")
        if not isinstance(actions, dict):
            raise ConfigError(WHERE, "actions", f"is a {type(actions).__name__}",
                              "a dict agent -> latent of the live agents")
        for a in actions:
            self._agent(a, f"actions[{a!r}]")
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise ConfigError(WHERE, "actions", f"has no latent for {', '.join(missing)}",
                              "a latent for every live agent")
        spec, L = self.central.spec_logic, self.latent_dim
        eff = np.empty((len(self.possible_agents), L))
        for a in self.possible_agents:
            if isinstance(actions[a], Preference):
                raise ConfigError(WHERE, f"actions[{a!r}]", "is a Preference; this view takes one latent per agent "
                                  "(give a Preference to the central env, e.g. evgrid/default)")
            try:
                z = np.asarray(actions[a], dtype=np.float64)
            except (TypeError, ValueError):
                raise ConfigError(WHERE, f"actions[{a!r}]", f"is {actions[a]!r}, not numbers",
                                  f"a latent of {L} entries in [-1, 1]") from None
            if z.shape != (L,):
                raise ConfigError(WHERE, f"actions[{a!r}]", f"has shape {z.shape}",
                                  f"a latent of shape ({L},) in [-1, 1]")
            eff[self._idx[a]] = spec.effective_latent(z)
        return eff

    def _preference(self, eff: np.ndarray) -> Preference:
        """The joint action as one Preference: each pair scored, each car decoded, by its charger's latent.

        Agents with the same latent are handled together, by the very computation the central
        projection does (``features @ w``, the block's own decoder), so equal latents give the
        central step bit for bit.
        """
        spec = self.central.spec_logic
        nf = spec.n_features
        groups: dict[bytes, list[int]] = {}
        for i in range(eff.shape[0]):
            groups.setdefault(eff[i].tobytes(), []).append(i)
        lat = [(sanitize_latent(eff[ids[0]], self.latent_dim), np.asarray(ids)) for ids in groups.values()]
        cands, _ = self.central.candidates()
        scores = np.zeros(len(cands))
        if len(cands):
            for z, ids in lat:
                own = np.isin(cands.resources, ids)
                scores[own] = (cands.features @ z[:nf])[own]

        def continuous(blocks: list[Block]) -> list[np.ndarray]:
            out = []
            for b in blocks:
                cols = np.asarray(b.label["chargers"])
                v = np.empty(len(cols))
                for z, ids in lat:
                    own = np.isin(cols, ids)
                    if own.any():
                        v[own] = np.asarray(b.decoder(z[nf:]), dtype=np.float64).reshape(-1)[own]
                out.append(v)
            return out

        return Preference(scores=scores, continuous=continuous)

    # -- observations -----------------------------------------------------------------------------------
    def _used(self) -> np.ndarray:
        """Per charger: its latent is read at this decision point (a car plugged in, or a feasible pair)."""
        c = self.central
        s = c.state
        cands, feas = c.candidates()
        used = s.car_at >= 0
        if len(cands):
            used = used | (np.bincount(cands.resources[feas], minlength=c.R)[: c.R] > 0)
        return used

    def _split(self, obs: dict[str, np.ndarray]) -> dict[str, dict[str, np.ndarray]]:
        c = self.central
        Q, R = c.Q, c.R
        cands, feas = c.candidates()
        feats = np.zeros((R, Q, N_FEATURES), dtype=np.float32)
        ok = np.zeros((R, Q), dtype=np.float32)
        cars = c.queue()
        if len(cands) and len(cars):
            slot = np.searchsorted(cars, cands.tasks)
            inq = slot < len(cars)
            inq[inq] = cars[slot[inq]] == cands.tasks[inq]
            r, q = cands.resources[inq], slot[inq]
            feats[r, q] = np.clip(cands.features[inq], -1.0, 1.0)
            ok[r, q] = feas[inq]
        return {a: {"charger": obs["chargers"][i].copy(), "candidates": feats[i], "feasible": ok[i],
                    "queue": obs["queue"], "time": obs["time"], "grid": obs["grid"]}
                for i, a in enumerate(self.possible_agents)}


__all__ = ["AGENT_PREFIX", "EVGridParallelEnv"]
