"""Continuous projection: ``argmin ||x - v||^2  s.t.  A x <= b,  lb <= x <= ub``.

One solver is compiled per block *pattern* (OSQP: sparsity set up once; then ``update(q, l, u,
Ax)``, warm start, solve).  The solver's tolerance never reaches the executed action:

1. if ``v`` is already feasible it is its own projection (exact, no solve);
2. a pure box is projected in closed form (clip);
3. box plus rows: a dual active-set method over the rows only (:func:`box_dual_projection`, a compiled
   kernel, see :mod:`cps_lirl._jit`): the box is
   kept implicit, ``x(lambda) = clip(v - A^T lambda, lb, ub)``, and the multipliers of the working rows
   solve one small linear system per iteration; the result is accepted only when it passes an exact
   KKT certificate (``lambda >= 0``, rows feasible to 1e-12, complementarity to rounding), so it is
   the projection (``status="exact"``, ``solver_status="dual"``); where it does not certify within
   ``dual_iter`` iterations, Goldfarb-Idnani's dual method (quadprog) on the stacked rows
   (``solver_status="goldfarb-idnani"``); otherwise
4. (a) up to ``warm_iter`` active-set corrections are tried from the rows ``v`` violates;
   when they reach the KKT conditions the result is exact and no solver is called; else (b) the QP is solved to a loose tolerance (default 1e-3: it only has to find the active
   set), then *finished exactly*: the dual method of step 3 from the solver's active rows, else, starting from the solver's active set, the equality-constrained
   projection is solved in closed form and the set corrected (a row with a negative multiplier
   leaves, the most violated row joins) until the KKT conditions hold -- primal feasible to 1e-12,
   multipliers non-negative -- so the result is the exact projection to rounding
   (``status="exact"``); measured with ``scripts/bench_assembly.py``, the loose tolerance plus
   the finish is faster than a tight solve and agrees with SLSQP at ftol 1e-12 to ~1e-12;
5. if the finished point still violates a row by any amount (rounding), it is pulled along the
   segment towards the block's strictly feasible ``anchor`` just far enough to satisfy every row;
   a move of more than 1e-9 is reported as ``status="pulled"`` (distance in ``pull``).
"""

from __future__ import annotations

import enum
import time
from dataclasses import dataclass
from typing import Callable, Hashable, NamedTuple

import numpy as np
import scipy.sparse as sp

from cps_lirl._jit import njit
from cps_lirl.logic.spec import Block, _residual, as_vector, row_violation

BACKENDS = ("osqp", "piqp")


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


@dataclass
class QPResult:
    """Outcome of one continuous projection.

    Attributes:
        x: the projected point (always satisfies the block's rows and bounds).
        status: ``interior`` (v was feasible), ``box`` (closed form), ``exact`` (active-set KKT
            finish accepted), ``pulled`` (anchor pull was needed), ``anchor`` (solver failed;
            the anchor itself is returned).
        solver_status: the backend's own status string (``""`` when no solve was needed).
        residual: largest row/bound violation of ``x`` (<= 0 means feasible).
        pull: distance moved by the anchor pull (0 when not pulled).
        solve_time_s: wall time of this projection.
        block: the block projected onto (for :attr:`active`).
        active_tol: a row within this of its bound counts as active.
    """

    x: np.ndarray
    status: str
    solver_status: str
    residual: float
    pull: float
    solve_time_s: float
    block: Block | None = None
    active_tol: float = 1e-6

    @property
    def active(self) -> np.ndarray:
        """Indices of the active rows of the stacked system ``G x <= h`` (A rows, then ub, then lb), computed
        on demand (none for the ``anchor`` fallback)."""
        if self.block is None or self.status == "anchor":
            return np.zeros(0, dtype=np.int64)
        G, h = stacked(self.block)
        return np.flatnonzero(G @ self.x - h >= -self.active_tol)


