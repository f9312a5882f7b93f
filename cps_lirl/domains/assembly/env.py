"""Robotic assembly: jobs x robot workcells; the reducer line (R^2AMS, five operations per reducer,
one arm per workcell) and the elevator door-header lines (three operations per workpiece, two arms
and a machine per workcell).

Description:
    ``jobs`` reducers each need five operations in order (place bottom shell, small gear
    assembling, large gear assembling, top shell, move reducer to buffer). An operation is a motion
    of a workcell's arm (a UR robot from ``example-robot-data``): an unloaded approach from where the
    arm stands to the part's pick pose, then a loaded transfer to the operation's goal pose (see
    :class:`OperationMotion`). A decision point occurs whenever at least one workcell is idle and
    at least one operation is ready; all idle workcells are assigned at once (a linear assignment)
    and each assigned operation gets its trajectory parameters ``x = (T_a, shape_a, T_t, shape_t)``
    (duration and B-spline time-scaling shape of each segment). Between decision points the line
    runs event to event; idle workcells hold their pose and draw holding power.

    The number of operations per job ``K`` comes from the scenario file (``operations_per_job``,
    5 for the reducer). Task ``t = job * K + op``.

Multi-arm workcells (the elevator door-header lines, ``assembly/elevator-pilot``, ``elevator-<N>``):
    Paper (field study): two parallel lines, each one hanging-plate workcell with two industrial
    robots and one assembly machine; the scheduler assigns workpieces to lines and orchestrates the
    three operations O1 tension-spring-bracket assembly, O2 door-lock assembly, O3 hanging-plate
    transfer. Our model:

    * *routing* (``"routing": "same_workcell"``): a workpiece runs all three operations on the line
      its O1 was assigned to (the paper assigns *workpieces* to lines), and a line holds one
      workpiece at a time, from its O1 until its O3 has finished (it sits in the machine's
      fixture). Declared as the :class:`~cps_lirl.logic.constraints.Binding` constraint
      (``routing`` in ``info["violations"]``), read by the projection and the checker alike;
    * *operation* (:class:`CellMotion`): both arms (UR10, the same Pinocchio/URDF dynamics as the
      reducer's arms) start together, each with its own approach + transfer motion from where it
      stands; when the slower one has arrived the machine runs its step (``machine_s``: 10, 14, 3 s);
      the operation ends then: ``duration = max(d_arm0, d_arm1) + machine_s``. Energy = both arms'
      motion energies + each arm's holding power at its goal while it waits (for the other arm, then
      for the machine) + ``machine_power_w * machine_s`` (500 W); between operations both arms of
      an idle line draw holding power. ``info["episode_metrics"]`` splits ``energy_machine``,
      ``energy_arms_wait`` and ``energy_robots`` (everything but the machine);
    * *continuous action*: 10 trajectory numbers per arm (20 per operation); ``"latent":
      "per_workcell"`` gives each line its own 20 latent entries, so two lines started at the same
      decision point can run at different speeds (latent dimension 7 + 2 x 20 = 47).

    The trajectories of both arms are checked (rows and, with ``physical_check``, dense samples) like
    a single arm's. Per-workcell utilisation ``utilisation_<r>`` = time the workcell ran operations /
    makespan (every assembly scenario reports it).

Hybrid action (lirl mode):
    latent ``z in [-1, 1]^17`` (reducer): 7 weights over per-(operation, workcell) features (see
    :meth:`AssemblySpec.candidates`) and 10 continuous entries decoded into each assigned
    operation's trajectory parameters, then projected onto the trajectory polytope (joint velocity
    and acceleration limits along the whole trajectory). Decoding (``trajectory_decode``):
    ``"pareto"`` (default) maps each entry affinely from the segment's time-optimal parameter
    (``-1``) to its energy-optimal one (``+1``), so the latent spans the time/energy trade-off of
    every operation (longer than energy-optimal is slower *and* costlier, so it is left out);
    ``"tradeoff"`` uses one entry per segment (its first) for all its parameters, moving along the
    straight line between the two optima; ``"box"`` maps durations over ``[T_min, T_max]`` and
    shapes over the default shape +- 0.15.
    Multi-arm cells: 10 continuous entries per arm, per workcell with ``"latent": "per_workcell"``.

Raw mode (``projection="raw"``):
    ``a in [-1, 1]^(2 + n_continuous)`` (12 for the reducer): ``a[0]`` picks a job, ``a[1]`` a workcell, ``a[2:]`` the trajectory
    parameters over their box (no polytope). Discretely infeasible actions are rejected (nothing
    happens, the violation is counted); kinematically infeasible trajectories are executed and
    counted.

Observation (``Dict``):
    ``job_progress`` (J,) operations started / K; ``job_busy`` (J,) time until the job's running
    operation ends / time scale (clipped to 10); ``cell_busy`` (R,) time until each workcell is free
    / time scale; ``cell_pose`` (R,) index of the pose the arm(s) stand at / K; ``cell_available`` (R,)
    1 if the workcell is up; ``progress`` (1,) fraction of all operations started.

Reward:
    per step ``-(alpha * dC / s_C + (1 - alpha) * dE / s_E)``, with ``dC`` the growth of the
    schedule's end time and ``dE`` the energy added (operations + holding), plus
    ``alpha * m_C / s_C + (1 - alpha) * m_E / s_E`` on the last step, so an episode's rewards sum to
    ``R = -(alpha * (C - m_C) / s_C + (1 - alpha) * (E - m_E) / s_E)`` with the scenario's
    normalisation statistics (random feasible rollouts, stored in the scenario file).

Episode end:
    terminated when every operation has finished; truncated after ``max_steps`` (raw mode only:
    projected episodes assign at least one operation per step).

Arguments:
    scenario: scenario name (``assembly/J10R3``) or path of a scenario file.
    alpha: makespan weight in [0, 1] (default: the scenario's).
    projection: ``"lirl"`` or ``"raw"``.
    qp_backend: ``"osqp"`` or ``"piqp"``.
    physical_check: the checker also samples every executed trajectory densely (200 points plus
        the spline knots) against the URDF velocity and the scenario's acceleration limits, on top
        of the declared rows (default off in training for speed; the tests and
        ``cps-lirl evaluate --export`` verify exported schedules densely).
    max_steps: step cap (default ``20 * jobs * K``).
    trajectory_decode: ``"pareto"``, ``"tradeoff"`` or ``"box"`` (see *Hybrid action*).
    allow_idle: planners that execute a precomputed schedule may leave an idle workcell idle
        (a pair is then chosen only if its score is positive; a step that assigns nothing runs to
        the next event). Off by default: decisions are non-delay. Never when nothing is running.
    time_noise: process-time noise factor ``s`` (0 = off, the default; the robustness experiment
        uses 0.1, 0.3, 0.5). Each executed operation draws ``eps ~ N(0, (s * mu)^2)`` from
        ``np_random`` with ``mu = T_min + 0.5 (T_max - T_min)`` of its motion (the feasible duration
        range at the arm's pose). Model: *process dwell*. The projected trajectory is executed as
        checked (its duration ``d`` and energy unchanged); the operation then occupies its workcell
        and its job for ``d + max(eps, 0)``, the arm holding at the goal pose and drawing its holding
        power over the dwell (``energy_dwell``). A negative draw cannot shorten a motion that has to
        run to its end, so it is clipped to 0: the realised extra time is half-normal, mean
        ``0.399 s mu``, and the occupancy always stays ``>= d > 0``.
    breakdown_p: breakdown probability per workcell per operation start (0 = off, the default;
        the experiment uses 0.01, 0.03, 0.05). When an operation starts on a workcell, with this
        probability (drawn from ``np_random``) the workcell fails at a time uniform over the
        operation's occupancy. The operation is interrupted: its partial energy is counted (the
        motion's energy times the fraction of its duration executed, plus dwell holding), the task
        returns to the queue (its job's next operation is it again, on any workcell) and must be
        re-executed; the workcell is down (``state.available[r] = False``: the feasibility mask and
        the checker's ``availability`` constraint exclude it, and it draws no holding power) for
        ``U(1.5, 3)`` times the interrupted operation's nominal time (its planned motion duration
        ``d``). The repair returns the arm to the pose it started the operation from. At most
        ``max_breakdowns`` (10) failures per episode.
"""

