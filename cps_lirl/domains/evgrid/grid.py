"""The station's grid in the projection: linear rows over the chargers' set-points, their margins, the exact check.

The projection uses LinDistFlow (:class:`~cps_lirl.domains.evgrid.feeder.Feeder`); the checker solves the
nonlinear backward/forward sweep (:meth:`GridModel.check`).

How the grid limits become linear rows, and the margin that makes them safe under the exact flow
----------------------------------------------------------------------------------------------------
LinDistFlow drops the losses, and every term it drops *lowers* voltages and *raises* flows, so each row
carries a margin computed from bounds on the branch currents
(``i_max`` per branch = the smaller of the branch's own limit and ``(sum(|S| of what hangs below) + the
losses strictly below with every branch at its limit) / v_lo`` with the set-points at their upper bounds):

* voltage, bus ``j``: ``U_lin_j - du_j >= v_lo^2`` with ``du`` from
  :meth:`~cps_lirl.domains.evgrid.feeder.Feeder.linearisation_error_bound` (``2 (r dP + x dQ)`` of the losses
  below each branch on the path, plus ``|z|^2 i_max^2``).  Only leaf buses need a row: with loads only,
  a child's linear voltage and margin are never better than its parent's.  The upper band needs no row:
  the exact voltage is below the linear one, which is below the slack's.  With PV (a negative base load,
  :mod:`~cps_lirl.domains.evgrid.der`) every bus gets a row, and the station check keeps the upper band with
  every charger off, which charging only lowers.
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

import math

import numpy as np

from cps_lirl.domains.evgrid.feeder import SQRT3, Feeder
from cps_lirl.domains.evgrid.kernels import _margins_kernel, pack_block_static

#: widest arc (degrees) one facet of a linearised apparent-power disc may cover
MAX_FACET_ARC_DEG = 15.0
#: slack every grid row keeps against rounding (per unit)
SAFETY_PU = 1e-6
#: relative tolerance of the checker on physical limits (the sweep converges to 1e-12 pu)
REL_TOL = 1e-7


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


def _half_plane(angles: np.ndarray) -> np.ndarray:
    """``angles`` shifted by multiples of 2 pi into one contiguous arc (the complement of their largest gap), which
    must be at most pi wide (a sum of powers in a wider arc has no inscribed-polygon bound); a ``ValueError``
    otherwise."""
    a = np.mod(np.asarray(angles, dtype=np.float64), 2.0 * np.pi)
    s = np.sort(a)
    gaps = np.diff(np.append(s, s[0] + 2.0 * np.pi))
    k = int(np.argmax(gaps))
    start = s[(k + 1) % len(s)]
    if 2.0 * np.pi - gaps[k] > np.pi + 1e-9:
        raise ValueError(f"the power-factor angles of the devices span {np.degrees(2.0 * np.pi - gaps[k]):.1f} deg, "
                         "more than a half-plane")
    return start + np.mod(a - start, 2.0 * np.pi)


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
        battery_bus, battery_pf: the bus index and power factor of a stationary battery
            (:mod:`~cps_lirl.domains.evgrid.battery`), or None: its power is one more column of the rows, after the
            chargers' (``n_cols = R + 1``), signed (+ charging, - discharging); its reactive power follows its sign.
            With a battery every bus gets a lower-voltage row, and an upper-voltage row ``U_lin_j <= v_hi^2`` (no
            margin: the exact voltage is below the linear one), since a discharging battery raises voltages; the
            disc facets cover the angles of charging and of discharging (``phi_b`` and ``phi_b - pi``), which
            with every other device must fit in a half-plane (a ``ValueError`` otherwise).
    """

    def __init__(self, feeder: Feeder, chargers: ChargerData, transformer_branch: int, transformer_kva: float,
                 v0: float, v_band: tuple[float, float], base_p_kw: np.ndarray, base_q_kvar: np.ndarray,
                 safety_pu: float = SAFETY_PU, battery_bus: int | None = None, battery_pf: float = 1.0) -> None:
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
        self.nb = nb = 0 if battery_bus is None else 1  # battery columns (after the chargers')
        self.n_cols = R + nb
        bus = chargers.bus
        tphi = chargers.tan_phi
        self.tan_phi = tphi
        tphi_b = math.tan(math.acos(battery_pf)) if nb else 0.0
        self._bus_cols = np.append(bus, battery_bus).astype(np.int64) if nb else bus
        self._pf_cols = np.append(chargers.power_factor, battery_pf) if nb else chargers.power_factor
        # charger power limit from its current at the lowest admissible voltage (kW, V in kV)
        self.p_current_kw = SQRT3 * f.v_base_kv * self.v_lo * chargers.max_current_a * chargers.power_factor
        self.p_limit_kw = np.minimum(chargers.max_power_kw, self.p_current_kw)
        # injection maps: charger kW -> bus p, q [pu]
        Ep = np.zeros((f.n_bus, R + nb))
        Ep[bus, np.arange(R)] = 1.0 / S
        if nb:
            Ep[battery_bus, R] = 1.0 / S
        Eq = Ep * (np.append(tphi, tphi_b) if nb else tphi)[None, :]
        self._Ep, self._Eq = Ep, Eq
        # angle of every device, per bus (chargers and the base load whenever it is non-zero)
        dev_angles: list[list[float]] = [[] for _ in range(f.n_bus)]
        for i in range(R):
            dev_angles[bus[i]].append(float(np.arctan(tphi[i])))
        if nb:  # charging and discharging at a constant power factor
            dev_angles[battery_bus] += [math.atan(tphi_b), math.atan(tphi_b) - math.pi]
        bp, bq = self.base_p, self.base_q
        for j in range(f.n_bus):
            on = (bp[:, j] != 0) | (bq[:, j] != 0)  # negative: PV at the bus (der.py)
            if on.any():
                ang = np.arctan2(bq[on, j], bp[on, j])
                dev_angles[j] += [float(ang.min()), float(ang.max())]
        rows_A: list[np.ndarray] = []
        self.kind: list[tuple] = []
        # constant part of each row's rhs: ("trafo"|"line", shrink, index) or ("volt", leaf)
        self._row_meta: list[tuple] = []
        # transformer facets
        all_ang = np.array([a for lst in dev_angles for a in lst]) if any(dev_angles) else np.zeros(1)
        theta, shrink = _facets(_half_plane(all_ang) if nb else all_ang)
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
            if not np.any(below[self._bus_cols]):
                continue
            self.lines.append(l)
            ang = np.array([a for j in np.flatnonzero(below) for a in dev_angles[j]])
            theta, shrink = _facets(_half_plane(ang) if nb else ang)
            for th in theta:
                rows_A.append(f.down[l] @ (np.cos(th) * Ep + np.sin(th) * Eq))
                self.kind.append(("line", l, float(th)))
                self._row_meta.append(("line", shrink, np.cos(th), np.sin(th), l))
        # voltage lower band at the leaves (with loads only, a bus is never lower than the leaves below it); with
        # an injection (PV: negative base load) at every bus
        for j in (f.leaves if not (np.any(bp < 0) or nb) else range(1, f.n_bus)):
            rows_A.append(2.0 * (f.R[j] @ Ep + f.X[j] @ Eq))
            self.kind.append(("voltage", int(j)))
            self._row_meta.append(("volt", 1.0, 0.0, 0.0, int(j)))
        if nb:  # upper band: U_lin_j = v0^2 - 2 (R_j p + X_j q) <= v_hi^2, every bus (a discharge raises voltages)
            for j in range(1, f.n_bus):
                rows_A.append(-2.0 * (f.R[j] @ Ep + f.X[j] @ Eq))
                self.kind.append(("voltage_high", int(j)))
                self._row_meta.append(("vhigh", 1.0, 0.0, 0.0, int(j)))
        self.A_full = np.vstack(rows_A) if rows_A else np.zeros((0, R + nb))
        self.m = self.A_full.shape[0]
        # vectorised rhs pieces
        meta = self._row_meta
        self._is_trafo = np.array([m[0] == "trafo" for m in meta])
        self._is_line = np.array([m[0] == "line" for m in meta])
        self._is_volt = np.array([m[0] == "volt" for m in meta])
        self._is_vhigh = np.array([m[0] == "vhigh" for m in meta], dtype=bool)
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
            elif kind == "vhigh":
                base_row[:, k] = -2.0 * (bp @ f.R[idx] + bq @ f.X[idx])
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
        ub_kw = self._cols(ub_kw)
        s_ch = (np.abs(ub_kw) / self._pf_cols) / f.s_base_kva  # |S| of each charger (and the battery) [pu]
        s_bus = np.hypot(self.base_p[t], self.base_q[t])
        np.add.at(s_bus, self._bus_cols, s_ch)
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
        s_down = self._base_abs_down[t] + self._K_ub @ np.abs(self._cols(ub_kw))
        return _margins_kernel(s_down, self.i_cap, self._loss_cap_below, self.v_lo, self._shrink, self._Mp, self._Mq)

    def _compile_margins(self) -> None:
        f = self.feeder
        B = f.n_bus
        # s_down = |S| of the loads at or below each branch = base part + K @ ub
        E = np.zeros((B, self.n_cols))
        E[self._bus_cols, np.arange(self.n_cols)] = 1.0 / (self._pf_cols * f.s_base_kva)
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
            elif self._is_vhigh[k]:
                continue  # no margin: the exact voltage is below the linear one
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
        out[self._is_vhigh] = self.v_hi ** 2 - self.v0 ** 2
        return out

    def block_tables(self, sell_price: np.ndarray) -> tuple:
        """What the block kernel reads besides the state: ``(rhs before margins (steps, m), base |S| below every
        branch (steps, B), the packed constants (:func:`pack_block_static`, with the chargers' ``sell_price``),
        m, B, v_lo, n_cols)`` (``n_cols``: the rows' columns, the chargers' and the battery's)."""
        static = pack_block_static(self.p_limit_kw, sell_price, self.A_full, self._K_ub, self.i_cap,
                                   self._loss_cap_below, self._shrink, self._Mp, self._Mq)
        return (np.ascontiguousarray(self._rhs_base), np.ascontiguousarray(self._base_abs_down), static, self.m,
                self._K_ub.shape[0], self.v_lo, self.n_cols)

    def rhs(self, t: int, ub_kw: np.ndarray) -> np.ndarray:
        """``b`` of the rows at step ``t`` with the chargers bounded by ``ub_kw`` (full charger vector; the battery's
        ``|p_b|`` bound after it, 0 when left out)."""
        return self._rhs_base[t] - self.margins(t, ub_kw)

    def _cols(self, v: np.ndarray) -> np.ndarray:
        """A per-charger vector with the battery's entry (0) appended where the grid has a battery column."""
        v = np.asarray(v, dtype=np.float64)
        return np.append(v, 0.0) if self.nb and v.shape[0] == self.R else v

    # -- the exact check ------------------------------------------------------------------------------
    def check(self, t: int, p_kw: np.ndarray) -> GridCheck:
        """Nonlinear power flow of the executed set-points and counts of violated grid limits."""
        f = self.feeder
        p_kw = self._cols(np.asarray(p_kw, dtype=np.float64))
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
        i_ch = (np.abs(pk[:self.R]) / self.ch.power_factor) / (SQRT3 * f.v_base_kv * np.maximum(v_bus, 1e-9))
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


__all__ = ["MAX_FACET_ARC_DEG", "REL_TOL", "SAFETY_PU", "ChargerData", "GridCheck", "GridModel"]
