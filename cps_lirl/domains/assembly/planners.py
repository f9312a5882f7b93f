"""Assembly baselines and references: hierarchical CP-SAT schedulers, a dispatching rule and the
CP-SAT best-known reference over allocation, sequencing and trajectory modes.

Every planner is a :class:`~cps_lirl.agents.policies.Policy`: it plans at ``reset`` and then, at each
decision point of the env, returns a :class:`~cps_lirl.projection.Preference` (scores over the
candidate pairs, the planned trajectory for each assigned operation), which the env projects and
the independent checker grades, so their metrics come from the same simulator as LIRL's. The CP-SAT
model itself (setups, routing, hints) is :mod:`cps_lirl.domains.assembly.schedule`.

* ``energy-opt`` / ``time-opt`` (hierarchical): every operation's trajectory is fixed first to its
  energy-optimal (time-optimal) parameters (:mod:`cps_lirl.domains.assembly.modes`), then a CP-SAT
  model allocates and sequences the operations minimising the makespan.
* ``cpsat-ref``: one CP-SAT model over allocation, sequencing and ``n_modes`` (default 8) trajectory
  modes per operation, minimising the alpha-weighted normalised objective
  ``alpha * C / s_C + (1 - alpha) * E / s_E`` directly (operation energies plus holding energy of
  idle arms); it reports its objective, bound and gap.
* ``dispatch``: non-delay rule, no solver: whenever workcells are idle they take the ready
  operations of the jobs waiting longest (FIFO), each at its energy-optimal trajectory.

Execution. The plan is a sequence per workcell. The env is built with ``allow_idle=True``: at each
decision point a workcell takes the next operation of its sequence if that is ready, and otherwise
stays idle (semi-active execution; never later than the plan when durations are exact). If the env
forces a decision that the plan does not contain (only possible when nothing is running) the
preference falls back to the plan's order and ``planner/deviations`` counts it.

``line0-first`` (:class:`LineFirstPolicy`) is the elevator plant's rule.

Time limit (``time_limit`` seconds, default 60) bounds the planning once the trajectory modes are
known: model building and the solve (``planner/plan_s``); the solver gets what is left. The mode
tables come first (``planner/modes_s``): one trajectory optimisation per motion segment, cached on
disk, so about 40 s for J10R3 on a cold cache and well under a second afterwards; ``planner/wall_s``
is the whole call. ``planner/status`` is ``OPTIMAL`` or
``FEASIBLE`` (stopped at the limit, with ``planner/gap`` > 0). Times are on a grid of ``time_unit``
seconds (default 0.01 s).

``plan_file`` (energy-opt and time-opt only: their model minimises the makespan and has no alpha): the
plan is read from that JSON file when it was made for the same scenario, trajectory modes, planner
settings and seed, else solved and written there (atomically), so an alpha sweep plans each scale
once (``planner/reused`` = 1 in the metrics of a reused plan; its ``planner/*_s`` times are the
original solve's).
"""

from __future__ import annotations

import hashlib
import json
import logging
import time
from pathlib import Path
from typing import Any

import numpy as np

from cps_lirl.agents.policies import Policy
from cps_lirl.domains.assembly.records import OperationRecord
from cps_lirl.domains.assembly.scenario import N_OPS
from cps_lirl.domains.assembly.schedule import SETUPS, Plan, solve_schedule
from cps_lirl.errors import ConfigError
from cps_lirl.io import atomic_write_json
from cps_lirl.domains.assembly.modes import ModeTable, mode_table
from cps_lirl.projection.projector import Preference

log = logging.getLogger(__name__)

