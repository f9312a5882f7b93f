"""Robot-arm trajectory physics for the assembly workcell (UR-class arms from example-robot-data).

One *operation* moves the arm at rest from ``q_start`` to ``q_goal`` along the straight joint-space
line ``q(s) = q_start + s (q_goal - q_start)``, ``s in [0, 1]``, with a time scaling ``s(t)`` given by
a clamped uniform cubic B-spline in normalised time ``tau = t / T``. The continuous decision is

    x = (T, sigma_2, ..., sigma_{n-3})        T: duration [s], sigma_j: free spline control points [-]

Along the path the inverse dynamics is exact and cheap (RNEA is linear in ``qdd`` and quadratic in
``qd``)::

    tau(t) = a(s) s_ddot + b(s) s_dot^2 + c(s),   a = M(q) dq,  b = C(q, dq) dq,  c = g(q)

so ``a, b, c`` are tabulated once per operation with Pinocchio and the electrical energy of any ``x``
is a few vectorised numpy operations. Joint velocity/acceleration limits become linear inequalities
``A x <= b`` through the convex-hull property of B-splines (:meth:`PathDynamics.polytope`), and an
independent dense-sampling check (:meth:`PathDynamics.check`) verifies executed trajectories.

The arm and its motors are :mod:`cps_lirl.domains.assembly.arm`, the B-spline time scaling
:mod:`cps_lirl.domains.assembly.timescaling`; this module is the dynamics along one operation.

Units: rad, rad/s, rad/s^2, N m, kg, s, W, J.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import linprog, minimize, minimize_scalar

from cps_lirl.domains.assembly.arm import ArmModel
from cps_lirl._jit import njit
from cps_lirl.domains.assembly.timescaling import TimeScaling

log = logging.getLogger(__name__)

FloatArray = NDArray[np.float64]


# --------------------------------------------------------------------------------------------------
# Path dynamics
# --------------------------------------------------------------------------------------------------
@dataclass
class _Quadrature:
    """Fixed quadrature in tau with precomputed basis rows (affine in the shape parameters)."""

    taus: FloatArray
    weights: FloatArray  # sums to 1 over tau in [0, 1]
    P: FloatArray = field(repr=False)  # (3, m, n_shape): B_r @ E
    p: FloatArray = field(repr=False)  # (3, m): B_r @ f

    def __post_init__(self) -> None:
        self.m = len(self.taus)
        self.P_flat = self.P.reshape(3 * self.m, -1)
        self.p_flat = self.p.reshape(-1)


class PathDynamics:
    """Dynamics, limits and energy of one straight joint-space operation.

    Args:
        arm: the arm.
        q_start, q_goal: start and goal joint positions [rad].
        payload_kg: payload mass at the tool [kg].
        scaling: time scaling (default ``TimeScaling(8)``).
        n_grid: number of s-grid points for the tabulated coefficients a, b, c.
        duration_ratio: ``T_max = duration_ratio * T_min``.
        n_quad: approximate number of quadrature nodes of :meth:`energy` (Gauss-Legendre, the same
            count on every polynomial piece of the spline).
        min_duration: lower bound on T [s] of the time-optimal LP (matters only for a null move).

    Decision ``x = (T, sigma_2..sigma_{n-3})``; ``dim = 1 + scaling.n_shape``.

    Polytope rows (:meth:`polytope`), always ``4 n - 10`` of them in this order, for every path
    (coefficients that are zero for a path stay as entries of their row), with ``h = dq``,
    ``rv = max_i |h_i| / vmax_i`` and ``ra = max_i |h_i| / amax_i``:

    * ``n - 3`` monotonicity rows ``sigma_j - sigma_{j+1} <= 0``, j = 1..n-3;
    * ``n - 3`` velocity rows ``rv d_j - T <= 0`` for the derivative control points
      ``d = D1 sigma``, j = 1..n-3 (``d_0 = d_{n-2} = 0`` identically);
    * ``2 (n - 2)`` acceleration rows ``+-ra e_j - 2 T_ref T <= -T_ref^2`` for ``e = D2 sigma``,
      ordered ``+e_0, -e_0, +e_1, -e_1, ...``.

    Since ``qd_i = h_i s'/T`` and ``qdd_i = h_i s''/T^2`` on a straight line, and ``s'`` (``s''``) lies
    in the convex hull of ``d`` (``e``), these rows bound the whole continuous trajectory; the
    acceleration rows use the tangent ``T_ref (2T - T_ref) <= T^2``, an inner approximation valid for
    every T.
    """

    def __init__(
        self,
        arm: ArmModel,
        q_start: ArrayLike,
        q_goal: ArrayLike,
        payload_kg: float = 0.0,
        scaling: TimeScaling | None = None,
        n_grid: int = 201,
        duration_ratio: float = 4.0,
        n_quad: int = 64,
        min_duration: float = 0.05,
    ) -> None:
        if n_grid < 2:
            raise ValueError("n_grid must be >= 2")
        if duration_ratio <= 1.0:
            raise ValueError(f"duration_ratio must be > 1, got {duration_ratio}")
        self.arm = arm
        self.q_start: FloatArray = arm._q(q_start).copy()
        self.q_goal: FloatArray = arm._q(q_goal).copy()
        self.dq: FloatArray = self.q_goal - self.q_start
        self.payload_kg = float(payload_kg)
        self.scaling = scaling if scaling is not None else TimeScaling()
        self.n_grid = int(n_grid)
        self.duration_ratio = float(duration_ratio)
        self.min_duration = float(min_duration)
        self.dim = 1 + self.scaling.n_shape
        self.r_vel = float(np.max(np.abs(self.dq) / arm.velocity_limits))
        self.r_acc = float(np.max(np.abs(self.dq) / arm.accel_limits))
        self._k = arm.copper_coeff
        self._standby = float(arm.motor.standby_w)
        self._regen = bool(arm.motor.regen)
        self._tabulate()
        self._quad = self._make_quadrature(n_quad)
        self._w_ones = np.multiply.outer(self._quad.weights, np.ones(arm.nq))
        self._w_k = np.multiply.outer(self._quad.weights, self._k)
        # scratch for energy(): [s'', s'^2, 1, w s'', w s'^2, w] per node (not thread-safe)
        self._coef_buf = np.ones((self._quad.m, 6))
        self._build_rows()
        self.T_ref = 0.0
        self._x_topt = self._solve_time_optimal()
        self.T_min = float(self._x_topt[0])
        self.T_max = self.duration_ratio * self.T_min
        self.T_ref = self.T_min
        self._x_anchor: FloatArray | None = None
        self._x_eopt: FloatArray | None = None

    # -- tabulation ---------------------------------------------------------------------------------
    def _tabulate(self) -> None:
        model, data = self.arm.model_for(self.payload_kg)
        nq = self.arm.nq
        zero = np.zeros(nq)
        self.s_grid: FloatArray = np.linspace(0.0, 1.0, self.n_grid)
        abc = np.empty((self.n_grid, 3, nq))
        for i, s in enumerate(self.s_grid):
            q = self.q_start + s * self.dq
            g = np.array(pin.rnea(model, data, q, zero, zero))
            abc[i, 0] = np.array(pin.rnea(model, data, q, zero, self.dq)) - g
            abc[i, 1] = np.array(pin.rnea(model, data, q, self.dq, zero)) - g
            abc[i, 2] = g
        self.abc: FloatArray = abc  # (n_grid, 3, nq): a, b, c [N m]
        self._abc_flat = abc.reshape(self.n_grid, 3 * nq)
        self._dabc_flat = np.vstack([np.diff(self._abc_flat, axis=0), np.zeros((1, 3 * nq))])
        # (a, b, c, da, db, dc) per grid interval, for one-gather interpolation in energy()
        self._table = np.hstack([self._abc_flat, self._dabc_flat]).reshape(self.n_grid, 6 * nq)

    def coefficients(self, s: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Interpolated ``a(s), b(s), c(s)`` [N m], each ``(len(s), nq)``."""
        V = self._interp(np.asarray(s, dtype=float).reshape(-1)).reshape(-1, 3, self.arm.nq)
        return V[:, 0], V[:, 1], V[:, 2]

    def _interp(self, s: FloatArray) -> FloatArray:
        """Linear interpolation of the flattened (a, b, c) table at s (any shape) -> (..., 3 nq)."""
        idx, w = self._cell(s)
        return self._abc_flat[idx] + w[..., None] * self._dabc_flat[idx]

    def _cell(self, s: FloatArray) -> tuple[NDArray[np.intp], FloatArray]:
        """Grid interval index and fractional position of s (clipped to [0, 1])."""
        u = np.minimum(np.maximum(s, 0.0), 1.0) * (self.n_grid - 1)
        idx = u.astype(np.intp)
        np.minimum(idx, self.n_grid - 2, out=idx)
        return idx, u - idx

    def _make_quadrature(self, n_quad: int) -> _Quadrature:
        bp = self.scaling.breakpoints
        per = max(2, math.ceil(n_quad / (len(bp) - 1)))
        xg, wg = np.polynomial.legendre.leggauss(per)
        lo, hi = bp[:-1, None], bp[1:, None]
        taus = (0.5 * (hi - lo) * (xg[None] + 1.0) + lo).ravel()
        weights = (0.5 * (hi - lo) * wg[None]).ravel()
        B = self.scaling.basis(taus)
        P = np.stack([Br @ self.scaling.E for Br in B])
        p = np.stack([Br @ self.scaling.f for Br in B])
        return _Quadrature(taus=taus, weights=weights, P=P, p=p)

    # -- constraints --------------------------------------------------------------------------------
    def _build_rows(self) -> None:
        sc = self.scaling
        n = sc.n_ctrl
        E, f = sc.E, sc.f
        # monotonicity: sigma_j - sigma_{j+1} <= 0, j = 1..n-3
        Dm = np.zeros((n - 3, n))
        for r, j in enumerate(range(1, n - 2)):
            Dm[r, j], Dm[r, j + 1] = 1.0, -1.0
        self._mono = (Dm @ E, -(Dm @ f))
        D1 = sc.D1[1 : n - 2]
        self._vel = (self.r_vel * (D1 @ E), -self.r_vel * (D1 @ f))
        D2 = np.repeat(sc.D2, 2, axis=0) * np.tile([1.0, -1.0], n - 2)[:, None]
        self._acc = (self.r_acc * (D2 @ E), -self.r_acc * (D2 @ f))
        self.n_rows = 4 * n - 10

    def polytope(self, T_ref: float | None = None) -> tuple[FloatArray, FloatArray]:
        """Linear inequalities ``A x <= b`` guaranteeing the velocity/acceleration limits.

        Args:
            T_ref: tangent point [s] of the acceleration rows; default ``self.T_ref`` (= ``T_min``).

        Returns:
            ``A`` of shape ``(4 n - 10, dim)`` and ``b`` of shape ``(4 n - 10,)``; see the class
            docstring for the row order.
        """
        Tr = self.T_ref if T_ref is None else float(T_ref)
        (Am, bm), (Av, bv), (Aa, ba) = self._mono, self._vel, self._acc
        A = np.zeros((self.n_rows, self.dim))
        b = np.empty(self.n_rows)
        nm, nv = len(bm), len(bv)
        A[:nm, 1:], b[:nm] = Am, bm
        A[nm : nm + nv, 0], A[nm : nm + nv, 1:], b[nm : nm + nv] = -1.0, Av, bv
        A[nm + nv :, 0], A[nm + nv :, 1:] = -2.0 * Tr, Aa
        b[nm + nv :] = ba - Tr * Tr
        return A, b

    def bounds(self) -> tuple[FloatArray, FloatArray]:
        """Box ``lb <= x <= ub``: T in [T_min, T_max] [s], shape parameters in [0, 1]."""
        lb = np.r_[self.T_min, np.zeros(self.scaling.n_shape)]
        ub = np.r_[self.T_max, np.ones(self.scaling.n_shape)]
        return lb, ub

    def is_feasible(self, x: ArrayLike, tol: float = 1e-9) -> bool:
        """Whether ``x`` satisfies the polytope and the bounds (within ``tol``)."""
        x = self._x(x)
        A, b = self.polytope()
        lb, ub = self.bounds()
        return bool(np.all(A @ x <= b + tol) and np.all(x >= lb - tol) and np.all(x <= ub + tol))

    def _x(self, x: ArrayLike) -> FloatArray:
        arr = np.asarray(x, dtype=float).reshape(-1)
        if arr.shape != (self.dim,):
            raise ValueError(f"expected x of length {self.dim} (T, shape...), got {arr.shape}")
        return arr

    # -- reference points ---------------------------------------------------------------------------
    def _solve_time_optimal(self, iters: int = 12, rtol: float = 1e-10) -> FloatArray:
        """Min T over the polytope by a fixed-point iteration on the tangent point T_ref.

        For the acceleration rows the update ``T_ref <- T*`` is Newton's iteration for
        ``T^2 = ra max|e|``: every iterate is feasible for the exact (quadratic) constraint and the
        sequence decreases to the fixed point, the time-optimal T of the exact problem. The returned
        point is feasible for ``polytope(T_ref=T*)`` because ``T*^2 >= T_prev (2 T* - T_prev)``.
        """
        sc = self.scaling
        sig = sc.full(sc.default_shape())
        T_ref = max(
            self.min_duration,
            self.r_vel * float(np.max(sc.D1 @ sig)),
            math.sqrt(self.r_acc * float(np.max(np.abs(sc.D2 @ sig)))),
        )
        c = np.r_[1.0, np.zeros(sc.n_shape)]
        bnds = [(self.min_duration, None)] + [(0.0, 1.0)] * sc.n_shape
        x = None
        for it in range(iters):
            A, b = self.polytope(T_ref)
            res = linprog(c, A_ub=A, b_ub=b, bounds=bnds, method="highs")
            if res.status != 0:
                raise RuntimeError(f"time-optimal LP failed: {res.message}")
            x = self._tighten(np.asarray(res.x[1:], dtype=float), T_ref)
            done = abs(x[0] - T_ref) <= rtol * T_ref
            T_ref = float(x[0])
            if done:
                break
        log.debug("time-optimal T=%.6f s after %d LP(s)", T_ref, it + 1)
        assert x is not None
        return x

    def _tighten(self, z: FloatArray, T_ref: float) -> FloatArray:
        """Exactly feasible ``(T, z)`` with the smallest T for shape z (removes LP tolerances)."""
        z = np.maximum.accumulate(np.clip(z, 0.0, 1.0))
        sigma = self.scaling.full(z)
        d = self.scaling.D1 @ sigma
        e = np.abs(self.scaling.D2 @ sigma)
        T = max(
            self.min_duration,
            self.r_vel * float(d.max()),
            (self.r_acc * float(e.max()) + T_ref * T_ref) / (2.0 * T_ref),
        )
        return np.r_[T * (1.0 + 1e-12), z]

    def time_optimal(self) -> FloatArray:
        """Time-optimal decision ``x`` (its T is ``T_min`` [s]); feasible for :meth:`polytope`."""
        return self._x_topt.copy()

    def anchor(self) -> FloatArray:
        """A strictly interior point of polytope and bounds (safe fallback for projections).

        ``T = (T_min + T_max)/2`` with the default (evenly spaced) shape when that is strictly
        interior; otherwise the Chebyshev centre (largest normalised slack) of the feasible set at
        that T, found by an LP.
        """
        if self._x_anchor is not None:
            return self._x_anchor.copy()
        T = 0.5 * (self.T_min + self.T_max)
        x = np.r_[T, self.scaling.default_shape()]
        if self._min_slack(x) <= 1e-6:
            x = self._chebyshev(T)
        if self._min_slack(x) <= 0.0:
            raise RuntimeError("could not find a strictly interior anchor point")
        self._x_anchor = x
        return x.copy()

    def _min_slack(self, x: FloatArray) -> float:
        A, b = self.polytope()
        lb, ub = self.bounds()
        norms = np.maximum(np.linalg.norm(A, axis=1), 1e-12)
        return float(min(np.min((b - A @ x) / norms), np.min(x - lb), np.min(ub - x)))

    def _chebyshev(self, T: float) -> FloatArray:
        A, b = self.polytope()
        m = self.scaling.n_shape
        Az, bz = A[:, 1:], b - A[:, 0] * T
        rows = np.vstack([Az, np.eye(m), -np.eye(m)])
        rhs = np.r_[bz, np.ones(m), np.zeros(m)]
        norms = np.maximum(np.linalg.norm(rows, axis=1), 1e-12)
        res = linprog(
            np.r_[np.zeros(m), -1.0],
            A_ub=np.hstack([rows, norms[:, None]]),
            b_ub=rhs,
            bounds=[(None, None)] * m + [(0.0, None)],
            method="highs",
        )
        if res.status != 0:
            raise RuntimeError(f"anchor LP failed: {res.message}")
        return np.r_[T, res.x[:m]]

    def pull_inside(self, x: ArrayLike, towards: ArrayLike | None = None) -> FloatArray:
        """Move ``x`` on the segment to a feasible point until it satisfies polytope and bounds.

        ``towards`` (default: :meth:`anchor`) must itself be feasible; ``x`` is returned unchanged
        when it is already feasible.
        """
        x = self._x(x)
        if self.is_feasible(x, tol=0.0):
            return x
        xa = self.anchor() if towards is None else self._x(towards)
        A, b = self.polytope()
        lb, ub = self.bounds()
        G = np.vstack([A, -np.eye(self.dim), np.eye(self.dim)])
        h = np.r_[b, -lb, ub]
        d = G @ (x - xa)
        slack = np.maximum(h - G @ xa, 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratios = np.where(d > 0, slack / d, np.inf)
        theta = min(1.0, float(np.min(ratios))) * (1.0 - 1e-12)
        return xa + theta * (x - xa)

    # -- trajectory ---------------------------------------------------------------------------------
    def samples(self, x: ArrayLike, n: int = 25) -> dict[str, FloatArray]:
        """Trajectory at ``n >= 2`` uniform times including both ends.

        Returns ``t`` (n,) [s], ``q``, ``qd``, ``qdd`` (n, nq) [rad, rad/s, rad/s^2] and ``s`` (n,).
        """
        if n < 2:
            raise ValueError("n must be >= 2")
        x = self._x(x)
        T = float(x[0])
        sigma = self.scaling.full(x[1:])
        taus = np.linspace(0.0, 1.0, n)
        B0, B1, B2 = self.scaling.basis(taus)
        s, sp, spp = B0 @ sigma, B1 @ sigma, B2 @ sigma
        return {
            "t": taus * T,
            "s": s,
            "q": self.q_start + s[:, None] * self.dq,
            "qd": (sp / T)[:, None] * self.dq,
            "qdd": (spp / T**2)[:, None] * self.dq,
        }

    def check(self, x: ArrayLike, n: int = 400) -> dict[str, float | bool]:
        """Independent physical check by dense sampling (does not use the polytope).

        The trajectory is evaluated with scipy's BSpline at ``n`` uniform times plus the spline
        knots. Returns ``vel_ratio`` = max |qd_i|/vmax_i, ``acc_ratio`` = max |qdd_i|/amax_i,
        ``s_min``, ``s_max``, ``pos_ok`` (joint position limits), ``duration`` [s] and ``ok``
        (ratios <= 1 + 1e-9 and positions within limits).
        """
        x = self._x(x)
        T = float(x[0])
        spl = self.scaling.spline(self.scaling.full(x[1:]))
        taus = np.union1d(np.linspace(0.0, 1.0, max(int(n), 2)), self.scaling.breakpoints)
        s, sp, spp = spl(taus), spl.derivative(1)(taus), spl.derivative(2)(taus)
        q = self.q_start + s[:, None] * self.dq
        qd = (sp / T)[:, None] * self.dq
        qdd = (spp / T**2)[:, None] * self.dq
        vel = float(np.max(np.abs(qd) / self.arm.velocity_limits))
        acc = float(np.max(np.abs(qdd) / self.arm.accel_limits))
        pos_ok = bool(
            np.all(q >= self.arm.position_lower - 1e-12) and np.all(q <= self.arm.position_upper + 1e-12)
        )
        ok = vel <= 1 + 1e-9 and acc <= 1 + 1e-9 and pos_ok and T > 0
        return {
            "vel_ratio": vel,
            "acc_ratio": acc,
            "s_min": float(s.min()),
            "s_max": float(s.max()),
            "pos_ok": pos_ok,
            "duration": T,
            "ok": bool(ok),
        }

    # -- energy -------------------------------------------------------------------------------------
    def energy(self, x: ArrayLike) -> float:
        """Electrical energy [J] of the operation ``x = (T, shape)``.

        ``T * sum_k w_k P(tau_k)`` with Gauss-Legendre nodes on every spline piece, the joint torques
        from the tabulated ``a, b, c`` (linear interpolation in s) and the power of
        :class:`MotorModel`. Vectorised numpy only (about 20 us per call).
        """
        x = np.asarray(x, dtype=float)
        T = float(x[0])
        Q = self._quad
        m = Q.m
        sv = Q.P_flat @ x[1:] + Q.p_flat  # s, s', s'' at the nodes
        s = sv[:m]
        sd = sv[m : 2 * m] * (1.0 / T)
        sdd = sv[2 * m :] * (1.0 / (T * T))
        idx, w = self._cell(s)
        C = self._coef_buf
        C[:, 0] = sdd
        C[:, 1] = sd * sd
        C[:, 3:] = C[:, :3] * w[:, None]
        L = self._table.take(idx, axis=0).reshape(m, 6, self.arm.nq)
        tau = np.einsum("kj,kji->ki", C, L)  # (m, nq) joint torques [N m]
        mech = tau * np.multiply.outer(sd, self.dq)
        if not self._regen:
            np.maximum(mech, 0.0, out=mech)
        return T * (np.vdot(self._w_ones, mech) + np.vdot(self._w_k, tau * tau) + self._standby)

    def energy_compiled(self, x: np.ndarray) -> float:
        """:meth:`energy` in one compiled call (:func:`~cps_lirl.domains.assembly.kernels.path_energy`, equal to
        rounding: its sums run in another order); for executed operations, where the numpy calls cost more
        than the arithmetic. ``x``: 1-D float64 of length ``dim``."""
        Q = self._quad
        return path_energy(x, Q.P_flat, Q.p_flat, self._table, self.n_grid, self.dq, Q.weights, self._k,
                           self._standby, self._regen)

    def energy_batch(self, X: ArrayLike) -> FloatArray:
        """Energies [J] of many decisions, ``X`` of shape ``(N, dim)`` -> ``(N,)``."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if X.ndim != 2 or X.shape[1] != self.dim:
            raise ValueError(f"expected X of shape (N, {self.dim}), got {X.shape}")
        out = np.empty(X.shape[0])
        Q, nq, m = self._quad, self.arm.nq, self._quad.m
        chunk = 256
        for lo in range(0, X.shape[0], chunk):
            Xc = X[lo : lo + chunk]
            n = Xc.shape[0]
            T = Xc[:, :1]
            SV = Xc[:, 1:] @ Q.P_flat.T + Q.p_flat
            s = SV[:, :m]
            sd = SV[:, m : 2 * m] / T
            sdd = SV[:, 2 * m :] / (T * T)
            idx, w = self._cell(s)
            C = np.empty((n, m, 6))
            C[..., 0] = sdd
            C[..., 1] = sd * sd
            C[..., 2] = 1.0
            C[..., 3:] = C[..., :3] * w[..., None]
            L = self._table.take(idx, axis=0).reshape(n, m, 6, nq)
            tau = np.einsum("nkj,nkji->nki", C, L)
            mech = tau * (sd[..., None] * self.dq)
            if not self._regen:
                np.maximum(mech, 0.0, out=mech)
            per = mech.reshape(n, -1) @ self._w_ones.ravel() + (tau * tau).reshape(n, -1) @ (
                self._w_k.ravel()
            )
            out[lo : lo + chunk] = T[:, 0] * (per + self._standby)
        return out

    # -- energy optimisation ------------------------------------------------------------------------
    def best_shape(self, T: float, z0: FloatArray, maxiter: int = 60) -> tuple[FloatArray, float]:
        """The least-energy shape at fixed duration ``T`` (SLSQP from the feasible ``z0``): ``(shape, energy)``.

        Never worse than ``z0``; the planners' mode tables (:mod:`cps_lirl.domains.assembly.modes`) use it too.
        """
        A, b = self.polytope()
        Az, bz = A[:, 1:], b - A[:, 0] * T
        cons = {"type": "ineq", "fun": lambda z: bz - Az @ z, "jac": lambda z: -Az}
        fun = lambda z: self.energy(np.r_[T, z])  # noqa: E731
        res = minimize(
            fun,
            z0,
            method="SLSQP",
            bounds=[(0.0, 1.0)] * self.scaling.n_shape,
            constraints=[cons],
            options={"maxiter": maxiter, "ftol": 1e-10},
        )
        x0 = np.r_[T, z0]
        x = self.pull_inside(np.r_[T, res.x], towards=x0)  # keeps T fixed
        e, e0 = self.energy(x), self.energy(x0)
        if e0 < e:  # SLSQP did not improve on the (feasible) start
            return np.asarray(z0, dtype=float).copy(), e0
        return x[1:], e

    def energy_curve(
        self, n: int = 25, optimise_shape: bool = True
    ) -> tuple[FloatArray, FloatArray]:
        """Energy [J] versus duration on ``n`` uniform T values [s] in ``[T_min, T_max]``.

        With ``optimise_shape`` (default) each value is the minimum over the shape at that T (SLSQP,
        warm-started along increasing T from the time-optimal shape, which is feasible for every
        T >= T_min); otherwise the time-optimal shape is used for every T.
        """
        Ts = np.linspace(self.T_min, self.T_max, n)
        z = self._x_topt[1:].copy()
        E = np.empty(n)
        for i, T in enumerate(Ts):
            if optimise_shape:
                z, E[i] = self.best_shape(float(T), z)
            else:
                E[i] = self.energy(np.r_[T, z])
        return Ts, E

    def energy_optimal(self, n_scan: int = 9) -> FloatArray:
        """Minimum-energy decision over polytope and bounds.

        A scan of ``n_scan`` durations with the best shape at each (:meth:`energy_curve`), a bounded
        Brent search on T around the best scan point (inner SLSQP over the shape), then an SLSQP
        polish over the full ``x``; the result is pulled inside the feasible set. Cached.
        """
        if self._x_eopt is not None:
            return self._x_eopt.copy()
        Ts = np.linspace(self.T_min, self.T_max, n_scan)
        shapes, energies = [], []
        z = self._x_topt[1:].copy()
        for T in Ts:
            z, e = self.best_shape(float(T), z)
            shapes.append(z)
            energies.append(e)
        k = int(np.argmin(energies))
        best = (energies[k], np.r_[Ts[k], shapes[k]])
        lo, hi = Ts[max(k - 1, 0)], Ts[min(k + 1, n_scan - 1)]
        z_lo = shapes[max(k - 1, 0)]  # feasible for every T >= its own T

        def inner(T: float) -> float:
            nonlocal best
            zz, e = self.best_shape(T, z_lo)
            if e < best[0]:
                best = (e, np.r_[T, zz])
            return e

        minimize_scalar(inner, bounds=(lo, hi), method="bounded", options={"xatol": 1e-4 * self.T_min})
        A, b = self.polytope()
        lb, ub = self.bounds()
        res = minimize(
            self.energy,
            best[1],
            method="SLSQP",
            bounds=list(zip(lb, ub)),
            constraints=[{"type": "ineq", "fun": lambda x: b - A @ x, "jac": lambda x: -A}],
            options={"maxiter": 100, "ftol": 1e-12},
        )
        x = self.pull_inside(res.x, towards=best[1])
        if self.energy(x) < best[0]:
            best = (self.energy(x), x)
        self._x_eopt = np.asarray(best[1], dtype=float)
        log.debug("energy-optimal T=%.4f s, E=%.3f J", self._x_eopt[0], best[0])
        return self._x_eopt.copy()


@njit
def path_energy(x: np.ndarray, P_flat: np.ndarray, p_flat: np.ndarray, table: np.ndarray, n_grid: int,
                dq: np.ndarray, weights: np.ndarray, copper: np.ndarray, standby: float, regen: bool) -> float:
    """Energy [J] of ``x = (T, shape)`` on one segment, :meth:`PathDynamics.energy` compiled (its definition, kept as
    the energy every optimisation and plan uses; ``tests/test_assembly_kernels.py``) in one pass over the quadrature
    nodes: ``T * (sum_k w_k sum_i [max(tau_ki sd_k dq_i, 0)
    + k_i tau_ki^2] + standby)`` with ``(s, s', s'')`` at node ``k`` from ``P_flat @ shape + p_flat``,
    ``sd = s' / T``, ``sdd = s'' / T^2``, the torques ``tau_k = a sdd + b sd^2 + c`` linearly interpolated in
    the ``(a, b, c, da, db, dc)`` table at ``s`` (clipped to [0, 1]), and the mechanical power clipped at 0
    unless ``regen``.

    Not bit-identical: numpy sums the node powers with BLAS (``vdot``, ``einsum``, ``@``), whose order and fused
    multiply-adds a loop cannot copy; it agrees to rounding (relative 1e-12, tested), so an executed operation's
    energy (:meth:`~cps_lirl.domains.assembly.motion.OperationMotion.executed_energy`) differs from the numpy
    value in its last bits."""
    T = x[0]
    m, nq, ns = weights.shape[0], dq.shape[0], x.shape[0] - 1
    inv_t = 1.0 / T
    inv_t2 = 1.0 / (T * T)
    mech_sum = 0.0
    cu_sum = 0.0
    for k in range(m):
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        for j in range(ns):
            z = x[1 + j]
            a0 += P_flat[k, j] * z
            a1 += P_flat[m + k, j] * z
            a2 += P_flat[2 * m + k, j] * z
        s = a0 + p_flat[k]
        sd = (a1 + p_flat[m + k]) * inv_t
        sdd = (a2 + p_flat[2 * m + k]) * inv_t2
        u = min(max(s, 0.0), 1.0) * (n_grid - 1)
        i0 = int(u)
        if i0 > n_grid - 2:
            i0 = n_grid - 2
        w = u - i0
        c1 = sd * sd
        c3, c4 = sdd * w, c1 * w
        wk = weights[k]
        for i in range(nq):
            tau = (sdd * table[i0, i] + c1 * table[i0, nq + i] + table[i0, 2 * nq + i]
                   + c3 * table[i0, 3 * nq + i] + c4 * table[i0, 4 * nq + i] + w * table[i0, 5 * nq + i])
            mech = tau * (sd * dq[i])
            if not regen and mech < 0.0:
                mech = 0.0
            mech_sum += wk * mech
            cu_sum += (wk * copper[i]) * (tau * tau)
    return T * (mech_sum + cu_sum + standby)


def direct_energy(arm: ArmModel, path: PathDynamics, x: ArrayLike, n: int = 2001) -> float:
    """Reference energy [J] of ``x`` with one Pinocchio RNEA call per sample (slow; for tests).

    ``n`` uniform samples in time, trapezoidal rule.
    """
    smp = path.samples(x, n)
    tau = np.array(
        [arm.rnea(q, qd, qdd, path.payload_kg) for q, qd, qdd in zip(smp["q"], smp["qd"], smp["qdd"])]
    )
    power = arm.electrical_power(tau, smp["qd"])
    return float(np.trapezoid(power, smp["t"]))
