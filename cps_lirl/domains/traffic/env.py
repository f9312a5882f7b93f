"""Traffic-signal control on a real SUMO network through libsumo (PettingZoo ``ParallelEnv``).

Description:
    One agent per traffic light of the network.  At a decision point an intersection chooses its
    next green phase and that phase's green time; the environment shows the yellow (and all-red)
    transition, then the green, and asks again when the green ends.  Decisions fall on a grid of
    ``decision_s`` seconds (default 5): a step runs SUMO second by second to the next grid time at
    which some intersection's green ends (agents not at a decision point this step have their action
    ignored; ``info[agent]["decision"]`` says which ones decided).
    Phases, controlled links and the foe relation are read from the network file
    (:mod:`cps_lirl.domains.traffic.network`); the rules are :mod:`cps_lirl.domains.traffic.spec`.

Hybrid action (lirl mode, per agent):
    latent ``z in [-1, 1]^7``: 6 weights over each candidate phase's features
    (:data:`cps_lirl.domains.traffic.spec.FEATURES`) choose the phase (constrained argmax: conflicting
    phases, an over-long keep and phases that would starve a movement past ``max_red`` are masked),
    ``z[6]`` is decoded into ``[min_green, max_green]``, projected onto the phase's green-time
    interval ``[lb, ub]`` (grid-compatible, ``ub`` bounded by max green and the max-red schedule) and
    executed as the nearest grid-compatible value.  A :class:`~cps_lirl.projection.Preference` is projected the same
    way (baselines).

Raw mode (``projection="raw"``):
    ``a in [-1, 1]^3``: ``a[0]`` picks any candidate phase (conflicting ones included), ``a[1]`` the
    green time over ``[1, 2 max_green]``, ``a[2]`` the yellow time over ``[0, 2 yellow]``; executed as
    asked (no all-red; the green stretched to the next grid time), violations counted. A
    :class:`~cps_lirl.logic.spec.HybridAction` (a phase and its green time, e.g. from the parameterised
    view) is switched with the rules' yellow and all-red instead, and executed unprojected the same way.

Program modes (``signals="fixed-time"`` or ``"actuated"``):
    SUMO runs the network's own program or the actuated program of the ``.actuated.add.xml`` file (whose
    programs the rules are then derived from: :func:`~cps_lirl.domains.traffic.network.with_programs`); actions
    are ignored; a step is ``decision_s`` seconds. ``fixed-time`` always runs the net's program as static: a
    program of another type (``actuated``, ...) runs as a static copy with its phase durations (one log line).
    ``actuated`` without an ``.actuated.add.xml`` (and no ``additional``) builds actuated programs from the net's
    phases (:func:`~cps_lirl.domains.traffic.sumocfg.actuated_programs_xml`) in the env's temp folder; the export
    keeps a copy.

Observation (``Dict`` per agent, padded to the largest intersection; ``observation=NAME``,
:mod:`~cps_lirl.domains.traffic.observe`): ``default``: ``queue`` (L,) halting vehicles / lane capacity and
    ``density`` (L,) vehicles / capacity on the approach lanes; ``phase`` (K,) one-hot of the current candidate
    phase; ``elapsed`` (1,) green time of the current phase / max_green; ``red_age`` (N,) time each link has waited
    / max_red. ``pressure`` adds per-link from-lane minus to-lane density, ``wait`` per-lane waiting time.

Reward (per agent; ``reward=NAME``, :mod:`~cps_lirl.domains.traffic.reward`): ``queue`` (default)
    ``-(halting vehicles on its approach lanes at the step end) * step seconds / 1000``; ``delay``, ``pressure``,
    ``wait``, ``speed`` as that module's docstring writes them.

Start (:mod:`~cps_lirl.domains.traffic.start`): SUMO starts at ``begin + u``, ``u`` drawn from ``{0..start_window}``
    by the reset's seed, runs ``warmup`` s with its programs, then the episode starts at ``begin_s = begin + u +
    warmup`` (``info[agent]["begin_s"]`` at reset); the warm-up's arrivals and teleports are left out of the metrics.

Episode end:
    truncated for every agent when the simulation reaches ``begin_s + horizon`` seconds (the env's clock,
    ``info["time"]`` and the exported ``time`` columns count from ``begin_s``, ``begin`` without a window or warm-up).

Metrics (RESCO conventions, ``info[agent]["episode_metrics"]`` at the end): ``delay`` (mean
tripinfo timeLoss + departDelay of arrived vehicles), ``trip_time``, ``waiting_time``, ``queue``
(halting vehicles per intersection, sampled every 10 s), ``throughput`` (arrived veh/h),
``violations`` (counted by the :class:`~cps_lirl.domains.traffic.spec.SignalMonitor` from the states
SUMO shows every second) and one ``violations/<rule>`` per rule; ``teleports`` and ``teleports/<reason>``
(``jam``, ``yield``, ``wrong_lane``: SUMO's own counts, ``simulation.getParameter("", "stats.teleports.*")``,
which equal the sum of ``simulation.getStartingTeleportNumber`` over the run); ``begin_s``, ``horizon_s``;
``co2_kg`` (the arrived vehicles' CO2, ``emissions=True``); ``per_light``: per traffic light its delay, queue,
throughput, green share per state and violations (:class:`~cps_lirl.domains.traffic.monitor.LightMetrics`, from
SUMO's lane data of its approach lanes, exported as ``lanedata.xml``).

Arguments:
    net, routes: ``.net.xml`` and ``.rou.xml`` paths (any network with traffic lights); ``routes`` may be
    several files (a comma list or a sequence), or None for an env that only reads its rules (reset refuses).
    additional: actuated programs (``signals="actuated"``; default ``<net stem>.actuated.add.xml``).
    additional_files: SUMO additional files loaded in every mode (comma list; vehicle types, detectors, ...).
    horizon: episode length in simulated seconds (None: 3600).  begin: SUMO's begin time [s].
    sumo_args: further SUMO options (a shell-quoted string); SUMO's own rejection is a one-line error at reset.
    tripinfo, emissions: keep SUMO's ``tripinfo.xml`` / ``emissions.xml`` in the export.
    phases: the candidate phases, ``"all"`` (program greens, splits, compositions) or ``"program"``.
    reward, observation: by name (above).  start_window, warmup: seconds (above; default 0).
    projection: ``"lirl"`` or ``"raw"``.  signals: ``"agent"``, ``"fixed-time"``, ``"actuated"``.
    min_green, max_green, max_red, yellow, allred: rules (seconds; yellow/allred None: the network's).
    decision_s: decision period (s).  qp_backend: ``"osqp"`` or ``"piqp"``.

libsumo runs one simulation per process: a second live ``TrafficEnv`` in the same process raises;
use subprocess environments to run several.
"""

