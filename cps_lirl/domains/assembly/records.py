"""What an assembly episode records: each executed operation (:class:`OperationRecord`, what the export writes
out and the planners compare with their plan) and the episode's running totals (:class:`EpisodeTotals`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class EpisodeTotals:
    """What an episode accumulates (reset with the episode); energies in J, times in s."""

    energy: float = 0.0  #: everything: operations, holding, dwell, less what breakdowns refunded
    ops_energy: float = 0.0  #: the operations' motions (and machines)
    hold_energy: float = 0.0  #: idle workcells holding their pose
    dwell_energy: float = 0.0  #: holding during process dwell (time noise)
    dwell_time: float = 0.0
    refund: float = 0.0  #: this step's energy of interrupted operations that was not drawn
    breakdowns: int = 0
    scheduled_breakdowns: int = 0
    repair_time: float = 0.0
    steps: int = 0
    ret: float = 0.0  #: the episode's return so far
    last_c: float = 0.0  #: the schedule's end time at the last step (the makespan reward's reference)


@dataclass
class OperationRecord:
    """One executed operation, as the env ran it (what :meth:`AssemblyEnv.export_record` writes out).

    ``end`` is the breakdown time for an interrupted operation, whose energy up to then is ``energy_partial``.
    """

    job: int
    op: int
    robot: int  #: the workcell
    start: float
    end: float
    energy: float  #: the motion's energy (J)
    x: np.ndarray  #: the executed trajectory parameters
    pose_from: int  #: the pose the arm(s) started from
    motion_duration: float
    dwell: float = 0.0  #: process dwell after the motion (time noise)
    dwell_power: float = 0.0
    energy_dwell: float = 0.0
    interrupted: bool = False
    energy_parts: dict[str, float] | None = None  #: multi-arm workcells: arms, wait, machine
    energy_partial: float | None = None  #: an interrupted operation's energy up to its breakdown
    repair_until: float | None = None  #: an interrupted operation: when its workcell is repaired

    @property
    def energy_total(self) -> float:
        """The energy the operation drew: motion plus dwell, or up to its breakdown."""
        return self.energy_partial if self.energy_partial is not None else self.energy + self.energy_dwell
