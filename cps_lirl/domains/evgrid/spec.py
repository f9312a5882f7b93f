"""EV-charging logic: which car may take which charger, and the grid limits on the power set-points.

Declared once, read by the projector (masks, rows) and by the independent checker (``violations``).

Discrete (per decision step, a linear assignment of waiting cars to chargers):
    ``capacity`` (a charger holds one car), ``eligibility`` (connector compatibility), ``availability``
    (a charger out of service takes nothing) -- the generic constraints of :mod:`cps_lirl.logic.constraints`
    reading ``load``/``capacity``/``available``/``task_type``/``eligible`` from :class:`EVState` -- and
    ``waiting`` (only a car that is waiting now may be plugged in, once).

Continuous (one block over the power set-points of every connected car, in kW, grid side):
    ``car_power`` (the car's own maximum, and 0 where no car is plugged in), ``car_energy`` (no more than
    the energy still requested), ``charger_power`` (rated power), ``charger_current`` (rated current at
    the bus voltage), ``transformer`` (apparent power <= kVA), ``line_ampacity`` (every cable's thermal
    current), ``voltage`` (every bus within the band, default [0.95, 1.05] pu).

How the grid limits become linear rows, and the margin that makes them safe under the exact flow
----------------------------------------------------------------------------------------------------
The projection uses LinDistFlow (:class:`~cps_lirl.domains.evgrid.feeder.Feeder`); the checker solves the
nonlinear backward/forward sweep.  LinDistFlow drops the losses, and every term it drops *lowers*
voltages and *raises* flows, so each row carries a margin computed from bounds on the branch currents
(``i_max`` per branch = the smaller of the branch's own limit and ``(sum(|S| of what hangs below) + the
losses strictly below with every branch at its limit) / v_lo`` with the set-points at their upper bounds):

* voltage, bus ``j``: ``U_lin_j - du_j >= v_lo^2`` with ``du`` from
  :meth:`~cps_lirl.domains.evgrid.feeder.Feeder.linearisation_error_bound` (``2 (r dP + x dQ)`` of the losses
  below each branch on the path, plus ``|z|^2 i_max^2``).  Only leaf buses need a row: with loads only,
  a child's linear voltage and margin are never better than its parent's.  The upper band needs no row:
  the exact voltage is below the linear one, which is below the slack's.
* line ``l``: ``|S_lin_l| <= v_lo * I_amp_l - |dS_down_l|`` (receiving-end power of the branch = loads
  below + losses below; its current is that over the child voltage, which the voltage rows keep
  ``>= v_lo``).
* transformer: ``|S_lin| <= S_rated - |dS_total|`` (the slack delivers the loads plus every loss).
* ``|S| <= c`` is a disc; it is replaced by an *inscribed* polygon: facets ``cos(t) P + sin(t) Q <=
  cos(w / 2) c`` whose arcs (width ``w <= 15 deg``) cover the range of power-factor angles the loads
  below can produce (one exact facet when they all share one power factor).
* charger current: ``P_i / pf_i <= sqrt(3) V_nom v_lo I_max_i`` (a bound on ``P_i``), safe because the bus
  voltage is ``>= v_lo``.
* every row also keeps ``safety_pu`` (1e-6 pu) of slack against rounding in the sweep.

Soundness: along ``lambda * x`` for ``lambda`` from 0 (strictly feasible: checked when the station
loads) to 1 the exact currents and voltages move continuously; while every exact limit holds the
current bounds hold, so each exact quantity stays within its linear value plus margin, i.e. strictly
inside its limit -- no limit can be reached first.  ``tests/test_evgrid_env.py`` checks this against the
sweep for hostile latents and for LP vertices that push single rows to their bounds.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cps_lirl.logic.constraints import Availability, Capacity, Eligibility
from cps_lirl._jit import njit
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
    _bounds_error,
    as_vector,
)
from cps_lirl.domains.evgrid.feeder import SQRT3, Feeder
from cps_lirl.projection.projector import sanitize_latent
from cps_lirl.projection.qp import FirstPaths, first_paths_kernel

#: widest arc (degrees) one facet of a linearised apparent-power disc may cover
MAX_FACET_ARC_DEG = 15.0
#: slack every grid row keeps against rounding (per unit)
SAFETY_PU = 1e-6
#: relative tolerance of the checker on physical limits (the sweep converges to 1e-12 pu)
REL_TOL = 1e-7

N_FEATURES = 7
N_CONTINUOUS = 5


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


def cars_after(state: EVState, pairs: np.ndarray) -> np.ndarray:
    """Car plugged into each charger once ``pairs`` are executed (pairs onto busy chargers are ignored)."""
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    return _cars_after(state.car_at, state.waiting, pairs)


@njit
def _cars_after(car_at: np.ndarray, waiting: np.ndarray, pairs: np.ndarray) -> np.ndarray:
    """:func:`cars_after` (compiled; the block kernel calls it too): pair ``(c, r)`` plugs car ``c`` into
    charger ``r`` when ``r`` is free, ``c`` is waiting and not plugged in elsewhere; in the pairs' order."""
    car = car_at.copy()
    R, T = car.shape[0], waiting.shape[0]
    for k in range(pairs.shape[0]):
        c, r = pairs[k, 0], pairs[k, 1]
        if not (0 <= r < R and car[r] < 0 and 0 <= c < T and waiting[c]):
            continue
        plugged = False
        for q in range(R):
            if car[q] == c:
                plugged = True
                break
        if not plugged:
            car[r] = c
    return car


