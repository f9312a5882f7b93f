"""The assembly logic (:class:`AssemblySpec`), read by the projection and the independent checker alike: the
decision state, the candidates (operation x workcell pairs with their features), the trajectory blocks and the
declared constraints (precedence, capacity, eligibility, availability, routing, trajectory limits)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from cps_lirl.domains.assembly.kernels import candidate_arrays
from cps_lirl.domains.assembly.modes import segment_modes  # the disk-cached optima
from cps_lirl.domains.assembly.motion import CellMotion, OperationMotion, _arm, _motor_items, _path
from cps_lirl.domains.assembly.scenario import AssemblyScenario
from cps_lirl.logic.constraints import Availability, Binding, Capacity, Eligibility, Precedence
from cps_lirl.logic.spec import (
    Block,
    Candidates,
    ContinuousConstraint,
    HybridAction,
    HybridSpec,
    SlotTable,
    block_row_violations,
)

SHAPE_DECODE_HALF_WIDTH = 0.15
TRAJECTORY_DECODES = ("pareto", "tradeoff", "box")
N_FEATURES = 7
N_CONTINUOUS = 10

# ------------------------------------------------------------------------------------------------
# state
# ------------------------------------------------------------------------------------------------
@dataclass
class AssemblyState:
    """The plant at a decision point; the arrays the declared constraints read (see logic.constraints)."""

    now: float
    load: np.ndarray  # (R,) int
    capacity: np.ndarray  # (R,) int
    available: np.ndarray  # (R,) bool
    task_type: np.ndarray  # (T,) int, op index
    eligible: np.ndarray  # (K, R) bool, K operations per job
    pred: np.ndarray  # (T,) int
    finished: np.ndarray  # (T,) bool
    started: np.ndarray  # (T,) bool
    pose: np.ndarray  # (R,) int: 0 home, k + 1 goal of op k
    free_at: np.ndarray  # (R,) float
    idle_since: np.ndarray  # (R,) float
    running: np.ndarray  # (R,) int task or -1
    job_next: np.ndarray  # (J,) int, next op not started
    job_ready: np.ndarray  # (J,) float, time the job's last started op ends
    bound: np.ndarray | None = None  # (T,) int: workcell a task must run on (-1 any); routing "same_workcell"
    reserved: np.ndarray | None = None  # (R,) int: job whose workpiece the workcell holds (-1 none); ditto
    task_group: np.ndarray | None = None  # (T,) int: job of each task


class TrajectoryLimits(ContinuousConstraint):
    """Joint velocity (URDF) and acceleration (scenario) limits along each executed trajectory.

    Declared as the trajectory polytope of :class:`~cps_lirl.domains.assembly.robot.PathDynamics` (rows
    that bound the whole continuous trajectory). The checker rebuilds each path from the state,
    counts violated rows and bounds, and (``physical=True``) also samples the trajectory densely
    against the limits, independently of the rows.
    """

    name = "kinematics"

    def __init__(self, spec: "AssemblySpec", physical: bool = True) -> None:
        self.spec = spec
        self.physical = physical

    def violations(self, state: AssemblyState, action: HybridAction) -> int:
        count = 0
        for (task, res), x in zip(action.pairs, action.x):
            if not (0 <= task < len(state.task_type) and 0 <= res < len(state.load)):
                count += 1
                continue
            pose, op = int(state.pose[res]), int(state.task_type[task])
            path = self.spec.path(int(res), pose, op)
            count += block_row_violations([self.spec.block(int(res), pose, op)], [x])
            if self.physical and np.all(np.isfinite(x)) and min(seg[0] for seg in path.split(x)) > 0:
                chk = path.check(x, n=200)
                count += int(chk["vel_ratio"] > 1 + 1e-9) + int(chk["acc_ratio"] > 1 + 1e-9)
        return count


class AssemblySpec(HybridSpec):
    """The assembly logic: capacity, precedence, eligibility, availability (and routing, when the
    scenario binds jobs to workcells); trajectory polytopes.

    ``n_continuous`` is 10 per arm of the largest workcell (10 for the single-arm reducer cells), times
    the number of workcells with ``"latent": "per_workcell"``.
    """

    n_features = N_FEATURES
    n_continuous = N_CONTINUOUS

    def __init__(self, scenario: AssemblyScenario, physical_check: bool = True) -> None:
        self.sc = scenario
        self.allow_idle = False
        self.trajectory_decode = "pareto"
        self.K = K = scenario.n_ops
        self.same_workcell = scenario.routing == "same_workcell"
        self.discrete = (Capacity(), Precedence(), Eligibility(), Availability())
        if self.same_workcell:
            self.discrete += (Binding(),)
        self.continuous = (TrajectoryLimits(self, physical=physical_check),)
        self.n_arms = max(c.n_arms for c in scenario.workcells)
        self.slice = N_CONTINUOUS * self.n_arms  # latent entries of one workcell's operation
        self.per_workcell = scenario.latent == "per_workcell"
        self.n_continuous = self.slice * (scenario.n_workcells if self.per_workcell else 1)
        R = scenario.n_workcells
        self._motor = _motor_items(scenario.motor)
        # poses: 0 = each cell's home, k + 1 = goal of op k
        self._paths: dict[tuple[int, int, int], Any] = {}
        self._blocks: dict[tuple[int, int, int], Block] = {}
        self.t_min = np.zeros((R, K + 1, K))
        self.e_fast = np.zeros((R, K + 1, K))
        for r in range(R):
            for p in range(K + 1):
                for k in range(K):
                    if k not in scenario.workcells[r].eligible_ops and scenario.multi_arm:
                        self.t_min[r, p, k] = np.nan
                        self.e_fast[r, p, k] = np.nan
                        continue
                    path = self.path(r, p, k)
                    self.t_min[r, p, k] = path.T_min
                    self.e_fast[r, p, k] = path.energy(path.time_optimal())
        self.t_scale = float(np.nanmean(self.t_min))
        self.e_scale = float(np.nanmean(self.e_fast))
        # features 2 and 3 of every (workcell, pose, op), read by candidates() at each decision point
        self._feat_time = -np.nan_to_num(self.t_min) / self.t_scale
        self._feat_energy = -np.nan_to_num(self.e_fast) / self.e_scale
        self._resource_ids = np.arange(R, dtype=np.int64)
        if not scenario.multi_arm:
            self.hold_w = np.array([[self.path(r, p, 0).arm.holding_power(self.pose_q(r, p), 0.0)
                                     for p in range(K + 1)] for r in range(R)])
        else:  # every arm of the cell holds at its pose
            self.hold_w = np.array([[sum(self.hold_arm_w(r, a, p) for a in range(scenario.workcells[r].n_arms))
                                     for p in range(K + 1)] for r in range(R)])

    def pose_q(self, r: int, p: int, arm: int = 0) -> np.ndarray:
        """Joint configuration of arm ``arm`` of workcell ``r`` at pose ``p`` (0 home, k + 1 goal of op k)."""
        if p == 0:
            return np.asarray(self.sc.workcells[r].all_arms[arm].home)
        return np.asarray(self.sc.operations[p - 1].motions[arm].goal)

    def hold_arm_w(self, r: int, arm: int, p: int) -> float:
        """Holding power [W] of arm ``arm`` of workcell ``r`` at pose ``p`` (unloaded)."""
        a = self.sc.workcells[r].all_arms[arm]
        return float(_arm(a.robot, self.sc.accel_limits, a.velocity_scale, self._motor).holding_power(
            self.pose_q(r, p, arm), 0.0))

    def path(self, r: int, pose: int, op: int) -> OperationMotion | CellMotion:
        """The motion of operation ``op`` on workcell ``r`` whose arms stand at ``pose`` (cached):
        an :class:`OperationMotion` for a single-arm cell without machine step, else a :class:`CellMotion`."""
        key = (r, pose, op)
        path = self._paths.get(key)
        if path is None:
            cell = self.sc.workcells[r]
            o = self.sc.operations[op]
            motions = []
            for a, (arm, mo) in enumerate(zip(cell.all_arms, o.motions)):
                args = (arm.robot, self.sc.accel_limits, arm.velocity_scale, self._motor)
                approach = _path(*args, tuple(self.pose_q(r, pose, a)), mo.pick, 0.0, self.sc.duration_ratio)
                transfer = _path(*args, mo.pick, mo.goal, mo.payload_kg, self.sc.duration_ratio)
                motions.append(OperationMotion(approach, transfer))
            if len(motions) == 1 and o.machine_s == 0.0:
                path = motions[0]
            else:
                path = CellMotion(motions, o.machine_s, cell.machine_power_w,
                                  [self.hold_arm_w(r, a, op + 1) for a in range(len(motions))])
            self._paths[key] = path
        return path

    # -- discrete universe -----------------------------------------------------------------------
    def candidates(self, state: AssemblyState) -> Candidates:
        """Each unfinished job's next operation on every workcell with a free slot, with its features (one compiled
        call, :func:`~cps_lirl.domains.assembly.kernels.candidate_arrays`; equal to :meth:`candidates_reference`)."""
        tasks, res, feats, slots = candidate_arrays(
            state.job_next, self.K, state.load, state.capacity, state.pose, self._feat_time, self._feat_energy,
            float(state.now), state.job_ready, state.idle_since, 5 * self.t_scale)
        idle_ok = self.allow_idle and bool(np.any(state.running >= 0))
        return Candidates.from_kernel(tasks, res, feats, SlotTable.from_kernel(self._resource_ids, slots), idle_ok)

    def candidates_reference(self, state: AssemblyState) -> Candidates:
        """:meth:`candidates` in numpy (its definition, kept for the equality test)."""
        K = self.K
        jobs = np.flatnonzero(state.job_next < K)
        R = len(state.load)
        # the universe: each unfinished job's next operation on every workcell with a free slot
        # (a busy workcell could never be feasible; the constraints still decide the rest)
        free = np.flatnonzero(state.load < state.capacity)
        tasks = np.repeat(jobs * K + state.job_next[jobs], len(free))
        res = np.tile(free, len(jobs))
        op = tasks % K
        pose = state.pose[res]
        feats = np.empty((len(tasks), N_FEATURES))
        feats[:, 0] = 1.0
        feats[:, 1] = (K - op) / K
        # an ineligible pair (NaN: no motion) is masked by the eligibility constraint anyway
        feats[:, 2] = self._feat_time[res, pose, op]
        feats[:, 3] = self._feat_energy[res, pose, op]
        jw = np.clip(state.now - state.job_ready[tasks // K], 0.0, 5 * self.t_scale) / (5 * self.t_scale)
        feats[:, 4] = jw
        feats[:, 5] = np.clip(state.now - state.idle_since[res], 0.0, 5 * self.t_scale) / (5 * self.t_scale)
        feats[:, 6] = op / max(K - 1, 1)
        slots = {int(r): int(state.capacity[r] - state.load[r]) for r in range(R)}
        idle_ok = self.allow_idle and bool(np.any(state.running >= 0))
        return Candidates(tasks, res, feats, slots, allow_unassigned=idle_ok)

    # -- continuous blocks -----------------------------------------------------------------------
    def block(self, r: int, pose: int, op: int) -> Block:
        """The trajectory polytope of op ``op`` on workcell ``r`` standing at ``pose`` (cached)."""
        key = (r, pose, op)
        blk = self._blocks.get(key)
        if blk is None:
            path = self.path(r, pose, op)
            A, b = path.polytope()
            lb, ub = path.bounds()
            decoder = None
            if self.trajectory_decode in ("pareto", "tradeoff"):
                # z = -1: each segment time-optimal; z = +1: energy-optimal (per entry, so a latent
                # with all entries equal interpolates between the two optima)
                dlo = np.concatenate([segment_modes(seg, "time")[0] for seg in path.segments])
                dhi = np.concatenate([segment_modes(seg, "energy")[0] for seg in path.segments])
                if self.trajectory_decode == "tradeoff":
                    # one entry per segment (its first) moves all its parameters along the segment
                    # between its two optima; the segment's other entries are unused
                    d = path.segments[0].dim
                    off = r * self.slice if self.per_workcell else 0
                    lead = off + np.repeat(np.arange(0, len(path.segments) * d, d), d)

                    def decoder(z_c: np.ndarray, _lo=dlo, _hi=dhi, _lead=lead) -> np.ndarray:
                        return _lo + 0.5 * (np.asarray(z_c, dtype=np.float64)[_lead] + 1.0) * (_hi - _lo)
            else:
                shape0 = path.scaling.default_shape()
                dlo = np.concatenate([np.r_[seg.T_min, np.clip(shape0 - SHAPE_DECODE_HALF_WIDTH, 0, 1)]
                                      for seg in path.segments])
                dhi = np.concatenate([np.r_[seg.T_max, np.clip(shape0 + SHAPE_DECODE_HALF_WIDTH, 0, 1)]
                                      for seg in path.segments])
            blk = Block(("traj",) + key, lb, ub, A, b, path.anchor(), dlo, dhi, decoder=decoder, label=key,
                        latent_offset=r * self.slice if self.per_workcell else 0)
            self._blocks[key] = blk
        return blk

    def blocks(self, state: AssemblyState, pairs: np.ndarray) -> list[Block]:
        return [self.block(int(r), int(state.pose[r]), int(state.task_type[task])) for task, r in pairs]
