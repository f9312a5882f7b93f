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
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np
from gymnasium import spaces

from cps_lirl.domains.traffic.lanes import LaneData, LaneLayout
from cps_lirl.domains.traffic.signal import TrafficSignal
from cps_lirl.domains.traffic.spec import PhaseTable, SignalRules
from cps_lirl.errors import ConfigError


class ObsContext(NamedTuple):
    """What an observation reads besides the lanes, fixed for the env's life."""

    layout: LaneLayout
    tables: list[PhaseTable]
    signals: list[TrafficSignal]
    rules: SignalRules
    K: int  # noqa: N815 (the padded sizes' names in the docs)
    N: int  # noqa: N815
    agent_mode: bool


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


class Observation(NamedTuple):
    """A named observation: its parts' spaces, the builder of its parts and the optional lane quantities it reads."""

    space: Callable[[ObsContext], dict[str, spaces.Box]]
    build: Callable[[ObsContext, LaneData, int, "list[str] | None"], dict[str, np.ndarray]]
    needs: tuple[str, ...]


OBSERVATIONS: dict[str, Observation] = {
    "default": Observation(_default_space, _default, ()),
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


__all__ = ["OBSERVATIONS", "ObsContext", "Observation", "Observer", "observation"]
