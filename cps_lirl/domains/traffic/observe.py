"""Per-agent observations of the traffic env, chosen by name (``--env-opt observation=NAME``), as sumo-rl's
``observations.py``: each is a ``spaces.Dict`` of bounded named parts, padded to the largest intersection so that
every agent's space is the same (parameter sharing), built from one step end's :class:`LaneData` and the signals'
timers. An observation never calls SUMO; its ``needs`` say which optional lane quantities the env must read.

``default`` (per agent; ``L`` approach lanes, ``K`` candidate phases, ``N`` links, each padded with zeros):

* ``queue`` (L,): ``min(halting_l / cap_l, 1)``, halting vehicles over the lane's jam capacity (length / 7.5 m);
* ``density`` (L,): ``min(vehicles_l / cap_l, 1)``;
* ``phase`` (K,): one-hot of the current candidate phase (program modes: of the state shown, when it is one);
* ``elapsed`` (1,): ``min(green seconds of the current phase / max_green, 1)``;
* ``red_age`` (N,): ``min(seconds each link has been red / max_red, 1)`` (0 for links green now).

``pressure``: ``default`` and ``pressure`` (N,), per link ``density(from lane) - density(to lane)`` in ``[-1, 1]``
(``density = min(vehicles / cap, 1)``; 0 for a pedestrian crossing, an unused link index, padding): max-pressure's
per-movement quantity, lane-normalised, in the link order of ``red_age``.

``wait``: ``default`` and ``wait`` (L,), per approach lane ``min(waiting_l / (cap_l * max_red), 1)``, the lane's
summed waiting seconds (SUMO ``lane.getWaitingTime``) over what a jammed lane waiting ``max_red`` would show.

``portable``: the same 25 numbers on every intersection of every network (nothing padded, nothing indexed by lane,
link or phase), so that a policy trained on one network acts on another (``cps-lirl evaluate RUN --scenario
OTHER``). Over the intersection's approach lanes ``l`` and its vehicle links ``j`` that its program serves:

* ``queue`` (2,): mean and max over ``l`` of ``min(halting_l / cap_l, 1)``;
* ``density`` (2,): mean and max over ``l`` of ``min(vehicles_l / cap_l, 1)``;
* ``red_age`` (2,): mean and max over ``j`` of ``min(seconds j has been red / max_red, 1)`` (0 for links green now);
* ``elapsed`` (1,): ``min(green seconds of the current phase / max_green, 1)``;
* ``current`` (6,): the current phase's candidate features, the ones the latent's first 6 entries weigh
  (:data:`~cps_lirl.domains.traffic.spec.FEATURES`: ``queue_share``, ``pressure``, ``is_current``, ``red_age``,
  ``slack``, ``served_share``, each in ``[-1, 1]``, ``TrafficSpec.phase_features``); 0 before the first decision;
* ``phase_mean``, ``phase_max`` (6,) each: those features' mean and max over every candidate phase.

The features are those of the decision state the projection reads (``TrafficSpec.phase_features``, computed at
every step end for every light). In program modes (``signals=fixed-time`` / ``actuated``) the env keeps no timers:
``red_age``, ``elapsed`` and the three feature parts are 0, as ``default``'s timers are.
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np
from gymnasium import spaces

from cps_lirl.domains.traffic.lanes import LaneData, LaneLayout
from cps_lirl.domains.traffic.signal import TrafficSignal
from cps_lirl.domains.traffic.spec import FEATURES, PhaseTable, SignalRules, TrafficSpec
from cps_lirl.errors import ConfigError


class ObsContext(NamedTuple):
    """What an observation reads besides the lanes, fixed for the env's life (:func:`obs_context`)."""

    layout: LaneLayout
    tables: list[PhaseTable]
    signals: list[TrafficSignal]
    rules: SignalRules
    K: int  # noqa: N815 (the padded sizes' names in the docs)
    N: int  # noqa: N815
    agent_mode: bool
    link_from: np.ndarray
    """``(agents, N)``: each vehicle link's incoming lane (index into the layout's lanes), -1 for a crossing,
    an unused link index or padding; ``link_to``: its outgoing lane, the same way."""
    link_to: np.ndarray
    spec: TrafficSpec
    """The rules' spec, whose ``phase_features`` the ``portable`` observation reads."""


