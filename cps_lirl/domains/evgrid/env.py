"""EV charging station on a radial low-voltage feeder: which car gets which charger, and how much power.

Description:
    A day of ``steps`` (288) steps of ``step_minutes`` (5). Cars arrive (a seeded Poisson process with
    a time-of-day rate, or a replayed session log) and join a FIFO queue; each step, waiting cars
    are plugged into compatible free chargers (several at once: a linear assignment) and every
    plugged-in car gets a power set-point. A car leaves when its requested energy is delivered (unless
    ``arrivals.leave_when_full`` is false) or at its departure; a waiting car leaves unserved after
    ``max_wait_minutes`` (or at its departure).
    The chargers hang on a radial feeder behind one transformer (:mod:`cps_lirl.domains.evgrid.feeder`);
    the limits -- transformer kVA, charger current, cable ampacity, bus voltage band, the car's own
    maximum power and remaining energy -- are declared in :mod:`cps_lirl.domains.evgrid.spec`, enforced by
    the projection (one QP over all set-points, LinDistFlow rows with a certified margin) and
    checked on the *nonlinear* power flow by the independent checker. Steps in which nothing can be
    decided (no car plugged in and no feasible plug-in) are simulated without asking the agent.

Hybrid action (lirl mode):
    latent ``z in [-1, 1]^12``: 7 weights over per-(car, charger) features (a pair is plugged in
    where its score is positive) and 5 weights over per-car features decoded into preliminary
    set-points (see :class:`~cps_lirl.domains.evgrid.spec.EVSpec`); the latent size does not depend on the
    station. ``z`` is a correction to the spec's default latent ``EVSpec.LATENT_PRIOR`` (``z = 0``:
    plug a waiting car into a charger where the pair scores above 0 -- large charger power, acceptance
    delivered, waited long -- and ask every connected car for more than full power, earliest departure
    first; a constant latent fitted on training days, see the spec), added before the projection. A :class:`~cps_lirl.projection.Preference` (baselines) is projected the same way.
    With a ``battery`` block the latent has a 13th entry, the battery's preferred power (``[-1, 1]`` of this
    step's range, 0 idle; :mod:`cps_lirl.domains.evgrid.battery`), its power is one more variable of the same
    QP block, and every step is a decision step (the battery can act without cars).

Raw mode (``projection="raw"``):
    ``a in [-1, 1]^(Q + R)`` (Q queue slots, R chargers): ``a[q]`` picks the charger of the q-th
    waiting car (``floor((a + 1) / 2 * (R + 1)) - 1``; -1 = keep waiting), ``a[Q + r]`` charger r's
    power as a fraction of its rated power. Executed unprojected: a plug-in onto a busy,
    incompatible or out-of-service charger is rejected (the car keeps waiting); powers are drawn as
    commanded, except that the car itself takes no more than its maximum power and remaining
    energy. Every violation is counted. A battery stays idle in raw mode.

Observation (``Dict``, all parts in [0, 1] unless noted):
    ``chargers`` (R, 5): plugged in, remaining energy / energy scale, time to departure / 12 h, the
    car's maximum power / the charger's limit, last set-point / the charger's limit;
    ``queue`` (Q, 4): slot used, energy requested / energy scale, waited / maximum wait, time to
    departure / 12 h; ``queue_compat`` (Q, R): the slot's car may use the charger (and it is free);
    ``time`` (4,) in [-1, 1]: sin and cos of the time of day, tariff / highest tariff, base load /
    transformer rating; ``grid`` (3,) in [0, 2]: last step's transformer loading, minimum voltage
    (``(v - 0.9) / 0.1``), largest cable loading, from the exact flow; with a battery only, ``battery`` (2,):
    its state of charge and its last power as ``(p / power_kw + 1) / 2``.

Reward:
    the step's money in currency units: the sales (each charger's kWh times its selling price) less the energy
    bought, ``tariff dt max(0, P - pv + p_b)`` (``P`` the chargers' kW, ``pv`` a station-owned PV plant's output,
    ``p_b`` the battery's power; each 0 without one: PV and a discharge offset the purchase, never beyond it), plus
    the fees charged in the step, minus the growth of the running demand charge (``demand_charge_per_kw`` x the
    growth of the day's peak import in kW, steps simulated without a decision included); the episode's rewards sum
    to ``net_revenue`` (:mod:`~cps_lirl.domains.evgrid.tariff`, :mod:`~cps_lirl.domains.evgrid.battery`).

Episode end:
    terminated at the end of the day (``horizon`` steps); there is no truncation.

Metrics (``info["episode_metrics"]``):
    ``revenue``, ``sales``, ``energy_cost``, ``energy_delivered_kwh``, ``energy_requested_kwh``,
    ``energy_fraction`` (delivered / requested by every arriving car), ``avg_power_kw`` (mean station
    power over the day), ``utilisation`` (time-averaged fraction of chargers with a car plugged in),
    ``arrivals``, ``served``, ``success_rate`` (arriving cars that got their requested energy, within
    ``SATISFIED_TOL_KWH`` = 0.01 kWh; until issue 20 it counted the cars that *started* charging, now
    ``started_rate``), ``started_rate``, ``satisfied_cars``, ``unsatisfied_cars``, ``energy_unmet_kwh`` (the
    arrived cars' shortfalls), ``mean_waiting_min`` (arrival step to plug-in step, cars plugged in),
    ``completed`` (cars unplugged full), ``violations`` (total count), ``violations/<constraint>`` (counts),
    ``max_excess/<constraint>_<unit>`` (the largest excess: kW, kWh, A, kVA, pu; see
    :func:`~cps_lirl.domains.evgrid.spec.violation_excess`), ``violation_rate`` (fraction of the
    day's steps with at least one violation), ``peak_transformer_loading`` (its largest kVA / rating),
    ``peak_transformer_kva``, ``min_voltage_pu``,
    ``max_line_loading`` (exact flow), ``demand_charge``, ``peak_import_kw``, ``fees`` (``session_fees`` +
    ``idle_fees``), ``net_revenue`` (revenue + fees - demand charge), ``return``, ``decisions``; with a battery
    ``battery_kwh_in``, ``battery_kwh_out`` (grid side), ``battery_soc_end``, ``battery_savings`` (its discharge
    offsets the station's purchase at the step's tariff, never beyond it; part of ``revenue``). Revenue is in
    the station's ``currency``
    (``env.currency``; the file's ``currency`` field, default EUR). Per car: ``cars.csv`` of the export
    (:mod:`cps_lirl.domains.evgrid.outcomes`).

Arguments:
    scenario: ``evgrid/default``, ``evgrid/large`` or the path of a station file.
    projection: ``"lirl"`` or ``"raw"``.
    qp_backend: ``"osqp"`` or ``"piqp"``.
    horizon: steps per episode (default: the station's, a day).
    sessions: path of a session file to replay instead of sampling arrivals: a CSV or an ACN-Data JSON export
        (:mod:`cps_lirl.domains.evgrid.sessions`), split by the arrival's local day; each reset replays the
        next picked day, in order, starting over after the last (``reset(options={"day": k})``: the k-th
        picked day); ``n_days`` is how many there are.
    arrival_scale: multiplies the arrival rate.
    latent: ``default`` or ``extended`` (three more weights, :mod:`~cps_lirl.domains.evgrid.latent_ext`).
    station_opt: ``KEY=VALUE`` overrides of the station file's fields (``transformer.kva=200``,
        ``chargers[2].max_power_kw=22``; :func:`~cps_lirl.domains.evgrid.station.apply_station_opts`), validated
        by the station file's own parser; CLI ``--station-opt``.
    timezone: IANA zone that places the session file's aware times on the local clock (default: the file's
        own ``timezone`` field, else UTC).
    station_map: JSON file mapping ACN ``stationID``/``spaceID`` onto the station's chargers (their inlet and
        ``max_power_kw``); without it every ACN car gets the station's AC connector type and fastest AC charger's
        power.
    pin: a replayed car may take only the charger its session names (the map's, the charger whose id is its
        ACN ``stationID``/``spaceID``, a CSV ``charger`` column) and waits for it; default False (any compatible
        free charger; :mod:`~cps_lirl.domains.evgrid.sessions` says why).
    days: which days of the session file to replay, in order: ``all``, ``2019-05-01``,
        ``2019-05-01:2019-05-03``, or day indices (``0,2``).

Station file (JSON, ``scenarios/evgrid/*.json``)::

    {"name": "evgrid/default", "time": {"step_minutes": 5, "steps": 288},
     "grid": {"voltage_kv": 0.4, "base_kva": 1000, "slack_voltage_pu": 1.0, "voltage_band_pu": [0.95, 1.05],
              "transformer": {"kva": 315, "uk_percent": 4.0, "r_percent": 1.1, "lv_bus": "lv"},
              "lines": [{"from": "lv", "to": "dc", "r_ohm": 0.01, "x_ohm": 0.005, "ampacity_a": 400}, ...]},
     "chargers": [{"id": "AC1", "bus": "ac", "kind": "AC", "connectors": ["type2"], "max_power_kw": 22,
                   "max_current_a": 32, "power_factor": 0.99}, ...],
     "base_load": {"kw_by_hour": [24 numbers], "power_factor": 0.95, "bus_share": {"lv": 1.0}},
     "tariff": {"price_per_kwh_by_hour": [24 numbers], "demand_charge_per_kw": 0, "session_fee": 0,
                "idle_fee_per_h": 0},                                # optional charges (tariff.py), default 0
     "pv": {"bus": "lv", "kwp": 60, "profile": "clear_sky"},          # optional (der.py)
     "battery": {"bus": "lv", "power_kw": 50, "energy_kwh": 100, "soc_initial": 0.5, "soc_min": 0.1,
                 "soc_max": 0.9, "efficiency": 0.95, "power_factor": 1.0},   # optional (battery.py)
     "selling_price_per_kwh": {"AC": 0.45, "DC": 0.65},
     "connectors": {"type2": ["type2"], "ccs": ["ccs", "type2"]},      # car inlet -> charger connectors
     "arrivals": {"rate_per_hour": [24 numbers], "max_wait_minutes": 15, "queue_size": 10, "leave_when_full": true,
                  "fleet": [{"name": "city", "share": 0.4, "connector": "type2", "max_power_kw": [7.4, 11],
                             "energy_kwh": [8, 25], "dwell_hours": [1, 6]}, ...]}}
"""

