"""Traffic-signal baselines as policies (see :mod:`cps_lirl.agents.policies` for the contract).

* ``fixed-time``: SUMO runs the network's own program as a static program, untouched (raw: nothing is
  projected; the monitor still counts what SUMO shows against the rules); a program of another type
  (``actuated``, ...) runs as a static copy with its phase durations.
* ``actuated``: SUMO's actuated control, the programs of ``<net>.actuated.add.xml``, else programs built from
  the net's own phases (green phases between the minimum green and the longest green, at most the maximum, that
  keeps every link's wait within ``max_red``; :func:`~cps_lirl.domains.traffic.sumocfg.actuated_programs_xml`).
* ``max-pressure``: at each decision the phase with the largest pressure (sum over its green
  links of vehicles on the incoming lane minus vehicles on the outgoing lane), held for the
  minimum green and then re-decided (keeping the phase is an extension), as in Varaiya's
  max-pressure with a fixed decision period.
* ``greedy``: the phase serving the most halting vehicles, same timing.

The last two return a :class:`~cps_lirl.projection.Preference`, executed through the same
projection as the learning agents, so they are legal by construction (conflicting compositions,
over-long keeps and starving choices are masked out).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from cps_lirl.agents.policies import Policy
from cps_lirl.projection.projector import Preference


class FixedTimePolicy(Policy):
    """SUMO's fixed-time program (the network's default program, run static), no override."""

    env_options = {"signals": "fixed-time"}

    def act(self, env: Any, obs: Any, agent: Any = None) -> None:
        return None


class ActuatedPolicy(FixedTimePolicy):
    """SUMO's actuated control (programs from ``<net>.actuated.add.xml``, else built from the net's phases)."""

    env_options = {"signals": "actuated"}


class _ScorePolicy(Policy):
    """Scores every candidate phase of the deciding intersection; green time = minimum green."""

    def __init__(self, green_s: float | None = None) -> None:
        self.green_s = green_s

    def scores(self, s: Any) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def act(self, env: Any, obs: Any, agent: Any = None) -> Preference | None:
        if agent is None:
            raise ValueError(f"{type(self).__name__} acts per intersection (PettingZoo traffic env)")
        if not env.at_decision(agent):
            return None
        s = env.decision_state(agent)
        green = float(self.green_s if self.green_s is not None else env.rules.min_green)
        return Preference(scores=self.scores(s), continuous=lambda blocks: [np.array([green]) for _ in blocks])


class MaxPressurePolicy(_ScorePolicy):
    """Max-pressure: incoming minus outgoing vehicles over each phase's green links."""

    def scores(self, s: Any) -> np.ndarray:
        t = s.table
        press_link = s.lane_count[t.link_in] - s.out_count[t.link_out]
        return t.green.astype(np.float64) @ press_link


class GreedyPolicy(_ScorePolicy):
    """Longest queue first: halting vehicles on the lanes each phase serves."""

    def scores(self, s: Any) -> np.ndarray:
        return s.table.phase_lanes @ s.lane_queue


__all__ = ["ActuatedPolicy", "FixedTimePolicy", "GreedyPolicy", "MaxPressurePolicy"]
