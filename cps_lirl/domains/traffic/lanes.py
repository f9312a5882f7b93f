"""The lanes a traffic env reads and what it reads on them: the layout (which lanes, in which order, whose they are)
built once from the network, and one step end's readings (:class:`LaneData`), the input of every observation
(:mod:`cps_lirl.domains.traffic.observe`) and reward (:mod:`cps_lirl.domains.traffic.reward`).

The env reads SUMO (it is the only place that calls libsumo); a reading is one array per quantity over
:attr:`LaneLayout.lanes`. ``halt`` and ``count`` are read at every step end (the projection's decision states use
them); ``wait``, ``speed`` (and the lanes' static ``max_speed``) only when the run's reward or observation names
them in its ``needs``, so that a run pays for nothing it does not use.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from cps_lirl.domains.traffic.network import SignalNetwork

#: the per-step lane quantities a reward or an observation may need, beyond ``halt`` and ``count``
#: (``wait``: SUMO ``lane.getWaitingTime``, the summed waiting seconds of the lane's vehicles; ``speed``:
#: ``lane.getLastStepMeanSpeed`` [m/s], with the lane's ``lane.getMaxSpeed`` read once per episode)
OPTIONAL = ("wait", "speed")


class LaneData(NamedTuple):
    """One step end's readings over :attr:`LaneLayout.lanes` (``None``: not read this run)."""

    halt: np.ndarray
    """Halting vehicles (speed < 0.1 m/s), SUMO ``lane.getLastStepHaltingNumber``."""
    count: np.ndarray
    """Vehicles on the lane, ``lane.getLastStepVehicleNumber``."""
    wait: np.ndarray | None = None
    """Summed waiting seconds of the lane's vehicles, ``lane.getWaitingTime`` (a vehicle's waiting time is the
    time since it last moved faster than 0.1 m/s)."""
    speed: np.ndarray | None = None
    """Mean speed of the lane's vehicles [m/s], ``lane.getLastStepMeanSpeed`` (the lane's speed limit when empty)."""
    max_speed: np.ndarray | None = None
    """The lanes' speed limits [m/s], ``lane.getMaxSpeed`` (read with ``speed``)."""


@dataclass(eq=False)
class LaneLayout:
    """Which lanes the env reads and which of them belong to which intersection (indices into :attr:`lanes`).

    Attributes:
        lanes: every intersection's approach, in- and out-lanes, each once, in first-seen order.
        cap: per lane, the vehicles it holds when jammed (:meth:`SignalNetwork.capacity`).
        app_ix, in_ix, out_ix: per intersection, its approach / controlled incoming / outgoing lanes.
        app_flat: every intersection's approach lanes, one after another (a lane in two is counted twice).
        app_lanes: the same, by lane id.
        app_pad: ``(intersections, L)`` approach lane index per slot, -1 past an intersection's lanes
            (``L``: the most approach lanes of any intersection); ``app_none``: where it is -1.
    """

    lanes: list[str]
    cap: np.ndarray
    app_ix: list[np.ndarray]
    in_ix: list[np.ndarray]
    out_ix: list[np.ndarray]
    app_flat: np.ndarray
    app_lanes: list[str]
    app_pad: np.ndarray
    app_none: np.ndarray

    @property
    def L(self) -> int:  # noqa: N802 (the padded size's name in the observation docs)
        return int(self.app_pad.shape[1])

    @classmethod
    def of(cls, network: SignalNetwork) -> LaneLayout:
        lanes: list[str] = []
        for it in network.intersections:
            for ln in (*it.approach_lanes, *it.in_lanes, *it.out_lanes):
                if ln not in lanes:
                    lanes.append(ln)
        lane_ix = {ln: k for k, ln in enumerate(lanes)}
        cap = np.array([network.capacity(ln) for ln in lanes])
        app_ix = [np.array([lane_ix[x] for x in it.approach_lanes]) for it in network.intersections]
        in_ix = [np.array([lane_ix[x] for x in it.in_lanes]) for it in network.intersections]
        out_ix = [np.array([lane_ix[x] for x in it.out_lanes]) for it in network.intersections]
        app_flat = np.concatenate(app_ix)
        width = max(len(it.approach_lanes) for it in network.intersections)
        app_pad = np.full((len(app_ix), width), -1, dtype=np.int64)
        for i, ix in enumerate(app_ix):
            app_pad[i, : len(ix)] = ix
        return cls(lanes, cap, app_ix, in_ix, out_ix, app_flat, [lanes[k] for k in app_flat], app_pad, app_pad < 0)


__all__ = ["LaneData", "LaneLayout", "OPTIONAL"]