class PlanPolicy(Policy):
    """Plans once per (scenario, alpha) at ``reset``, then executes the plan through the projection."""

    env_options = {"allow_idle": True}
    kind = "energy"
    objective = "makespan"

    def __init__(self, time_limit: float = 60.0, setup: str = "auto", exact_max_tasks: int = 100,
                 time_unit: float = 0.01, workers: int = 2, n_modes: int = 8, use_cache: bool = True,
                 plan_file: str | None = None) -> None:
        if plan_file is not None and self.objective != "makespan":
            raise ConfigError("planner", "plan_file", f"is set for a planner whose plan depends on alpha "
                              f"(objective {self.objective!r})", "only the makespan planners (energy-opt, time-opt)")
        if not (time_limit > 0):
            raise ConfigError("planner", "time_limit", f"is {time_limit}", "a positive number of seconds")
        if setup not in SETUPS:
            raise ConfigError("planner", "setup", f"is {setup!r}", SETUPS)
        if self.kind == "grid" and int(n_modes) < 8:
            raise ConfigError("planner", "n_modes", f"is {n_modes}", "an integer >= 8")
        self.time_limit, self.setup, self.exact_max_tasks = float(time_limit), setup, int(exact_max_tasks)
        self.time_unit, self.workers, self.n_modes, self.use_cache = float(time_unit), int(workers), int(n_modes), use_cache
        self.plan_file = None if plan_file is None else Path(plan_file)
        self.plan: Plan | None = None
        self.table: ModeTable | None = None
        self._key: tuple | None = None

    def reset(self, env: Any, seed: int | None = None) -> None:
        super().reset(env, seed)
        key = (env.scenario_name, env.alpha, id(env.spec_logic))
        if self._key != key:
            t0 = time.perf_counter()
            self.table = mode_table(env.spec_logic, self.kind, self.n_modes, self.use_cache)
            self._prepare(env)
            t1 = time.perf_counter()  # the limit starts once the trajectories are known
            self.plan = self._load_plan(env, seed or 0)
            if self.plan is None:
                self.plan = self._solve(env, t1 + self.time_limit, seed or 0)
                self.plan.info["planner/modes_s"] = self.table.build_s
                self.plan.info["planner/plan_s"] = time.perf_counter() - t1
                self.plan.info["planner/wall_s"] = time.perf_counter() - t0
                self._save_plan(env, seed or 0)
            self._key = key
        self._env = env

    def _prepare(self, env: Any) -> None:
        """Other mode tables the solve needs, built before the time limit starts (memoised)."""

    # -- reuse of an alpha-independent plan (``plan_file``) -------------------------------------------
    def _plan_key(self, env: Any, seed: int) -> dict[str, Any]:
        """What the plan depends on: the scenario and its trajectory modes, the planner and its settings
        (not alpha: the makespan planners' model has no alpha)."""
        return {"scenario": env.scenario_name, "jobs": env.J, "workcells": env.R, "planner": type(self).__name__,
                "modes": hashlib.sha256(np.ascontiguousarray(self.table.x).tobytes()).hexdigest(),
                "time_limit": self.time_limit, "setup": self.setup, "exact_max_tasks": self.exact_max_tasks,
                "time_unit": self.time_unit, "workers": self.workers, "n_modes": self.n_modes, "seed": seed}

    def _load_plan(self, env: Any, seed: int) -> Plan | None:
        """The plan in ``plan_file`` when it was made for this key (else None: solve)."""
        if self.plan_file is None or not self.plan_file.is_file():
            return None
        data = json.loads(self.plan_file.read_text())
        if data.get("key") != self._plan_key(env, seed):
            log.info("plan file %s was made for other settings: solving", self.plan_file)
            return None
        p = data["plan"]
        info = {**p["info"], "planner/reused": 1.0}
        return Plan([[(int(t), int(m)) for t, m in seq] for seq in p["sequences"]], np.asarray(p["start"], dtype=float),
                    np.asarray(p["end"], dtype=float), np.asarray(p["cell"], dtype=np.int64),
                    np.asarray(p["mode"], dtype=np.int64), info)

    def _save_plan(self, env: Any, seed: int) -> None:
        if self.plan_file is None:
            return
        p = self.plan
        atomic_write_json(self.plan_file, {"key": self._plan_key(env, seed), "plan": {
            "sequences": p.sequences, "start": p.start.tolist(), "end": p.end.tolist(), "cell": p.cell.tolist(),
            "mode": p.mode.tolist(), "info": {k: v for k, v in p.info.items() if k != "planner/reused"}}})

    def _solve(self, env: Any, deadline: float, seed: int) -> Plan:
        return solve_schedule(env, self.table, self.objective, self.time_limit, self.setup, self.exact_max_tasks,
                              self.time_unit, self.workers, seed, deadline)

    def _next(self, state: Any) -> list[int]:
        """Per workcell the next planned task not yet started (-1: none)."""
        out = []
        for seq in self.plan.sequences:
            nxt = next((t for t, _ in seq if not state.started[t]), -1)
            out.append(nxt)
        return out

    def act(self, env: Any, obs: Any, agent: Any = None) -> Preference:
        state = env.decision_state()
        cands = env.spec_logic.candidates(state)
        nxt = self._next(state)
        plan, table = self.plan, self.table
        want = np.array([nxt[r] == t for t, r in zip(cands.tasks, cands.resources)], dtype=bool)
        # wanted pairs score 2; the others (chosen only when the env forces a non-delay decision,
        # i.e. nothing is running) in (-1, 0), earlier planned starts and planned cells first
        order = plan.start[cands.tasks] / max(float(plan.end.max()), 1e-9)
        other = -0.75 - 0.2 * order + 0.2 * (plan.cell[cands.tasks] == cands.resources)
        scores = np.where(want, 2.0, other)

        def continuous(blocks: list[Any]) -> list[np.ndarray]:
            out = []
            for b in blocks:
                r, pose, op = b.label
                t = nxt[r]
                mode = int(plan.mode[t]) if t >= 0 and t % env.K == op else 0
                out.append(table.x[r, pose, op, mode].copy())
            return out

        return Preference(scores=scores, continuous=continuous)

    def episode_info(self) -> dict[str, Any]:
        """Planner metrics for the evaluation (merged into the episode's metrics)."""
        info = dict(self.plan.info) if self.plan is not None else {}
        info["planner/deviations"] = float(plan_deviations(self.plan, self._env.records, self._env.K))
        return info


