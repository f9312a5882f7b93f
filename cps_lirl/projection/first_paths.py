"""The projection's first paths, compiled: inside, the box, and the dual active-set method with its certificate.

Steps 1-3 of :meth:`~cps_lirl.projection.qp.QPProjector.project` (and step 5 after step 3) in one
``njit`` call (:func:`first_paths_kernel`): ``v`` already feasible, the clip into a pure box, or the
exact dual method over the rows with the box implicit (:func:`box_dual_projection`), certified by the
KKT conditions and pulled to the block's anchor where its rows miss by rounding. A spec's own block
kernel calls :func:`first_paths_kernel` on its numbers; :class:`FirstPaths` names the result and
:class:`QPPath` says which path it took. ``tests/test_projection_fast_paths.py`` checks each kernel against
its numpy definition.
"""

from __future__ import annotations

import enum
from typing import NamedTuple

import numpy as np

from cps_lirl._jit import njit
from cps_lirl.logic.spec import _residual, row_violation


class QPPath(enum.IntEnum):
    """Which path :func:`first_paths` took: steps 1-3 of :meth:`QPProjector.project`, and step 5 after step 3.

    The values are the integer codes the compiled kernels return (numba hands back tuples of plain numbers);
    Python compares against the members.
    """

    INTERIOR = 0  #: ``v`` meets every bound and row; ``x`` is a copy of it
    BOX = 1  #: no rows: ``x`` is the clip into the box
    DUAL_EXACT = 2  #: the dual method certified ``x``, and its rows hold as :meth:`Block.residual` evaluates them
    DUAL_OTHER = 3  #: anything else: the projection goes on past step 3
    NONFINITE = 4  #: ``v`` has a NaN or infinite entry (nothing else was done)
    DUAL_PULLED = 5  #: the dual method certified a point whose rows miss by rounding; ``x`` is it pulled to the anchor


# the codes as the compiled kernels read them (numba freezes module-level ints at compile time)
_INTERIOR, _BOX, _DUAL_EXACT = int(QPPath.INTERIOR), int(QPPath.BOX), int(QPPath.DUAL_EXACT)
_DUAL_OTHER, _NONFINITE, _DUAL_PULLED = int(QPPath.DUAL_OTHER), int(QPPath.NONFINITE), int(QPPath.DUAL_PULLED)
_PATH_OF = {int(p): p for p in QPPath}


class FirstPaths(NamedTuple):
    """The result of :func:`first_paths`: steps 1-3 of :meth:`QPProjector.project` (and step 5 after step 3).

    Attributes:
        x: the point the path gives (``v``, or a copy, on ``NONFINITE`` and on ``DUAL_OTHER`` when the dual method
            did not run).
        viol: the largest row violation of ``x`` as the dual method measured it (0 on ``INTERIOR`` and ``BOX``,
            inf where it did not run).
        certified: whether ``x`` is exact: ``v`` inside, the clip, or the dual method's KKT certificate (on
            ``DUAL_OTHER`` it says whether the dual method certified a point the block's rows reject).
        path: which path (:class:`QPPath`).
        pull: the distance the anchor pull moved ``x`` (0 except on ``DUAL_PULLED``).
    """

    x: np.ndarray
    viol: float
    certified: bool
    path: QPPath
    pull: float

    @classmethod
    def from_kernel(cls, x: np.ndarray, viol: float, certified: bool, path: int, pull: float) -> "FirstPaths":
        """The numbers of :func:`first_paths_kernel` (or of a kernel that calls it), the path code as its
        :class:`QPPath` (an unknown code raises ``KeyError``)."""
        return cls(x, float(viol), bool(certified), _PATH_OF[path], float(pull))