# ------------------------------------------------------------------------------------------------
# the linearised grid
# ------------------------------------------------------------------------------------------------
@dataclass
class ChargerData:
    """What the logic needs about the chargers (arrays over chargers)."""

    bus: np.ndarray  # (R,) bus index
    power_factor: np.ndarray  # (R,)
    max_power_kw: np.ndarray  # (R,) rated power
    max_current_a: np.ndarray  # (R,) rated current (per phase, three-phase)

    @property
    def tan_phi(self) -> np.ndarray:
        pf = self.power_factor
        return np.sqrt(np.maximum(1.0 - pf ** 2, 0.0)) / pf


def _facets(angles: np.ndarray, max_arc_deg: float = MAX_FACET_ARC_DEG) -> tuple[np.ndarray, float]:
    """Normals of an inscribed polygon covering the angle range of ``angles`` and its shrink ``cos(w/2)``."""
    lo, hi = float(np.min(angles)), float(np.max(angles))
    span = hi - lo
    n = max(1, int(np.ceil(span / np.deg2rad(max_arc_deg) - 1e-12)))
    w = span / n
    theta = lo + (np.arange(n) + 0.5) * w
    return theta, float(np.cos(w / 2.0))


@dataclass
class GridCheck:
    """The nonlinear flow of one executed step and its limit violations."""

    flow: Any
    transformer_kva: float
    transformer_kw: float
    transformer_kvar: float
    v_min: float
    v_max: float
    line_loading: np.ndarray  # (B,) |I| / ampacity per branch (nan where no limit)
    charger_current_a: np.ndarray  # (R,)
    counts: dict[str, int] = field(default_factory=dict)


@njit
def _margins_kernel(s_down: np.ndarray, i_cap: np.ndarray, loss_cap_below: np.ndarray, v_lo: float,
                    shrink: np.ndarray, Mp: np.ndarray, Mq: np.ndarray) -> np.ndarray:
    """:meth:`GridModel.margins` from ``s_down`` (|S| at or below every branch): ``shrink * hypot(Mp i^2, Mq i^2)``
    with ``i = min(i_cap, (s_down + loss_cap_below) / v_lo)``; plain loops (the matrices are a few dozen
    entries a side, where a BLAS call costs more than its arithmetic)."""
    B = s_down.shape[0]
    i2 = np.empty(B)
    for j in range(B):
        i = min(i_cap[j], (s_down[j] + loss_cap_below[j]) / v_lo)
        i2[j] = i * i
    m = Mp.shape[0]
    out = np.empty(m)
    for k in range(m):
        p = 0.0
        q = 0.0
        for j in range(B):
            p += Mp[k, j] * i2[j]
            q += Mq[k, j] * i2[j]
        out[k] = shrink[k] * np.hypot(p, q)
    return out


def pack_block_static(p_limit_kw: np.ndarray, sell_price: np.ndarray, A_full: np.ndarray, K_ub: np.ndarray,
                      i_cap: np.ndarray, loss_cap_below: np.ndarray, shrink: np.ndarray, Mp: np.ndarray,
                      Mq: np.ndarray) -> np.ndarray:
    """The block kernel's constant arrays (``R`` chargers, ``m`` rows, ``B`` branches: ``(R,) (R,) (m, R) (B, R)
    (B,) (B,) (m,) (m, B) (m, B)``) in one float64 buffer, row-major, in this order (:func:`_unpack_static`)."""
    return np.concatenate([np.asarray(a, dtype=np.float64).ravel() for a in
                           (p_limit_kw, sell_price, A_full, K_ub, i_cap, loss_cap_below, shrink, Mp, Mq)])


@njit
def _unpack_static(static: np.ndarray, R: int, m: int, B: int):
    """Views of :func:`pack_block_static`'s buffer."""
    o = 0
    p_limit_kw = static[o:o + R]
    o += R
    sell_price = static[o:o + R]
    o += R
    A_full = static[o:o + m * R].reshape((m, R))
    o += m * R
    K_ub = static[o:o + B * R].reshape((B, R))
    o += B * R
    i_cap = static[o:o + B]
    o += B
    loss_cap_below = static[o:o + B]
    o += B
    shrink = static[o:o + m]
    o += m
    Mp = static[o:o + m * B].reshape((m, B))
    o += m * B
    Mq = static[o:o + m * B].reshape((m, B))
    return p_limit_kw, sell_price, A_full, K_ub, i_cap, loss_cap_below, shrink, Mp, Mq


