"""A naive reference projection for benchmarks: SciPy SLSQP on the same QP.

``min ||x - v||^2  s.t.  A x <= b,  lb <= x <= ub`` solved by ``scipy.optimize.minimize(method="SLSQP")``
from ``clip(v)`` with ``ftol=1e-12``. It is what a straightforward implementation would do; the
benchmark scripts time it side by side with :class:`~cps_lirl.projection.qp.QPProjector`.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.optimize import minimize

from cps_lirl.logic.spec import Block


def slsqp_projection(block: Block, v: np.ndarray) -> tuple[np.ndarray, bool, float]:
    """``(x, ok, seconds)``; ``ok`` when SLSQP reports success and ``x`` meets every row to 1e-6."""
    t0 = time.perf_counter()
    cons = [{"type": "ineq", "fun": lambda x: block.b - block.A @ x, "jac": lambda x: -block.A}] if block.A.shape[0] else []
    res = minimize(lambda x: float((x - v) @ (x - v)), np.clip(v, block.lb, block.ub), jac=lambda x: 2 * (x - v),
                   bounds=list(zip(block.lb, block.ub)), constraints=cons, method="SLSQP",
                   options={"ftol": 1e-12, "maxiter": 500})
    dt = time.perf_counter() - t0
    ok = bool(res.success) and block.residual(res.x) <= 1e-6
    return res.x, ok, dt
