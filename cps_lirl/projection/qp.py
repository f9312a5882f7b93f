"""Continuous projection: ``argmin ||x - v||^2  s.t.  A x <= b,  lb <= x <= ub``.

One solver is compiled per block *pattern* (OSQP: sparsity set up once; then ``update(q, l, u,
Ax)``, warm start, solve).  The solver's tolerance never reaches the executed action:

1. if ``v`` is already feasible it is its own projection (exact, no solve);
2. a pure box is projected in closed form (clip);
3. box plus rows: a dual active-set method over the rows only (:func:`box_dual_projection`, a compiled
   kernel in :mod:`cps_lirl.projection.first_paths`, see :mod:`cps_lirl._jit`): the box is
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

import time
from dataclasses import dataclass
from typing import Callable, Hashable

import numpy as np
import osqp
import scipy.sparse as sp

from cps_lirl.logic.spec import Block, as_vector
from cps_lirl.projection.first_paths import FirstPaths, QPPath, box_dual_projection, first_paths

BACKENDS = ("osqp", "piqp")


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
        import piqp  # lazy: optional backend (the piqp extra)

        n = block.n
        self.solver = piqp.DenseSolver()
        self.solver.settings.eps_abs = eps
        self.solver.settings.eps_rel = eps
        self.solver.settings.max_iter = max_iter
        self._setup = False
        self._n = n

    def solve(self, block: Block, v: np.ndarray) -> tuple[np.ndarray | None, str]:
        import piqp  # lazy: optional backend (the piqp extra)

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
        then the caller's, not in ``solve_time_s``, and where they end the projection (``INTERIOR``,
        ``DUAL_EXACT``) ``v`` is not read again.
        """
        t0 = time.perf_counter()
        if first is not None:  # the caller's kernel ran steps 1-3 at v (and checked it): most steps end here
            p = first.path
            if p is QPPath.DUAL_EXACT:
                return QPResult(first.x, "exact", "dual", 0.0, 0.0, time.perf_counter() - t0, block, self.active_tol)
            if p is QPPath.INTERIOR:
                return QPResult(first.x, "interior", "", 0.0, 0.0, time.perf_counter() - t0, block, self.active_tol)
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
        import quadprog  # lazy: the projection stays usable without it (None: the next fallback)
    except ImportError:  # pragma: no cover - quadprog is a dependency; keep the projection usable without it
        return None
    try:
        return np.asarray(quadprog.solve_qp(np.eye(v.shape[0]), np.asarray(v, dtype=np.float64),
                                            -np.ascontiguousarray(G.T), -np.asarray(h, dtype=np.float64), 0)[0])
    except ValueError:  # "constraints are inconsistent" / "matrix G is not positive definite"
        return None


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