@njit
def _block_buffer_size(n: int, m: int) -> int:
    """Entries of :func:`_block_numbers`' float buffer for ``n`` chargers with a car and ``m`` rows (the parts of
    :func:`_unpack_block`)."""
    return 5 * n + m + m * n + n * N_CONTINUOUS


@njit
def _unpack_block(out: np.ndarray, n: int, m: int):
    """Views of :func:`_block_numbers`' float buffer, the one definition of its layout (the kernel fills them,
    :meth:`EVSpec._block` reads them): ``lb, ub, anchor`` (``n`` each), ``b`` (``m``), ``A`` (``m x n``, row-major),
    ``phi`` (``n x 5``), ``v, x`` (``n`` each), in this order."""
    o = 0
    lb = out[o:o + n]
    o += n
    ub = out[o:o + n]
    o += n
    anchor = out[o:o + n]
    o += n
    b = out[o:o + m]
    o += m
    A = out[o:o + m * n].reshape((m, n))
    o += m * n
    phi = out[o:o + n * N_CONTINUOUS].reshape((n, N_CONTINUOUS))
    o += n * N_CONTINUOUS
    v = out[o:o + n]
    o += n
    x = out[o:o + n]
    return lb, ub, anchor, b, A, phi, v, x


#: :func:`_unpack_block` as plain Python, for the views on the Python side (a compiled call costs more than the slices)
_unpack_block_py = getattr(_unpack_block, "py_func", _unpack_block)

#: the path code :func:`_block_numbers` returns where it did not run the QP's first paths (no :class:`~cps_lirl.projection.qp.QPPath`)
_FIRST_PATHS_NOT_RUN = -1


@njit
def _block_numbers(t: int, dt_h: float, tariff: float, car_at: np.ndarray, waiting: np.ndarray, pairs: np.ndarray,
                   energy_rem: np.ndarray, max_power: np.ndarray, energy_req: np.ndarray, departure: np.ndarray,
                   rhs_base: np.ndarray, base_abs_down: np.ndarray, static: np.ndarray, m: int, B: int, v_lo: float,
                   laxity_scale_h: float, z_c: np.ndarray, gain: float, dual_iter: int):
    """The numbers of :meth:`EVSpec.block_for` for the ``n`` chargers with a car once ``pairs`` are executed
    (:func:`cars_after`), packed (every returned array costs a microsecond to hand back):
    ``(ints, floats, bad, viol, ok, path, pull)`` with ``ints = [cols; cars]`` (``(2, n)``: the chargers and the
    car at each), ``floats`` the buffer of :func:`_unpack_block` (``lb, ub, anchor, b, A, phi, v, x``; views of it
    make the block; ``v`` is the block's decoded point :func:`_decode_powers` at ``z_c``, unused with ``z_c``
    empty; ``x, viol, ok, path, pull`` are the QP's first paths
    (:func:`~cps_lirl.projection.qp.first_paths_kernel`) at ``v`` with ``dual_iter`` > 0 and ``z_c`` given, else
    ``path`` is ``_FIRST_PATHS_NOT_RUN``), ``bad`` the bound check of :func:`~cps_lirl.logic.spec.Block` (0:
    finite and ``lb <= ub``).

    Compiled: it runs every step, where unboxing each array argument costs about a microsecond too, so the
    station's constant arrays come packed in ``static`` (:func:`pack_block_static`); ``rhs_base`` and
    ``base_abs_down`` are :class:`GridModel`'s ``(steps, m)`` / ``(steps, B)`` tables, read at row ``t``.
    """
    R = car_at.shape[0]
    p_limit_kw, sell_price, A_full, K_ub, i_cap, loss_cap_below, shrink, Mp, Mq = _unpack_static(static, R, m, B)
    rhs_base_t, base_abs_down_t = rhs_base[t], base_abs_down[t]
    car = _cars_after(car_at, waiting, pairs)
    n = 0
    for r in range(R):
        n += car[r] >= 0
    ints = np.empty((2, n), dtype=np.int64)
    out = np.empty(_block_buffer_size(n, m))
    lb, ub, anchor, b, A, phi, v, x = _unpack_block(out, n, m)
    c = 0
    for r in range(R):
        if car[r] >= 0:
            ints[0, c] = r
            ints[1, c] = car[r]
            lb[c] = 0.0
            ub[c] = max(min(p_limit_kw[r], min(max_power[car[r]], energy_rem[car[r]] / dt_h)), 0.0)
            c += 1
    cols, cars = ints[0], ints[1]
    for k in range(m):
        for c in range(n):
            A[k, c] = A_full[k, cols[c]]
    s_down = base_abs_down_t.copy()  # + K_ub @ ub over the connected chargers only
    for j in range(B):
        for c in range(n):
            s_down[j] += K_ub[j, cols[c]] * ub[c]
    margin = _margins_kernel(s_down, i_cap, loss_cap_below, v_lo, shrink, Mp, Mq)
    for k in range(m):
        b[k] = rhs_base_t[k] - margin[k]
    tau = 1.0  # the anchor tau ub with tau half the largest step from 0 towards ub that the rows allow
    for k in range(m):
        au = 0.0  # (A ub)_k
        for c in range(n):
            au += A[k, c] * ub[c]
        if au > 0.0:
            tau = min(tau, b[k] / au)
    tau *= 0.5
    for c in range(n):
        anchor[c] = tau * ub[c]
    for c in range(n):
        d = departure[cars[c]]
        rem = energy_rem[cars[c]]
        lax = (d - t) * dt_h - rem / max(ub[c], 1e-9)
        phi[c, 0] = 1.0
        phi[c, 1] = 1.0 - 2.0 * lax / laxity_scale_h
        price = sell_price[cols[c]]
        phi[c, 2] = 2.0 * (price - tariff) / max(price, 1e-9) - 1.0  # the sale's margin over the tariff
        phi[c, 3] = 2.0 * rem / max(energy_req[cars[c]], 1e-9) - 1.0
        if n > 1:  # departure rank: +1 earliest .. -1 latest (ties share the mean rank)
            less = 0
            same = 0  # cars at the same departure step, this one included
            for e in range(n):
                de = departure[cars[e]]
                if de < d:
                    less += 1
                elif de == d:
                    same += 1
            phi[c, 4] = 1.0 - (less + 0.5 * (same - 1)) / (n - 1)
        else:
            phi[c, 4] = 1.0
        for j in range(N_CONTINUOUS):
            phi[c, j] = min(max(phi[c, j], -1.0), 1.0)
    bad = _bounds_error(lb, ub)
    viol, ok, path, pull = np.inf, False, _FIRST_PATHS_NOT_RUN, 0.0
    if z_c.shape[0] >= N_CONTINUOUS:
        v[:] = _decode_powers(phi, ub, gain, z_c)
        if dual_iter > 0 and bad == 0 and n > 0:
            xf, viol, ok, path, pull = first_paths_kernel(v, A, b, lb, ub, anchor, dual_iter)
            x[:] = xf
    else:
        v[:] = 0.0
    if path == _FIRST_PATHS_NOT_RUN:
        x[:] = v
    return ints, out, bad, viol, ok, path, pull


