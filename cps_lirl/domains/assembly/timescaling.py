"""The time scaling of an operation: a clamped uniform cubic B-spline ``s(tau)`` in normalised time.

Its control points are the trajectory's shape parameters (:class:`TimeScaling`); the derivative maps
``D1``, ``D2`` make ``s'`` and ``s''`` linear in them, which is what turns the joint limits into linear rows
(:meth:`cps_lirl.domains.assembly.robot.PathDynamics.polytope`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.interpolate import BSpline

FloatArray = NDArray[np.float64]


# --------------------------------------------------------------------------------------------------
# Time scaling
# --------------------------------------------------------------------------------------------------
class TimeScaling:
    """Clamped uniform cubic B-spline time scaling ``s(tau)``, ``tau in [0, 1]``.

    Control points ``sigma_0..sigma_{n-1}`` with ``sigma_0 = sigma_1 = 0`` and
    ``sigma_{n-2} = sigma_{n-1} = 1`` fixed, so ``s(0) = 0``, ``s(1) = 1`` and ``s'(0) = s'(1) = 0``
    (the arm is at rest at both ends). The free *shape* parameters are ``sigma_2..sigma_{n-3}``.
    Knots: ``[0]*4 + uniform interior (n-4 knots) + [1]*4`` (``n - 3`` polynomial pieces).

    ``D1`` ((n-1) x n) maps sigma to the control points of ``s'`` (a quadratic B-spline on knots
    ``t[1:-1]``) and ``D2`` ((n-2) x n) maps sigma to the control points of ``s''`` (piecewise linear,
    knots ``t[2:-2]``).
    """

    degree = 3

    def __init__(self, n_ctrl: int = 8) -> None:
        if n_ctrl < 5:
            raise ValueError(f"n_ctrl must be >= 5 (at least one free shape parameter), got {n_ctrl}")
        self.n_ctrl = int(n_ctrl)
        n, k = self.n_ctrl, self.degree
        self.knots: FloatArray = np.r_[np.zeros(k + 1), np.linspace(0, 1, n - 2)[1:-1], np.ones(k + 1)]
        self.D1: FloatArray = self._diff(self.knots, k, n)
        self.D2: FloatArray = self._diff(self.knots[1:-1], k - 1, n - 1) @ self.D1
        # sigma = E @ shape + f
        self.E: FloatArray = np.zeros((n, self.n_shape))
        self.E[2 : n - 2] = np.eye(self.n_shape)
        self.f: FloatArray = np.zeros(n)
        self.f[n - 2 :] = 1.0

    @staticmethod
    def _diff(t: FloatArray, k: int, n: int) -> FloatArray:
        """Matrix of the derivative coefficients ``k (c_{j+1} - c_j) / (t_{j+k+1} - t_{j+1})``."""
        D = np.zeros((n - 1, n))
        for j in range(n - 1):
            h = t[j + k + 1] - t[j + 1]
            D[j, j], D[j, j + 1] = -k / h, k / h
        return D

    @property
    def n_shape(self) -> int:
        """Number of free shape parameters, ``n_ctrl - 4``."""
        return self.n_ctrl - 4

    @property
    def breakpoints(self) -> FloatArray:
        """Distinct knots in [0, 1] (ends of the polynomial pieces)."""
        return np.unique(self.knots)

    def default_shape(self) -> FloatArray:
        """Evenly spaced, strictly increasing interior control points in (0, 1)."""
        return np.linspace(0.0, 1.0, self.n_ctrl - 2)[1:-1].copy()

    def full(self, shape: ArrayLike) -> FloatArray:
        """All control points sigma (length n_ctrl) from the shape parameters."""
        z = np.asarray(shape, dtype=float).reshape(-1)
        if z.shape != (self.n_shape,):
            raise ValueError(f"expected {self.n_shape} shape parameters, got {z.shape}")
        return self.E @ z + self.f

    def basis(self, taus: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Matrices ``(B0, B1, B2)``, each ``(len(taus), n_ctrl)``: ``s^(r)(taus) = B_r @ sigma``.

        Derivatives are with respect to normalised time tau.
        """
        x = np.clip(np.asarray(taus, dtype=float).reshape(-1), 0.0, 1.0)
        t, k = self.knots, self.degree
        B0 = BSpline.design_matrix(x, t, k).toarray()
        B1 = BSpline.design_matrix(x, t[1:-1], k - 1).toarray() @ self.D1
        B2 = BSpline.design_matrix(x, t[2:-2], k - 2).toarray() @ self.D2
        return B0, B1, B2

    def spline(self, sigma: ArrayLike) -> BSpline:
        """The scipy BSpline ``s(tau)`` for control points sigma."""
        return BSpline(self.knots, np.asarray(sigma, dtype=float), self.degree)

