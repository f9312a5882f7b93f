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

Observation (``Dict``, ``observation=NAME``, :mod:`~cps_lirl.domains.assembly.observe`):
    ``default``: ``job_progress`` (J,) operations started / K; ``job_busy`` (J,) time until the job's
    running operation ends / time scale (clipped to 10); ``cell_busy`` (R,) time until each workcell is
    free / time scale; ``cell_pose`` (R,) pose index / K; ``cell_available`` (R,) 1 if the workcell is
    up; ``progress`` (1,) fraction of all operations started. ``repair``: ``default`` plus ``cell_repair`` (R,)
    time until each workcell's repair ends / time scale (0 while up). ``portable``: 21 pooled summaries whatever
    J, R, K.

Reward:
    per step ``-(alpha * dC / s_C + (1 - alpha) * dE / s_E)``, with ``dC`` the growth of the
    schedule's end time and ``dE`` the energy added (operations + holding), plus
    ``alpha * m_C / s_C + (1 - alpha) * m_E / s_E`` on the last step, so an episode's rewards sum to
    ``R = -(alpha * (C - m_C) / s_C + (1 - alpha) * (E - m_E) / s_E)`` with the scenario's
    normalisation statistics (random feasible rollouts, stored in the scenario file; for a file without
    the block computed on first use and cached by the file's hash, see
    :mod:`~cps_lirl.domains.assembly.normalise`; ``env.objective_normalisation`` says which).
    In ``lirl`` mode, where every episode completes, the last step's constant is also reported as
    ``info["reward_offset"]``: the same for every episode, it is left out of what learners learn from
    (:mod:`cps_lirl.experiments.rollout`).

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
    observation: ``"default"``, ``"portable"`` or ``"repair"`` (see *Observation*).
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

import dataclasses
import functools
import json
import logging
import re
import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cps_lirl.domains.assembly.motion import CellMotion, OperationMotion
from cps_lirl.domains.assembly.normalise import ensure_normalisation
from cps_lirl.domains.assembly.observe import check_observation, observation_space, observe
from cps_lirl.domains.assembly.records import EpisodeTotals, OperationRecord
from cps_lirl.domains.assembly.scenario import AssemblyScenario, load_scenario, parse_scenario
from cps_lirl.domains.assembly.spec import TRAJECTORY_DECODES, AssemblySpec, AssemblyState, TrajectoryLimits
from cps_lirl.domains.base import ParamSlots, ProjectedEnv, ViolationLedger, check_projection_mode, projection_info
from cps_lirl.errors import ConfigError, UserError, check_alpha
from cps_lirl.io import atomic_write_json
from cps_lirl.logic.spec import HybridAction
from cps_lirl.paths import scenario_file

log = logging.getLogger(__name__)


# ------------------------------------------------------------------------------------------------
# environment
# ------------------------------------------------------------------------------------------------
ELEVATOR_RE = re.compile(r"^assembly/elevator-([0-9]+)$")


def rollout_statistics(data: dict[str, Any], episodes: int, seed: int = 0) -> dict[str, Any]:
    """Normalisation statistics of a scenario dict from random feasible rollouts: the ``random``
    policy (uniform latent through the projection, trajectories decoded over the whole box,
    ``trajectory_decode="box"``, so the scale does not depend on how a method decodes its latent),
    seeds ``seed .. seed + episodes - 1``."""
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
    if not isinstance(jobs, int) or jobs < 1:
        raise ConfigError("scenario assembly/elevator-<N>", "N", f"is {jobs!r}", "an integer >= 1 (or 'pilot')")
    name = f"assembly/elevator-{jobs}"
    try:
        shipped = load_scenario(scenario_file(name))
    except UserError:
        shipped = None
    if shipped is not None:
        return ensure_normalisation(shipped, rollout_statistics)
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
    sc = parse_scenario(data, where=name)
    return dataclasses.replace(sc, normalisation=dataclasses.replace(sc.normalisation, source="computed"))


def resolve_scenario(scenario: str | Path | AssemblyScenario) -> AssemblyScenario:
    """A scenario object as given (a parsed dict without a block keeps the raw objective: how the statistics
    are computed), else the named or given file, whose missing normalisation block is computed or read from
    the cache (:func:`~cps_lirl.domains.assembly.normalise.ensure_normalisation`)."""
    if isinstance(scenario, AssemblyScenario):
        return scenario
    p = Path(str(scenario))
    if p.suffix == ".json" and p.exists():
        return ensure_normalisation(load_scenario(p), rollout_statistics)
    m = ELEVATOR_RE.match(str(scenario))
    if m:
        return elevator_scenario(int(m.group(1)))
    return ensure_normalisation(load_scenario(scenario_file(str(scenario))), rollout_statistics)