from __future__ import annotations

import csv
import io
import json
import logging
import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cps_lirl.domains.base import ParamSlots, ProjectedEnv, ViolationLedger, check_projection_mode, projection_info
from cps_lirl.domains.evgrid.battery import BATTERY_EXCESS_UNITS, BatteryLedger, hour_of
from cps_lirl.domains.evgrid.sessions import SessionLog, pinned_types, read_session_file
from cps_lirl.domains.evgrid.latent_ext import make_spec
from cps_lirl.domains.evgrid.outcomes import (
    SATISFIED_TOL_KWH,
    CarLedger,
    ViolationRow,
    battery_charger_row,
    car_metrics,
    car_rows,
    cars_csv,
    currency_of,
    excess_metrics,
    feeder_csv,
    feeder_row,
    line_name,
    station_limits,
    violations_csv,
)
from cps_lirl.domains.evgrid.spec import (
    EVState,
    StationLogic,
    cars_after,
    full_power,
    violation_excess,
)
from cps_lirl.domains.evgrid.tariff import TariffLedger, charging_price
from cps_lirl.domains.evgrid.station import (
    EMPTY_CAR_KWH,
    Sessions,
    Station,
    _int,
    _num,
    read_sessions,
    apply_station_opts,
    resolve_station,
    sample_sessions,
)
from cps_lirl.errors import ConfigError, UserError
from cps_lirl.io import atomic_write_bytes
from cps_lirl.logic.spec import HybridAction
from cps_lirl.projection.projector import ProjectionResult, Projector