@njit
def _solve_small(M: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """``M^-1 rhs`` for a small symmetric PSD ``M`` (Gaussian elimination with partial pivoting; least
    squares when a pivot vanishes, i.e. dependent working rows)."""
    k = rhs.shape[0]
    a = M.copy()
    y = rhs.copy()
    scale = 0.0
    for i in range(k):
        scale = max(scale, abs(a[i, i]))
    for c in range(k):
        p = c
        for i in range(c + 1, k):
            if abs(a[i, c]) > abs(a[p, c]):
                p = i
        if abs(a[p, c]) <= 1e-13 * scale:
            return np.linalg.lstsq(M, rhs)[0]
        if p != c:
            for j in range(k):
                a[c, j], a[p, j] = a[p, j], a[c, j]
            y[c], y[p] = y[p], y[c]
        for i in range(c + 1, k):
            f = a[i, c] / a[c, c]
            if f != 0.0:
                for j in range(c, k):
                    a[i, j] -= f * a[c, j]
                y[i] -= f * y[c]
    out = np.empty(k)
    for c in range(k - 1, -1, -1):
        s = y[c]
        for j in range(c + 1, k):
            s -= a[c, j] * out[j]
        out[c] = s / a[c, c]
    return out


@njit
def _dual_slope(y0: np.ndarray, c: np.ndarray, lb: np.ndarray, ub: np.ndarray, cb: float, t: float) -> float:
    """``c . clip(y0 - t c, lb, ub) - cb``: the slope of the dual along a multiplier step (non-increasing in ``t``)."""
    s = -cb
    for j in range(y0.shape[0]):
        s += c[j] * min(max(y0[j] - t * c[j], lb[j]), ub[j])
    return s


@njit
def _dual_line_step(y0: np.ndarray, c: np.ndarray, lb: np.ndarray, ub: np.ndarray, cb: float) -> float:
    """The exact line search of :func:`box_dual_projection`: the ``t`` in [0, 1] that maximises the (concave,
    piecewise quadratic) dual along a multiplier step ``d``, i.e. the root of :func:`_dual_slope` with
    ``y0 = v - A_W^T lambda``, ``c = A_W^T d``, ``cb = d . b_W`` (1 where the slope stays positive).

    The slope is piecewise linear between the breakpoints where a variable meets a bound, so the root is
    found exactly: the breakpoints in order, then linear interpolation on the segment where it changes sign.
    """
    n = y0.shape[0]
    g0 = _dual_slope(y0, c, lb, ub, cb, 0.0)
    if not g0 > 0.0:
        return 0.0
    g1 = _dual_slope(y0, c, lb, ub, cb, 1.0)
    if not g1 < 0.0:
        return 1.0
    bp = np.empty(2 * n + 1)
    nb = 0
    for j in range(n):
        if c[j] != 0.0:
            for bound in (lb[j], ub[j]):
                t = (y0[j] - bound) / c[j]
                if 0.0 < t < 1.0:
                    bp[nb] = t
                    nb += 1
    bp[nb] = 1.0
    bs = np.sort(bp[:nb + 1])
    ta, ga = 0.0, g0
    for i in range(nb + 1):
        tb = bs[i]
        gb = _dual_slope(y0, c, lb, ub, cb, tb)
        if gb <= 0.0:
            return tb if ga == gb else ta + (tb - ta) * ga / (ga - gb)  # the slope is linear on [ta, tb]
        ta, ga = tb, gb
    return 1.0


@njit
def _box_dual_kernel(v: np.ndarray, A: np.ndarray, b: np.ndarray, lb: np.ndarray, ub: np.ndarray, max_iter: int,
                     working: np.ndarray, x_start: np.ndarray) -> tuple[np.ndarray, float, bool]:
    """The loop of :func:`box_dual_projection` (``working`` empty: start from the box projection;
    ``x_start`` empty: the free set from ``v``)."""
    m, n = A.shape
    x = np.minimum(np.maximum(v, lb), ub)
    if m == 0:
        return x, -np.inf, True
    r = A @ x - b
    if working.shape[0] == 0 and r.max() <= 0.0:  # the box projection meets every row: they are inactive
        return x, r.max(), True
    inv = np.zeros(m)
    for i in range(m):
        s = 0.0
        for j in range(n):
            s += A[i, j] * A[i, j]
        if s > 0.0:
            inv[i] = 1.0 / np.sqrt(s)
    W = np.empty(m, dtype=np.int64)  # the working rows, W[:k]
    if working.shape[0] > 0:
        k = working.shape[0]
        W[:k] = working
        xs = x if x_start.shape[0] == 0 else x_start
        free = (xs > lb) & (xs < ub)
    else:
        k = 1
        W[0] = np.argmax(r * inv)
        free = (v >= lb) & (v <= ub)
    viol = np.inf
    y = v.copy()
    last_W = np.empty(0, dtype=np.int64)
    last_lw = np.empty(0)
    lam = np.empty(0)  # the multipliers of W[:k] at the current point (empty: none yet)
    for _ in range(max_iter):
        AW = A[W[:k]]
        fr = free.astype(np.float64)
        M = (AW * fr) @ AW.T
        stuck = np.diag(M) <= 0.0
        if stuck.any():
            # a working row without a free variable would never move: free the clipped variables that its
            # growing multiplier moves back into the box (Newton then assumes them free; the next
            # iteration clips them again where needed)
            inward = np.zeros(n, dtype=np.bool_)
            touch = np.zeros(n, dtype=np.bool_)
            for i in range(k):
                if not stuck[i]:
                    continue
                for j in range(n):
                    a = AW[i, j]
                    if (a > 0.0 and y[j] > ub[j]) or (a < 0.0 and y[j] < lb[j]):
                        inward[j] = True
                    if a != 0.0:
                        touch[j] = True
            free = free | (inward if inward.any() else touch)
            fr = free.astype(np.float64)
            M = (AW * fr) @ AW.T
        rhs = AW @ np.where(free, v, x) - b[W[:k]]
        if k == 1:
            d = M[0, 0]
            lw = rhs / d if d > 0.0 else np.zeros(1)
        else:
            lw = _solve_small(M, rhs)
        if lam.shape[0] == k:  # damped: the dual's maximum on the segment to the Newton point
            d_lam = lw - lam
            lw = lam + _dual_line_step(v - AW.T @ lam, AW.T @ d_lam, lb, ub, d_lam @ b[W[:k]]) * d_lam
        y = v - AW.T @ lw
        x = np.minimum(np.maximum(y, lb), ub)
        r = A @ x - b
        viol = r.max()
        if not np.isfinite(viol):
            break
        lw_min = lw.min()
        if viol <= 1e-12 and lw_min >= 0.0:
            rW = r[W[:k]]
            tol = 1e-12 * (np.abs(AW) @ np.abs(x) + np.abs(b[W[:k]]))
            if not ((rW < -tol) & (lw > 0.0)).any():
                return x, viol, True
        new_free = (y >= lb) & (y <= ub)
        if (new_free != free).any():  # the box part of the active set first
            if last_W.shape[0] == k and (last_W == W[:k]).all() and (last_lw == lw).all():
                break  # the same step again (an overshoot the free-set update cannot fix)
            last_W = W[:k].copy()
            last_lw = lw.copy()
            free = new_free
            lam = lw
            continue
        if lw_min < 0.0:  # a row that pulls the wrong way leaves
            i = np.argmin(lw)
            W[i:k - 1] = W[i + 1:k].copy()
            lam = np.concatenate((lw[:i], lw[i + 1:]))
            k -= 1
            if k == 0:
                W[0] = np.argmax(r * inv)
                k = 1
                lam = np.zeros(1)
            continue
        j = np.argmax(r * inv)  # the most violated row joins
        if (W[:k] == j).any() or k == m:  # numerically dependent rows: give up, the caller falls back
            break
        W[k] = j
        lam = np.concatenate((lw, np.zeros(1)))
        k += 1
    return x, viol, False


@njit
def anchor_pull(A: np.ndarray, b: np.ndarray, lb: np.ndarray, ub: np.ndarray, x: np.ndarray,
                anchor: np.ndarray) -> tuple[np.ndarray, float, bool]:
    """:func:`pull_to_anchor` ``(A, b, x, anchor, Block.residual)`` for a point ``x`` in the box, compiled:
    ``(y, distance moved, done)``; ``done`` is False (and ``x`` returned) where the anchor does not hold every
    row strictly, which the Python function reports as an error.

    The step is the largest from the anchor towards ``x`` that keeps every row; it shrinks geometrically while
    :meth:`Block.residual` (its compiled definition, the bounds included) is above 0 at the result.
    """
    m, n = A.shape
    t = 1.0
    for i in range(m):
        s_anchor = 0.0
        s_step = 0.0
        for j in range(n):
            s_anchor += A[i, j] * anchor[j]
            s_step += A[i, j] * (x[j] - anchor[j])
        slack = b[i] - s_anchor
        if not slack > 0.0:
            return x, 0.0, False
        if s_step > 0.0 and slack / s_step < t:
            t = slack / s_step
    y = np.empty(n)
    shrink = 1e-12
    while True:
        for j in range(n):
            y[j] = anchor[j] + t * (x[j] - anchor[j])
        if _residual(A, b, lb, ub, y) <= 0.0:
            break
        if shrink >= 1.0:
            y[:] = anchor
            if _residual(A, b, lb, ub, y) > 0.0:
                return x, 0.0, False
            break
        t *= 1.0 - shrink
        shrink *= 10.0
    d = 0.0
    for j in range(n):
        d += (y[j] - x[j]) ** 2
    return y, np.sqrt(d), True


@njit
def first_paths_kernel(v: np.ndarray, A: np.ndarray, b: np.ndarray, lb: np.ndarray, ub: np.ndarray,
                       anchor: np.ndarray, dual_iter: int) -> tuple[np.ndarray, float, bool, int, float]:
    """:func:`first_paths` compiled, its result as the plain tuple ``(x, viol, certified, path code, pull)`` (the
    fields of :class:`FirstPaths`, the code a :class:`QPPath` value): a spec's block kernel calls it on its own
    numbers and hands the result, named by :meth:`FirstPaths.from_kernel`, to ``project``.

    ``NONFINITE``: ``v`` has a NaN or infinite entry (nothing else is done);
    ``INTERIOR``: ``v`` meets every bound and row (``x`` a copy); ``BOX``: no rows, ``x`` the clip;
    ``DUAL_EXACT``: the dual method certified ``x`` and its rows hold as :meth:`Block.residual` evaluates
    them (:func:`~cps_lirl.logic.spec.row_violation`); ``DUAL_PULLED``: it certified a point whose rows
    miss by rounding (the certificate allows 1e-12), and ``x`` is that point pulled towards ``anchor``
    (:func:`anchor_pull`, ``pull`` the distance; its residual is 0); ``DUAL_OTHER``: anything else
    (``certified`` says whether the dual method certified; ``dual_iter`` 0: it did not run, ``x`` is ``v``).
    ``pull`` is 0 except on ``DUAL_PULLED``.
    """
    m, n = A.shape
    for j in range(n):
        if not np.isfinite(v[j]):
            return v, np.inf, False, _NONFINITE, 0.0
    inside = True
    for j in range(n):
        if not (v[j] >= lb[j] and v[j] <= ub[j]):
            inside = False
            break
    if inside and m and not row_violation(A, b, v) <= 0.0:
        inside = False
    if inside:
        return v.copy(), 0.0, True, _INTERIOR, 0.0
    if m == 0:
        return np.minimum(np.maximum(v, lb), ub), 0.0, True, _BOX, 0.0
    if dual_iter <= 0:
        return v.copy(), np.inf, False, _DUAL_OTHER, 0.0
    x, viol, ok = _box_dual_kernel(v, A, b, lb, ub, dual_iter, np.empty(0, dtype=np.int64), np.empty(0))
    if ok and viol <= 0.0 and row_violation(A, b, x) <= 0.0:  # the block's own residual decides
        return x, viol, ok, _DUAL_EXACT, 0.0
    if ok:  # x is in the box (a clip) and certified: only rounding in the rows is left (step 5)
        y, pull, done = anchor_pull(A, b, lb, ub, x, anchor)
        if done:
            return y, viol, ok, _DUAL_PULLED, pull
    return x, viol, ok, _DUAL_OTHER, 0.0


def first_paths(v: np.ndarray, A: np.ndarray, b: np.ndarray, lb: np.ndarray, ub: np.ndarray, anchor: np.ndarray,
                dual_iter: int) -> FirstPaths:
    """Steps 1-3 of :meth:`QPProjector.project` (and step 5 after step 3) in one compiled call
    (:func:`first_paths_kernel`, which says what each :class:`QPPath` means here), the result named.

    The arrays are taken as they are (1-D / 2-D float64, as a :class:`Block` holds them).
    """
    return FirstPaths.from_kernel(*first_paths_kernel(v, A, b, lb, ub, anchor, dual_iter))


def box_dual_projection(v: np.ndarray, A: np.ndarray, b: np.ndarray, lb: np.ndarray, ub: np.ndarray,
                        max_iter: int = 12, working: np.ndarray | None = None,
                        x_start: np.ndarray | None = None) -> tuple[np.ndarray, float, bool]:
    """Exact projection of ``v`` onto ``{x : A x <= b, lb <= x <= ub}`` by an active-set method on the rows' dual.

    The box stays implicit: for multipliers ``lambda >= 0`` of the rows the minimiser of the Lagrangian
    over the box is ``x(lambda) = clip(v - A^T lambda, lb, ub)``.  A working set ``W`` of rows, held as
    equalities, and the set ``F`` of variables inside the box (closed: a variable at a kink counts as
    free) give one small linear system per iteration, ``(A_WF A_WF^T) lambda_W = A_W z - b_W`` with
    ``z = v`` on ``F`` and ``x`` elsewhere; then ``F`` is updated from ``v - A_W^T lambda_W`` until it is
    consistent, a row with a negative multiplier leaves ``W``, else the most violated row (in distance,
    ``r_i / ||A_i||``) joins.  ``W`` starts from the most violated row of the box projection, or from
    ``working`` (with ``F`` from ``x_start``: a solver's estimate).

    That system is a (semismooth) Newton step on the dual restricted to ``W``.  From the second iteration
    on, the step is damped by an exact line search (:func:`_dual_line_step`): the new multipliers maximise
    the dual on the segment from the current ones to Newton's.  Undamped, the free set can cycle where
    ``v`` lies far outside the box (an EV priority request far above the chargers' bounds), and every such
    block fell back to Goldfarb-Idnani. The hand-worked case is in ``tests/test_projection_fast_paths.py``.

    The result is accepted only on the KKT certificate of the strictly convex QP: ``x`` *is*
    ``clip(v - A^T lambda)`` (stationarity, with box multipliers ``>= 0`` by construction), ``lambda >= 0``,
    every row feasible to 1e-12 and every row with ``lambda_i > 0`` tight to rounding
    (``|r_i| <= 1e-12 (|A_i| |x| + |b_i|)``).  Returns ``(x, max row violation, certified)``; when not
    certified the caller falls back to another method.
    """
    v = np.ascontiguousarray(v, dtype=np.float64)
    A = np.ascontiguousarray(A, dtype=np.float64)
    w = np.empty(0, dtype=np.int64) if working is None else np.ascontiguousarray(working, dtype=np.int64)
    xs = np.empty(0) if x_start is None or not len(w) else np.ascontiguousarray(x_start, dtype=np.float64)
    x, viol, ok = _box_dual_kernel(v, A, np.ascontiguousarray(b, dtype=np.float64),
                                   np.ascontiguousarray(lb, dtype=np.float64),
                                   np.ascontiguousarray(ub, dtype=np.float64), int(max_iter), w, xs)
    return x, float(viol), bool(ok)

