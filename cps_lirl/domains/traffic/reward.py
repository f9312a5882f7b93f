"""Per-agent rewards of the traffic env, chosen by name (``--env-opt reward=NAME``), as sumo-rl's reward functions.

A reward is computed at each step end for every intersection ``i`` from the step's :class:`LaneData` (``prev``: the
readings at the step's start, ``cur``: at its end) and the step's length ``dt`` [s]; it never calls SUMO, its
``needs`` say which optional lane quantities the env must read. ``A_i``: the approach lanes of ``i``.

* ``queue`` (the default): ``r_i = -sum_{l in A_i} halting_l(t) * dt / 1000``, halting vehicles at the step end
  times the step's seconds: the queue's vehicle-seconds [1000 veh s] by the rectangle rule.
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np

from cps_lirl.domains.traffic.lanes import LaneData, LaneLayout
from cps_lirl.errors import ConfigError

#: rewards are in thousands of vehicle-seconds (``queue``) or scaled to the same magnitude
REWARD_SCALE = 1.0 / 1000.0


def _queue(lay: LaneLayout, prev: LaneData, cur: LaneData, dt: int) -> np.ndarray:
    halt = cur.halt
    return np.array([-float(halt[ix].sum()) * dt * REWARD_SCALE for ix in lay.app_ix])


class Reward(NamedTuple):
    """A named reward: per intersection from the lanes at the step's start and end, and its optional lane needs."""

    fn: Callable[[LaneLayout, LaneData, LaneData, int], np.ndarray]
    needs: tuple[str, ...]


REWARDS: dict[str, Reward] = {
    "queue": Reward(_queue, ()),
}


def reward(name: str) -> Reward:
    """The reward called ``name``, or a one-line ConfigError listing the names."""
    if name not in REWARDS:
        raise ConfigError("env", "reward", f"is {name!r}", tuple(REWARDS))
    return REWARDS[name]


__all__ = ["REWARDS", "REWARD_SCALE", "Reward", "reward"]