from __future__ import annotations

import logging
import os
import shutil
import tempfile
import time
import weakref
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from cps_lirl.domains.base import ParamSlots, ProjectedEnv, check_projection_mode
from cps_lirl.domains.traffic.lanes import LaneData, LaneLayout
from cps_lirl.domains.traffic.monitor import LightMetrics
from cps_lirl.domains.traffic.network import SumoInputError, check_routes, read_network, with_programs
from cps_lirl.domains.traffic.observe import Observer, obs_context
from cps_lirl.domains.traffic.reward import reward as reward_named
from cps_lirl.domains.traffic.signal import TrafficSignal
from cps_lirl.domains.traffic.record import write_record
from cps_lirl.domains.traffic.start import check_demand, draw_offset, first_trips_co2, takeover, warm_up
from cps_lirl.domains.traffic.spec import MONITORED, PhaseTable, SignalMonitor, SignalRules, SignalState, TrafficSpec
from cps_lirl.domains.traffic.sumocfg import (
    ACTUATED_ID, NEED_PATHS, TELEPORTS, apply_sumocfg, captured_stderr, file_list, read_tripinfo, seconds,
    signal_programs, start_error, sumo_arg_tokens, sumo_command,
)
from cps_lirl.errors import ConfigError, UserError
from cps_lirl.logic.spec import HybridAction
from cps_lirl.paths import scenarios_dir

SIGNALS = ("agent", "fixed-time", "actuated")
QUEUE_SAMPLE_S = 10

log = logging.getLogger(__name__)
_LIVE: weakref.ReferenceType | None = None  # the env that owns this process's libsumo simulation


class SumoRunError(UserError):
    """SUMO failed during a run; results written so far are kept."""


def _libsumo():
    try:
        import libsumo  # lazy: optional extra [sumo]
    except ImportError as e:  # optional simulator
        raise UserError("traffic scenarios need libsumo (pip install 'cps-lirl[sumo]')") from e
    return libsumo


def _net_edges(path: Path) -> set[str]:
    root = ET.parse(path).getroot()
    return {e.get("id") for e in root.iter("edge") if e.get("function") != "internal"}