def stacked(block: Block) -> tuple[np.ndarray, np.ndarray]:
    """``G x <= h`` with G = [A; I; -I], h = [b; ub; -lb]."""
    n = block.n
    eye = np.eye(n)
    return np.vstack([block.A, eye, -eye]), np.concatenate([block.b, block.ub, -block.lb])


def _max_violation(G: np.ndarray, h: np.ndarray, x: np.ndarray) -> float:
    return float(np.max(G @ x - h))


def equality_projection(v: np.ndarray, C: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Projection of ``v`` onto ``{x : C x = d}`` and its multipliers (least-squares if rank-deficient)."""
    if C.shape[0] == 0:
        return v.copy(), np.zeros(0)
    try:
        lam = np.linalg.solve(C @ C.T, C @ v - d)
    except np.linalg.LinAlgError:  # degenerate vertex: dependent active rows
        lam, *_ = np.linalg.lstsq(C @ C.T, C @ v - d, rcond=None)
    return v - C.T @ lam, lam


class _OSQPSolver:
    def __init__(self, block: Block, eps: float, max_iter: int) -> None:
        import osqp

        n, m = block.n, block.A.shape[0]
        dense = np.vstack([np.ones((m, n)), np.eye(n)])  # structural pattern: A dense, then I
        pattern = sp.csc_matrix(dense)
        self._rows = pattern.indices.copy()
        self._cols = np.repeat(np.arange(n), np.diff(pattern.indptr))
        self._m = m
        data = np.vstack([block.A, np.eye(n)])[self._rows, self._cols]
        M = sp.csc_matrix((data, pattern.indices, pattern.indptr), shape=dense.shape)
        l, u = self._lu(block)
        self._A = block.A
        self.solver = osqp.OSQP()
        self.solver.setup(
            sp.identity(n, format="csc"), np.zeros(n), M, l, u,
            verbose=False, eps_abs=eps, eps_rel=eps, polishing=False, warm_starting=True,
            max_iter=max_iter, check_termination=5, scaling=10,
        )

    def _lu(self, block: Block) -> tuple[np.ndarray, np.ndarray]:
        l = np.concatenate([np.full(self._m, -np.inf), block.lb])
        u = np.concatenate([block.b, block.ub])
        return l, u

    def solve(self, block: Block, v: np.ndarray) -> tuple[np.ndarray | None, str]:
        l, u = self._lu(block)
        if block.A is not self._A and not np.array_equal(block.A, self._A):
            # new matrix values: OSQP refactors the KKT system; unchanged matrices skip that
            data = np.vstack([block.A, np.eye(block.n)])[self._rows, self._cols]
            self.solver.update(q=-v, l=l, u=u, Ax=data)
            self._A = block.A
        else:
            self.solver.update(q=-v, l=l, u=u)
        res = self.solver.solve(raise_error=False)
        status = str(res.info.status)
        x = res.x
        if x is None or not np.all(np.isfinite(x)):
            return None, status
        return np.asarray(x, dtype=np.float64), status


class _PIQPSolver:
    def __init__(self, block: Block, eps: float, max_iter: int) -> None:
        import piqp

        n = block.n
        self.solver = piqp.DenseSolver()
        self.solver.settings.eps_abs = eps
        self.solver.settings.eps_rel = eps
        self.solver.settings.max_iter = max_iter
        self._setup = False
        self._n = n

    def solve(self, block: Block, v: np.ndarray) -> tuple[np.ndarray | None, str]:
        import piqp

        G = np.asfortranarray(block.A if block.A.shape[0] else np.zeros((0, self._n)))
        hu = block.b.copy()
        hl = np.full_like(hu, -np.inf)
        if not self._setup:
            self.solver.setup(np.asfortranarray(np.eye(self._n)), -v, None, None, G, hl, hu, block.lb, block.ub)
            self._setup = True
        else:
            self.solver.update(c=-v, G=G, h_l=hl, h_u=hu, x_l=block.lb, x_u=block.ub)
        status = self.solver.solve()
        x = np.asarray(self.solver.result.x, dtype=np.float64)
        ok = status == piqp.PIQP_SOLVED
        return (x if ok and np.all(np.isfinite(x)) else None), str(status)


class QPProjector:
    """Projects onto block polytopes, one compiled solver per block pattern.

    Args:
        backend: ``"osqp"`` (default) or ``"piqp"``.
        eps: solver tolerance (absolute and relative) before the exact finish.
        active_tol: a row counts as active for the exact finish when within this of its bound.
        max_iter: solver iteration cap.
        finish_iter: active-set corrections allowed after the solver.
        warm_iter: active-set corrections tried *before* the solver, from the rows ``v`` violates
            (0: always call the solver). Small QPs whose violated rows are (nearly) the active set
            -- most of the assembly and EV blocks -- are then solved exactly without the solver
            (``solver_status == ""``); the rest go to OSQP/PIQP and the finish.
        dual_iter: iterations of the dual active-set method over the rows (:func:`box_dual_projection`),
            tried first on blocks with at most twice as many rows as variables and as the first exact
            finish after the solver (0: never); when it does not certify its result the warm try /
            solver path above runs.
    """

    def __init__(self, backend: str = "osqp", eps: float = 1e-3, active_tol: float = 1e-6, max_iter: int = 10000,
                 finish_iter: int = 25, warm_iter: int = 6, dual_iter: int = 12) -> None:
        if backend not in BACKENDS:
            raise ValueError(f"qp backend {backend!r} is not one of {list(BACKENDS)}")
        self.backend = backend
        self.eps = eps
        self.active_tol = active_tol
        self.max_iter = max_iter
        self.finish_iter = finish_iter
        self.warm_iter = warm_iter
        self.dual_iter = dual_iter
        self._solvers: dict[Hashable, object] = {}

    def _solver(self, block: Block):
        key = (block.pattern, block.n, block.A.shape[0])
        s = self._solvers.get(key)
        if s is None:
            cls = _OSQPSolver if self.backend == "osqp" else _PIQPSolver
            s = cls(block, self.eps, self.max_iter)
            self._solvers[key] = s
        return s

    def project(self, block: Block, v: np.ndarray, first: FirstPaths | None = None) -> QPResult:
        """Project ``v`` onto ``block`` (the numbered steps below).

        ``first``: the result of :func:`first_paths` at ``(v, block, self.dual_iter)`` where the caller's compiled
        kernel has already run them (a spec's block builder, one compiled call fewer per step); their time is
        then the caller's, not in ``solve_time_s``.
        """
        t0 = time.perf_counter()
        v = as_vector(v)
        lb, ub, A, b = block.lb, block.ub, block.A, block.b
        n, m = lb.shape[0], b.shape[0]
        if v.shape[0] != n:
            raise ValueError(f"project: v has {v.shape[0]} entries, block has {n}")
        # 1. already feasible (its residual is then 0), 2. box only: exact in closed form, 3. the dual
        #    active-set method over the rows, accepted only on an exact KKT certificate -- one compiled call
        tol = self.active_tol
        anchor = block.anchor
        if first is None:
            first = first_paths(v, A, b, lb, ub, anchor, self.dual_iter)
        if first.path == QPPath.NONFINITE:  # a NaN or inf entry: the anchor's there
            v = np.where(np.isfinite(v), v, anchor)
            first = first_paths(v, A, b, lb, ub, anchor, self.dual_iter)
        path, x = first.path, first.x
        if path == QPPath.INTERIOR:
            return QPResult(x, "interior", "", 0.0, 0.0, time.perf_counter() - t0, block, tol)
        if path == QPPath.BOX:
            return QPResult(x, "box", "", 0.0, 0.0, time.perf_counter() - t0, block, tol)
        if path == QPPath.DUAL_EXACT:
            return QPResult(x, "exact", "dual", 0.0, 0.0, time.perf_counter() - t0, block, tol)
        if path == QPPath.DUAL_PULLED:  # step 5 done in the same call (a move of rounding size stays "exact")
            pull = first.pull
            return QPResult(x, "exact" if pull <= 1e-9 else "pulled", "dual", 0.0, pull, time.perf_counter() - t0,
                            block, tol)
        viol, ok = first.viol, first.certified
        solver_status = "dual"
        G = h = None
        if self.dual_iter > 0:
            if not ok:
                # 3b. where the dual method does not certify (v far outside, e.g. priority requests far
                #     above the bounds): Goldfarb-Idnani on the stacked rows, exact and cheaper than
                #     OSQP plus a finish at these sizes
                G, h = stacked(block)
                x_gi = goldfarb_idnani(v, G, h)
                if x_gi is not None:
                    viol = _max_violation(G, h, x_gi)
                    if viol <= 1e-9 * (1.0 + float(np.max(np.abs(h)))):
                        x, ok, solver_status = x_gi, True, "goldfarb-idnani"
        if not ok:
            x, viol, ok, solver_status, G, h = self._project_stacked(block, v)
            if x is None:
                x = block.anchor.copy()
                return QPResult(x, "anchor", solver_status, block.residual(x), float(np.linalg.norm(x - v)),
                                time.perf_counter() - t0, block, tol)
        status = "exact" if ok else "solver"
        # 5. pull towards the strictly feasible anchor if any row is still violated (by rounding
        #    after an exact finish: the move is then ~1e-16 and the status stays "exact")
        #    The block's own residual decides (``A @ x`` and the stacked ``G @ x`` may round differently).
        pull = 0.0
        residual = block.residual(x)
        if viol > 0.0 or residual > 0.0:
            # the dual path's x lies in the box (a clip): its rows alone set the step (the check is full)
            Gp, hp = (A, b) if G is None else (G, h)
            x, pull = pull_to_anchor(Gp, hp, x, block.anchor, block.residual)
            residual = 0.0  # pull_to_anchor checked block.residual(x) <= 0
            if pull > 1e-9:  # more than rounding
                status = "pulled"
        return QPResult(x, status, solver_status, residual, pull, time.perf_counter() - t0, block, tol)

    def _project_stacked(self, block: Block, v: np.ndarray):
        """Step 4: warm active-set try on the stacked rows, else the solver and the exact finish.

        Returns ``(x or None, max violation, exact, solver status, G, h)`` (the stacked system, reused).
        """
        G, h = stacked(block)
        ok = False
        x, viol, solver_status = v, np.inf, ""
        if self.warm_iter > 0:
            # 4a. a few active-set corrections from the rows v violates: exact when they converge
            x, viol, ok = active_set_finish(v, G, h, np.flatnonzero(G @ v - h > 0.0), self.warm_iter)
        if not ok:
            x_solver, solver_status = self._solver(block).solve(block, v)
            if x_solver is None:
                return None, np.inf, False, solver_status, G, h
            # 4b. exact finish: the dual method from the solver's active rows, else the stacked finish
            #     from its active set (drop a row whose multiplier is negative, add the most violated
            #     row) until the KKT conditions hold
            m = block.A.shape[0]
            slack = G @ x_solver - h
            if self.dual_iter > 0:
                x, viol, ok = box_dual_projection(v, block.A, block.b, block.lb, block.ub, self.dual_iter,
                                                  np.flatnonzero(slack[:m] >= -self.active_tol), x_solver)
                if ok:
                    return x, viol, ok, solver_status, G, h

            x, viol, ok = active_set_finish(v, G, h, np.flatnonzero(slack >= -self.active_tol), self.finish_iter)
            if not ok:
                # 4c. Goldfarb-Idnani's dual active-set method (quadprog), exact for this strictly convex
                #     QP; reached where v lies far outside (e.g. a priority request far above the bounds)
                x_gi = goldfarb_idnani(v, G, h)
                if x_gi is not None:
                    viol_gi = _max_violation(G, h, x_gi)
                    if viol_gi <= 1e-9 * (1.0 + float(np.max(np.abs(h)))):
                        return x_gi, viol_gi, True, solver_status, G, h
                viol_s = _max_violation(G, h, x_solver)
                if viol_s < viol:
                    x, viol = x_solver, viol_s
        return x, viol, ok, solver_status, G, h


def goldfarb_idnani(v: np.ndarray, G: np.ndarray, h: np.ndarray) -> np.ndarray | None:
    """``argmin ||x - v||^2 s.t. G x <= h`` by quadprog (None if it is not installed or reports failure)."""
    try:
        import quadprog
    except ImportError:  # pragma: no cover - quadprog is a dependency; keep the projection usable without it
        return None
    try:
        return np.asarray(quadprog.solve_qp(np.eye(v.shape[0]), np.asarray(v, dtype=np.float64),
                                            -np.ascontiguousarray(G.T), -np.asarray(h, dtype=np.float64), 0)[0])
    except ValueError:  # "constraints are inconsistent" / "matrix G is not positive definite"
        return None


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


def active_set_finish(v: np.ndarray, G: np.ndarray, h: np.ndarray, active: np.ndarray,
                      max_iter: int = 25) -> tuple[np.ndarray, float, bool]:
    """Exact projection of ``v`` onto ``{x : G x <= h}`` from an estimate of the active set.

    A primal-dual active-set correction: project onto the active rows as equalities; a row with a
    negative multiplier leaves the set, else the most violated row joins it; stop when the point is
    feasible (to 1e-12, rounding is left to the anchor pull) and every multiplier is non-negative,
    i.e. the KKT conditions of the strictly convex QP hold, so the point is *the* projection.
    Returns ``(x, max violation, converged)``.
    """
    W = list(active)
    x, viol = v, np.inf
    for _ in range(max_iter):
        x, lam = equality_projection(v, G[W], h[W])
        if lam.size and lam.min() < -1e-10:
            W.pop(int(np.argmin(lam)))
            continue
        r = G @ x - h
        k = int(np.argmax(r))
        viol = float(r[k])
        if viol <= 1e-12:
            return x, viol, True
        if k in W:  # numerically dependent rows: give up, the caller falls back
            break
        W.append(k)
    return x, float(np.max(G @ x - h)), False


def pull_to_anchor(G: np.ndarray, h: np.ndarray, x: np.ndarray, anchor: np.ndarray,
                   residual: Callable[[np.ndarray], float] | None = None) -> tuple[np.ndarray, float]:
    """Largest step from ``anchor`` towards ``x`` that keeps every row of ``G y <= h``.

    ``anchor`` must be strictly feasible; the returned point is then feasible in floating point
    (checked, with the step shrunk geometrically on a rounding miss): ``max(G y - h) <= 0`` and, when
    given, ``residual(y) <= 0`` (e.g. :meth:`Block.residual`, whose ``A @ y`` may round differently
    from the stacked product).
    """
    d = x - anchor
    Gd = G @ d
    slack = h - G @ anchor
    if np.any(slack <= 0):
        raise ValueError("pull_to_anchor: the anchor is not strictly feasible")
    with np.errstate(divide="ignore", invalid="ignore"):
        ratios = np.where(Gd > 0, slack / Gd, np.inf)
    t = min(1.0, float(np.min(ratios)))
    y = anchor + t * d
    shrink = 1e-12
    while np.max(G @ y - h) > 0.0 or (residual is not None and residual(y) > 0.0):
        if shrink >= 1.0:
            y = anchor.copy()
            if residual is not None and residual(y) > 0.0:
                raise ValueError("pull_to_anchor: the anchor is not strictly feasible")
            break
        t *= 1.0 - shrink
        shrink *= 10.0
        y = anchor + t * d
    return y, float(np.linalg.norm(y - x))