log = logging.getLogger(__name__)

# ------------------------------------------------------------------------------------------------
# environment
# ------------------------------------------------------------------------------------------------
class EVGridEnv(ProjectedEnv, gym.Env):
    __doc__ = __doc__
    metadata = {"render_modes": []}

    def __init__(self, scenario: str | Path | Station = "evgrid/default", projection: str = "lirl",
                 qp_backend: str = "osqp", horizon: int | None = None, sessions: str | Path | None = None,
                 arrival_scale: float = 1.0, timezone: str | None = None, station_map: str | Path | None = None,
                 days: Any = "all", station_opt: Any = None, pin: bool = False,
                 latent: str = "default") -> None:
        super().__init__()
        check_projection_mode(projection)
        self.station = st = apply_station_opts(resolve_station(scenario), station_opt)
        self.currency = currency_of(st.raw, st.name)
        self.scenario_name = st.name
        self.horizon = st.steps if horizon is None else int(_int("env", "horizon", horizon, 1, st.steps))
        self.arrival_scale = _num("env", "arrival_scale", arrival_scale, lo=0.0)
        self._sessions_path = Path(sessions) if sessions is not None else None
        self._replay: SessionLog | None = None
        self._next_day = 0
        self.pin = bool(pin)
        if sessions is not None:
            self._replay = read_session_file(sessions, st, timezone, station_map, days, pin=self.pin)
            self._log_after_horizon()
        else:
            for name, val, unset in (("timezone", timezone, None), ("station_map", station_map, None),
                                     ("days", days, "all"), ("pin", self.pin, False)):
                if val != unset:
                    raise ConfigError("env", name, f"is {val!r} without a session file", "set sessions=FILE too")
        R, Q = st.n_chargers, st.queue_size
        self.R, self.Q = R, Q
        self.dt_h = st.dt_h
        e_scale = float(max(max(f.energy_kwh[1] for f in st.fleet), 1.0))
        self.e_scale = e_scale
        info = StationLogic(st.sell_price, float(np.max(st.tariff)), e_scale, laxity_scale_h=2.0,
                            max_wait_steps=st.max_wait_steps)
        self._init_projection(make_spec(latent, st, info), projection, qp_backend)
        self.nb = self.spec_logic.nb  # 1 with a battery: its power follows the chargers' in the executed vector
        self.qp_backend = qp_backend
        self.p_limit = st.grid.p_limit_kw
        self.observation_space = spaces.Dict({
            "chargers": spaces.Box(0.0, 1.0, (R, 5), np.float32),
            "queue": spaces.Box(0.0, 1.0, (Q, 4), np.float32),
            "queue_compat": spaces.Box(0.0, 1.0, (Q, R), np.float32),
            "time": spaces.Box(-1.0, 1.0, (4,), np.float32),
            "grid": spaces.Box(0.0, 2.0, (3,), np.float32),
            **({"battery": spaces.Box(0.0, 1.0, (2,), np.float32)} if self.nb else {}),
        })
        dim = self.spec_logic.latent_dim if projection == "lirl" else Q + R
        self.action_space = spaces.Box(-1.0, 1.0, (dim,), np.float32)
        self.state: EVState | None = None
        self.sessions: Sessions | None = None

    # -- replayed session files --------------------------------------------------------------------------
    @property
    def n_days(self) -> int | None:
        """Days of the replayed session file (its picked days), ``None`` when arrivals are sampled."""
        return None if self._replay is None else len(self._replay)

    def _log_after_horizon(self) -> None:
        end = self.horizon * self.station.step_minutes
        late = sum(int(np.count_nonzero(d.arrival_min >= end)) for d in self._replay.days)
        if late:
            log.info("sessions %s: %d cars arrive after the horizon (%d steps, %g min) and are not replayed",
                     self._replay.path, late, self.horizon, end)

    def _replay_day(self, options: dict[str, Any]) -> Sessions:
        rp = self._replay
        if not len(rp):
            raise UserError(f"session file {rp.path}: no day to replay")
        k = options.get("day", self._next_day)
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not (0 <= k < len(rp)):
            raise ConfigError("reset options", "day", f"is {k!r}", f"an index of the picked days, 0..{len(rp) - 1}")
        self._next_day = (int(k) + 1) % len(rp)
        return rp.days[int(k)]

    # -- helpers -----------------------------------------------------------------------------------------
    def decision_state(self) -> EVState:
        assert self.state is not None, "call reset() first"
        return self.state

    def candidates(self):
        """The current decision point's candidates and their feasibility mask (what a Preference scores)."""
        return self._cands

    def queue(self) -> np.ndarray:
        """Waiting cars in FIFO order (the raw action's queue slots)."""
        return np.flatnonzero(self.state.waiting)[: self.Q]

    def _set_step(self, t: int) -> None:
        s, st = self.state, self.station
        s.t = t
        if t < st.steps:
            s.tariff = float(st.tariff[t])
            s.base_p = st.grid.base_p[t]
            s.base_q = st.grid.base_q[t]
        # arrivals of this step join the queue (a full queue turns them away)
        new = np.flatnonzero(s.arrival == t) if t < self.horizon else np.zeros(0, dtype=np.int64)
        for c in new:
            if int(np.count_nonzero(s.waiting)) >= self.Q:
                self._balked += 1
                self._cars.balked[c] = True
                continue
            s.waiting[c] = True
        self._arrivals += len(new)
        cands = self.spec_logic.candidates(s)
        feas = self.spec_logic.feasible_mask(s, cands)
        self._cands = (cands, feas)

    def _has_decision(self) -> bool:
        return bool(self.nb) or bool(np.any(self.state.car_at >= 0)) or bool(self._cands[1].any())

    def _obs(self) -> dict[str, np.ndarray]:
        s, st = self.state, self.station
        R, Q = self.R, self.Q
        t = min(s.t, st.steps - 1)
        ch = np.zeros((R, 5), dtype=np.float32)
        has = s.car_at >= 0
        c = s.car_at[has]
        lim = self.p_limit[has]
        ch[has, 0] = 1.0
        ch[has, 1] = np.clip(s.energy_rem[c] / self.e_scale, 0, 1)
        ch[has, 2] = np.clip((s.departure[c] - s.t) * self.dt_h / 12.0, 0, 1)
        ch[has, 3] = np.clip(s.max_power[c] / lim, 0, 1)
        ch[:, 4] = np.clip(self._last_p / self.p_limit, 0, 1)
        qu = np.zeros((Q, 4), dtype=np.float32)
        comp = np.zeros((Q, R), dtype=np.float32)
        cars = self.queue()
        n = len(cars)
        if n:
            qu[:n, 0] = 1.0
            qu[:n, 1] = np.clip(s.energy_req[cars] / self.e_scale, 0, 1)
            qu[:n, 2] = np.clip((s.t - s.arrival[cars]) / st.max_wait_steps, 0, 1)
            qu[:n, 3] = np.clip((s.departure[cars] - s.t) * self.dt_h / 12.0, 0, 1)
            free = (s.load == 0) & s.available
            comp[:n] = (s.eligible[s.task_type[cars]] & free[None, :]).astype(np.float32)
        hour = 2 * np.pi * (s.t * st.step_minutes / 60.0) / 24.0
        base_kva = float(np.hypot(st.base_p_kw[t].sum(), st.base_q_kvar[t].sum()))
        tm = np.array([np.sin(hour), np.cos(hour), st.tariff[t] / max(np.max(st.tariff), 1e-9),
                       min(base_kva / st.transformer_kva, 1.0)], dtype=np.float32)
        gr = np.clip(np.array([self._last_grid[0], (self._last_grid[1] - 0.9) / 0.1, self._last_grid[2]]), 0, 2)
        out = {"chargers": ch, "queue": qu, "queue_compat": comp, "time": np.clip(tm, -1, 1),
               "grid": gr.astype(np.float32)}
        if self.nb:  # state of charge, last power in [0, 1]
            out["battery"] = np.clip(np.array([self._battery.soc, (self._last_pb / st.battery.power_kw + 1.0) / 2.0],
                                              dtype=np.float32), 0, 1)
        return out

    # -- gym API --------------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        st = self.station
        options = options or {}
        if "sessions" in options:
            ses = options["sessions"]
            ses = ses if isinstance(ses, Sessions) else read_sessions(ses, st, pin=self.pin)
        elif self._replay is not None:
            ses = self._replay_day(options)
        else:
            ses = sample_sessions(st, self.np_random, self.arrival_scale)
        self.sessions = ses
        # a fresh projector per day: its QP solvers warm-start from their last solution, so a day then
        # depends on its seed alone, not on the days before
        self.projector = Projector(self.spec_logic, backend=self.qp_backend)
        a, d = ses.steps(st.step_minutes)
        T, R = len(ses), self.R
        task_type, eligible = pinned_types(st.eligible, ses.connector, ses.pinned)  # a pinned car: its charger
        self.state = EVState(
            t=0, dt_h=self.dt_h, load=np.zeros(R, dtype=np.int64), capacity=np.ones(R, dtype=np.int64),
            available=np.array([c.available for c in st.chargers], dtype=bool), task_type=task_type,
            eligible=eligible, waiting=np.zeros(T, dtype=bool), car_at=np.full(R, -1, dtype=np.int64),
            arrival=a, departure=d, energy_req=ses.energy_kwh.copy(), energy_rem=ses.energy_kwh.copy(),
            max_power=ses.max_power_kw.copy(), tariff=float(st.tariff[0]), base_p=st.grid.base_p[0],
            base_q=st.grid.base_q[0], battery_kwh=st.battery.e_initial if self.nb else 0.0,
        )
        self._battery = BatteryLedger.new(st.battery) if self.nb else None
        self._last_pb = 0.0
        self._served = np.zeros(T, dtype=bool)
        self._arrivals = 0
        self._balked = 0
        self._last_p = np.zeros(R)
        self._last_grid = (0.0, 1.0, 0.0)
        self._m = {"revenue": 0.0, "sales": 0.0, "energy_cost": 0.0, "energy_kwh": 0.0, "occupied": 0.0,
                   "violations": 0, "viol_steps": 0, "steps": 0, "decisions": 0, "return": 0.0,
                   "peak_tr": 0.0, "v_min": np.inf, "line_max": 0.0, "completed": 0}
        self.ledger = ViolationLedger({n: 0 for n in self.checker.names})
        self._cars = CarLedger.new(T)
        self._tariff = TariffLedger(st.charges, R, st.step_minutes, self.horizon)
        self._rec_violations: list[ViolationRow] = []
        self._rec_charging: list[tuple] = []
        self._rec_feeder: list[tuple] = []
        self.proj_times: list[float] = []
        self._set_step(0)
        self._skip()
        return self._obs(), {"step": self.state.t, **({"day": ses.day} if ses.day else {})}

    def _project(self, action: Any) -> ProjectionResult:
        """The projection of the policy's latent (the spec's default added) or of a controller's preference;
        the power block is projected at every step with a connected car (``blocks_without_pairs``)."""
        t0 = time.perf_counter()
        res = self.project(self.state, action, *self._cands)  # adds the spec's latent prior
        res.solve_time_s = time.perf_counter() - t0
        return res

    def raw_action(self, plug: dict[int, int] | None = None, power_kw: np.ndarray | None = None) -> np.ndarray:
        """Encode a raw action: ``plug`` car -> charger for queued cars, ``power_kw`` per charger (rated max if None)."""
        a = np.full(self.Q + self.R, -1.0, dtype=np.float32)
        q = {int(c): k for k, c in enumerate(self.queue())}
        for c, r in (plug or {}).items():
            if int(c) in q:
                a[q[int(c)]] = 2.0 * (r + 1 + 0.5) / (self.R + 1) - 1.0
        rated = np.array([c.max_power_kw for c in self.station.chargers])
        p = rated if power_kw is None else np.clip(np.asarray(power_kw, dtype=np.float64), 0.0, rated)
        a[self.Q:] = 2.0 * p / rated - 1.0
        return np.clip(a, -1.0, 1.0)

    # -- the parameterised view (baselines; cps_lirl.domains.base.ParameterisedEnv) ------------------------
    def param_shape(self) -> tuple[int, int]:
        """Slot ``q * R + r``: plug the ``q``-th waiting car into charger ``r``; the last slot plugs in no car.
        Every slot's parameters are the power set-points of all chargers (kW, over ``[0, rated]``)."""
        return self.Q * self.R + 1, self.R

    def param_slots(self) -> ParamSlots:
        """The feasible plug-ins now (by the spec's own feasibility) and the chargers' power boxes."""
        n_slots, R = self.param_shape()
        mask = np.zeros(n_slots, dtype=bool)
        mask[-1] = True  # plugging in nobody is always possible
        pos = {int(c): q for q, c in enumerate(self.queue())}
        cands, feas = self._cands
        for c, r in zip(cands.tasks[feas], cands.resources[feas]):
            if int(c) in pos:
                mask[pos[int(c)] * R + int(r)] = True
        rated = np.array([c.max_power_kw for c in self.station.chargers])
        return ParamSlots(mask, np.zeros((n_slots, R)), np.tile(rated, (n_slots, 1)))

    def param_action(self, k: int, x: np.ndarray) -> np.ndarray:
        """Slot ``k`` with the chargers' set-points ``x`` (kW) as a raw action (executed or rejected by :meth:`step`)."""
        q, r = divmod(int(k), self.R)
        cars = self.queue()
        plug = {int(cars[q]): r} if q < len(cars) else {}
        return self.raw_action(plug, np.asarray(x, dtype=np.float64))

    def _decode_raw(self, a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        a = np.clip(np.nan_to_num(np.asarray(a, dtype=np.float64).reshape(-1), nan=-1.0), -1.0, 1.0)
        if a.shape[0] != self.Q + self.R:
            raise ValueError(f"raw action has {a.shape[0]} entries, expected {self.Q + self.R}")
        cars = self.queue()
        pick = np.minimum(np.floor((a[: self.Q] + 1.0) / 2.0 * (self.R + 1)).astype(np.int64) - 1, self.R - 1)
        pairs = np.array([[c, pick[k]] for k, c in enumerate(cars) if pick[k] >= 0], dtype=np.int64).reshape(-1, 2)
        rated = np.array([c.max_power_kw for c in self.station.chargers])
        p = (a[self.Q:] + 1.0) / 2.0 * rated
        return pairs, p

    def step(self, action: Any):
        assert self.state is not None, "call reset() first"
        s, st = self.state, self.station
        info: dict[str, Any] = {}
        if s.t >= self.horizon:  # a day without any decision
            return self._finish(self._tariff.take(), {"cost": 0, "violations": dict(self.ledger.by_name)})
        if self.projects(action):
            res = self._project(action)
            pairs = res.action.pairs
            n_p = self.R + self.nb
            p = full_power(res.action.blocks[0], res.action.x[0], n_p) if res.action.blocks else np.zeros(n_p)
            # timings stay off info (deterministic); the full result is on last_projection
            info["projection"] = projection_info(res)
            self.proj_times.append(res.solve_time_s)
            executed_pairs = pairs
        else:
            self.last_projection = None
            pairs, p_cmd = self._decode_raw(action)
            # discretely infeasible plug-ins are rejected (the car keeps waiting); counted below
            ok = np.array([self._pair_ok(c, r, pairs[:k]) for k, (c, r) in enumerate(pairs)], dtype=bool)
            executed_pairs = pairs[ok] if len(pairs) else pairs
            self.ledger.rejected += int(np.sum(~ok))
            car = cars_after(s, executed_pairs)
            has = car >= 0
            cc = np.maximum(car, 0)
            # the car's own battery management takes no more than it accepts / still wants
            p = np.where(has, np.minimum(p_cmd, np.minimum(s.max_power[cc], s.energy_rem[cc] / s.dt_h)), 0.0)
            if self.nb:  # the battery stays idle in raw mode
                p = np.append(p, 0.0)
        action_exec = HybridAction(pairs, [p])
        violations = self.checker.violations(s, action_exec)
        cost = self.ledger.add(violations)
        if cost:
            self._record_violations(action_exec, violations)
        reward = self._execute(executed_pairs, p, cost)
        info.update({"cost": cost, "violations": violations, "revenue": reward, "power_kw": float(p[:self.R].sum())})
        if self.nb:
            info["battery_kw"] = self._last_pb
        self._advance()
        self._skip()
        return self._finish(reward + self._tariff.take(), info)

    def _finish(self, reward: float, info: dict[str, Any]):
        self._m["return"] += reward
        terminated = self.state.t >= self.horizon
        info["step"] = self.state.t
        if terminated:
            info["episode_metrics"] = self.episode_metrics()
        return self._obs(), float(reward), terminated, False, info

    def _pair_ok(self, c: int, r: int, earlier: np.ndarray) -> bool:
        s = self.state
        if not (0 <= r < self.R) or s.load[r] > 0 or not s.available[r] or not s.waiting[c]:
            return False
        if not s.eligible[s.task_type[c], r]:
            return False
        return not np.any(earlier[:, 1] == r) if len(earlier) else True

    def _execute(self, pairs: np.ndarray, p: np.ndarray, cost: int) -> float:
        """Plug in, deliver one step of energy (and run the battery), record the exact flow; returns the step's
        revenue."""
        s, st = self.state, self.station
        p_all = p
        p = p_all[:self.R]
        for c, r in pairs:
            c, r = int(c), int(r)
            s.car_at[r] = c
            s.load[r] = 1
            s.waiting[c] = False
            self._served[c] = True
            self._cars.plug(c, r, s.t)
            self._tariff.fee(s.t, r, st.charges.session_fee, idle=False)
        has = s.car_at >= 0
        for r in np.flatnonzero(has & (s.energy_rem[np.maximum(s.car_at, 0)] <= EMPTY_CAR_KWH)):
            self._tariff.fee(s.t, int(r), st.charges.idle_fee_per_h * s.dt_h, idle=True)
        p = np.where(has & np.isfinite(p), p, 0.0)
        pb = float(p_all[self.R]) if self.nb and np.isfinite(p_all[self.R]) else 0.0
        # per kWh charged: the tariff, less what a station-owned PV plant covers (tariff.py)
        price = charging_price(s.tariff, p, float(st.pv.station_kw[s.t]) if st.pv is not None else 0.0)
        self._tariff.energy(s.t, p, s.dt_h, st.sell_price, price)
        self._cars.deliver(s.car_at, p, s.dt_h, st.sell_price, price)
        c = s.car_at[has]
        e = p[has] * s.dt_h
        s.energy_rem[c] = np.maximum(s.energy_rem[c] - e, 0.0)
        sales = float(np.sum(p * st.sell_price) * s.dt_h)
        cost_e = float(np.sum(p) * price * s.dt_h)
        if self.nb:  # the chargers and the battery buy together; a discharge offsets, never beyond (battery.py)
            pv_kw = float(st.pv.station_kw[s.t]) if st.pv is not None else 0.0
            delta = self._battery.execute(s.t, pb, float(np.sum(p)) - pv_kw, s.dt_h, s.tariff)
            tl = self._tariff
            tl.by_hour[hour_of(s.t, st.step_minutes, tl.by_hour.shape[0]), 2] += delta
            cost_e += delta
        m = self._m
        m["sales"] += sales
        m["energy_cost"] += cost_e
        m["revenue"] += sales - cost_e
        m["energy_kwh"] += float(np.sum(p) * s.dt_h)
        m["decisions"] += 1
        m["violations"] += cost
        m["viol_steps"] += int(cost > 0)
        chk = self.spec_logic.grid_check(s, np.append(p, pb) if self.nb else p)
        if self.nb:
            s.battery_kwh = self._battery.e_kwh
            self._last_pb = pb
        for r in range(self.R):
            car = s.car_at[r]
            self._rec_charging.append((s.t, st.chargers[r].id, self.sessions.ids[car] if car >= 0 else "",
                                       float(p[r]), float(chk.charger_current_a[r])))
        self._record_flow(chk)
        self._last_p = p
        return sales - cost_e

    def _record_flow(self, chk) -> None:
        s = self.state
        lmax = float(np.nanmax(chk.line_loading)) if np.any(np.isfinite(chk.line_loading)) else 0.0
        self._rec_feeder.append(feeder_row(s.t, chk, self.station.grid.tb))
        self._tariff.flow(s.t, chk.transformer_kw)
        m = self._m
        m["steps"] += 1
        m["occupied"] += float(np.count_nonzero(s.car_at >= 0)) / self.R
        m["peak_tr"] = max(m["peak_tr"], chk.transformer_kva / self.station.transformer_kva)
        m["v_min"] = min(m["v_min"], chk.v_min)
        m["line_max"] = max(m["line_max"], lmax)
        self._last_grid = (chk.transformer_kva / self.station.transformer_kva, chk.v_min, lmax)

    def _advance(self) -> None:
        """End of the step: finished or departing cars unplug, cars waiting too long leave; next step starts."""
        s = self.state
        t_next = s.t + 1
        for r in np.flatnonzero(s.car_at >= 0):
            c = s.car_at[r]
            full = s.energy_rem[c] <= EMPTY_CAR_KWH
            if (full and self.station.leave_when_full) or s.departure[c] <= t_next:
                self._m["completed"] += int(full)
                s.car_at[r] = -1
                s.load[r] = 0
        gone = s.waiting & ((t_next - s.arrival >= self.station.max_wait_steps) | (s.departure <= t_next))
        s.waiting[gone] = False
        self._set_step(t_next)

    def _skip(self) -> None:
        """Simulate steps without a decision (base load only) up to the next decision point or the horizon."""
        while self.state.t < self.horizon and not self._has_decision():
            chk = self.spec_logic.grid_check(self.state, np.zeros(self.R))
            for r in range(self.R):
                self._rec_charging.append((self.state.t, self.station.chargers[r].id, "", 0.0, 0.0))
            self._record_flow(chk)
            self._last_p = np.zeros(self.R)
            self._advance()

    # -- metrics and export ---------------------------------------------------------------------------------
    def episode_metrics(self) -> dict[str, float]:
        m, s, st = self._m, self.state, self.station
        steps = max(m["steps"], 1)
        arrivals = max(self._arrivals, 0)
        arrived = s.arrival < min(s.t, self.horizon)
        requested = float(np.sum(s.energy_req[arrived]))
        served = int(np.count_nonzero(self._served))
        out = {
            "revenue": m["revenue"], "sales": m["sales"], "energy_cost": m["energy_cost"],
            "energy_delivered_kwh": m["energy_kwh"], "energy_requested_kwh": requested,
            "energy_fraction": m["energy_kwh"] / requested if requested > 0 else 1.0,
            "avg_power_kw": m["energy_kwh"] / (steps * self.dt_h),
            "utilisation": m["occupied"] / steps,
            "arrivals": float(arrivals), "served": float(served),
            **car_metrics(self.car_rows(), arrivals, served),
            "completed": float(m["completed"]), "balked": float(self._balked),
            "violations": float(m["violations"]), "violation_rate": m["viol_steps"] / steps,
            "rejected": float(self.ledger.rejected),
            "peak_transformer_loading": m["peak_tr"], "peak_transformer_kva": m["peak_tr"] * st.transformer_kva,
            "min_voltage_pu": m["v_min"] if np.isfinite(m["v_min"]) else 1.0,
            "max_line_loading": m["line_max"], "return": m["return"], "decisions": float(m["decisions"]),
            "steps": float(m["steps"]),
        }
        for k, v in self.ledger.by_name.items():
            out[f"violations/{k}"] = float(v)
        out.update(excess_metrics(self._rec_violations, self.spec_logic.excess_units))
        out.update(self._tariff.metrics(m["revenue"]))
        if self.nb:
            out.update(self._battery.metrics())
        return {k: float(v) for k, v in out.items()}

    def car_rows(self):
        """What happened to each car that arrived (the rows of ``cars.csv``, :func:`~.outcomes.car_rows`)."""
        st = self.station
        return car_rows(self._cars, self.state, self.sessions, [c.id for c in st.chargers], st.step_minutes,
                        st.max_wait_steps, self.horizon)

    def _record_violations(self, action: HybridAction, violations: dict[str, int]) -> None:
        """One row per violated constraint of this step: its count and, for a continuous one, the largest excess."""
        st, t = self.station, self.state.t
        bad = [n for n, k in violations.items() if k]
        sizes = violation_excess(self.spec_logic, self.state, action, bad)
        ids = [c.id for c in st.chargers]
        for n in bad:
            ex = sizes.get(n)
            if ex is None:
                self._rec_violations.append(ViolationRow(t, n, int(violations[n]), float("nan"), "count", ""))
                continue
            if n == "voltage":
                where = f"bus {st.bus_names[ex.index]}"
            elif n == "line_ampacity":
                where = f"line {line_name(st.bus_names, st.feeder.parent, ex.index)}"
            elif n == "transformer":
                where = "transformer"
            elif n in BATTERY_EXCESS_UNITS:
                where = "battery"
            else:
                where = f"charger {ids[ex.index]}" if 0 <= ex.index < len(ids) else ""
            self._rec_violations.append(ViolationRow(t, n, int(violations[n]), ex.amount, ex.unit, where))

    def limits(self) -> dict[str, Any]:
        """Every limit the projection and the checker use (``limits.json``, :func:`~.outcomes.station_limits`)."""
        return station_limits(self.station, self.currency)

    def export_record(self, directory: str | Path) -> list[Path]:
        """Write ``charging.csv``, ``cars.csv`` (one row per car, :mod:`~cps_lirl.domains.evgrid.outcomes`),
        ``feeder.csv`` (clock time, transformer kW / kvar / kVA and its limit, the extreme voltages with their bus
        and the band), ``violations.csv`` (per step and constraint: count, largest excess, unit, where),
        ``limits.json``, ``metrics.json``, ``sessions.csv``, ``revenue_by_hour.csv`` and ``revenue_by_charger.csv``
        (:mod:`~cps_lirl.domains.evgrid.tariff`) and the station file (with any ``station_opt``
        applied) of the most recent episode. Everything is rendered first, then each file is written
        atomically (temp file + ``os.replace``)."""
        if self.state is None:
            raise UserError("export_record: no episode has been run")
        st = self.station

        def csv_text(header, rows, fmt) -> str:
            buf = io.StringIO()
            w = csv.writer(buf, lineterminator="\n")
            w.writerow(header)
            for row in rows:
                w.writerow(fmt(row))
            return buf.getvalue()

        files = {
            "charging.csv": csv_text(("step", "charger", "vehicle", "power_kw", "current_a"), self._rec_charging,
                                     lambda r: (r[0], r[1], r[2], f"{r[3]:.6f}", f"{r[4]:.6f}")),
            "cars.csv": cars_csv(self.car_rows(), self.currency, self.pin),
            "feeder.csv": feeder_csv(self._rec_feeder, st.step_minutes, st.transformer_kva, st.v_band, st.bus_names,
                                     st.feeder.parent, self._battery.records if self.nb else None),
            "violations.csv": violations_csv(self._rec_violations, st.step_minutes),
            "limits.json": json.dumps(self.limits(), indent=1) + "\n",
            "metrics.json": json.dumps({"scenario": self.scenario_name, "mode": self.mode, "currency": self.currency,
                                        "satisfied_tolerance_kwh": SATISFIED_TOL_KWH,
                                        "metrics": self.episode_metrics()}, indent=1) + "\n",
            "sessions.csv": self.sessions.to_csv(st.connector_types, [c.id for c in st.chargers]),
            "revenue_by_hour.csv": self._tariff.hour_csv(),
            "revenue_by_charger.csv": self._tariff.charger_csv([c.id for c in st.chargers]) + (
                battery_charger_row(self._battery) if self.nb else ""),
        }
        station_bytes = st.path.read_bytes() if st.path is not None else (json.dumps(st.raw, indent=1) + "\n").encode()
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        out = [atomic_write_bytes(directory / name, text.encode()) for name, text in files.items()]
        out.append(atomic_write_bytes(directory / "station.json", station_bytes))
        return out


__all__ = ["EVGridEnv"]
