"""Per-agent rewards of the traffic env, chosen by name (``--env-opt reward=NAME``), as sumo-rl's reward functions.

A reward is computed at each step end for every intersection ``i`` from the step's :class:`LaneData` (``prev``: the
readings at the step's start, ``cur``: at its end) and the step's length ``dt`` [s]; it never calls SUMO, its
``needs`` say which optional lane quantities the env must read. ``A_i``: the approach lanes of ``i``.

``I_i`` / ``O_i``: its controlled incoming / outgoing lanes. Per lane (SUMO's lane getters, one call per lane):
``halting_l`` (``getLastStepHaltingNumber``, speed < 0.1 m/s), ``n_l`` (``getLastStepVehicleNumber``), ``W_l``
(``getWaitingTime``: the summed waiting seconds of its vehicles, each counting since it last moved faster than
0.1 m/s), ``v_l`` (``getLastStepMeanSpeed``) and ``vmax_l`` (``getMaxSpeed``). Every reward is higher-is-better,
0 at its best except ``delay`` (which is positive when waiting vehicles get going), and in thousands of
vehicle-seconds or scaled to the same magnitude:

* ``queue`` (the default, and what every run before these names used, so that earlier results and trained
  policies stay comparable): ``r_i = -sum_{A_i} halting_l(t) * dt / 1000``, halting vehicles at the step end times
  the step's seconds: the queue's vehicle-seconds by the rectangle rule.
* ``delay`` (sumo-rl's ``diff-waiting-time``): ``r_i = (W_i(t - dt) - W_i(t)) / 1000``, ``W_i = sum_{A_i} W_l``:
  the waiting the step added, less the waiting of the vehicles that got going or left the approaches. Over an
  episode it sums to ``-W_i(end) / 1000``. sumo-rl sums each vehicle's accumulated waiting time
  (``vehicle.getAccumulatedWaitingTime``, per vehicle and lane); this reads the lanes' current waiting time, one
  call per lane, so a vehicle that moves up in a queue stops counting until it halts again.
* ``pressure`` (max-pressure's quantity): ``r_i = -|sum_{I_i} n_l - sum_{O_i} n_l| * dt / 1000``.
* ``wait``: ``r_i = -sum_{A_i} W_l(t) * dt / (1000 * WAIT_S)``, ``WAIT_S = 30`` s: the summed waiting seconds grow
  with the queue times its age; divided by a typical age so that its magnitude is the queue's.
* ``speed`` (sumo-rl's ``average-speed``, less 1): ``r_i = (S_i - 1) * dt / 100``, ``S_i = sum_{A_i} n_l
  min(v_l / vmax_l, 1) / sum_{A_i} n_l`` (1 when no vehicle is there): the vehicles' mean speed over the limit
  (sumo-rl divides each vehicle's speed by its own allowed speed; here the lane's mean by the lane's limit).

Magnitudes (mean ``|r_i|`` per step on ``traffic/grid3x5``, 900 s, seed 3; ``docs/traffic.md``): fixed-time queue
0.014, delay 0.024, pressure 0.018, wait 0.008, speed 0.027; random latents 0.030, 0.049, 0.034, 0.031, 0.035.
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np

from cps_lirl.domains.traffic.lanes import LaneData, LaneLayout
from cps_lirl.errors import ConfigError

#: rewards are in thousands of vehicle-seconds (``queue``) or scaled to the same magnitude
REWARD_SCALE = 1.0 / 1000.0
#: ``wait``'s divisor [s] (a waiting vehicle's summed waiting seconds grow about this much faster than its count)
WAIT_S = 30.0
#: ``speed``'s scale: a fully stopped approach at ``SPEED_SCALE`` per second
SPEED_SCALE = 1.0 / 100.0


def _sums(ix_list: list[np.ndarray], values: np.ndarray) -> np.ndarray:
    return np.array([float(values[ix].sum()) for ix in ix_list])


def _queue(lay: LaneLayout, prev: LaneData, cur: LaneData, dt: int) -> np.ndarray:
    halt = cur.halt
    return np.array([-float(halt[ix].sum()) * dt * REWARD_SCALE for ix in lay.app_ix])


def _delay(lay: LaneLayout, prev: LaneData, cur: LaneData, dt: int) -> np.ndarray:
    return (_sums(lay.app_ix, prev.wait) - _sums(lay.app_ix, cur.wait)) * REWARD_SCALE


def _wait(lay: LaneLayout, prev: LaneData, cur: LaneData, dt: int) -> np.ndarray:
    return -_sums(lay.app_ix, cur.wait) * dt * REWARD_SCALE / WAIT_S


def _pressure(lay: LaneLayout, prev: LaneData, cur: LaneData, dt: int) -> np.ndarray:
    return -np.abs(_sums(lay.in_ix, cur.count) - _sums(lay.out_ix, cur.count)) * dt * REWARD_SCALE


def _speed(lay: LaneLayout, prev: LaneData, cur: LaneData, dt: int) -> np.ndarray:
    ratio = cur.count * np.clip(cur.speed / np.maximum(cur.max_speed, 1e-9), 0.0, 1.0)
    n, moving = _sums(lay.app_ix, cur.count), _sums(lay.app_ix, ratio)
    mean = np.where(n > 0, moving / np.maximum(n, 1.0), 1.0)
    return (mean - 1.0) * dt * SPEED_SCALE


class Reward(NamedTuple):
    """A named reward: per intersection from the lanes at the step's start and end, and its optional lane needs."""

    fn: Callable[[LaneLayout, LaneData, LaneData, int], np.ndarray]
    needs: tuple[str, ...]


REWARDS: dict[str, Reward] = {
    "queue": Reward(_queue, ()),
    "delay": Reward(_delay, ("wait",)),
    "pressure": Reward(_pressure, ()),
    "wait": Reward(_wait, ("wait",)),
    "speed": Reward(_speed, ("speed",)),
}


def reward(name: str) -> Reward:
    """The reward called ``name``, or a one-line ConfigError listing the names."""
    if name not in REWARDS:
        raise ConfigError("env", "reward", f"is {name!r}", tuple(REWARDS))
    return REWARDS[name]


__all__ = ["REWARDS", "REWARD_SCALE", "Reward", "reward"]