class TrafficEnv(ProjectedEnv, ParallelEnv):
    __doc__ = __doc__
    metadata = {"render_modes": [], "name": "cps_lirl_traffic_v0"}

    def __init__(self, net: str | Path | None = None, routes: str | Path | list | tuple | None = None,
                 additional: str | Path | None = None, additional_files: str | list | tuple | None = None,
                 horizon: float | None = None, begin: float | None = 0.0, projection: str = "lirl",
                 signals: str = "agent", min_green: float = 5.0, max_green: float = 60.0, max_red: float = 120.0,
                 yellow: float | None = None, allred: float | None = None, qp_backend: str = "osqp",
                 decision_s: int = 5, sumo_args: str | None = None, tripinfo: bool = False, emissions: bool = False,
                 phases: str = "all", reward: str = "queue", observation: str = "default",
                 start_window: float = 0, warmup: float = 0, prior: str = "none",
                 scenario_name: str = "traffic") -> None:
        check_projection_mode(projection)
        if signals not in SIGNALS:
            raise ConfigError("env", "signals", f"is {signals!r}", SIGNALS)
        if net is None:
            raise ConfigError("env", "net", "is missing", NEED_PATHS)
        horizon, begin = seconds("horizon", 3600 if horizon is None else horizon, 1), seconds("begin", begin or 0, 0)
        self.net_path = Path(net).resolve()
        self.routes_paths = [Path(r).resolve() for r in file_list(routes)]
        self.routes_path = self.routes_paths[0] if self.routes_paths else None
        self.additional_files = [Path(a).resolve() for a in file_list(additional_files)]
        for a in self.additional_files:
            if not a.is_file():
                raise SumoInputError(f"additional file {a} not found")
        self._sumo_tokens = sumo_arg_tokens(sumo_args)
        self.sumo_args = sumo_args
        self.rules = SignalRules(float(min_green), float(max_green), float(max_red),
                                 None if yellow is None else float(yellow), None if allred is None else float(allred),
                                 decision_s)
        self.rules.validate("env")
        self.network = read_network(self.net_path)
        edges = _net_edges(self.net_path)
        for r in self.routes_paths:
            check_routes(r, edges)
        self.horizon, self.begin = horizon, begin
        self.start_window, self.warmup = seconds("start_window", start_window, 0), seconds("warmup", warmup, 0)
        if self.routes_paths:
            check_demand(self.routes_paths, begin, self.start_window, self.warmup, horizon)
        self.episode_begin = begin  # SUMO's time at the env's clock 0 (begin + the drawn offset + warmup)
        self.start_offset = 0
        self.signals = signals
        self.tripinfo, self.emissions, self.phases = bool(tripinfo), bool(emissions), phases
        self.decision_s = int(decision_s)
        self.scenario_name = scenario_name
        self._tmp = tempfile.mkdtemp(prefix="cps_lirl_sumo_")
        progs = signal_programs(signals, self.net_path, additional, self.rules.min_green, self.rules.max_green,
                                Path(self._tmp), self.rules.max_red)
        self.additional, self.generated, self._programs = progs.additional, progs.generated, progs.programs
        if progs.note:
            log.info(progs.note)
        if signals == "actuated":  # the rules are derived from the programs SUMO runs
            self.network = with_programs(self.network, self.additional, ACTUATED_ID)
        self.tables = [PhaseTable(it, self.rules, phases=phases) for it in self.network.intersections]
        self._init_projection(TrafficSpec(self.rules, prior), projection, qp_backend)
        self.monitor = SignalMonitor(self.tables, self.rules)
        self.light_metrics = LightMetrics(self.network.intersections, self._tmp, self.begin, self.horizon)
        self._lane_data_begin = self.begin
        self.possible_agents = list(self.network.tls_ids)
        self.agents: list[str] = []
        self._idx = {a: i for i, a in enumerate(self.possible_agents)}
        # padded sizes and lane bookkeeping (cps_lirl.domains.traffic.lanes)
        self.layout = lay = LaneLayout.of(self.network)
        self.lanes, self.L = lay.lanes, lay.L
        self.K = max(t.k for t in self.tables)
        self.N = max(t.n for t in self.tables)
        self.traffic_signals = [TrafficSignal(tid, tab, app, inc, out) for tid, tab, app, inc, out in
                                zip(self.possible_agents, self.tables, lay.app_ix, lay.in_ix, lay.out_ix)]
        self.reward_fn = reward_named(reward)
        self.observer = Observer(observation, obs_context(lay, self.tables, self.traffic_signals, self.rules,
                                                          signals == "agent"), self.possible_agents)
        self.reward_name, self.observation_name = reward, observation
        self._needs = set(self.reward_fn.needs) | set(self.observer.needs)  # the optional lane readings
        obs = self.observer.space
        dim = self.spec_logic.latent_dim if projection == "lirl" else 3
        act = spaces.Box(-1.0, 1.0, (dim,), np.float32)
        self._obs_spaces = {a: obs for a in self.possible_agents}
        self._act_spaces = {a: act for a in self.possible_agents}
        self._running = False
        self.np_random = np.random.default_rng()
        self.signal_log: list[tuple[int, list[str]]] = []
        self.warmup_log: list[list[str]] = []  # the states shown in each warm-up second (start.warm_up)
        self._series: list[tuple[int, int, float, float, float, float]] = []
        self.last_metrics: dict[str, float] = {}
        self.now = 0

    # -- PettingZoo ---------------------------------------------------------------------------------
    def observation_space(self, agent: str) -> spaces.Space:
        return self._obs_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space:
        return self._act_spaces[agent]

    # -- simulator boundary (every libsumo call is in these methods) ---------------------------------
    def _start(self, seed: int, sumo_begin: int) -> None:
        global _LIVE
        if not self.routes_paths:
            raise ConfigError("env", "routes", "is missing", NEED_PATHS)
        owner = _LIVE() if _LIVE is not None else None
        if owner is not None and owner is not self and owner._running:
            raise RuntimeError("libsumo runs one simulation per process and another TrafficEnv is live; "
                               "close it first or run environments in subprocesses")
        ls = _libsumo()
        self._ls = ls
        self._tripinfo = os.path.join(self._tmp, "tripinfo.xml")
        self._emission_file = os.path.join(self._tmp, "emissions.xml")
        adds = [*self.additional_files, *{p: None for p in (self.additional, self.generated) if p is not None},
                self.light_metrics.additional]
        self.sumo_seed = int(seed)
        args = sumo_command(self.net_path, self.routes_paths, sumo_begin, int(seed), self._tripinfo,
                            self._emission_file if self.emissions else None, adds, self._sumo_tokens)
        with captured_stderr() as err:
            try:
                ls.start(args)
                failed = None
            except Exception as e:
                failed = str(e)
        if failed is not None:
            what = f"--sumo-args {self.sumo_args!r}" if self.sumo_args else \
                f"{self.net_path.name} / {', '.join(r.name for r in self.routes_paths)}"
            raise SumoRunError(f"SUMO rejected {what}: {start_error(err[0], failed)}")
        if err[0].strip():
            log.warning("SUMO at start: %s", " ".join(err[0].split()))
        _LIVE = weakref.ref(self)
        self._running = True
        # plain getters at step ends (lane subscriptions would be evaluated at every simulationStep
        # call); the extension functions directly, without the wrapper's Python frame
        lib = getattr(ls, "_libsumo", None)
        self._get_halt = getattr(lib, "lane_getLastStepHaltingNumber", ls.lane.getLastStepHaltingNumber)
        self._get_count = getattr(lib, "lane_getLastStepVehicleNumber", ls.lane.getLastStepVehicleNumber)
        self._get_state = getattr(lib, "trafficlight_getRedYellowGreenState", ls.trafficlight.getRedYellowGreenState)
        self._get_next_switch = getattr(lib, "trafficlight_getNextSwitch", ls.trafficlight.getNextSwitch)
        self._get_wait = getattr(lib, "lane_getWaitingTime", ls.lane.getWaitingTime)
        self._get_vehicles = getattr(lib, "vehicle_getIDCount", ls.vehicle.getIDCount)
        self._get_speed = getattr(lib, "lane_getLastStepMeanSpeed", ls.lane.getLastStepMeanSpeed)
        self._max_speed = np.array([ls.lane.getMaxSpeed(ln) for ln in self.lanes]) if "speed" in self._needs else None
        if self.signals == "actuated":
            for tid in self.possible_agents:
                ls.trafficlight.setProgram(tid, ACTUATED_ID)
        for tid, pid in self._programs.items():  # fixed-time: the net's program (or its static copy)
            if ls.trafficlight.getProgram(tid) != pid:
                ls.trafficlight.setProgram(tid, pid)

    def _stop(self) -> None:
        global _LIVE
        if self._running:
            try:
                self._ls.close()
            except Exception:
                pass
            self._running = False
            if _LIVE is not None and _LIVE() is self:
                _LIVE = None

    def _lane_data(self) -> LaneData:
        n = len(self.lanes)
        halt = np.fromiter(map(self._get_halt, self.lanes), float, n)
        cnt = np.fromiter(map(self._get_count, self.lanes), float, n)
        if not self._needs:
            return LaneData(halt, cnt)
        wait = np.fromiter(map(self._get_wait, self.lanes), float, n) if "wait" in self._needs else None
        speed = np.fromiter(map(self._get_speed, self.lanes), float, n) if "speed" in self._needs else None
        return LaneData(halt, cnt, wait, speed, self._max_speed)

    def _advance(self, until: int) -> None:
        """Run SUMO up to ``until`` (exclusive), applying the signal schedule; record per second the state shown.

        SUMO steps several seconds at once (``simulationStep(t_end)``) over a run of seconds in which no shown
        state can change: up to the next time this env sets a state, the next queue sample, and the earliest next
        switch SUMO reports for any traffic light (``getNextSwitch``).  A state this env sets at ``t`` is shown
        from ``t`` (read before the step).  A program's switch due at ``t`` is applied at the start of SUMO's step
        from ``t``, after a read at ``t``: program modes step one second, read what ran during ``[t, t+1)``, then
        run on to the next switch (actuated programs, which may switch early, second by second).  The env's clock
        counts from ``begin``; SUMO's is ``begin`` ahead."""
        tl, ids = self._ls.trafficlight, self.possible_agents
        get_state, next_switch = self._get_state, self._get_next_switch
        agent = self.signals == "agent"
        per_second = self.signals == "actuated"
        t = self.now
        try:
            while self.now < until:
                t = self.now
                if t % QUEUE_SAMPLE_S == 0:
                    self._sample(t)
                end = t + 1
                if agent:
                    if t >= self._next_set:
                        nxt = np.inf
                        for sig in self.traffic_signals:
                            for st in sig.pop_due(t):
                                tl.setRedYellowGreenState(sig.tls_id, st)
                            nxt = min(nxt, sig.next_change())
                        self._next_set = nxt
                    states = list(map(get_state, ids))
                    end = max(end, int(min(until, self._next_set, (t // QUEUE_SAMPLE_S + 1) * QUEUE_SAMPLE_S)))
                    self._record(t, states, end)  # shown from t: kept should SUMO fail in the step
                    self._step(t, end)
                else:
                    self._step(t, t + 1)  # second t, with any switch due at t
                    states = list(map(get_state, ids))
                    if not per_second:  # the states hold up to the next switch (>= t + 1)
                        switch = min(map(next_switch, ids)) - self.episode_begin
                        end = max(end, int(min(until, (t // QUEUE_SAMPLE_S + 1) * QUEUE_SAMPLE_S,
                                               np.floor(switch + 1e-6))))
                        self._step(t + 1, end)
                    self._record(t, states, end)
                self.now = end
        except Exception as e:
            if isinstance(e, UserError):
                raise
            self._stop()
            raise SumoRunError(f"SUMO failed at t={t} s on {self.net_path.name}: {e}") from None

    def _step(self, t: int, end: int) -> None:  # SUMO's steps from t to end (none when end <= t), timed
        if end > t:
            w = time.perf_counter()
            self._ls.simulationStep() if end == t + 1 else self._ls.simulationStep(float(end + self.episode_begin))
            self.sim_wall_s += time.perf_counter() - w

    def _record(self, t: int, states: list[str], end: int) -> None:  # the states shown over [t, end)
        self.monitor.observe_run(t, states, end - t)
        self.signal_log.extend((u, states) for u in range(t, end))

    def _sample(self, t: int) -> None:
        """The ``QUEUE_SAMPLE_S`` sample at ``t`` (before the step from ``t``): the ``queue`` metric's halting
        vehicles per intersection and a ``timeseries.csv`` row (read-only getters: the simulation is unchanged)."""
        app = self.layout.app_lanes
        per_lane = np.fromiter(map(self._get_halt, app), float, len(app))
        self.light_metrics.sample(per_lane)  # per light (metrics["per_light"])
        halt = float(per_lane.sum())
        cnt = float(sum(map(self._get_count, app)))
        wait = float(sum(map(self._get_wait, app)))
        n = len(self.traffic_signals)
        self._queue_samples.append(halt / n)
        self._series.append((t, int(self._get_vehicles()), cnt, halt, halt / n,
                             wait / cnt if cnt > 0 else 0.0))

    # -- state ------------------------------------------------------------------------------------------
    def decision_state(self, agent: str | None = None) -> SignalState:
        """The :class:`SignalState` of ``agent`` (default: the first agent) now."""
        i = self._idx[agent if agent is not None else self.possible_agents[0]]
        return self.traffic_signals[i].state(self.now, self._lanes.halt, self._lanes.count)

    def at_decision(self, agent: str) -> bool:
        return self.signals == "agent" and self.traffic_signals[self._idx[agent]].due(self.now)

    # -- the parameterised view (baselines; cps_lirl.domains.base.ParameterisedParallelEnv) ----------------
    def param_shape(self) -> tuple[int, int]:
        """Per signal: slot ``p`` is its phase ``p`` (padded to the largest program), with one parameter, the
        green time over ``[min_green, max_green]``."""
        return self.K, 1

    def param_slots(self, agent: str) -> ParamSlots:
        """The phases the rules allow this signal now (the spec's discrete feasibility) and the green box."""
        s = self.decision_state(agent)
        cands = self.spec_logic.candidates(s)
        mask = np.zeros(self.K, dtype=bool)
        mask[: s.table.k] = self.spec_logic.feasible_mask(s, cands)
        return ParamSlots(mask, np.full((self.K, 1), self.rules.min_green), np.full((self.K, 1), self.rules.max_green))

    def param_action(self, agent: str, k: int, x: np.ndarray) -> HybridAction:
        """Phase ``k`` for ``x[0]`` seconds of green, switched with the rules' yellow and all-red (as the plant's
        controller would), executed unprojected: a phase the rules forbid now is shown and counted."""
        return HybridAction(np.array([[int(k), 0]]), [np.asarray(x, dtype=np.float64).reshape(-1)[:1]])

    def _all_obs(self) -> dict[str, dict[str, np.ndarray]]:
        return self.observer(self._lanes, self.now, self.signal_log[-1][1] if self.signal_log else None)

    # -- episode ------------------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        self._stop()
        sumo_seed = int(self.np_random.integers(0, 2**31 - 1))
        self.start_offset = draw_offset(self.np_random, self.start_window)  # the same seed, the same offset
        sumo_begin = self.begin + self.start_offset
        self.episode_begin = sumo_begin + self.warmup
        if self.episode_begin != self._lane_data_begin:  # per-light laneData over this episode's period
            self.light_metrics = LightMetrics(self.network.intersections, self._tmp, self.episode_begin, self.horizon)
            self._lane_data_begin = self.episode_begin
        self._start(sumo_seed, sumo_begin)
        self._warm_up()
        self.agents = list(self.possible_agents)
        self.now = 0
        self.sim_wall_s = 0.0  # wall seconds inside SUMO's simulationStep this episode (benchmarks)
        for sig in self.traffic_signals:
            sig.reset()
        self._next_set = 0
        self._queue_samples: list[float] = []
        self.light_metrics.reset()
        self._series: list[tuple[int, int, float, float, float, float]] = []  #: timeseries.csv rows
        self._return = 0.0
        self._decisions = 0
        self.signal_log = []
        self.monitor.reset(0.0)
        self._viol_seen = 0
        self.last_metrics = {}
        self.last_projection = None
        if self.signals == "agent":
            for i, tid in enumerate(self.possible_agents):
                self._ls.trafficlight.setRedYellowGreenState(tid, "r" * self.tables[i].n)
                if self.warmup:  # the program's state cleared through yellow and all-red, then the first decision
                    sig, tab = self.traffic_signals[i], self.tables[i]
                    sig.schedule, end = takeover(self._warm_states[i], tab.yellow_s, tab.allred_s)
                    sig.green_end = int(self.rules.up(end))
        self._lanes = self._lane_data()  # before SUMO's first step (no vehicle yet) or after the warm-up
        obs = self._all_obs()
        infos = {a: {"decision": self.at_decision(a), "begin_s": self.episode_begin} for a in self.agents}
        return obs, infos

    def _warm_up(self) -> None:
        """SUMO runs ``warmup`` seconds with the programs it started with, second by second, counting the vehicles
        that arrive (the first ones of tripinfo.xml) and the teleports, which the episode's metrics leave out, and
        recording the states shown (``warmup_log``, the record's seconds before ``begin_s``)."""
        self._warm_arrived, self.warmup_log = 0, []
        self._warm_teleports: dict[str, float] = {}
        if not self.warmup:
            return
        try:
            self._warm_arrived, self.warmup_log = warm_up(self._ls, self._get_state, self.possible_agents, self.warmup)
            self._warm_teleports = self._teleports()
            self._warm_states = list(self.warmup_log[-1])  # what each light shows at the take-over
        except Exception as e:
            self._stop()
            raise SumoRunError(f"SUMO failed in the warm-up on {self.net_path.name}: {e}") from None

    def _decide(self, i: int, agent: str, action: Any) -> dict[str, Any]:
        tab = self.tables[i]
        s = self.decision_state(agent)
        info: dict[str, Any] = {"decision": True}
        if self.projects(action):
            res = self.project(s, action)  # last_projection: the last signal's decision
            if res.status == "ok":
                p, x, blocks = int(res.action.pairs[0, 0]), float(res.action.x[0][0]), res.action.blocks
            else:  # the spec's mask always keeps a phase (TrafficSpec.fallback); should the projection still
                # choose none, the fallback runs at its shortest green (the checkers count what it breaks)
                p = self.spec_logic.fallback(s)
                x, blocks = float(self.spec_logic.limits(s)[1][p]), []
            d = self.spec_logic.snap(s, p, x)
            yellow = None
            info["executed_latent"] = res.executed_latent
            act = HybridAction(np.array([[p, 0]]), [np.array([float(d)])], blocks)
        elif isinstance(action, HybridAction):  # a phase and its green, with the rules' yellow and all-red
            p = min(max(int(action.pairs[0, 0]), 0), tab.k - 1)
            g = float(np.nan_to_num(np.asarray(action.x[0], np.float64).reshape(-1)[0], nan=self.rules.min_green))
            y = tab.switch_time(s.current, p)
            d = max(int(self.rules.up(max(1.0, g) + y)) - y, 1)  # the next decision on the grid
            yellow = None
            act = HybridAction(np.array([[p, 0]]), [np.array([float(d)])])
        else:
            a = np.clip(np.nan_to_num(np.asarray(action, np.float64).reshape(-1), nan=0.0), -1, 1)
            p = min(int((a[0] + 1) / 2 * tab.k), tab.k - 1)
            d = max(1, int(round(1 + (a[1] + 1) / 2 * (2 * self.rules.max_green - 1))))
            yellow = int(round((a[2] + 1) / 2 * 2 * tab.yellow_s))
            y = yellow if (s.current >= 0 and p != s.current and tab.leaves[s.current, p]) else 0
            d = int(self.rules.up(d + y)) - y  # stretched so that the next decision is on the grid
            act = HybridAction(np.array([[p, 0]]), [np.array([float(d)])])
        info["decision_violations"] = self.checker.violations(s, act)
        info["phase"] = tab.phases[p]
        info["green_s"] = d
        self._apply(i, p, d, yellow)
        self._decisions += 1
        return info

    def _apply(self, i: int, p: int, d: int, yellow: int | None) -> None:
        if self.traffic_signals[i].apply(self.now, p, d, yellow):
            self._next_set = min(self._next_set, self.now)

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise RuntimeError("step() after the episode ended; call reset()")
        infos: dict[str, dict[str, Any]] = {a: {"decision": False} for a in self.agents}
        t0 = self.now
        if self.signals == "agent":
            for i, a in enumerate(self.possible_agents):
                if self.traffic_signals[i].due(self.now):
                    if a not in actions:
                        raise ValueError(f"agent {a} is at a decision point and got no action")
                    infos[a] = self._decide(i, a, actions[a])
            until = min(min(sig.green_end for sig in self.traffic_signals), self.horizon)
        else:
            until = min(self.now + self.decision_s, self.horizon)
        self._advance(max(until, self.now + 1))
        self.monitor.check_running(self.now)
        prev, self._lanes = self._lanes, self._lane_data()
        dt = self.now - t0
        total = self.monitor.total()
        step_cost = total - self._viol_seen
        self._viol_seen = total
        done = self.now >= self.horizon
        obs, rew = self._all_obs(), {}
        for a, r in zip(self.possible_agents, self.reward_fn.fn(self.layout, prev, self._lanes, dt)):
            rew[a] = float(r)
            self._return += rew[a]
        viol = dict(self.monitor.counts)
        for a in self.agents:
            infos[a].update({"cost": float(step_cost), "violations": viol, "time": self.now})
        if done:
            metrics = self._finish()
            for a in self.agents:
                infos[a]["episode_metrics"] = metrics
        term = {a: False for a in self.agents}
        trunc = {a: done for a in self.agents}
        if done:
            self.agents = []
        return obs, rew, term, trunc, infos

    def episode_metrics(self) -> dict[str, float]:
        """The metrics of the last finished episode (SUMO's trip data is read when the episode ends)."""
        return dict(self.last_metrics)

    def _teleports(self) -> dict[str, float]:
        """SUMO's teleport counts so far: total and by reason (``stats.teleports.*``)."""
        get = self._ls.simulation.getParameter
        out = {"teleports": float(get("", "stats.teleports.total"))}
        for key, sumo_key in TELEPORTS:
            out[f"teleports/{key}"] = float(get("", f"stats.teleports.{sumo_key}"))
        return out

    def _finish(self) -> dict[str, float]:
        try:
            teleports = self._teleports()
        except Exception as e:
            self._stop()
            raise SumoRunError(f"SUMO gave no teleport statistics ({e})") from None
        self._stop()
        for k, v in self._warm_teleports.items():  # the warm-up's are not the episode's
            teleports[k] -= v
        n_warm = self._warm_arrived
        try:
            delay, trip, wait, co2 = read_tripinfo(self._tripinfo)
            if n_warm:  # the vehicles that arrived during the warm-up: the file's first (arrival order)
                delay, trip, wait = delay[n_warm:], trip[n_warm:], wait[n_warm:]
                co2 -= first_trips_co2(self._tripinfo, n_warm) if self.emissions else 0.0
        except (OSError, ET.ParseError) as e:
            raise SumoRunError(f"SUMO wrote no readable tripinfo ({e})") from None
        mean = lambda v: float(np.mean(v)) if v else 0.0  # noqa: E731
        m = {
            "delay": mean(delay), "trip_time": mean(trip), "waiting_time": mean(wait),
            "queue": mean(self._queue_samples), "throughput": len(delay) * 3600.0 / self.horizon,
            "arrived": float(len(delay)), "violations": float(self.monitor.total()), "return": self._return,
            "decisions": float(self._decisions), "horizon_s": float(self.horizon),
            "begin_s": float(self.episode_begin), "start_offset_s": float(self.start_offset),
            "warmup_s": float(self.warmup), "warmup_arrived": float(n_warm), **teleports,
        }
        if self.emissions:
            m["co2_kg"] = co2 / 1e6
        for k in MONITORED:
            m[f"violations/{k}"] = float(self.monitor.counts[k])
        m["per_light"] = self.light_metrics.finish(self.signal_log, self.monitor, self.horizon)
        self.last_metrics = m
        return m

    def close(self) -> None:
        self._stop()

    def __del__(self) -> None:
        try:
            self._stop()
            shutil.rmtree(self._tmp, ignore_errors=True)
        except Exception:
            pass

    # -- record ------------------------------------------------------------------------------------------
    def export_record(self, directory: str | Path) -> list[Path]:
        """The episode's record (:func:`~cps_lirl.domains.traffic.record.write_record` lists the files)."""
        return write_record(self, directory)


class TrafficGymEnv(gym.Env):
    """Single-agent (centralised) Gymnasium view of :class:`TrafficEnv`.

    Observation: ``Dict`` of every intersection's ``Dict``; action: the agents' actions
    concatenated in ``possible_agents`` order; reward: the sum over intersections; ``info`` carries
    the step's ``cost`` and ``violations`` and, at the end, ``episode_metrics``.
    """

    metadata = {"render_modes": []}

    def __init__(self, **options: Any) -> None:
        super().__init__()
        self.par = TrafficEnv(**options)
        agents = self.par.possible_agents
        self.observation_space = spaces.Dict({a: self.par.observation_space(a) for a in agents})
        self.dim = int(self.par.action_space(agents[0]).shape[0])
        self.action_space = spaces.Box(-1.0, 1.0, (self.dim * len(agents),), np.float32)
        self.spec_logic, self.checker, self.projector = self.par.spec_logic, self.par.checker, self.par.projector

    def decision_state(self, agent: str | None = None) -> SignalState:
        return self.par.decision_state(agent)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        obs, _ = self.par.reset(seed=int(self.np_random.integers(0, 2**31 - 1)))
        return obs, {"begin_s": self.par.episode_begin}

    def step(self, action: Any):
        agents = self.par.possible_agents
        if isinstance(action, dict):
            acts = action
        else:
            a = np.asarray(action, np.float32).reshape(len(agents), self.dim)
            acts = {ag: a[k] for k, ag in enumerate(agents)}
        obs, rew, term, trunc, infos = self.par.step(acts)
        i0 = infos[agents[0]]
        info = {"cost": i0["cost"], "violations": i0["violations"], "time": i0["time"]}
        if "episode_metrics" in i0:
            info["episode_metrics"] = i0["episode_metrics"]
        return obs, float(sum(rew.values())), all(term.values()), all(trunc.values()), info

    def export_record(self, directory: str | Path) -> list[Path]:
        return self.par.export_record(directory)

    def close(self) -> None:
        self.par.close()


def _resolve(path: str | Path | None) -> Path | None:
    if path is None:
        return None
    p = Path(path)
    if p.is_absolute() or p.exists():
        return p
    return scenarios_dir() / p


def make_traffic(net: str | Path | None = None, routes: str | Path | list | None = None,
                 additional: str | Path | None = None, central: bool = False, sumocfg: str | Path | None = None,
                 **options: Any) -> TrafficEnv | TrafficGymEnv:
    """A traffic env; relative paths that do not exist from here are read under ``scenarios/``.

    ``sumocfg``: a SUMO configuration file (or ``"resco:<map>"``) gives the net, route files, additional files,
    begin and the horizon (its end - begin); ``net``, ``routes``, ``additional_files``, ``begin`` and ``horizon``
    given here override it (:func:`~cps_lirl.domains.traffic.sumocfg.apply_sumocfg`, one log line).
    ``central=True`` gives the single-agent Gymnasium view.
    """
    if sumocfg is not None:
        cfg = sumocfg if str(sumocfg).startswith("resco:") else _resolve(sumocfg)
        net, routes, options = apply_sumocfg(cfg, net, routes, options)
    opts = dict(net=_resolve(net), routes=[_resolve(r) for r in file_list(routes)] or None,
                additional=_resolve(additional), **options)
    if options.get("additional_files") is not None:
        opts["additional_files"] = [_resolve(a) for a in file_list(options["additional_files"])]
    return TrafficGymEnv(**opts) if central else TrafficEnv(**opts)


__all__ = ["SIGNALS", "SumoRunError", "TrafficEnv", "TrafficGymEnv", "make_traffic"]