def plan_deviations(plan: Plan, records: list[OperationRecord], ops_per_job: int = N_OPS) -> int:
    """Executed operations whose workcell or position in the workcell's sequence differs from the plan."""
    pos = {t: (r, i) for r, seq in enumerate(plan.sequences) for i, (t, _) in enumerate(seq)}
    count, seen = 0, [0] * len(plan.sequences)
    for rec in sorted(records, key=lambda q: (q.start, q.robot)):
        t, r = rec.job * ops_per_job + rec.op, rec.robot
        if pos.get(t) != (r, seen[r]):
            count += 1
        seen[r] += 1
    return count


class EnergyOptPolicy(PlanPolicy):
    """Hierarchical: energy-optimal trajectories fixed, then CP-SAT minimises the makespan."""

    kind = "energy"


class TimeOptPolicy(PlanPolicy):
    """Hierarchical: time-optimal (fastest) trajectories fixed, then CP-SAT minimises the makespan."""

    kind = "time"


class CPSatRefPolicy(PlanPolicy):
    """CP-SAT over allocation, sequencing and ``n_modes`` trajectory modes; the weighted objective.

    Warm-started: the first ``warm_fraction`` of the time limit solves the two hierarchical models
    (time-optimal and energy-optimal trajectories, makespan), whose schedules are hints of the
    joint model, which gets the rest of the time. Its mode set contains both hierarchical
    trajectories, so its model objective is never worse than their schedules' in the same model.
    """

    kind = "grid"
    objective = "weighted"

    def __init__(self, *args: Any, warm_fraction: float = 0.5, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        if not (0.0 <= warm_fraction < 1.0):
            raise ConfigError("planner", "warm_fraction", f"is {warm_fraction}", "a number in [0, 1)")
        self.warm_fraction = float(warm_fraction)

    def _prepare(self, env: Any) -> None:
        if self.warm_fraction > 0:
            for kind in ("time", "energy"):
                mode_table(env.spec_logic, kind, self.n_modes, self.use_cache)

    def _solve(self, env: Any, deadline: float, seed: int) -> Plan:
        warm: list[tuple[Plan, int]] = []
        infos: dict[str, Any] = {}
        if self.warm_fraction > 0:
            each = self.warm_fraction * self.time_limit / 2
            for kind, mode in (("time", 0), ("energy", self.n_modes - 3)):
                tab = mode_table(env.spec_logic, kind, self.n_modes, self.use_cache)
                p = solve_schedule(env, tab, "makespan", each, self.setup, self.exact_max_tasks, self.time_unit,
                                   self.workers, seed, time.perf_counter() + each + 1.0 + env.J * env.K / 500)
                warm.append((p, mode))
                infos[f"planner/warm_{kind}_status"] = p.info["planner/status"]
        plan = solve_schedule(env, self.table, self.objective, self.time_limit, self.setup, self.exact_max_tasks,
                              self.time_unit, self.workers, seed, deadline, warm_starts=warm)
        plan.info.update(infos)
        return plan


class DispatchPolicy(Policy):
    """Non-delay FIFO dispatching: idle workcells take the ready operations of the longest-waiting
    jobs (ties: lower job index), each at its energy-optimal trajectory."""

    def __init__(self, use_cache: bool = True, time_limit: float | None = None) -> None:
        self.use_cache = use_cache
        self.table: ModeTable | None = None
        self._spec: Any = None

    def reset(self, env: Any, seed: int | None = None) -> None:
        super().reset(env, seed)
        if self._spec is not env.spec_logic:
            self.table = mode_table(env.spec_logic, "energy", use_cache=self.use_cache)
            self._spec = env.spec_logic

    def act(self, env: Any, obs: Any, agent: Any = None) -> Preference:
        state = env.decision_state()
        cands = env.spec_logic.candidates(state)
        job = cands.tasks // env.K
        wait = state.now - state.job_ready[job]
        ts = max(env.spec_logic.t_scale, 1e-9)
        fast = np.nan_to_num(env.spec_logic.t_min[cands.resources, state.pose[cands.resources], cands.tasks % env.K]) / ts
        scores = 1.0 + wait / ts - 1e-3 * job / max(env.J, 1) - 1e-4 * fast
        table = self.table

        def continuous(blocks: list[Any]) -> list[np.ndarray]:
            return [table.x[b.label[0], b.label[1], b.label[2], 0].copy() for b in blocks]

        return Preference(scores=scores, continuous=continuous)

    def episode_info(self) -> dict[str, Any]:
        return {"planner/modes_s": float(self.table.build_s) if self.table is not None else 0.0}


SPEEDS = ("nominal", "energy", "time")


class LineFirstPolicy(Policy):
    """The elevator plant's rule-based dispatcher: fill line 0 first.

    Non-delay, no solver. Whenever lines (workcells) are idle: a line that holds a workpiece continues
    it (its next operation); a free line takes the lowest-numbered waiting workpiece, and when
    several lines are free at once the lowest-numbered workpiece goes to the lowest-numbered line
    (so line 0 is never left idle while work waits, line 1 gets work only when line 0 is busy or
    taken). Trajectories at a fixed program speed, not optimised (``speed``):

    * ``"nominal"`` (default): every arm segment at the middle of its feasible duration range,
      ``T = T_min + 0.5 (T_max - T_min)`` (the same ``mu`` the robustness experiment uses), with the
      default (symmetric) time-scaling shape: a taught program at a moderate speed override;
    * ``"energy"`` / ``"time"``: every segment at its energy-optimal / time-optimal parameters.

    The preferred point goes through the projection like every other method's (it is feasible
    already for the default shape; the QP returns it unchanged).
    """

    def __init__(self, speed: str = "nominal", use_cache: bool = True, time_limit: float | None = None) -> None:
        if speed not in SPEEDS:
            raise ConfigError("policy line0-first", "speed", f"is {speed!r}", SPEEDS)
        self.speed, self.use_cache = speed, use_cache
        self.table: ModeTable | None = None
        self._spec: Any = None

    def reset(self, env: Any, seed: int | None = None) -> None:
        super().reset(env, seed)
        if self.speed != "nominal" and self._spec is not env.spec_logic:
            self.table = mode_table(env.spec_logic, self.speed, use_cache=self.use_cache)
        self._spec = env.spec_logic

    def act(self, env: Any, obs: Any, agent: Any = None) -> Preference:
        state = env.decision_state()
        spec = env.spec_logic
        cands = spec.candidates(state)
        K, R, J = spec.K, env.R, max(env.J, 1)
        job = cands.tasks // K
        r = cands.resources
        started = state.job_next[job] > 0  # a workpiece in progress (bound to its line) first
        # a lone workpiece goes to the lowest free line (-0.1 r / R); for several, the sum of
        # -job * (R - r) is largest when low jobs go to low lines (rearrangement inequality)
        scores = 2.0 + 1.0 * started - 0.1 * r / R - 0.1 * job * (R - r) / (J * R + 1.0)

        def continuous(blocks: list[Any]) -> list[np.ndarray]:
            out = []
            for b in blocks:
                rr, pose, op = b.label
                if self.table is not None:
                    out.append(self.table.x[rr, pose, op, 0].copy())
                    continue
                path = spec.path(rr, pose, op)
                out.append(np.concatenate([np.r_[seg.T_min + 0.5 * (seg.T_max - seg.T_min), seg.scaling.default_shape()]
                                           for seg in path.segments]))
            return out

        return Preference(scores=scores, continuous=continuous)

    def episode_info(self) -> dict[str, Any]:
        return {"planner/modes_s": float(self.table.build_s) if self.table is not None else 0.0}


__all__ = ["CPSatRefPolicy", "DispatchPolicy", "LineFirstPolicy", "EnergyOptPolicy", "PlanPolicy", "TimeOptPolicy"]
