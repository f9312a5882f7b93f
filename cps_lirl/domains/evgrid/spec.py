"""EV-charging logic: which car may take which charger, and the grid limits on the power set-points.

Declared once, read by the projector (masks, rows) and by the independent checker (``violations``).

Discrete (per decision step, a linear assignment of waiting cars to chargers):
    ``capacity`` (a charger holds one car), ``eligibility`` (connector compatibility; a car pinned to its charger,
    ``pin=True``, has a type of its own that allows that charger alone:
    :func:`~cps_lirl.domains.evgrid.sessions.pinned_types`), ``availability``
    (a charger out of service takes nothing) -- the generic constraints of :mod:`cps_lirl.logic.constraints`
    reading ``load``/``capacity``/``available``/``task_type``/``eligible`` from :class:`EVState` -- and
    ``waiting`` (only a car that is waiting now may be plugged in, once).

Continuous (one block over the power set-points of every connected car, in kW, grid side):
    ``car_power`` (the car's own maximum, and 0 where no car is plugged in), ``car_energy`` (no more than
    the energy still requested), ``charger_power`` (rated power), ``charger_current`` (rated current at
    the bus voltage), ``transformer`` (apparent power <= kVA), ``line_ampacity`` (every cable's thermal
    current), ``voltage`` (every bus within the band, default [0.95, 1.05] pu). With a stationary battery
    (:mod:`cps_lirl.domains.evgrid.battery`) its signed power is one more variable of the block, in the same grid
    rows at its bus, and the checker adds ``battery_power`` (``|p_b| <= power_kw``) and ``battery_soc`` (the state
    of charge after the step within ``[soc_min, soc_max]``).

The projection caps a charger at ``min(rated kW, sqrt(3) V_nom v_lo I_max pf)`` (its current at the band's
lowest voltage, the only one it can guarantee), while the checker allows ``I_max`` at the exact bus voltage:
:func:`charger_power_limits` says per charger where that falls short of the rating, and why, with the numbers.
A violation's size (A over a current limit, kVA over the transformer, p.u. outside the band, ...) is
:func:`violation_excess`.

How the grid limits become linear rows with a margin that keeps them safe under the exact flow is
:mod:`cps_lirl.domains.evgrid.grid`; the compiled kernels that build each step's numbers are
:mod:`cps_lirl.domains.evgrid.kernels`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from cps_lirl.logic.constraints import Availability, Capacity, Eligibility
from cps_lirl.logic.spec import (
    CHECK_TOL,
    Block,
    Candidates,
    ContinuousConstraint,
    DecodedBlock,
    DiscreteConstraint,
    HybridAction,
    HybridSpec,
    SlotTable,
    as_vector,
)
from cps_lirl.domains.evgrid.battery import BATTERY_EXCESS_UNITS, Battery
from cps_lirl.domains.evgrid.feeder import SQRT3
from cps_lirl.domains.evgrid.grid import REL_TOL, GridCheck, GridModel
from cps_lirl.domains.evgrid.kernels import (
    _FIRST_PATHS_NOT_RUN,
    N_CONTINUOUS,
    N_FEATURES,
    _block_numbers,
    _candidate_numbers,
    _cars_after,
    _decode_battery,
    _decode_powers,
    _front_numbers,
    _unpack_block_py,
)
from cps_lirl.projection.projector import sanitize_latent
from cps_lirl.projection.first_paths import FirstPaths


# ------------------------------------------------------------------------------------------------
# the state the logic reads
# ------------------------------------------------------------------------------------------------
@dataclass
class EVState:
    """The station at a decision step (the arrays the declared constraints read).

    Cars are numbered by their session index in the day; chargers by their position in the station file.
    """

    t: int  # step index
    dt_h: float  # step length [h]
    load: np.ndarray  # (R,) int, 1 if a car is plugged in
    capacity: np.ndarray  # (R,) int, ones
    available: np.ndarray  # (R,) bool
    task_type: np.ndarray  # (T,) int, connector type of each car
    eligible: np.ndarray  # (n_types, R) bool
    waiting: np.ndarray  # (T,) bool, car is in the queue now
    car_at: np.ndarray  # (R,) int, car plugged into each charger (-1: none)
    arrival: np.ndarray  # (T,) int, arrival step
    departure: np.ndarray  # (T,) int, departure step (the car is present for steps arrival..departure-1)
    energy_req: np.ndarray  # (T,) kWh requested
    energy_rem: np.ndarray  # (T,) kWh still wanted
    max_power: np.ndarray  # (T,) kW the car accepts
    tariff: float  # price of energy bought now [per kWh]
    base_p: np.ndarray  # (B,) base load now [pu]
    base_q: np.ndarray  # (B,) [pu]
    battery_kwh: float = 0.0  # energy stored in the station's battery now (0 without one)


def cars_after(state: EVState, pairs: np.ndarray) -> np.ndarray:
    """Car plugged into each charger once ``pairs`` are executed (pairs onto busy chargers are ignored)."""
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    return _cars_after(state.car_at, state.waiting, pairs)


# ------------------------------------------------------------------------------------------------
# constraints
# ------------------------------------------------------------------------------------------------
class Waiting(DiscreteConstraint):
    """Only a car that is waiting now may be plugged in, and only once."""

    name = "waiting"

    def mask(self, state: EVState, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        return np.asarray(state.waiting)[tasks]

    def violations(self, state: EVState, action: HybridAction) -> int:
        T = len(state.waiting)
        c = action.pairs[:, 0]
        valid = (c >= 0) & (c < T)
        cv = c[valid]
        return int(np.sum(~valid)) + int(np.sum(~state.waiting[cv])) + (len(cv) - len(np.unique(cv)))


class _PowerConstraint(ContinuousConstraint):
    """A limit on the executed set-points ``action.x[0]`` (kW per charger, full vector; with a battery its power
    after the chargers')."""

    def __init__(self, spec: "EVSpec") -> None:
        self.spec = spec

    @staticmethod
    def power(state: EVState, action: HybridAction, nb: int = 0) -> np.ndarray:
        R = len(state.car_at)
        if not action.x:
            return np.zeros(R + nb)
        return np.asarray(action.x[0], dtype=np.float64).reshape(-1)

    def chargers(self, state: EVState, action: HybridAction) -> np.ndarray | None:
        """The chargers' set-points, None when ``action.x[0]`` is not one entry per charger (and the battery's)."""
        p = self.power(state, action, self.spec.nb)
        if p.shape[0] != len(state.car_at) + self.spec.nb:
            return None
        return p[:len(state.car_at)] if self.spec.nb else p

    def per_car(self, state: EVState, action: HybridAction) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """``(p, has, car)``: the set-points, which chargers hold a car once the action's plug-ins are made, and
        that car's index (0 where none); None when ``p`` is not one entry per charger."""
        p = self.chargers(state, action)
        if p is None:
            return None
        car = cars_after(state, action.pairs)
        return p, car >= 0, np.maximum(car, 0)


class CarPower(_PowerConstraint):
    """A car draws at most its own maximum power; an empty charger draws nothing; no negative power."""

    name = "car_power"

    def violations(self, state: EVState, action: HybridAction) -> int:
        pc = self.per_car(state, action)
        if pc is None:
            return 1
        p, has, car = pc
        lim = np.where(has, state.max_power[car], 0.0)
        bad = ~np.isfinite(p) | (p < -CHECK_TOL) | (p > lim * (1 + REL_TOL) + CHECK_TOL)
        return int(np.sum(bad))


class CarEnergy(_PowerConstraint):
    """No car receives more energy in a step than it still requests."""

    name = "car_energy"

    def violations(self, state: EVState, action: HybridAction) -> int:
        pc = self.per_car(state, action)
        if pc is None:
            return 1
        p, has, car = pc
        rem = np.where(has, state.energy_rem[car], 0.0)
        e = np.where(np.isfinite(p), p, np.inf) * state.dt_h
        return int(np.sum(has & (e > rem * (1 + REL_TOL) + CHECK_TOL)))


class ChargerPower(_PowerConstraint):
    """A charger delivers at most its rated power."""

    name = "charger_power"

    def violations(self, state: EVState, action: HybridAction) -> int:
        p = self.chargers(state, action)
        if p is None:
            return 1
        lim = self.spec.grid.ch.max_power_kw
        return int(np.sum(~np.isfinite(p) | (p > lim * (1 + REL_TOL) + CHECK_TOL)))


class _GridConstraint(_PowerConstraint):
    def violations(self, state: EVState, action: HybridAction) -> int:
        if self.chargers(state, action) is None:
            return 1
        return self.spec.grid_check(state, self.power(state, action, self.spec.nb)).counts[self.name]


class ChargerCurrent(_GridConstraint):
    """Each charger's phase current, at its bus voltage from the exact flow, within its rating."""

    name = "charger_current"


class TransformerLimit(_GridConstraint):
    """Apparent power through the transformer (exact flow, losses included) within its kVA rating."""

    name = "transformer"


class LineAmpacity(_GridConstraint):
    """Every cable's current (exact flow) within its ampacity."""

    name = "line_ampacity"


class VoltageBand(_GridConstraint):
    """Every bus voltage (exact flow) within the band."""

    name = "voltage"


class _BatteryConstraint(_PowerConstraint):
    def battery_power(self, state: EVState, action: HybridAction) -> float | None:
        """The executed battery power [kW] (NaN stays NaN), None when the vector has the wrong length."""
        if self.chargers(state, action) is None:
            return None
        return float(self.power(state, action, 1)[len(state.car_at)])


class BatteryPower(_BatteryConstraint):
    """The battery's power within ``[-power_kw, power_kw]``."""

    name = "battery_power"

    def violations(self, state: EVState, action: HybridAction) -> int:
        p = self.battery_power(state, action)
        if p is None or not np.isfinite(p):
            return 1
        return int(abs(p) > self.spec.battery.power_kw * (1 + REL_TOL) + CHECK_TOL)


class BatterySoc(_BatteryConstraint):
    """The battery's stored energy after the step (its efficiency applied) within ``[soc_min, soc_max]``."""

    name = "battery_soc"

    def violations(self, state: EVState, action: HybridAction) -> int:
        p = self.battery_power(state, action)
        if p is None or not np.isfinite(p):
            return 1
        b = self.spec.battery
        e = b.energy_after(state.battery_kwh, p, state.dt_h)
        tol = REL_TOL * b.energy_kwh + CHECK_TOL
        return int(e < b.e_min - tol or e > b.e_max + tol)


# ------------------------------------------------------------------------------------------------
# the spec
# ------------------------------------------------------------------------------------------------
@dataclass
class StationLogic:
    """Per-charger data the spec's features need besides the grid."""

    sell_price: np.ndarray  # (R,) per kWh
    tariff_max: float
    energy_scale_kwh: float
    laxity_scale_h: float
    max_wait_steps: int


_NO_LATENT = np.zeros(0)


class EVSpec(HybridSpec):
    """EV-station logic: assignment of waiting cars to chargers; one QP block over all set-points.

    Discrete features of a pair (car ``c``, charger ``r``), columns of :attr:`Candidates.features`:
    ``0`` bias (the assignment plugs a car in only where the score is positive), ``1`` how long the
    car has waited (fraction of the maximum wait), ``2`` the charger's power limit over the station's
    largest, ``3`` the fraction of the car's acceptance the charger can deliver, ``4`` the car's
    urgency (``1 - 2 laxity / laxity_scale``, clipped), ``5`` energy requested / energy scale,
    ``6`` the charger's unused power beyond what the car accepts / the largest limit.

    Continuous latent (5 entries ``w``), decoded per connected car ``i`` into the preliminary
    set-point ``v_i = clip(ub_i + K P (phi_i . w), 0, ub_i + K P)`` (``P`` the station's largest
    charger limit, ``K`` = :attr:`PRIORITY_GAIN`) with ``phi_i = (1, urgency, margin, remaining,
    departure rank)``: urgency as above, ``margin = 2 (price_i - tariff) / price_i - 1``,
    ``remaining = 2 E_rem / E_req - 1`` and the departure rank among the connected cars (``1`` the
    earliest, ``0`` the latest, ties share their mean; ``1`` for a single car); so the latent size does not depend on the
    station size. ``v`` may exceed ``ub``: where a grid row binds, the Euclidean projection cuts every
    car on it by the same amount (``x_i = min(ub_i, v_i - lambda a_i)``), so an overshoot ``v_i - ub_i``
    is a priority -- a car whose overshoot is larger by more than another's ``ub`` is served first.

    With a battery the continuous latent has a 6th entry ``w_b``: the battery's preferred power, ``w_b ub_b``
    for ``w_b >= 0`` and ``-w_b lb_b`` below (``[lb_b, ub_b]`` this step's range, :mod:`~.battery`; 0 idle,
    its prior entry 0). It is the block's last variable; where a row binds the projection moves it with the cars
    (a discharge frees the transformer, cable and voltage rows it shares with them).

    The latent is a correction to a default (:attr:`LATENT_PRIOR`, applied by
    :meth:`effective_latent` before the projection): ``z = 0`` plugs a waiting car into a compatible
    charger where the pair scores above 0 (large charger power, acceptance delivered, waited long;
    unused power, urgency and a large request count against it) and asks every connected car for
    more than full power, earliest departure first. The prior is the best constant latent that
    ``scripts/latent_ceiling.py evgrid/default --train-seeds 0-11 --init-std 0.3 --iters 10 --pop 16
    --elite 4`` found (training days only; rounded), searched around the hand-set default
    ``(0.5, 0, 0.3, 0.5, 0, 0, -0.5, 0, 0, 0, 0, 0.5)`` (best-matching charger, full power, earliest
    departure first). The policy learns state-dependent corrections; every latent, corrected or
    not, goes through the same projection, so feasibility does not depend on the prior.
    """

    n_features = N_FEATURES
    n_continuous = N_CONTINUOUS
    blocks_without_pairs = True  # the connected cars' powers are projected at every step
    #: latent added to the policy's before projecting (discrete weights, then continuous); see the class docstring
    LATENT_PRIOR = np.array([0.03, 0.36, 1.0, 0.37, -0.27, -0.24, -1.0,  0.47, -0.06, -0.13, -0.1, 0.5])
    latent_prior = LATENT_PRIOR
    #: overshoot of the preliminary set-point per unit of ``phi . w``, in units of the largest charger limit
    PRIORITY_GAIN = 4.0

    def __init__(self, grid: GridModel, info: StationLogic, battery: Battery | None = None) -> None:
        self.grid = grid
        self.info = info
        self.battery = battery
        self.nb = nb = 0 if battery is None else 1
        if nb != grid.nb:
            raise ValueError("EVSpec: the battery and the grid's battery column must come together")
        self.discrete = (Capacity(), Eligibility(), Availability(), Waiting())
        self.continuous = (CarPower(self), CarEnergy(self), ChargerPower(self), ChargerCurrent(self),
                           TransformerLimit(self), LineAmpacity(self), VoltageBand(self))
        #: the continuous constraints' size units (:data:`EXCESS_UNITS`, and the battery's with one)
        self.excess_units = dict(EXCESS_UNITS)
        if nb:  # the battery's preferred power is one more latent entry, 0 (idle) by default
            self.continuous += (BatteryPower(self), BatterySoc(self))
            self.excess_units.update(BATTERY_EXCESS_UNITS)
            self.n_continuous = N_CONTINUOUS + 1
            self.latent_prior = np.append(self.LATENT_PRIOR, 0.0)
        self._p_lim_max = float(np.max(grid.p_limit_kw))
        self._gain = self.PRIORITY_GAIN * self._p_lim_max
        self._tables = grid.block_tables(info.sell_price)  # the block kernel's constant arguments
        self._check_cache: tuple[Any, GridCheck] | None = None

    def effective_latent(self, z: np.ndarray) -> np.ndarray:
        """The latent the projection decodes: ``clip(LATENT_PRIOR + z, -1, 1)`` (``z`` sanitised first), as
        :meth:`Projector.project <cps_lirl.projection.projector.Projector.project>` adds :attr:`latent_prior`."""
        return sanitize_latent(z, self.latent_dim, self.latent_prior)

    # -- features ---------------------------------------------------------------------------------------
    def urgency(self, state: EVState, cars: np.ndarray, p_cap: np.ndarray) -> np.ndarray:
        """``1 - 2 laxity / laxity_scale`` clipped to [-1, 1]; laxity = time left - time to finish at ``p_cap``."""
        left_h = (state.departure[cars] - state.t) * state.dt_h
        need_h = state.energy_rem[cars] / np.maximum(p_cap, 1e-9)
        lax = left_h - need_h
        return np.clip(1.0 - 2.0 * lax / self.info.laxity_scale_h, -1.0, 1.0)

    def candidates(self, state: EVState) -> Candidates:
        """Every waiting car on every charger, with the features of the class docstring (one compiled call:
        it runs every step; :meth:`candidates_reference` is the definition, equal bit for bit)."""
        tasks, res, feats, free, slots = _candidate_numbers(
            state.waiting, state.t, state.dt_h, state.arrival, state.departure, state.energy_rem, state.energy_req,
            state.max_power, state.available, state.capacity, state.load, self.grid.p_limit_kw, self._p_lim_max,
            max(self.info.max_wait_steps, 1), self.info.laxity_scale_h, self.info.energy_scale_kwh)
        return Candidates(tasks, res, feats, SlotTable(free, slots), allow_unassigned=True)

    def candidates_reference(self, state: EVState) -> Candidates:
        """:meth:`candidates` written with numpy."""
        cars = np.flatnonzero(state.waiting)
        R = len(state.car_at)
        tasks = np.repeat(cars, R)
        res = np.tile(np.arange(R), len(cars))
        p_lim = self.grid.p_limit_kw[res]
        car_max = state.max_power[tasks]
        rate = np.minimum(p_lim, car_max)
        feats = np.empty((len(tasks), N_FEATURES))
        feats[:, 0] = 1.0
        feats[:, 1] = np.clip((state.t - state.arrival[tasks]) / max(self.info.max_wait_steps, 1), 0.0, 1.0)
        feats[:, 2] = p_lim / self._p_lim_max
        feats[:, 3] = rate / np.maximum(car_max, 1e-9)
        feats[:, 4] = self.urgency(state, tasks, rate)
        feats[:, 5] = np.clip(state.energy_req[tasks] / self.info.energy_scale_kwh, 0.0, 1.0)
        feats[:, 6] = np.maximum(p_lim - car_max, 0.0) / self._p_lim_max
        free = np.flatnonzero(state.available)
        slots = SlotTable(free, state.capacity[free] - state.load[free])
        return Candidates(tasks, res, feats, slots, allow_unassigned=True)

    # -- the continuous block -----------------------------------------------------------------------------
    def upper_bounds(self, state: EVState, car: np.ndarray) -> np.ndarray:
        """Upper bound of every charger's set-point given the car plugged into each (0 where none)."""
        has = car >= 0
        c = np.maximum(car, 0)
        ub = np.minimum(self.grid.p_limit_kw, np.minimum(state.max_power[c], state.energy_rem[c] / state.dt_h))
        return np.where(has, np.maximum(ub, 0.0), 0.0)

    def block_for(self, state: EVState, pairs: np.ndarray) -> Block | None:
        """The power block of the chargers with a car once ``pairs`` are executed (:func:`cars_after`), or None
        if none is plugged in.

        Its numbers come from one compiled kernel (it runs every step): the same bounds as
        :meth:`upper_bounds`, the rows of :meth:`GridModel.rhs`, the features of the class docstring.
        """
        return self._block(state, pairs, _NO_LATENT, 0)[0]

    def _block(self, state: EVState, pairs: np.ndarray, z_c: np.ndarray,
               dual_iter: int) -> tuple[Block | None, np.ndarray | None, FirstPaths | None]:
        """:meth:`block_for`, the block's decoded point at ``z_c`` (None with ``z_c`` empty) and the QP's first
        paths at it (None unless ``dual_iter`` > 0), from one kernel call."""
        if not (type(pairs) is np.ndarray and pairs.dtype == np.int64 and pairs.ndim == 2):
            pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
        rhs_base, base_abs_down, static, m, B, v_lo, C = self._tables
        if not 0 <= state.t < rhs_base.shape[0]:  # the kernel reads row t unchecked
            raise IndexError(f"EV block: step {state.t} outside the day's {rhs_base.shape[0]} steps")
        bat_lb, bat_ub = self.battery.bounds(state.battery_kwh, state.dt_h) if self.nb else (0.0, 0.0)
        numbers = _block_numbers(
            state.t, state.dt_h, state.tariff, state.car_at, state.waiting, pairs, state.energy_rem, state.max_power,
            state.energy_req, state.departure, rhs_base, base_abs_down, static, m, B, v_lo, self.info.laxity_scale_h,
            z_c, self._gain, dual_iter, C, bat_lb, bat_ub)
        return self._made_block(state.t, numbers, z_c.shape[0] > 0, bat_lb, bat_ub)

    def _made_block(self, t: int, numbers: tuple, decoded: bool, bat_lb: float,
                    bat_ub: float) -> tuple[Block | None, np.ndarray | None, FirstPaths | None]:
        """The block, its decoded point and first paths (as :meth:`_block` returns them) from
        :func:`_block_numbers`' ``(ints, floats, bad, viol, ok, path, pull)`` at step ``t`` (``decoded``: a latent
        was given)."""
        ints, floats, bad, viol, ok, path, pull = numbers
        n = ints.shape[1]
        if n == 0:
            return None, None, None
        if bad:
            raise ValueError(f"EV block at step {t}: " + ("a bound is not finite" if bad == 1 else "lb > ub"))
        lb, ub, anchor, b, A, phi, v, x = _unpack_block_py(floats, n, self._tables[3])
        gain = self._gain
        if self.nb:  # the cars' variables, then the battery's (label "battery": its index in the block)
            k = n - 1

            def decoder(z: np.ndarray, _phi=phi[:k], _ub=ub[:k], _g=gain, _lo=bat_lb, _hi=bat_ub) -> np.ndarray:
                z = as_vector(z)
                return np.append(_decode_powers(_phi, _ub, _g, z), _decode_battery(_lo, _hi, z[N_CONTINUOUS]))

            blk = Block.from_kernel(("evgrid+battery", n), lb, ub, A, b, anchor, decoder,
                                    {"chargers": ints[0], "cars": ints[1][:k], "phi": phi, "battery": k})
        else:
            def decoder(z: np.ndarray, _phi=phi, _ub=ub, _g=gain) -> np.ndarray:
                return _decode_powers(_phi, _ub, _g, as_vector(z))

            # views of the packed numbers (see _block_numbers)
            blk = Block.from_kernel(("evgrid", n), lb, ub, A, b, anchor, decoder,
                                    {"chargers": ints[0], "cars": ints[1], "phi": phi})
        if not decoded:
            return blk, None, None
        first = None if path == _FIRST_PATHS_NOT_RUN else FirstPaths.from_kernel(x, viol, ok, path, pull)
        return blk, v, first

    def choice_and_blocks(self, state: EVState, z: np.ndarray, offset: np.ndarray, cands: Candidates,
                          feasible: np.ndarray, scores_in: np.ndarray, keys: np.ndarray, vals: np.ndarray,
                          shortcut: bool, dual_iter: int) -> tuple:
        """The projector's fused front (see :class:`~cps_lirl.projection.projector.Projector`): its
        :func:`~cps_lirl.projection.projector.latent_choice` on these arguments and, where the shortcut decided the
        pairs, :meth:`decoded_blocks` of them at the sanitised latent, in one compiled call
        (:func:`~cps_lirl.domains.evgrid.kernels._front_numbers`). Returns ``(z, n_feasible, chosen, pairs, done,
        decoded)``: ``latent_choice``'s numbers, and the decoded blocks (None where not ``done``)."""
        rhs_base, base_abs_down, static, m, B, v_lo, C = self._tables
        if not 0 <= state.t < rhs_base.shape[0]:  # the kernel reads row t unchecked
            raise IndexError(f"EV block: step {state.t} outside the day's {rhs_base.shape[0]} steps")
        bat_lb, bat_ub = self.battery.bounds(state.battery_kwh, state.dt_h) if self.nb else (0.0, 0.0)
        out = _front_numbers(
            z, offset, N_FEATURES, feasible, cands.tasks, cands.resources, cands.features, scores_in, keys, vals,
            bool(cands.allow_unassigned), shortcut, state.t, state.dt_h, state.tariff, state.car_at, state.waiting,
            state.energy_rem, state.max_power, state.energy_req, state.departure, rhs_base, base_abs_down, static, m,
            B, v_lo, self.info.laxity_scale_h, self._gain, dual_iter, C, bat_lb, bat_ub)
        zz, n_feasible, chosen, pairs, done = out[:5]
        if not done:
            return zz, n_feasible, chosen, pairs, done, None
        blk, v, first = self._made_block(state.t, out[5:], True, bat_lb, bat_ub)
        return zz, n_feasible, chosen, pairs, done, [] if blk is None else [DecodedBlock(blk, v, first)]

    def blocks(self, state: EVState, pairs: np.ndarray) -> list[Block]:
        blk = self.block_for(state, pairs)
        return [] if blk is None else [blk]

    def decoded_blocks(self, state: EVState, pairs: np.ndarray, z_c: np.ndarray,
                       dual_iter: int = 0) -> list[DecodedBlock]:
        """:meth:`blocks` with the decoded point (equal to ``Block.decode``) and, with ``dual_iter`` > 0, the QP's
        first paths, computed in the same kernel call."""
        z_c = as_vector(z_c)
        if z_c.shape[0] < self.n_continuous:
            raise ValueError(f"EV block needs {self.n_continuous} continuous latent entries, latent has {z_c.shape[0]}")
        blk, v, first = self._block(state, pairs, z_c, int(dual_iter))
        return [] if blk is None else [DecodedBlock(blk, v, first)]

    # -- the exact check ----------------------------------------------------------------------------------
    def grid_check(self, state: EVState, p_kw: np.ndarray) -> GridCheck:
        """Nonlinear flow and grid violation counts of executed set-points (cached for the last call); with a
        battery, its power after the chargers' (left out: 0)."""
        key = (id(state), state.t, np.asarray(p_kw, dtype=np.float64).tobytes())
        if self._check_cache is not None and self._check_cache[0] == key:
            return self._check_cache[1]
        res = self.grid.check(state.t, p_kw)
        self._check_cache = (key, res)
        return res


# ------------------------------------------------------------------------------------------------
# how far past a limit (violation sizes) and what a charger can deliver (power limits)
# ------------------------------------------------------------------------------------------------
#: the unit a violation's size is measured in, per continuous constraint (the discrete ones are counts only)
EXCESS_UNITS = {"car_power": "kW", "car_energy": "kWh", "charger_power": "kW", "charger_current": "A",
                "transformer": "kVA", "line_ampacity": "A", "voltage": "pu"}


class Excess(NamedTuple):
    """The largest excess of one constraint in one executed step: ``amount`` in ``unit`` past the limit, at
    ``index`` (a charger for the car and charger rows, a bus for the voltage, the branch's child bus for a line,
    -1 for the transformer)."""

    amount: float
    unit: str
    index: int


def _worst(excess: np.ndarray) -> tuple[float, int]:
    ex = np.where(np.isnan(excess), np.inf, excess)
    k = int(np.argmax(ex))
    return float(ex[k]), k


def violation_excess(spec: EVSpec, state: EVState, action: HybridAction, names: Any = None) -> dict[str, Excess]:
    """The size of each continuous violation of ``action`` (executed set-points ``action.x[0]``, kW per charger):
    ``car_power`` ``max(p - car max, -p)`` [kW], ``car_energy`` ``p dt - E_rem`` [kWh], ``charger_power``
    ``p - rated`` [kW], ``charger_current`` ``I - I_max`` [A] with ``I = P / (sqrt(3) V_nom v_bus pf)`` at the
    exact bus voltage, ``transformer`` ``|S| - kVA`` [kVA] (exact flow, losses included), ``line_ampacity``
    ``|I| - ampacity`` [A], ``voltage`` ``max(v_lo - v, v - v_hi)`` [pu]. Only the constraints in ``names`` (all
    of :data:`EXCESS_UNITS` when None) are sized; an amount <= 0 means the limit holds (the caller asks for the
    constraints the checker counted). With a battery (its power after the chargers' in ``action.x[0]``) also
    ``battery_power`` ``|p_b| - power_kw`` [kW] and ``battery_soc`` the stored energy after the step outside
    ``[E_min, E_max]`` [kWh]."""
    units = spec.excess_units
    names = units if names is None else [n for n in names if n in units]
    out: dict[str, Excess] = {}
    p_all = _PowerConstraint.power(state, action, spec.nb)
    R = len(state.car_at)
    if p_all.shape[0] != R + spec.nb:
        return {n: Excess(float("inf"), units[n], -1) for n in names}
    p = p_all[:R]
    g = spec.grid
    car = cars_after(state, action.pairs)
    has, c = car >= 0, np.maximum(car, 0)
    chk = spec.grid_check(state, np.where(np.isfinite(p_all), p_all, 0.0)) if any(
        n in ("charger_current", "transformer", "line_ampacity", "voltage") for n in names) else None
    for n in names:
        if n in BATTERY_EXCESS_UNITS:
            b, pb = spec.battery, float(p_all[R])
            if not np.isfinite(pb):
                amount = float("inf")
            elif n == "battery_power":
                amount = abs(pb) - b.power_kw
            else:
                e = b.energy_after(state.battery_kwh, pb, state.dt_h)
                amount = max(b.e_min - e, e - b.e_max)
            out[n] = Excess(amount, units[n], -1)
            continue
        if n == "car_power":
            lim = np.where(has, state.max_power[c], 0.0)
            amount, k = _worst(np.maximum(p - lim, -p))
        elif n == "car_energy":
            amount, k = _worst(np.where(has, p * state.dt_h - state.energy_rem[c], -np.inf))
        elif n == "charger_power":
            amount, k = _worst(p - g.ch.max_power_kw)
        elif n == "charger_current":
            amount, k = _worst(chk.charger_current_a - g.ch.max_current_a)
        elif n == "transformer":
            amount, k = chk.transformer_kva - g.kva, -1
        elif n == "line_ampacity":
            f = g.feeder
            amp = np.where(np.isfinite(f.ampacity_a), f.ampacity_a, np.nan)
            ex = np.where(np.isfinite(chk.line_loading), (chk.line_loading - 1.0) * amp, -np.inf)
            ex[g.tb] = -np.inf
            amount, k = _worst(ex)
        else:  # voltage
            vm = chk.flow.v_mag
            ex = np.maximum(g.v_lo - vm, vm - g.v_hi)
            ex[0] = -np.inf  # the slack
            amount, k = _worst(ex)
        out[n] = Excess(amount, units[n], k)
    return out


class ChargerLimit(NamedTuple):
    """What one charger can deliver, and what the projection allows it (:func:`charger_power_limits`)."""

    rated_kw: float  # the station file's max_power_kw
    rated_a: float  # max_current_a (per phase)
    power_factor: float
    kw_at_slack: float  # rated_a carries this at the slack voltage v0 (the highest any bus reaches)
    kw_at_band_low: float  # ... and this at the band's lowest voltage v_lo
    limit_kw: float  # the projection's cap: min(rated_kw, kw_at_band_low)
    v_needed_pu: float  # the bus voltage at which rated_a carries rated_kw
    reachable: bool  # rated_kw <= kw_at_slack: some voltage in the feeder lets the charger reach it
    note: str  # empty where limit_kw == rated_kw; otherwise why not, with the numbers


def charger_power_limits(grid: GridModel, ids: Any = None) -> list[ChargerLimit]:
    """Each charger's power limit from its rated power and current, and why it falls short of the rating.

    A three-phase charger at rated current ``I`` and power factor ``pf`` draws ``P = sqrt(3) V_nom v I pf``
    at bus voltage ``v`` [pu] (``V_nom`` line-to-line, kV). The exact check (:class:`ChargerCurrent`) allows
    ``I`` at the bus voltage of the exact flow. The projection's rows are linear in the set-points, so it
    caps a charger at ``min(rated kW, sqrt(3) V_nom v_lo I pf)``: the band's lowest voltage is the only one
    it can guarantee at the charger's bus (the voltage rows keep every bus >= ``v_lo``), so the cap is safe
    at any voltage the projection allows. Loads only lower the voltage below the slack's ``v0``, so a
    rating with ``sqrt(3) V_nom v0 I pf`` < rated kW is never reached by any controller. An "11 kW / 16 A"
    charger at pf 0.99 on 0.4 kV: ``16 A`` carry 10.97 kW at 1.00 pu and 10.43 kW at 0.95 pu; the projection
    caps it at 10.43 kW, the rated 11 kW would need 1.002 pu.
    """
    ch = grid.ch
    v_kv = grid.feeder.v_base_kv
    out = []
    for i in range(len(ch.bus)):
        rated, amps, pf = float(ch.max_power_kw[i]), float(ch.max_current_a[i]), float(ch.power_factor[i])
        per_pu = SQRT3 * v_kv * amps * pf
        at_v0, at_lo = per_pu * grid.v0, per_pu * grid.v_lo
        limit = float(grid.p_limit_kw[i])
        need = rated / per_pu
        reach = rated <= at_v0 * (1 + 1e-12)
        name = f"{ids[i]}: " if ids is not None else ""
        note = ""
        if limit < rated * (1 - 1e-12):
            head = (f"{name}{rated:g} kW needs {rated / (SQRT3 * v_kv * pf * grid.v0):.2f} A at {v_kv * 1000:g} V "
                    f"x {grid.v0:g} pu and pf {pf:g}, rated {amps:g} A: ")
            if not reach:
                note = (head + f"never reachable (at most {at_v0:.2f} kW at the slack's {grid.v0:g} pu, the highest "
                        f"voltage in the feeder); the projection caps it at {limit:.2f} kW ({amps:g} A at the band's "
                        f"lowest {grid.v_lo:g} pu, safe at any voltage in the band)")
            else:
                note = (head + f"reached only at a bus voltage >= {need:.4f} pu; the projection caps it at "
                        f"{limit:.2f} kW ({amps:g} A at the band's lowest {grid.v_lo:g} pu, safe at any voltage in "
                        "the band)")
        out.append(ChargerLimit(rated, amps, pf, at_v0, at_lo, limit, need, reach, note))
    return out


def full_power(block: Block, x: np.ndarray, n_chargers: int) -> np.ndarray:
    """A block point scattered into the vector of every charger's set-point (0 where no car); with a battery pass
    ``n_chargers + 1``: its power is the last entry."""
    p = np.zeros(n_chargers)
    p[block.label["chargers"]] = x
    return p


__all__ = [
    "EXCESS_UNITS", "CarEnergy", "CarPower", "ChargerCurrent", "ChargerLimit", "ChargerPower", "EVSpec", "EVState",
    "Excess", "LineAmpacity", "StationLogic", "TransformerLimit", "VoltageBand", "Waiting", "cars_after",
    "charger_power_limits", "full_power", "violation_excess",
]