from __future__ import annotations

import functools
import logging
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cps_lirl.errors import ConfigError, UserError, check_alpha
from cps_lirl.domains.assembly.scenario import AssemblyScenario, load_scenario
from cps_lirl.logic.constraints import Availability, Binding, Capacity, Eligibility, Precedence
from cps_lirl.logic.spec import (
    Block,
    Candidates,
    ContinuousConstraint,
    HybridAction,
    HybridSpec,
    block_row_violations,
)
from cps_lirl.paths import scenario_file
from cps_lirl.domains.base import ProjectedEnv, ViolationLedger, check_projection_mode, projection_info
from cps_lirl.projection.projector import sanitize_latent

log = logging.getLogger(__name__)

SHAPE_DECODE_HALF_WIDTH = 0.15
TRAJECTORY_DECODES = ("pareto", "tradeoff", "box")
N_FEATURES = 7
N_CONTINUOUS = 10


# ------------------------------------------------------------------------------------------------
# physics cache: one PathDynamics per (arm, start pose, goal pose, payload)
# ------------------------------------------------------------------------------------------------
@functools.lru_cache(maxsize=32)
def _arm(robot: str, accel: tuple[float, ...], vscale: float, motor_items: tuple) -> Any:
    from cps_lirl.domains.assembly.robot import ArmModel, MotorModel

    motor = MotorModel(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in motor_items}) if motor_items else MotorModel()
    return ArmModel(robot, accel_limits=np.asarray(accel), motor=motor, velocity_scale=vscale)


@functools.lru_cache(maxsize=4096)
def _path(robot: str, accel: tuple[float, ...], vscale: float, motor_items: tuple, q0: tuple, q1: tuple,
          payload: float, ratio: float) -> Any:
    from cps_lirl.domains.assembly.robot import PathDynamics

    return PathDynamics(_arm(robot, accel, vscale, motor_items), np.asarray(q0), np.asarray(q1), payload,
                        duration_ratio=ratio)


def _motor_items(motor: dict[str, Any]) -> tuple:
    return tuple(sorted((k, tuple(v) if isinstance(v, list) else v) for k, v in motor.items()))