@njit
def _candidate_numbers(waiting: np.ndarray, t: int, dt_h: float, arrival: np.ndarray, departure: np.ndarray,
                       energy_rem: np.ndarray, energy_req: np.ndarray, max_power: np.ndarray, available: np.ndarray,
                       capacity: np.ndarray, load: np.ndarray, p_limit_kw: np.ndarray, p_lim_max: float,
                       max_wait: int, laxity_scale_h: float, energy_scale_kwh: float):
    """The arrays of :meth:`EVSpec.candidates`: ``(tasks, resources, features, free chargers, their free
    slots)``, each feature computed as :meth:`EVSpec.candidates_reference` does."""
    T, R = waiting.shape[0], p_limit_kw.shape[0]
    nw = 0
    for c in range(T):
        nw += waiting[c]
    tasks = np.empty(nw * R, dtype=np.int64)
    res = np.empty(nw * R, dtype=np.int64)
    feats = np.empty((nw * R, N_FEATURES))
    k = 0
    for c in range(T):
        if not waiting[c]:
            continue
        car_max = max_power[c]
        wait = min(max((t - arrival[c]) / max_wait, 0.0), 1.0)
        left_h = (departure[c] - t) * dt_h
        req = min(max(energy_req[c] / energy_scale_kwh, 0.0), 1.0)
        for r in range(R):
            p_lim = p_limit_kw[r]
            rate = min(p_lim, car_max)
            tasks[k] = c
            res[k] = r
            feats[k, 0] = 1.0
            feats[k, 1] = wait
            feats[k, 2] = p_lim / p_lim_max
            feats[k, 3] = rate / max(car_max, 1e-9)
            lax = left_h - energy_rem[c] / max(rate, 1e-9)
            feats[k, 4] = min(max(1.0 - 2.0 * lax / laxity_scale_h, -1.0), 1.0)
            feats[k, 5] = req
            feats[k, 6] = max(p_lim - car_max, 0.0) / p_lim_max
            k += 1
    nf = 0
    for r in range(R):
        nf += available[r]
    free = np.empty(nf, dtype=np.int64)
    slots = np.empty(nf, dtype=np.int64)
    j = 0
    for r in range(R):
        if available[r]:
            free[j] = r
            slots[j] = capacity[r] - load[r]
            j += 1
    return tasks, res, feats, free, slots


