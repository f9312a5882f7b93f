"""Continuous projection: ``argmin ||x - v||^2  s.t.  A x <= b,  lb <= x <= ub``.

One solver is compiled per block *pattern* (OSQP: sparsity set up once; then ``update(q, l, u,
Ax)``, warm start, solve).  The solver's tolerance never reaches the executed action:

1. if ``v`` is already feasible it is its own projection (exact, no solve);
2. a pure box is projected in closed form (clip);
3. otherwise the QP is solved, then *finished exactly*: the active set the solver found is used to
   solve the equality-constrained projection in closed form (KKT), accepted when it is primal
   feasible and its multipliers are non-negative (then it is the exact projection, to rounding);
4. if the finished point still violates a row by any amount, it is pulled along the segment
   towards the block's strictly feasible ``anchor`` just far enough to satisfy every row
   (``status="pulled"``; the distance moved is reported in ``pull``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Hashable

import numpy as np
import scipy.sparse as sp

from cps_lirl.logic.spec import Block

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
        active: indices of active rows of the stacked system ``G x <= h`` (A rows, then ub, then lb).
        pull: distance moved by the anchor pull (0 when not pulled).
        solve_time_s: wall time of this projection.
    """

    x: np.ndarray
    status: str
    solver_status: str
    residual: float
    active: np.ndarray
    pull: float
    solve_time_s: float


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
            verbose=False, eps_abs=eps, eps_rel=eps, polishing=True, warm_starting=True,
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
    """

    def __init__(self, backend: str = "osqp", eps: float = 1e-7, active_tol: float = 1e-6, max_iter: int = 10000) -> None:
        if backend not in BACKENDS:
            raise ValueError(f"qp backend {backend!r} is not one of {list(BACKENDS)}")
        self.backend = backend
        self.eps = eps
        self.active_tol = active_tol
        self.max_iter = max_iter
        self._solvers: dict[Hashable, object] = {}

    def _solver(self, block: Block):
        key = (block.pattern, block.n, block.A.shape[0])
        s = self._solvers.get(key)
        if s is None:
            cls = _OSQPSolver if self.backend == "osqp" else _PIQPSolver
            s = cls(block, self.eps, self.max_iter)
            self._solvers[key] = s
        return s

    def project(self, block: Block, v: np.ndarray) -> QPResult:
        t0 = time.perf_counter()
        v = np.asarray(v, dtype=np.float64).reshape(-1)
        if v.shape[0] != block.n:
            raise ValueError(f"project: v has {v.shape[0]} entries, block has {block.n}")
        v = np.where(np.isfinite(v), v, block.anchor)
        m = block.A.shape[0]
        # 1. already feasible, 2. box only: exact in closed form
        inside_box = np.all(v >= block.lb) and np.all(v <= block.ub)
        if inside_box and (m == 0 or np.all(block.A @ v <= block.b)):
            return QPResult(v.copy(), "interior", "", block.residual(v), np.zeros(0, dtype=np.int64), 0.0,
                            time.perf_counter() - t0)
        if m == 0:
            x = np.clip(v, block.lb, block.ub)
            G, h = stacked(block)
            active = np.flatnonzero(np.abs(G @ x - h) <= 0.0)
            return QPResult(x, "box", "", block.residual(x), active, 0.0, time.perf_counter() - t0)
        G, h = stacked(block)
        x_solver, solver_status = self._solver(block).solve(block, v)
        if x_solver is None:
            x = block.anchor.copy()
            return QPResult(x, "anchor", solver_status, block.residual(x), np.zeros(0, dtype=np.int64),
                            float(np.linalg.norm(x - v)), time.perf_counter() - t0)
        # 3. exact finish on the solver's active set
        slack = G @ x_solver - h
        active = np.flatnonzero(slack >= -self.active_tol)
        x_eq, lam = equality_projection(v, G[active], h[active])
        viol_eq = _max_violation(G, h, x_eq)
        if np.all(lam >= -1e-9) and viol_eq <= 1e-12:
            x, viol, status = x_eq, viol_eq, "exact"
        else:
            viol_s = _max_violation(G, h, x_solver)
            x, viol, status = (x_eq, viol_eq, "solver") if viol_eq < viol_s else (x_solver, viol_s, "solver")
        # 4. pull towards the strictly feasible anchor if any row is still violated (by rounding
        #    after an exact finish: the move is then ~1e-16 and the status stays "exact")
        pull = 0.0
        if viol > 0.0:
            x, pull = pull_to_anchor(G, h, x, block.anchor)
            if pull > 1e-12:
                status = "pulled"
        return QPResult(x, status, solver_status, block.residual(x), active, pull, time.perf_counter() - t0)


def pull_to_anchor(G: np.ndarray, h: np.ndarray, x: np.ndarray, anchor: np.ndarray) -> tuple[np.ndarray, float]:
    """Largest step from ``anchor`` towards ``x`` that keeps every row of ``G y <= h``.

    ``anchor`` must be strictly feasible; the returned point is then feasible in floating point
    (checked, with the step shrunk geometrically on a rounding miss).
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
    while np.max(G @ y - h) > 0.0:
        if shrink >= 1.0:
            y = anchor.copy()
            break
        t *= 1.0 - shrink
        shrink *= 10.0
        y = anchor + t * d
    return y, float(np.linalg.norm(y - x))