def obs_context(layout: LaneLayout, tables: list[PhaseTable], signals: list[TrafficSignal], rules: SignalRules,
                agent_mode: bool) -> ObsContext:
    K, N = max(t.k for t in tables), max(t.n for t in tables)  # noqa: N806
    ix = {ln: k for k, ln in enumerate(layout.lanes)}
    frm, to = np.full((len(tables), N), -1, np.int64), np.full((len(tables), N), -1, np.int64)
    for i, t in enumerate(tables):
        it = t.inter
        for j, (a, b, veh) in enumerate(zip(it.link_from, it.link_to, it.vehicle)):
            if veh and a in ix and b in ix:
                frm[i, j], to[i, j] = ix[a], ix[b]
    return ObsContext(layout, tables, signals, rules, K, N, agent_mode, frm, to, TrafficSpec(rules))


def _default_space(ctx: ObsContext) -> dict[str, spaces.Box]:
    L = ctx.layout.L
    return {
        "queue": spaces.Box(0.0, 1.0, (L,), np.float32),
        "density": spaces.Box(0.0, 1.0, (L,), np.float32),
        "phase": spaces.Box(0.0, 1.0, (ctx.K,), np.float32),
        "elapsed": spaces.Box(0.0, 1.0, (1,), np.float32),
        "red_age": spaces.Box(0.0, 1.0, (ctx.N,), np.float32),
    }


def _default(ctx: ObsContext, lanes: LaneData, now: int, shown: list[str] | None) -> dict[str, np.ndarray]:
    """The ``default`` parts, each ``(agents, size)``; ``shown``: the states shown last (program modes)."""
    lay = ctx.layout
    pad = lay.app_pad
    halt_n = np.clip(lanes.halt / lay.cap, 0.0, 1.0)[pad].astype(np.float32)
    cnt_n = np.clip(lanes.count / lay.cap, 0.0, 1.0)[pad].astype(np.float32)
    halt_n[lay.app_none] = 0.0
    cnt_n[lay.app_none] = 0.0
    n = len(ctx.signals)
    ph = np.zeros((n, ctx.K), np.float32)
    el = np.zeros((n, 1), np.float32)
    ra = np.zeros((n, ctx.N), np.float32)
    if ctx.agent_mode:
        max_green, max_red = ctx.rules.max_green, ctx.rules.max_red
        for i, sig in enumerate(ctx.signals):
            if sig.current >= 0:
                ph[i, sig.current] = 1.0
            el[i, 0], ra[i, : sig.table.n] = sig.timers(now, max_green, max_red)
    elif shown is not None:
        for i, tab in enumerate(ctx.tables):
            st = shown[i]
            if st in tab.phases:
                ph[i, tab.index(st)] = 1.0
    return {"queue": halt_n, "density": cnt_n, "phase": ph, "elapsed": el, "red_age": ra}


def _pressure_space(ctx: ObsContext) -> dict[str, spaces.Box]:
    return {**_default_space(ctx), "pressure": spaces.Box(-1.0, 1.0, (ctx.N,), np.float32)}


def _pressure(ctx: ObsContext, lanes: LaneData, now: int, shown: list[str] | None) -> dict[str, np.ndarray]:
    """``default`` and per link ``density(from lane) - density(to lane)`` (0 where no vehicle link)."""
    dens = np.clip(lanes.count / ctx.layout.cap, 0.0, 1.0)
    none = ctx.link_from < 0
    p = (dens[ctx.link_from] - dens[ctx.link_to]).astype(np.float32)
    p[none] = 0.0
    return {**_default(ctx, lanes, now, shown), "pressure": p}


def _wait_space(ctx: ObsContext) -> dict[str, spaces.Box]:
    return {**_default_space(ctx), "wait": spaces.Box(0.0, 1.0, (ctx.layout.L,), np.float32)}


def _wait(ctx: ObsContext, lanes: LaneData, now: int, shown: list[str] | None) -> dict[str, np.ndarray]:
    """``default`` and per approach lane ``min(waiting_l / (cap_l * max_red), 1)``."""
    lay = ctx.layout
    w = np.clip(lanes.wait / (lay.cap * ctx.rules.max_red), 0.0, 1.0)[lay.app_pad].astype(np.float32)
    w[lay.app_none] = 0.0
    return {**_default(ctx, lanes, now, shown), "wait": w}