class OperationMotion:
    """One operation's arm motion: an unloaded *approach* from where the arm stands to the part's
    pick pose, then a loaded *transfer* from the pick pose to the operation's goal pose.

    Decision ``x = (T_a, shape_a, T_t, shape_t)`` (2 x 5 numbers; see
    :class:`~cps_lirl.domains.assembly.robot.PathDynamics`). The segments are independent, so the polytope is
    block diagonal, the time- and energy-optimal decisions are those of each segment, and the
    duration is ``T_a + T_t``. The arm is at rest between segments (both time scalings start and
    end at rest), so the whole motion is continuous in position and velocity.
    """

    def __init__(self, approach: Any, transfer: Any) -> None:
        self.segments = (approach, transfer)
        self.approach, self.transfer = approach, transfer
        self.arm = transfer.arm
        self.scaling = transfer.scaling
        self.seg_dim = approach.dim
        self.dim = 2 * self.seg_dim
        self.payload_kg = transfer.payload_kg
        self.q_start, self.q_pick, self.q_goal = approach.q_start, transfer.q_start, transfer.q_goal
        self.T_min = approach.T_min + transfer.T_min
        self.T_max = approach.T_max + transfer.T_max
        A1, b1 = approach.polytope()
        A2, b2 = transfer.polytope()
        self._A = np.block([[A1, np.zeros((A1.shape[0], A2.shape[1]))], [np.zeros((A2.shape[0], A1.shape[1])), A2]])
        self._b = np.r_[b1, b2]
        (l1, u1), (l2, u2) = approach.bounds(), transfer.bounds()
        self._lb, self._ub = np.r_[l1, l2], np.r_[u1, u2]

    def split(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        x = np.asarray(x, dtype=np.float64)
        return x[: self.seg_dim], x[self.seg_dim:]

    def duration(self, x: np.ndarray) -> float:
        xa, xt = self.split(x)
        return float(xa[0] + xt[0])

    def polytope(self) -> tuple[np.ndarray, np.ndarray]:
        return self._A, self._b

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return self._lb, self._ub

    def anchor(self) -> np.ndarray:
        return np.r_[self.approach.anchor(), self.transfer.anchor()]

    def time_optimal(self) -> np.ndarray:
        return np.r_[self.approach.time_optimal(), self.transfer.time_optimal()]

    def energy_optimal(self) -> np.ndarray:
        return np.r_[self.approach.energy_optimal(), self.transfer.energy_optimal()]

    def energy(self, x: np.ndarray) -> float:
        xa, xt = self.split(x)
        return float(self.approach.energy(xa) + self.transfer.energy(xt))

    def check(self, x: np.ndarray, n: int = 200) -> dict[str, float]:
        xa, xt = self.split(x)
        ca, ct = self.approach.check(xa, n=n), self.transfer.check(xt, n=n)
        return {"vel_ratio": max(ca["vel_ratio"], ct["vel_ratio"]), "acc_ratio": max(ca["acc_ratio"], ct["acc_ratio"]),
                "pos_ok": bool(ca["pos_ok"] and ct["pos_ok"]), "ok": bool(ca["ok"] and ct["ok"])}

    def samples(self, x: np.ndarray, n: int = 25) -> dict[str, np.ndarray]:
        """Samples of the whole motion in time from 0 to its duration (both ends, the junction twice)."""
        xa, xt = self.split(x)
        na = max(2, n // 2 + 1)
        sa, st = self.approach.samples(xa, n=na), self.transfer.samples(xt, n=max(2, n - na + 1))
        return {"t": np.r_[sa["t"], xa[0] + st["t"]], "q": np.vstack([sa["q"], st["q"]]),
                "qd": np.vstack([sa["qd"], st["qd"]]), "qdd": np.vstack([sa["qdd"], st["qdd"]])}

    def energy_curve(self, n: int = 25) -> tuple[np.ndarray, np.ndarray]:
        """Energy vs total duration: the approach at its energy optimum, the transfer's curve on top."""
        xa = self.approach.energy_optimal()
        Ts, E = self.transfer.energy_curve(n)
        return Ts + xa[0], E + self.approach.energy(xa)


class CellMotion:
    """One operation of a multi-arm workcell: every arm makes its own :class:`OperationMotion`
    (approach unloaded, transfer loaded, from where that arm stands), all starting together; then
    the workcell's machine runs its step of ``machine_s`` seconds. The operation ends when the last
    arm has arrived and the machine step is done::

        duration(x) = max_i d_i(x_i) + machine_s

    Decision ``x``: the arms' decisions one after the other (``10 * n_arms`` numbers); the polytope
    is block diagonal (each arm's own joint limits). Energy [J]: every arm's motion energy, plus
    each arm's holding power at its goal while it waits (for the slower arm, then for the machine
    step), plus ``machine_power_w * machine_s``; so an arm that needlessly races the other, or a
    slow arm that keeps the other waiting, costs energy. The arms move in disjoint workspaces of
    the cell (the scenario's poses), so they are not coupled kinematically.
    """

    def __init__(self, motions: list[OperationMotion], machine_s: float, machine_w: float,
                 hold_goal_w: list[float]) -> None:
        self.motions = tuple(motions)
        self.n_arms = len(self.motions)
        self.machine_s, self.machine_w = float(machine_s), float(machine_w)
        self.hold_goal_w = np.asarray(hold_goal_w, dtype=np.float64)
        self.segments = tuple(seg for m in self.motions for seg in m.segments)
        self.arm = self.motions[0].arm
        self.scaling = self.motions[0].scaling
        self.seg_dim = self.motions[0].seg_dim
        self.arm_dim = self.motions[0].dim
        self.dim = sum(m.dim for m in self.motions)
        self.payload_kg = self.motions[0].payload_kg
        self.q_start, self.q_pick, self.q_goal = self.motions[0].q_start, self.motions[0].q_pick, self.motions[0].q_goal
        self.T_min = max(m.T_min for m in self.motions) + self.machine_s
        self.T_max = max(m.T_max for m in self.motions) + self.machine_s
        As = [m.polytope() for m in self.motions]
        n_rows = sum(A.shape[0] for A, _ in As)
        A = np.zeros((n_rows, self.dim))
        i = j = 0
        for Ai, _ in As:
            A[i:i + Ai.shape[0], j:j + Ai.shape[1]] = Ai
            i, j = i + Ai.shape[0], j + Ai.shape[1]
        self._A, self._b = A, np.concatenate([b for _, b in As])
        self._lb = np.concatenate([m.bounds()[0] for m in self.motions])
        self._ub = np.concatenate([m.bounds()[1] for m in self.motions])

    def per_arm(self, x: np.ndarray) -> list[np.ndarray]:
        x = np.asarray(x, dtype=np.float64)
        out, j = [], 0
        for m in self.motions:
            out.append(x[j:j + m.dim])
            j += m.dim
        return out

    def split(self, x: np.ndarray) -> list[np.ndarray]:
        """Every segment's decision (arm 0 approach, arm 0 transfer, arm 1 approach, ...)."""
        return [p for m, xi in zip(self.motions, self.per_arm(x)) for p in m.split(xi)]

    def arm_durations(self, x: np.ndarray) -> np.ndarray:
        return np.array([m.duration(xi) for m, xi in zip(self.motions, self.per_arm(x))])

    def duration(self, x: np.ndarray) -> float:
        return float(np.max(self.arm_durations(x)) + self.machine_s)

    def polytope(self) -> tuple[np.ndarray, np.ndarray]:
        return self._A, self._b

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return self._lb, self._ub

    def anchor(self) -> np.ndarray:
        return np.concatenate([m.anchor() for m in self.motions])

    def time_optimal(self) -> np.ndarray:
        return np.concatenate([m.time_optimal() for m in self.motions])

    def energy_optimal(self) -> np.ndarray:
        """Each arm's motion at its own energy optimum (the waiting terms are not optimised)."""
        return np.concatenate([m.energy_optimal() for m in self.motions])

    def energy_parts(self, x: np.ndarray) -> dict[str, float]:
        """``arms`` (motions), ``wait`` (arms holding at their goals), ``machine`` [J]."""
        xs = self.per_arm(x)
        d = np.array([m.duration(xi) for m, xi in zip(self.motions, xs)])
        total = float(np.max(d) + self.machine_s)
        return {"arms": float(sum(m.energy(xi) for m, xi in zip(self.motions, xs))),
                "wait": float(np.sum(self.hold_goal_w * (total - d))),
                "machine": self.machine_w * self.machine_s}

    def energy(self, x: np.ndarray) -> float:
        p = self.energy_parts(x)
        return p["arms"] + p["wait"] + p["machine"]

    def check(self, x: np.ndarray, n: int = 200) -> dict[str, float]:
        cs = [m.check(xi, n=n) for m, xi in zip(self.motions, self.per_arm(x))]
        return {"vel_ratio": max(c["vel_ratio"] for c in cs), "acc_ratio": max(c["acc_ratio"] for c in cs),
                "pos_ok": all(c["pos_ok"] for c in cs), "ok": all(c["ok"] for c in cs)}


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
                from cps_lirl.domains.assembly.modes import segment_modes  # the disk-cached optima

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


# ------------------------------------------------------------------------------------------------
# environment
# ------------------------------------------------------------------------------------------------
ELEVATOR_RE = re.compile(r"^assembly/elevator-([0-9]+)$")


def rollout_statistics(data: dict[str, Any], episodes: int, seed: int = 0) -> dict[str, Any]:
    """Normalisation statistics of a scenario dict from random feasible rollouts: the ``random``
    policy (uniform latent through the projection, trajectories decoded over the whole box,
    ``trajectory_decode="box"``, so the scale does not depend on how a method decodes its latent),
    seeds ``seed .. seed + episodes - 1``."""
    from cps_lirl.domains.assembly.scenario import parse_scenario

    env = AssemblyEnv(parse_scenario({k: v for k, v in data.items() if k != "normalisation"}), trajectory_decode="box")
    space = env.action_space
    ms, es = [], []
    for ep in range(seed, seed + episodes):
        rng = np.random.default_rng(ep)
        env.reset(seed=ep)
        done = False
        while not done:
            _, _, term, trunc, info = env.step(rng.uniform(space.low, space.high))
            done = term or trunc
        m = info["episode_metrics"]
        if m["violations"] != 0 or m["completed"] != 1.0:
            raise RuntimeError(f"random rollout {ep} of {data.get('name')}: {m['violations']} violations, "
                               f"completed {m['completed']}")
        ms.append(m["makespan"])
        es.append(m["energy"])
    ddof = 1 if episodes > 1 else 0
    return {"makespan_mean": float(np.mean(ms)), "makespan_std": max(float(np.std(ms, ddof=ddof)), 1e-9),
            "energy_mean": float(np.mean(es)), "energy_std": max(float(np.std(es, ddof=ddof)), 1e-9),
            "episodes": int(episodes), "seed": int(seed), "policy": "random"}


def elevator_episodes(jobs: int) -> int:
    """Random rollouts behind the statistics of a generated ``elevator-<N>`` (fewer for big orders)."""
    return int(max(10, min(50, 200 // max(jobs, 1))))


@functools.lru_cache(maxsize=8)
def elevator_scenario(jobs: int) -> AssemblyScenario:
    """``assembly/elevator-<jobs>``: the pilot's line definition (``elevator-pilot.json``) with ``jobs``
    workpieces. A shipped file of that name wins; otherwise the normalisation statistics are computed
    here from :func:`elevator_episodes` random feasible rollouts (recorded in the scenario)."""
    import json

    from cps_lirl.domains.assembly.scenario import parse_scenario

    if not isinstance(jobs, int) or jobs < 1:
        raise ConfigError("scenario assembly/elevator-<N>", "N", f"is {jobs!r}", "an integer >= 1 (or 'pilot')")
    name = f"assembly/elevator-{jobs}"
    try:
        return load_scenario(scenario_file(name))
    except UserError:
        pass
    pilot = json.loads(scenario_file("assembly/elevator-pilot").read_text())
    if jobs == pilot["jobs"]:
        return load_scenario(scenario_file("assembly/elevator-pilot"))
    data = {k: v for k, v in pilot.items() if k != "normalisation"}
    data.update(name=name, jobs=jobs,
                description=str(pilot.get("description", "")).replace(f"{pilot['jobs']} workpieces", f"{jobs} workpieces"))
    n = elevator_episodes(jobs)
    t0 = time.perf_counter()
    data["normalisation"] = rollout_statistics(data, n)
    log.info("%s: generated from elevator-pilot, normalisation from %d random rollouts in %.1f s", name, n,
             time.perf_counter() - t0)
    return parse_scenario(data, where=name)


def resolve_scenario(scenario: str | Path | AssemblyScenario) -> AssemblyScenario:
    if isinstance(scenario, AssemblyScenario):
        return scenario
    p = Path(str(scenario))
    if p.suffix == ".json" and p.exists():
        return load_scenario(p)
    m = ELEVATOR_RE.match(str(scenario))
    if m:
        return elevator_scenario(int(m.group(1)))
    return load_scenario(scenario_file(str(scenario)))


class AssemblyEnv(ProjectedEnv, gym.Env):
    __doc__ = __doc__
    metadata = {"render_modes": []}

    def __init__(self, scenario: str | Path | AssemblyScenario = "assembly/J10R3", alpha: float | None = None,
                 projection: str = "lirl", qp_backend: str = "osqp", physical_check: bool = False,
                 max_steps: int | None = None, allow_idle: bool = False, time_noise: float = 0.0,
                 breakdown_p: float = 0.0, max_breakdowns: int = 10, trajectory_decode: str = "pareto") -> None:
        super().__init__()
        check_projection_mode(projection)
        if trajectory_decode not in TRAJECTORY_DECODES:
            raise ConfigError("env", "trajectory_decode", f"is {trajectory_decode!r}", TRAJECTORY_DECODES)
        if not (np.isfinite(time_noise) and 0.0 <= float(time_noise) <= 10.0):
            raise ConfigError("env", "time_noise", f"is {time_noise!r}", "a sigma factor in [0, 10]")
        if not (np.isfinite(breakdown_p) and 0.0 <= float(breakdown_p) < 1.0):
            raise ConfigError("env", "breakdown_p", f"is {breakdown_p!r}", "a probability in [0, 1)")
        if int(max_breakdowns) < 0:
            raise ConfigError("env", "max_breakdowns", f"is {max_breakdowns!r}", "an integer >= 0")
        self.time_noise, self.breakdown_p = float(time_noise), float(breakdown_p)
        self.max_breakdowns = int(max_breakdowns)
        self.sc = resolve_scenario(scenario)
        self.scenario_name = self.sc.name
        self.alpha = check_alpha(self.sc.alpha if alpha is None else alpha, "env")
        spec = AssemblySpec(self.sc, physical_check=physical_check)
        spec.allow_idle = bool(allow_idle)
        spec.trajectory_decode = trajectory_decode
        self._init_projection(spec, projection, qp_backend)
        J, R = self.sc.jobs, self.sc.n_workcells
        self.J, self.R = J, R
        self.K = K = self.sc.n_ops
        self.max_steps = int(max_steps) if max_steps else 20 * J * K
        norm = self.sc.normalisation
        if norm is None:  # un-normalised scenario (e.g. while computing the statistics)
            self.norm = (0.0, 1.0, 0.0, 1.0)
        else:
            self.norm = (norm.makespan_mean, norm.makespan_std, norm.energy_mean, norm.energy_std)
        self.observation_space = spaces.Dict({
            "job_progress": spaces.Box(0.0, 1.0, (J,), np.float32),
            "job_busy": spaces.Box(0.0, 10.0, (J,), np.float32),
            "cell_busy": spaces.Box(0.0, 10.0, (R,), np.float32),
            "cell_pose": spaces.Box(0.0, 1.0, (R,), np.float32),
            "cell_available": spaces.Box(0.0, 1.0, (R,), np.float32),
            "progress": spaces.Box(0.0, 1.0, (1,), np.float32),
        })
        dim = self.spec_logic.latent_dim if projection == "lirl" else 2 + self.spec_logic.n_continuous
        self.action_space = spaces.Box(-1.0, 1.0, (dim,), np.float32)
        self._eligible = np.zeros((K, R), dtype=bool)
        for r, c in enumerate(self.sc.workcells):
            self._eligible[list(c.eligible_ops), r] = True
        self.state: AssemblyState | None = None
        self.records: list[dict[str, Any]] = []

    # -- helpers -----------------------------------------------------------------------------------
    def decision_state(self) -> AssemblyState:
        assert self.state is not None, "call reset() first"
        return self.state

    def _obs(self) -> dict[str, np.ndarray]:
        s = self.state
        ts = self.spec_logic.t_scale
        job_busy = np.clip((s.job_ready - s.now) / ts, 0.0, 10.0)
        return {
            "job_progress": (np.minimum(s.job_next, self.K) / self.K).astype(np.float32),
            "job_busy": job_busy.astype(np.float32),
            "cell_busy": np.clip((s.free_at - s.now) / ts, 0.0, 10.0).astype(np.float32),
            "cell_pose": (s.pose / self.K).astype(np.float32),
            "cell_available": s.available.astype(np.float32),
            "progress": np.array([s.started.mean()], dtype=np.float32),
        }

    def _has_decision(self) -> bool:
        """Whether a feasible pair exists now; keeps the candidates for the projection of this step."""
        s = self.state
        if not np.any(s.available & (s.load < s.capacity)):  # no workcell could take a task (capacity, availability)
            return False
        cands = self.spec_logic.candidates(s)
        feas = self.spec_logic.feasible_mask(s, cands)
        self._cands = (cands, feas)
        return bool(feas.any())

    def _advance(self, wait: bool = False) -> float:
        """Run events until a decision point or the end; returns holding energy accrued [J].

        ``wait``: the decision point was declined (``allow_idle``), so run at least one event.
        """
        s = self.state
        hold = 0.0
        while not s.finished.all():
            if not wait and self._has_decision():
                break
            wait = False
            busy = s.running >= 0
            down = ~s.available
            if not busy.any() and not down.any():
                raise RuntimeError("assembly deadlock: no running operation and no feasible decision "
                                   "(is every operation eligible on an available workcell?)")
            t_next = float(np.min(np.r_[s.free_at[busy], self._fail_at[busy], self._repair_until[down]]))
            hold += self._hold(t_next)
            s.now = t_next
            for r in np.flatnonzero(busy & (self._fail_at <= t_next)):
                self._interrupt(int(r))
            busy = s.running >= 0
            for r in np.flatnonzero(down & (self._repair_until <= t_next)):
                s.available[r] = True
                s.idle_since[r] = t_next
                self._repair_until[r] = np.inf
            done = busy & (s.free_at <= t_next)
            for r in np.flatnonzero(done):
                task = s.running[r]
                if s.reserved is not None and task % self.K == self.K - 1:
                    s.reserved[r] = -1  # the workpiece leaves the workcell with its last operation
                s.finished[task] = True
                s.running[r] = -1
                s.load[r] = 0
                s.idle_since[r] = s.free_at[r]
                self._fail_at[r] = np.inf
        return hold

    def _interrupt(self, r: int) -> None:
        """A breakdown of workcell ``r`` now: the running operation stops, its task is queued again."""
        s = self.state
        task = int(s.running[r])
        rec = self.records[self._running_rec[r]]
        elapsed = s.now - rec["start"]
        d = rec["motion_duration"]
        partial = rec["energy"] * min(elapsed / d, 1.0) + rec["dwell_power"] * max(elapsed - d, 0.0)
        full = rec["energy"] + rec["energy_dwell"]
        self._refund += full - partial
        self._ops_energy -= rec["energy"] - rec["energy"] * min(elapsed / d, 1.0)
        self._dwell_energy -= rec["energy_dwell"] - rec["dwell_power"] * max(elapsed - d, 0.0)
        rec.update({"interrupted": True, "end": s.now, "energy_partial": partial})
        op, job = task % self.K, task // self.K
        s.started[task] = False
        s.running[r] = -1
        s.load[r] = 0
        s.free_at[r] = s.now
        s.pose[r] = rec["pose_from"]
        s.job_next[job] = op
        s.job_ready[job] = s.now
        s.available[r] = False
        repair = float(self.np_random.uniform(1.5, 3.0)) * d
        self._repair_until[r] = s.now + repair
        rec["repair_until"] = s.now + repair
        self._fail_at[r] = np.inf
        self._repair_time += repair
        self._breakdowns += 1

    def _hold(self, t_next: float) -> float:
        """Holding energy of idle, available workcells from now to ``t_next``."""
        s = self.state
        idle = (s.running < 0) & s.available
        dt = max(t_next - s.now, 0.0)
        if dt == 0.0 or not idle.any():
            return 0.0
        w = self.spec_logic.hold_w[np.flatnonzero(idle), s.pose[idle]]
        return float(np.sum(w) * dt)

    def _makespan_so_far(self) -> float:
        s = self.state
        return float(max(s.now, np.max(s.free_at)))

    # -- gym API -----------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        J, R, K = self.J, self.R, self.K
        T = J * K
        tasks = np.arange(T)
        self.state = AssemblyState(
            now=0.0,
            load=np.zeros(R, dtype=np.int64), capacity=np.ones(R, dtype=np.int64),
            available=np.ones(R, dtype=bool), task_type=tasks % K, eligible=self._eligible,
            pred=np.where(tasks % K == 0, -1, tasks - 1), finished=np.zeros(T, dtype=bool),
            started=np.zeros(T, dtype=bool), pose=np.zeros(R, dtype=np.int64), free_at=np.zeros(R),
            idle_since=np.zeros(R), running=np.full(R, -1, dtype=np.int64), job_next=np.zeros(J, dtype=np.int64),
            job_ready=np.zeros(J), bound=np.full(T, -1, dtype=np.int64), reserved=np.full(R, -1, dtype=np.int64),
            task_group=tasks // K,
        )
        self.records = []
        self._fail_at = np.full(R, np.inf)
        self._repair_until = np.full(R, np.inf)
        self._running_rec = np.full(R, -1, dtype=np.int64)
        self._breakdowns = 0
        self._scheduled_breakdowns = 0
        self._repair_time = 0.0
        self._refund = 0.0
        self._dwell_energy = 0.0
        self._dwell_time = 0.0
        self._ops_energy = 0.0
        self._energy = self._advance()
        self._hold_energy = self._energy
        self._steps = 0
        self.ledger = ViolationLedger()
        self._return = 0.0
        self._last_c = self._makespan_so_far()
        return self._obs(), {"decision_time": self.state.now}

    def _execute(self, pairs: np.ndarray, xs: list[np.ndarray]) -> float:
        s = self.state
        e_ops = 0.0
        for (task, r), x in zip(pairs, xs):
            task, r = int(task), int(r)
            op, job = task % self.K, task // self.K
            pose = int(s.pose[r])
            path = self.spec_logic.path(r, pose, op)
            x = np.asarray(x, dtype=np.float64)
            energy = float(path.energy(x))
            d = path.duration(x)
            dwell, dwell_w = 0.0, 0.0
            if self.time_noise > 0:
                mu = path.T_min + 0.5 * (path.T_max - path.T_min)
                dwell = max(float(self.np_random.normal(0.0, self.time_noise * mu)), 0.0)
                dwell_w = float(self.spec_logic.hold_w[r, op + 1])
            start, end = s.now, s.now + d + dwell
            if (self.breakdown_p > 0 and self._scheduled_breakdowns < self.max_breakdowns
                    and self.np_random.random() < self.breakdown_p):
                self._scheduled_breakdowns += 1
                self._fail_at[r] = start + float(self.np_random.uniform(0.0, 1.0)) * (end - start)
            self._running_rec[r] = len(self.records)
            self.records.append({"job": job, "op": op, "robot": r, "start": start, "end": end, "energy": energy,
                                 "x": x.copy(), "pose_from": pose, "motion_duration": d, "dwell": dwell,
                                 "dwell_power": dwell_w, "energy_dwell": dwell_w * dwell, "interrupted": False})
            if isinstance(path, CellMotion):
                self.records[-1]["energy_parts"] = path.energy_parts(x)
            self._dwell_energy += dwell_w * dwell
            self._dwell_time += dwell
            e_ops += dwell_w * dwell
            s.started[task] = True
            s.running[r] = task
            s.load[r] += 1
            s.free_at[r] = end
            s.pose[r] = op + 1
            s.job_next[job] = op + 1
            s.job_ready[job] = end
            if self.spec_logic.same_workcell:
                s.bound[job * self.K:(job + 1) * self.K] = r
                s.reserved[r] = job
            e_ops += energy
        return e_ops

    def _raw_action(self, a: np.ndarray) -> tuple[np.ndarray, list[np.ndarray]]:
        """Raw hybrid action: job, workcell and the trajectory over its box (no polytope)."""
        s = self.state
        a = np.clip(np.nan_to_num(np.asarray(a, dtype=np.float64), nan=0.0), -1.0, 1.0)
        job = min(int((a[0] + 1.0) / 2.0 * self.J), self.J - 1)
        r = min(int((a[1] + 1.0) / 2.0 * self.R), self.R - 1)
        K = self.K
        op = int(s.job_next[job])
        task = job * K + min(op, K - 1) if op < K else job * K + K - 1
        path = self.spec_logic.path(r, int(s.pose[r]), int(s.task_type[task]))
        lb, ub = path.bounds()
        x = lb + 0.5 * (a[2:2 + len(lb)] + 1.0) * (ub - lb)
        return np.array([[task, r]]), [x]

    def step(self, action: Any):
        assert self.state is not None, "call reset() first"
        s = self.state
        self._steps += 1
        info: dict[str, Any] = {}
        if self.projects(action):
            res = self.project(s, action, *self._cands)
            pairs, xs = res.action.pairs, res.action.x
            info["projection"] = projection_info(res)
            info["executed_latent"] = res.executed_latent
            violations = self.checker.violations(s, res.action)
            executed = True
        else:
            pairs, xs = self._raw_action(action)
            violations = self.checker.violations(s, HybridAction(pairs, xs))
            discrete_bad = sum(v for k, v in violations.items() if k != "kinematics")
            executed = discrete_bad == 0
            if not executed:
                self.ledger.rejected += 1
        cost = self.ledger.add(violations)
        dwell0 = self._dwell_energy
        e_step = self._execute(pairs, xs) if executed else 0.0
        self._ops_energy += e_step - (self._dwell_energy - dwell0)
        self._refund = 0.0
        hold = self._advance(wait=len(pairs) == 0) if executed else 0.0
        self._hold_energy += hold
        e_step += hold - self._refund
        self._energy += e_step
        c_now = self._makespan_so_far()
        mc, sc_, me, se = self.norm
        a = self.alpha
        reward = -(a * (c_now - self._last_c) / sc_ + (1 - a) * e_step / se)
        self._last_c = c_now
        terminated = bool(s.finished.all())
        truncated = (not terminated) and self._steps >= self.max_steps
        if terminated:
            reward += a * mc / sc_ + (1 - a) * me / se
        self._return += reward
        info.update({"cost": cost, "violations": violations, "executed": executed, "makespan": c_now,
                     "energy": self._energy, "decision_time": s.now})
        if terminated or truncated:
            info["episode_metrics"] = self.episode_metrics()
        return self._obs(), float(reward), terminated, truncated, info

    # -- metrics and export ------------------------------------------------------------------------
    def objective(self, makespan: float, energy: float) -> float:
        mc, sc_, me, se = self.norm
        return -(self.alpha * (makespan - mc) / sc_ + (1 - self.alpha) * (energy - me) / se)

    def utilisation(self) -> np.ndarray:
        """Per workcell: time it ran operations (an interrupted one until its breakdown) / makespan."""
        busy = np.zeros(self.R)
        for rec in self.records:
            busy[rec["robot"]] += rec["end"] - rec["start"]
        makespan = self._makespan_so_far()
        return busy / makespan if makespan > 0 else busy

    def episode_metrics(self) -> dict[str, float]:
        s = self.state
        makespan = self._makespan_so_far()
        extra: dict[str, float] = {f"utilisation_{r}": float(u) for r, u in enumerate(self.utilisation())}
        if self.sc.multi_arm:  # completed operations' parts (the machine's and the waiting arms' energy)
            parts = [rec["energy_parts"] for rec in self.records if "energy_parts" in rec and not rec["interrupted"]]
            extra["energy_machine"] = float(sum(p["machine"] for p in parts))
            extra["energy_arms_wait"] = float(sum(p["wait"] for p in parts))
            extra["energy_robots"] = float(self._energy - extra["energy_machine"])
        return {
            "makespan": makespan,
            "energy": self._energy,
            "energy_ops": self._ops_energy,
            "energy_holding": self._hold_energy,
            "energy_dwell": self._dwell_energy,
            "objective": self.objective(makespan, self._energy),
            "return": self._return,
            "violations": float(self.ledger.total),
            "rejected": float(self.ledger.rejected),
            "steps": float(self._steps),
            "completed": float(s.finished.all()),
            "breakdowns": float(self._breakdowns),
            "repair_time": self._repair_time,
            "noise": self.time_noise,
            "noise_dwell_time": self._dwell_time,
            "breakdown_p": self.breakdown_p,
        } | extra

    def export_record(self, directory: str | Path, samples: int = 25) -> list[Path]:
        """Write ``schedule.json`` and ``robot.json`` for the most recent episode (atomically).

        Each operation has ``job, op, op_name, robot`` (the workcell), ``start, end, duration, energy``
        and, for a single-arm workcell, the arm's motion (``q_start, q_pick, q_goal, payload_kg``,
        ``trajectory`` with both segments' parameters, ``samples`` of ``t, q, qd``). In a multi-arm
        workcell the motions are under ``arms`` (one entry per arm, with ``arm``, ``model``,
        ``motion_duration`` and ``energy_motion`` beside the same fields), followed by ``machine``
        (``start`` = when the slower arm arrived, ``end`` = the operation's end, ``power_w``, ``energy``)
        and ``energy_parts`` (``arms``, ``wait``, ``machine``; they sum to ``energy``). ``robot.json``
        lists per workcell the arm's URDF, joint limits (``velocity_limits``: the URDF's ``urdf_velocity_limits``
        times ``velocity_scale``, what the trajectories respect) and home; a multi-arm workcell also lists them
        per arm under ``arms``, so every sampled trajectory can be checked against its arm's URDF.
        """
        from cps_lirl.io import atomic_write_json

        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        ops = []
        for rec in self.records:
            path = self.spec_logic.path(rec["robot"], rec["pose_from"], rec["op"])
            x = rec["x"]
            op = {
                "job": rec["job"], "op": rec["op"], "op_name": self.sc.operations[rec["op"]].name,
                "robot": rec["robot"], "start": rec["start"], "end": rec["end"], "duration": rec["end"] - rec["start"],
                "energy": rec.get("energy_partial", rec["energy"] + rec.get("energy_dwell", 0.0)),
                "motion_duration": rec.get("motion_duration", rec["end"] - rec["start"]),
                "dwell": rec.get("dwell", 0.0), "interrupted": bool(rec.get("interrupted", False)),
            }
            if isinstance(path, CellMotion):
                cell = self.sc.workcells[rec["robot"]]
                d_arms = path.arm_durations(x)
                t_machine = rec["start"] + float(np.max(d_arms))
                op["arms"] = [{"arm": a, "model": cell.all_arms[a].robot, "motion_duration": float(d_arms[a]),
                               "energy_motion": float(m.energy(xa)), **_motion_export(m, xa, rec["start"], samples)}
                              for a, (m, xa) in enumerate(zip(path.motions, path.per_arm(x)))]
                op["machine"] = {"start": t_machine, "end": t_machine + path.machine_s, "duration": path.machine_s,
                                 "power_w": path.machine_w, "energy": path.machine_w * path.machine_s}
                op["energy_parts"] = dict(rec["energy_parts"])
            else:
                op.update(_motion_export(path, x, rec["start"], samples))
            ops.append(op)
        m = self.episode_metrics()
        schedule = {"scenario": self.scenario_name, "alpha": self.alpha, "makespan": m["makespan"],
                    "energy": m["energy"], "energy_ops": m["energy_ops"], "energy_holding": m["energy_holding"],
                    "objective": m["objective"], "units": {"time": "s", "energy": "J", "angle": "rad"},
                    "operations": ops}
        robots = []
        for r, cell in enumerate(self.sc.workcells):
            path0 = self.spec_logic.path(r, 0, cell.eligible_ops[0])
            arms = [m.arm for m in path0.motions] if isinstance(path0, CellMotion) else [path0.arm]
            entries = [{"model": a.robot, "urdf": str(arm.urdf_path), "urdf_file": arm.urdf_path.name,
                        "joint_names": list(arm.joint_names), "velocity_limits": arm.velocity_limits.tolist(),
                        "urdf_velocity_limits": np.asarray(arm.model.velocityLimit, dtype=float).tolist(),
                        "velocity_scale": a.velocity_scale, "acceleration_limits": arm.accel_limits.tolist(),
                        "home": list(a.home)} for a, arm in zip(cell.all_arms, arms)]
            entry = {"robot": r, **entries[0]}
            if isinstance(path0, CellMotion):  # a multi-arm cell: every arm; entry 0's fields are arm 0's
                entry.update(name=cell.name, arms=[{"arm": i, **e} for i, e in enumerate(entries)],
                             machine_power_w=cell.machine_power_w)
            robots.append(entry)
        p1 = atomic_write_json(directory / "schedule.json", schedule)
        p2 = atomic_write_json(directory / "robot.json", {
            "units": {"velocity": "rad/s", "acceleration": "rad/s^2"},
            "limits": "velocity_limits = urdf_velocity_limits * velocity_scale and acceleration_limits bound every "
                      "trajectory; joint positions stay within the URDF's limits",
            "workcells": robots})
        return [p1, p2]


def _motion_export(path: OperationMotion, x: np.ndarray, start: float, samples: int) -> dict[str, Any]:
    """One arm's motion in ``schedule.json``: poses, both segments' parameters, samples in time."""
    smp = path.samples(x, n=max(samples, 25))
    return {
        "payload_kg": path.payload_kg,
        "q_start": path.q_start.tolist(), "q_goal": path.q_goal.tolist(),
        "q_pick": path.q_pick.tolist(),
        "trajectory": {
            "type": "two straight joint-space segments (approach unloaded, transfer loaded), each with a "
                    "clamped uniform cubic B-spline time scaling s(t/T) from rest to rest",
            "segments": [{"name": name, "q_from": seg.q_start.tolist(), "q_to": seg.q_goal.tolist(),
                          "payload_kg": seg.payload_kg, "T": float(xs[0]), "shape": xs[1:].tolist(),
                          "sigma": seg.scaling.full(xs[1:]).tolist(), "knots": seg.scaling.knots.tolist()}
                         for name, seg, xs in zip(("approach", "transfer"), path.segments, path.split(x))],
        },
        "samples": {"t": (start + smp["t"]).tolist(), "q": smp["q"].tolist(), "qd": smp["qd"].tolist()},
    }


def scenario_summary(env: AssemblyEnv) -> dict[str, Any]:
    return {"name": env.scenario_name, "jobs": env.J, "workcells": env.R, "alpha": env.alpha}


__all__ = ["AssemblyEnv", "AssemblySpec", "AssemblyState", "CellMotion", "OperationMotion", "TrajectoryLimits",
           "elevator_scenario", "rollout_statistics"]