@njit
def _decode_powers(phi: np.ndarray, ub: np.ndarray, gain: float, z_c: np.ndarray) -> np.ndarray:
    """The block's decoder (see :class:`EVSpec`): ``clip(ub + gain (phi . w), 0, ub + gain)``, ``w = z_c[:5]``."""
    n = ub.shape[0]
    v = np.empty(n)
    for i in range(n):
        s = 0.0
        for j in range(N_CONTINUOUS):
            s += phi[i, j] * z_c[j]
        x = ub[i] + gain * s
        hi = ub[i] + gain
        v[i] = 0.0 if x < 0.0 else (hi if x > hi else x)
    return v


class GridModel:
    """Linear rows over the chargers' power set-points, their state-dependent right-hand sides, and the exact check.

    Args:
        feeder: the radial network (bus 0 = slack behind the transformer).
        chargers: charger arrays.
        transformer_branch: bus index of the transformer's low-voltage side (its branch is the transformer).
        transformer_kva: rating.
        v0: slack voltage [pu].
        v_band: ``(v_lo, v_hi)`` [pu].
        base_p_kw, base_q_kvar: ``(steps, B)`` base load of every bus at every step.
        safety_pu: extra slack per row.
    """

    def __init__(self, feeder: Feeder, chargers: ChargerData, transformer_branch: int, transformer_kva: float,
                 v0: float, v_band: tuple[float, float], base_p_kw: np.ndarray, base_q_kvar: np.ndarray,
                 safety_pu: float = SAFETY_PU) -> None:
        self.feeder = f = feeder
        self.ch = chargers
        self.tb = int(transformer_branch)
        self.kva = float(transformer_kva)
        self.v0 = float(v0)
        self.v_lo, self.v_hi = float(v_band[0]), float(v_band[1])
        self.safety = float(safety_pu)
        S = f.s_base_kva
        self.base_p = np.asarray(base_p_kw, dtype=np.float64) / S  # (steps, B) pu
        self.base_q = np.asarray(base_q_kvar, dtype=np.float64) / S
        R = len(chargers.bus)
        self.R = R
        bus = chargers.bus
        tphi = chargers.tan_phi
        self.tan_phi = tphi
        # charger power limit from its current at the lowest admissible voltage (kW, V in kV)
        self.p_current_kw = SQRT3 * f.v_base_kv * self.v_lo * chargers.max_current_a * chargers.power_factor
        self.p_limit_kw = np.minimum(chargers.max_power_kw, self.p_current_kw)
        # injection maps: charger kW -> bus p, q [pu]
        Ep = np.zeros((f.n_bus, R))
        Ep[bus, np.arange(R)] = 1.0 / S
        Eq = Ep * tphi[None, :]
        self._Ep, self._Eq = Ep, Eq
        # angle of every device, per bus (chargers and the base load whenever it is non-zero)
        dev_angles: list[list[float]] = [[] for _ in range(f.n_bus)]
        for i in range(R):
            dev_angles[bus[i]].append(float(np.arctan(tphi[i])))
        bp, bq = self.base_p, self.base_q
        for j in range(f.n_bus):
            on = (bp[:, j] > 0) | (bq[:, j] > 0)
            if on.any():
                ang = np.arctan2(bq[on, j], bp[on, j])
                dev_angles[j] += [float(ang.min()), float(ang.max())]
        rows_A: list[np.ndarray] = []
        self.kind: list[tuple] = []
        # constant part of each row's rhs: ("trafo"|"line", shrink, index) or ("volt", leaf)
        self._row_meta: list[tuple] = []
        # transformer facets
        all_ang = np.array([a for lst in dev_angles for a in lst]) if any(dev_angles) else np.zeros(1)
        theta, shrink = _facets(all_ang)
        for th in theta:
            rows_A.append((np.cos(th) * Ep.sum(0) + np.sin(th) * Eq.sum(0)))
            self.kind.append(("transformer", float(th)))
            self._row_meta.append(("trafo", shrink, np.cos(th), np.sin(th), -1))
        # line facets (branches with a finite ampacity that carry at least one charger)
        self.lines = []
        for l in range(1, f.n_bus):
            if l == self.tb or not np.isfinite(f.ampacity_a[l]):
                continue
            below = f.down[l] > 0
            if not np.any(below[bus]):
                continue
            self.lines.append(l)
            ang = np.array([a for j in np.flatnonzero(below) for a in dev_angles[j]])
            theta, shrink = _facets(ang)
            for th in theta:
                rows_A.append(f.down[l] @ (np.cos(th) * Ep + np.sin(th) * Eq))
                self.kind.append(("line", l, float(th)))
                self._row_meta.append(("line", shrink, np.cos(th), np.sin(th), l))
        # voltage lower band at the leaves
        for j in f.leaves:
            rows_A.append(2.0 * (f.R[j] @ Ep + f.X[j] @ Eq))
            self.kind.append(("voltage", int(j)))
            self._row_meta.append(("volt", 1.0, 0.0, 0.0, int(j)))
        self.A_full = np.vstack(rows_A) if rows_A else np.zeros((0, R))
        self.m = self.A_full.shape[0]
        # vectorised rhs pieces
        meta = self._row_meta
        self._is_trafo = np.array([m[0] == "trafo" for m in meta])
        self._is_line = np.array([m[0] == "line" for m in meta])
        self._is_volt = np.array([m[0] == "volt" for m in meta])
        self._shrink = np.array([m[1] for m in meta])
        self._cos = np.array([m[2] for m in meta])
        self._sin = np.array([m[3] for m in meta])
        self._idx = np.array([m[4] for m in meta], dtype=np.int64)
        # current caps per branch [pu]: lines their ampacity, the transformer its kVA at the slack voltage
        cap = f.amps_to_pu(f.ampacity_a)
        cap[self.tb] = min(cap[self.tb], (self.kva / S) / self.v0)
        cap[0] = 0.0
        self.i_cap = cap
        # bound on the losses strictly below each branch with every branch at its cap (lines: ampacity,
        # transformer: its kVA); a branch without a cap below (none: all lines have one) would make it inf
        cap_loss = np.abs(f.z) * np.where(np.isfinite(cap), cap, 0.0) ** 2
        cap_loss[0] = 0.0
        self._loss_cap_below = f.down @ cap_loss - cap_loss
        self.s_rated_pu = self.kva / S
        # base-load part of every row at every step: (steps, m)
        P_down = bp @ f.path  # (steps, B) linear flows of the base load
        Q_down = bq @ f.path
        base_row = np.zeros((bp.shape[0], self.m))
        for k, (kind, _, c, s_, idx) in enumerate(meta):
            if kind == "trafo":
                base_row[:, k] = c * bp.sum(1) + s_ * bq.sum(1)
            elif kind == "line":
                base_row[:, k] = c * P_down[:, idx] + s_ * Q_down[:, idx]
            else:
                base_row[:, k] = 2.0 * (bp @ f.R[idx] + bq @ f.X[idx])
        self._base_row = base_row
        self._rhs_base = self.rhs_static()[None, :] - base_row - self.safety  # (steps, m)
        self._compile_margins()

    @property
    def steps(self) -> int:
        return self.base_p.shape[0]

    def current_bounds(self, t: int, ub_kw: np.ndarray) -> np.ndarray:
        """Upper bound on every branch current [pu] when the chargers draw at most ``ub_kw``."""
        f = self.feeder
        s_ch = (ub_kw / self.ch.power_factor) / f.s_base_kva  # |S| of each charger [pu]
        s_bus = np.hypot(self.base_p[t], self.base_q[t])
        np.add.at(s_bus, self.ch.bus, s_ch)
        s_down = s_bus @ f.path  # |S| of the loads at or below each branch
        # the receiving end of branch l also carries the losses strictly below it, each at most
        # |z_k| cap_k^2 while every exact limit holds (the soundness argument's premise)
        return np.minimum(self.i_cap, (s_down + self._loss_cap_below) / self.v_lo)

    def margins(self, t: int, ub_kw: np.ndarray) -> np.ndarray:
        """Per-row margin (pu, in row units) that makes the linear rows safe for the exact flow.

        The bound of :meth:`~cps_lirl.domains.evgrid.feeder.Feeder.linearisation_error_bound` is linear in the
        squared current bounds, so it is precompiled into two matrices: ``shrink * hypot(Mp i^2, Mq i^2)``
        (:meth:`margins_reference` evaluates it the long way; the tests compare the two).
        """
        s_down = self._base_abs_down[t] + self._K_ub @ ub_kw
        return _margins_kernel(s_down, self.i_cap, self._loss_cap_below, self.v_lo, self._shrink, self._Mp, self._Mq)

    def _compile_margins(self) -> None:
        f = self.feeder
        B = f.n_bus
        # s_down = |S| of the loads at or below each branch = base part + K @ ub
        E = np.zeros((B, self.R))
        E[self.ch.bus, np.arange(self.R)] = 1.0 / (self.ch.power_factor * f.s_base_kva)
        self._K_ub = f.path.T @ E
        self._base_abs_down = np.hypot(self.base_p, self.base_q) @ f.path  # (steps, B)
        # margins from i^2 (columns: branches; branch 0 carries nothing)
        keep = np.ones(B)
        keep[0] = 0.0
        D = f.down - np.eye(B)  # strictly below
        Dr, Dx = D * (f.r * keep)[None, :], D * (f.x * keep)[None, :]
        per_branch = 2.0 * (f.r[:, None] * Dr + f.x[:, None] * Dx) + np.diag((f.r ** 2 + f.x ** 2) * keep)
        Mu = f.path @ per_branch
        Mp = np.zeros((self.m, B))
        Mq = np.zeros((self.m, B))
        for k in range(self.m):
            idx = self._idx[k]
            if self._is_volt[k]:
                Mp[k] = Mu[idx]
            elif self._is_line[k]:
                Mp[k], Mq[k] = Dr[idx], Dx[idx]
            else:
                Mp[k], Mq[k] = f.r * keep, f.x * keep
        self._Mp, self._Mq = Mp, Mq

    def margins_reference(self, t: int, ub_kw: np.ndarray) -> np.ndarray:
        """:meth:`margins` the long way, from :meth:`current_bounds` and the feeder's error bound."""
        bound = self.feeder.linearisation_error_bound(self.current_bounds(t, ub_kw))
        out = np.zeros(self.m)
        out[self._is_volt] = bound["du"][self._idx[self._is_volt]]
        li = self._idx[self._is_line]
        out[self._is_line] = self._shrink[self._is_line] * np.hypot(bound["dp_down"][li], bound["dq_down"][li])
        out[self._is_trafo] = self._shrink[self._is_trafo] * float(np.hypot(bound["dp_total"], bound["dq_total"]))
        return out

    def rhs_static(self) -> np.ndarray:
        """The rows' limits before base load and margins."""
        out = np.zeros(self.m)
        out[self._is_trafo] = self._shrink[self._is_trafo] * self.s_rated_pu
        li = self._idx[self._is_line]
        out[self._is_line] = self._shrink[self._is_line] * self.v_lo * self.i_cap[li]
        out[self._is_volt] = self.v0 ** 2 - self.v_lo ** 2
        return out

    def block_tables(self, sell_price: np.ndarray) -> tuple:
        """What the block kernel reads besides the state: ``(rhs before margins (steps, m), base |S| below every
        branch (steps, B), the packed constants (:func:`pack_block_static`, with the chargers' ``sell_price``),
        m, B, v_lo)``."""
        static = pack_block_static(self.p_limit_kw, sell_price, self.A_full, self._K_ub, self.i_cap,
                                   self._loss_cap_below, self._shrink, self._Mp, self._Mq)
        return (np.ascontiguousarray(self._rhs_base), np.ascontiguousarray(self._base_abs_down), static, self.m,
                self._K_ub.shape[0], self.v_lo)

    def rhs(self, t: int, ub_kw: np.ndarray) -> np.ndarray:
        """``b`` of the rows at step ``t`` with the chargers bounded by ``ub_kw`` (full charger vector)."""
        return self._rhs_base[t] - self.margins(t, ub_kw)

    # -- the exact check ------------------------------------------------------------------------------
    def check(self, t: int, p_kw: np.ndarray) -> GridCheck:
        """Nonlinear power flow of the executed set-points and counts of violated grid limits."""
        f = self.feeder
        p_kw = np.asarray(p_kw, dtype=np.float64)
        finite = np.all(np.isfinite(p_kw))
        pk = np.where(np.isfinite(p_kw), p_kw, 0.0)
        p = self.base_p[t] + self._Ep @ pk
        q = self.base_q[t] + self._Eq @ pk
        flow = f.sweep(p, q, v0=self.v0)
        vm = flow.v_mag[1:]
        S = f.s_base_kva
        s_t = flow.s_send[self.tb] * S
        i_a = np.abs(flow.i_branch) * f.i_base
        with np.errstate(divide="ignore", invalid="ignore"):
            loading = np.where(np.isfinite(f.ampacity_a), i_a / f.ampacity_a, np.nan)
        loading[0] = np.nan
        v_bus = flow.v_mag[self.ch.bus]
        i_ch = (np.abs(pk) / self.ch.power_factor) / (SQRT3 * f.v_base_kv * np.maximum(v_bus, 1e-9))
        bad_flow = not (flow.converged and finite and np.all(np.isfinite(flow.v)))
        line_idx = [l for l in range(1, f.n_bus) if l != self.tb and np.isfinite(f.ampacity_a[l])]
        counts = {
            "transformer": int(bad_flow or abs(s_t) > self.kva * (1 + REL_TOL)),
            "line_ampacity": int(bad_flow) + int(np.sum(i_a[line_idx] > f.ampacity_a[line_idx] * (1 + REL_TOL))),
            "voltage": int(bad_flow) + int(np.sum((vm < self.v_lo * (1 - REL_TOL)) | (vm > self.v_hi * (1 + REL_TOL)))),
            "charger_current": int(np.sum(i_ch > self.ch.max_current_a * (1 + REL_TOL))) + int(not finite),
        }
        return GridCheck(flow, float(abs(s_t)), float(s_t.real), float(s_t.imag), float(vm.min()), float(vm.max()),
                         loading, i_ch, counts)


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
    """A limit on the executed set-points ``action.x[0]`` (kW per charger, full vector)."""

    def __init__(self, spec: "EVSpec") -> None:
        self.spec = spec

    @staticmethod
    def power(state: EVState, action: HybridAction) -> np.ndarray:
        R = len(state.car_at)
        if not action.x:
            return np.zeros(R)
        return np.asarray(action.x[0], dtype=np.float64).reshape(-1)

    def per_car(self, state: EVState, action: HybridAction) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """``(p, has, car)``: the set-points, which chargers hold a car once the action's plug-ins are made, and
        that car's index (0 where none); None when ``p`` is not one entry per charger."""
        p = self.power(state, action)
        if p.shape != state.car_at.shape:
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
        p = self.power(state, action)
        if p.shape != state.car_at.shape:
            return 1
        lim = self.spec.grid.ch.max_power_kw
        return int(np.sum(~np.isfinite(p) | (p > lim * (1 + REL_TOL) + CHECK_TOL)))