#: ``portable``'s parts and their sizes, in the order of the module docstring
PORTABLE_PARTS = {"queue": 2, "density": 2, "red_age": 2, "elapsed": 1, "current": len(FEATURES),
                  "phase_mean": len(FEATURES), "phase_max": len(FEATURES)}


def _portable_space(ctx: ObsContext) -> dict[str, spaces.Box]:
    feat = ("current", "phase_mean", "phase_max")  # candidate features lie in [-1, 1] (pressure may be negative)
    return {k: spaces.Box(-1.0 if k in feat else 0.0, 1.0, (n,), np.float32) for k, n in PORTABLE_PARTS.items()}


def _mean_max(x: np.ndarray) -> tuple[float, float]:
    return (float(x.mean()), float(x.max())) if x.size else (0.0, 0.0)


def _portable(ctx: ObsContext, lanes: LaneData, now: int, shown: list[str] | None) -> dict[str, np.ndarray]:
    """Per intersection the size-free summaries of the module docstring, each part ``(agents, size)``."""
    lay = ctx.layout
    halt_n = np.clip(lanes.halt / lay.cap, 0.0, 1.0)
    cnt_n = np.clip(lanes.count / lay.cap, 0.0, 1.0)
    out = {k: np.zeros((len(ctx.signals), n), np.float32) for k, n in PORTABLE_PARTS.items()}
    max_green, max_red = ctx.rules.max_green, ctx.rules.max_red
    for i, sig in enumerate(ctx.signals):
        app = lay.app_ix[i]
        out["queue"][i] = _mean_max(halt_n[app])
        out["density"][i] = _mean_max(cnt_n[app])
        if not ctx.agent_mode:
            continue
        tab = sig.table
        el, ra = sig.timers(now, max_green, max_red)
        out["red_age"][i] = _mean_max(ra[tab.vehicle & tab.served])
        out["elapsed"][i, 0] = el
        f = ctx.spec.phase_features(sig.state(now, lanes.halt, lanes.count))  # (k, features)
        if sig.current >= 0:
            out["current"][i] = f[sig.current]
        out["phase_mean"][i] = f.mean(axis=0)
        out["phase_max"][i] = f.max(axis=0)
    return out


class Observation(NamedTuple):
    """A named observation: its parts' spaces, the builder of its parts and the optional lane quantities it reads."""

    space: Callable[[ObsContext], dict[str, spaces.Box]]
    build: Callable[[ObsContext, LaneData, int, "list[str] | None"], dict[str, np.ndarray]]
    needs: tuple[str, ...]


OBSERVATIONS: dict[str, Observation] = {
    "default": Observation(_default_space, _default, ()),
    "pressure": Observation(_pressure_space, _pressure, ()),
    "wait": Observation(_wait_space, _wait, ("wait",)),
    "portable": Observation(_portable_space, _portable, ()),
}


def observation(name: str) -> Observation:
    """The observation called ``name``, or a one-line ConfigError listing the names."""
    if name not in OBSERVATIONS:
        raise ConfigError("env", "observation", f"is {name!r}", tuple(OBSERVATIONS))
    return OBSERVATIONS[name]


class Observer:
    """One env's observation: its ``Dict`` space (the same for every agent) and the per-agent dicts."""

    def __init__(self, name: str, ctx: ObsContext, agents: list[str]) -> None:
        self.name, self.ctx, self.agents = name, ctx, agents
        self.kind = observation(name)
        self.needs = self.kind.needs
        self.space = spaces.Dict(self.kind.space(ctx))

    def __call__(self, lanes: LaneData, now: int, shown: list[str] | None) -> dict[str, dict[str, np.ndarray]]:
        parts = self.kind.build(self.ctx, lanes, now, shown)
        return {a: {k: v[i] for k, v in parts.items()} for i, a in enumerate(self.agents)}


__all__ = ["OBSERVATIONS", "PORTABLE_PARTS", "ObsContext", "Observation", "Observer", "observation"]