class AssemblyEnv(ProjectedEnv, gym.Env):
    __doc__ = __doc__
    metadata = {"render_modes": []}

    def __init__(self, scenario: str | Path | AssemblyScenario = "assembly/J10R3", alpha: float | None = None,
                 projection: str = "lirl", qp_backend: str = "osqp", physical_check: bool = False,
                 max_steps: int | None = None, allow_idle: bool = False, time_noise: float = 0.0,
                 breakdown_p: float = 0.0, max_breakdowns: int = 10, trajectory_decode: str = "pareto",
                 observation: str = "default") -> None:
        super().__init__()
        check_projection_mode(projection)
        self.observation = check_observation(observation)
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
            self.objective_normalisation = "none: the raw objective (s and J added; only to compute statistics)"
        else:
            self.norm = (norm.makespan_mean, norm.makespan_std, norm.energy_mean, norm.energy_std)
            self.objective_normalisation = norm.describe()
        self.observation_space = observation_space(self.observation, J, R)
        dim = self.spec_logic.latent_dim if projection == "lirl" else 2 + self.spec_logic.n_continuous
        self.action_space = spaces.Box(-1.0, 1.0, (dim,), np.float32)
        self._eligible = np.zeros((K, R), dtype=bool)
        for r, c in enumerate(self.sc.workcells):
            self._eligible[list(c.eligible_ops), r] = True
        self.state: AssemblyState | None = None
        self.records: list[OperationRecord] = []

    # -- helpers -----------------------------------------------------------------------------------
    def decision_state(self) -> AssemblyState:
        assert self.state is not None, "call reset() first"
        return self.state

    def _obs(self) -> dict[str, np.ndarray]:
        """The observation named by ``observation`` (:mod:`~cps_lirl.domains.assembly.observe`)."""
        return observe(self.observation, self.state, self.K, self.spec_logic.t_scale, self._repair_until)

    def _has_decision(self) -> bool:
        """Whether a feasible pair exists now; keeps the candidates for the projection of this step."""
        s = self.state
        if not np.count_nonzero(s.available & (s.load < s.capacity)):  # no workcell could take a task now
            return False
        cands = self.spec_logic.candidates(s)
        feas = self.spec_logic.feasible_mask(s, cands)
        self._cands = (cands, feas)
        return np.count_nonzero(feas) > 0

    def _advance(self, wait: bool = False) -> float:
        """Run events until a decision point or the end; returns holding energy accrued [J].

        ``wait``: the decision point was declined (``allow_idle``), so run at least one event.
        """
        s = self.state
        hold = 0.0
        n_tasks = s.finished.shape[0]
        while np.count_nonzero(s.finished) < n_tasks:  # not every task has finished
            if not wait and self._has_decision():
                break
            wait = False
            busy = s.running >= 0
            down = ~s.available
            any_busy, any_down = np.count_nonzero(busy) > 0, np.count_nonzero(down) > 0
            if not any_busy and not any_down:
                raise RuntimeError("assembly deadlock: no running operation and no feasible decision "
                                   "(is every operation eligible on an available workcell?)")
            t_next = np.inf
            if any_busy:
                t_next = min(s.free_at[busy].min(), self._fail_at[busy].min())
            if any_down:
                t_next = min(t_next, self._repair_until[down].min())
            t_next = float(t_next)  # the earliest end, breakdown or repair (the min of the parts' minima)
            hold += self._hold(t_next)
            s.now = t_next
            if self.breakdown_p > 0:  # no breakdown is ever scheduled otherwise
                for r in np.flatnonzero(busy & (self._fail_at <= t_next)):
                    self._interrupt(int(r))
                busy = s.running >= 0
            if any_down:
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
        elapsed = s.now - rec.start
        d = rec.motion_duration
        partial = rec.energy * min(elapsed / d, 1.0) + rec.dwell_power * max(elapsed - d, 0.0)
        full = rec.energy + rec.energy_dwell
        self.ep.refund += full - partial
        self.ep.ops_energy -= rec.energy - rec.energy * min(elapsed / d, 1.0)
        self.ep.dwell_energy -= rec.energy_dwell - rec.dwell_power * max(elapsed - d, 0.0)
        rec.interrupted, rec.end, rec.energy_partial = True, s.now, partial
        op, job = task % self.K, task // self.K
        s.started[task] = False
        s.running[r] = -1
        s.load[r] = 0
        s.free_at[r] = s.now
        s.pose[r] = rec.pose_from
        s.job_next[job] = op
        s.job_ready[job] = s.now
        s.available[r] = False
        repair = float(self.np_random.uniform(1.5, 3.0)) * d
        self._repair_until[r] = s.now + repair
        rec.repair_until = s.now + repair
        self._fail_at[r] = np.inf
        self.ep.repair_time += repair
        self.ep.breakdowns += 1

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
        self.ep = EpisodeTotals()
        self.ep.energy = self.ep.hold_energy = self._advance()
        self.ledger = ViolationLedger()
        self.ep.last_c = self._makespan_so_far()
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
            energy = float(path.executed_energy(x))
            d = path.duration(x)
            dwell, dwell_w = 0.0, 0.0
            if self.time_noise > 0:
                mu = path.T_min + 0.5 * (path.T_max - path.T_min)
                dwell = max(float(self.np_random.normal(0.0, self.time_noise * mu)), 0.0)
                dwell_w = float(self.spec_logic.hold_w[r, op + 1])
            start, end = s.now, s.now + d + dwell
            if (self.breakdown_p > 0 and self.ep.scheduled_breakdowns < self.max_breakdowns
                    and self.np_random.random() < self.breakdown_p):
                self.ep.scheduled_breakdowns += 1
                self._fail_at[r] = start + float(self.np_random.uniform(0.0, 1.0)) * (end - start)
            self._running_rec[r] = len(self.records)
            self.records.append(OperationRecord(job, op, r, start, end, energy, x.copy(), pose, d, dwell, dwell_w,
                                                dwell_w * dwell))
            if isinstance(path, CellMotion):
                self.records[-1].energy_parts = path.energy_parts(x)
            self.ep.dwell_energy += dwell_w * dwell
            self.ep.dwell_time += dwell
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

    # -- the parameterised view (baselines; cps_lirl.domains.base.ParameterisedEnv) ------------------------
    def param_shape(self) -> tuple[int, int]:
        """Slot ``job * R + workcell``: the job's next operation on that workcell; its trajectory parameters."""
        return self.J * self.R, self.spec_logic.n_continuous

    def param_slots(self) -> ParamSlots:
        """The feasible (job, workcell) slots now and each slot's trajectory box (zeros for a finished job)."""
        s, R, K = self.state, self.R, self.K
        n_slots, P = self.param_shape()
        mask = np.zeros(n_slots, dtype=bool)
        lo, hi = np.zeros((n_slots, P)), np.zeros((n_slots, P))
        cands, feas = self._cands
        mask[(cands.tasks[feas] // K) * R + cands.resources[feas]] = True
        for j in np.flatnonzero(s.job_next < K):
            task = j * K + int(s.job_next[j])
            for r in range(R):
                if not self._eligible[int(s.task_type[task]), r]:
                    continue
                lb, ub = self.spec_logic.path(r, int(s.pose[r]), int(s.task_type[task])).bounds()
                lo[j * R + r, : len(lb)], hi[j * R + r, : len(ub)] = lb, ub
        return ParamSlots(mask, lo, hi)

    def param_action(self, k: int, x: np.ndarray) -> HybridAction:
        """Slot ``k`` with trajectory parameters ``x`` as a raw action (executed or rejected by :meth:`step`)."""
        job, r = divmod(int(k), self.R)
        op = int(self.state.job_next[job])
        task = job * self.K + min(op, self.K - 1)
        n = self.spec_logic.path(r, int(self.state.pose[r]), int(self.state.task_type[task])).bounds()[0].size \
            if self._eligible[int(self.state.task_type[task]), r] else self.spec_logic.n_continuous
        return HybridAction(np.array([[task, r]]), [np.asarray(x, dtype=np.float64)[:n]])

    def step(self, action: Any):
        assert self.state is not None, "call reset() first"
        s = self.state
        self.ep.steps += 1
        info: dict[str, Any] = {}
        if self.projects(action):
            res = self.project(s, action, *self._cands)
            pairs, xs = res.action.pairs, res.action.x
            info["projection"] = projection_info(res)
            info["executed_latent"] = res.executed_latent
            violations = self.checker.violations(s, res.action)
            executed = True
        else:
            pairs, xs = (action.pairs, list(action.x)) if isinstance(action, HybridAction) else self._raw_action(action)
            violations = self.checker.violations(s, HybridAction(pairs, xs))
            discrete_bad = sum(v for k, v in violations.items() if k != "kinematics")
            executed = discrete_bad == 0
            if not executed:
                self.ledger.rejected += 1
        cost = self.ledger.add(violations)
        dwell0 = self.ep.dwell_energy
        e_step = self._execute(pairs, xs) if executed else 0.0
        self.ep.ops_energy += e_step - (self.ep.dwell_energy - dwell0)
        self.ep.refund = 0.0
        hold = self._advance(wait=len(pairs) == 0) if executed else 0.0
        self.ep.hold_energy += hold
        e_step += hold - self.ep.refund
        self.ep.energy += e_step
        c_now = self._makespan_so_far()
        mc, sc_, me, se = self.norm
        a = self.alpha
        reward = -(a * (c_now - self.ep.last_c) / sc_ + (1 - a) * e_step / se)
        self.ep.last_c = c_now
        terminated = bool(s.finished.all())
        truncated = (not terminated) and self.ep.steps >= self.max_steps
        if terminated:
            offset = a * mc / sc_ + (1 - a) * me / se
            reward += offset
            if self.mode == "lirl":  # every projected episode completes, so every one gets it
                info["reward_offset"] = offset
        self.ep.ret += reward
        info.update({"cost": cost, "violations": violations, "executed": executed, "makespan": c_now,
                     "energy": self.ep.energy, "decision_time": s.now})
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
            busy[rec.robot] += rec.end - rec.start
        makespan = self._makespan_so_far()
        return busy / makespan if makespan > 0 else busy

    def episode_metrics(self) -> dict[str, float]:
        s = self.state
        makespan = self._makespan_so_far()
        extra: dict[str, float] = {f"utilisation_{r}": float(u) for r, u in enumerate(self.utilisation())}
        if self.sc.multi_arm:  # completed operations' parts (the machine's and the waiting arms' energy)
            parts = [rec.energy_parts for rec in self.records if rec.energy_parts is not None and not rec.interrupted]
            extra["energy_machine"] = float(sum(p["machine"] for p in parts))
            extra["energy_arms_wait"] = float(sum(p["wait"] for p in parts))
            extra["energy_robots"] = float(self.ep.energy - extra["energy_machine"])
        return {
            "makespan": makespan,
            "energy": self.ep.energy,
            "energy_ops": self.ep.ops_energy,
            "energy_holding": self.ep.hold_energy,
            "energy_dwell": self.ep.dwell_energy,
            "objective": self.objective(makespan, self.ep.energy),
            "return": self.ep.ret,
            "violations": float(self.ledger.total),
            "rejected": float(self.ledger.rejected),
            "steps": float(self.ep.steps),
            "completed": float(s.finished.all()),
            "breakdowns": float(self.ep.breakdowns),
            "repair_time": self.ep.repair_time,
            "noise": self.time_noise,
            "noise_dwell_time": self.ep.dwell_time,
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
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        ops = []
        for rec in self.records:
            path = self.spec_logic.path(rec.robot, rec.pose_from, rec.op)
            x = rec.x
            op = {
                "job": rec.job, "op": rec.op, "op_name": self.sc.operations[rec.op].name,
                "robot": rec.robot, "start": rec.start, "end": rec.end, "duration": rec.end - rec.start,
                "energy": rec.energy_total, "motion_duration": rec.motion_duration,
                "dwell": rec.dwell, "interrupted": rec.interrupted,
            }
            if isinstance(path, CellMotion):
                cell = self.sc.workcells[rec.robot]
                d_arms = path.arm_durations(x)
                t_machine = rec.start + float(np.max(d_arms))
                op["arms"] = [{"arm": a, "model": cell.all_arms[a].robot, "motion_duration": float(d_arms[a]),
                               "energy_motion": float(m.energy(xa)), **_motion_export(m, xa, rec.start, samples)}
                              for a, (m, xa) in enumerate(zip(path.motions, path.per_arm(x)))]
                op["machine"] = {"start": t_machine, "end": t_machine + path.machine_s, "duration": path.machine_s,
                                 "power_w": path.machine_w, "energy": path.machine_w * path.machine_s}
                op["energy_parts"] = dict(rec.energy_parts)
            else:
                op.update(_motion_export(path, x, rec.start, samples))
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