class _GridConstraint(_PowerConstraint):
    def violations(self, state: EVState, action: HybridAction) -> int:
        p = self.power(state, action)
        if p.shape != state.car_at.shape:
            return 1
        return self.spec.grid_check(state, p).counts[self.name]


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

    def __init__(self, grid: GridModel, info: StationLogic) -> None:
        self.grid = grid
        self.info = info
        self.discrete = (Capacity(), Eligibility(), Availability(), Waiting())
        self.continuous = (CarPower(self), CarEnergy(self), ChargerPower(self), ChargerCurrent(self),
                           TransformerLimit(self), LineAmpacity(self), VoltageBand(self))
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
        rhs_base, base_abs_down, static, m, B, v_lo = self._tables
        if not 0 <= state.t < rhs_base.shape[0]:  # the kernel reads row t unchecked
            raise IndexError(f"EV block: step {state.t} outside the day's {rhs_base.shape[0]} steps")
        ints, floats, bad, viol, ok, path, pull = _block_numbers(
            state.t, state.dt_h, state.tariff, state.car_at, state.waiting, pairs, state.energy_rem, state.max_power,
            state.energy_req, state.departure, rhs_base, base_abs_down, static, m, B, v_lo, self.info.laxity_scale_h,
            z_c, self._gain, dual_iter)
        n = ints.shape[1]
        if n == 0:
            return None, None, None
        if bad:
            raise ValueError(f"EV block at step {state.t}: " + ("a bound is not finite" if bad == 1 else "lb > ub"))
        lb, ub, anchor, b, A, phi, v, x = _unpack_block_py(floats, n, m)
        gain = self._gain

        def decoder(z: np.ndarray, _phi=phi, _ub=ub, _g=gain) -> np.ndarray:
            return _decode_powers(_phi, _ub, _g, as_vector(z))

        # views of the packed numbers (see _block_numbers)
        blk = Block.from_kernel(("evgrid", n), lb, ub, A, b, anchor, decoder,
                                {"chargers": ints[0], "cars": ints[1], "phi": phi})
        if not z_c.shape[0]:
            return blk, None, None
        first = None if path == _FIRST_PATHS_NOT_RUN else FirstPaths.from_kernel(x, viol, ok, path, pull)
        return blk, v, first

    def blocks(self, state: EVState, pairs: np.ndarray) -> list[Block]:
        blk = self.block_for(state, pairs)
        return [] if blk is None else [blk]

    def decoded_blocks(self, state: EVState, pairs: np.ndarray, z_c: np.ndarray,
                       dual_iter: int = 0) -> list[DecodedBlock]:
        """:meth:`blocks` with the decoded point (equal to ``Block.decode``) and, with ``dual_iter`` > 0, the QP's
        first paths, computed in the same kernel call."""
        z_c = as_vector(z_c)
        if z_c.shape[0] < N_CONTINUOUS:
            raise ValueError(f"EV block needs {N_CONTINUOUS} continuous latent entries, latent has {z_c.shape[0]}")
        blk, v, first = self._block(state, pairs, z_c, int(dual_iter))
        return [] if blk is None else [DecodedBlock(blk, v, first)]

    # -- the exact check ----------------------------------------------------------------------------------
    def grid_check(self, state: EVState, p_kw: np.ndarray) -> GridCheck:
        """Nonlinear flow and grid violation counts of executed set-points (cached for the last call)."""
        key = (id(state), state.t, np.asarray(p_kw, dtype=np.float64).tobytes())
        if self._check_cache is not None and self._check_cache[0] == key:
            return self._check_cache[1]
        res = self.grid.check(state.t, p_kw)
        self._check_cache = (key, res)
        return res


def full_power(block: Block, x: np.ndarray, n_chargers: int) -> np.ndarray:
    """A block point scattered into the vector of every charger's set-point (0 where no car)."""
    p = np.zeros(n_chargers)
    p[block.label["chargers"]] = x
    return p


__all__ = [
    "N_CONTINUOUS", "N_FEATURES", "CarEnergy", "CarPower", "ChargerCurrent", "ChargerData", "ChargerPower", "EVSpec",
    "EVState", "GridCheck", "GridModel", "LineAmpacity", "StationLogic", "TransformerLimit", "VoltageBand", "Waiting",
    "cars_after", "full_power",
]
