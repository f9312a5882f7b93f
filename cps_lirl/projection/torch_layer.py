"""Differentiable continuous projection (torch autograd from the KKT conditions).

At the solution ``x* = Pi(v)`` of ``min ||x - v||^2 s.t. G x <= h`` with active rows ``C`` (full
row rank, strict complementarity), ``x* = v - C^T (C C^T)^{-1} (C v - h_C)``, so

    dx*/dv = I - C^T (C C^T)^{-1} C          (projection onto the active constraints' null space)
    dx*/dh_C = C^T (C C^T)^{-1}

The forward pass runs the ordinary projector (OSQP + exact finish); the backward pass applies these
Jacobians.  Verified with ``torch.autograd.gradcheck`` in the tests.
"""

from __future__ import annotations

import numpy as np
import torch

from cps_lirl.logic.spec import Block
from cps_lirl.projection.qp import QPProjector, stacked


def _active_rows(G: np.ndarray, h: np.ndarray, x: np.ndarray, tol: float) -> np.ndarray:
    return np.flatnonzero(G @ x - h >= -tol)


class _ProjectFn(torch.autograd.Function):
    @staticmethod
    def forward(ctx, v: torch.Tensor, h: torch.Tensor, G: torch.Tensor, block: Block, qp: QPProjector, tol: float):
        Gn = G.detach().cpu().double().numpy()
        hn = h.detach().cpu().double().numpy()
        m = block.A.shape[0]
        n = block.n
        blk = Block(block.pattern, -hn[m + n:], hn[m:m + n], Gn[:m], hn[:m], block.anchor)
        res = qp.project(blk, v.detach().cpu().double().numpy())
        act = _active_rows(Gn, hn, res.x, tol)
        ctx.save_for_backward(torch.as_tensor(Gn[act], dtype=v.dtype))
        ctx.act = act
        ctx.n_rows = Gn.shape[0]
        return torch.as_tensor(res.x, dtype=v.dtype, device=v.device)

    @staticmethod
    def backward(ctx, grad_x: torch.Tensor):
        (C,) = ctx.saved_tensors
        if C.shape[0] == 0:
            return grad_x, torch.zeros(ctx.n_rows, dtype=grad_x.dtype), None, None, None, None
        CCt = C @ C.T
        # minimum-norm solve keeps the backward pass defined at degenerate vertices
        K = torch.linalg.pinv(CCt)
        tmp = K @ (C @ grad_x)
        grad_v = grad_x - C.T @ tmp
        grad_h = torch.zeros(ctx.n_rows, dtype=grad_x.dtype)
        grad_h[torch.as_tensor(ctx.act)] = tmp
        return grad_v, grad_h, None, None, None, None


def project_torch(v: torch.Tensor, block: Block, qp: QPProjector | None = None, h: torch.Tensor | None = None,
                  tol: float = 1e-9) -> torch.Tensor:
    """Differentiable ``Pi(v)`` onto ``block`` (gradients w.r.t. ``v`` and, optionally, ``h``).

    Args:
        v: ``(n,)`` preliminary point.
        block: the polytope.
        qp: projector to reuse (a fresh OSQP one if None).
        h: optional right-hand side of the stacked system ``[A; I; -I] x <= [b; ub; -lb]`` as a
            tensor, to differentiate w.r.t. the constraint levels.
        tol: a row is active when within ``tol`` of its bound.
    """
    qp = qp or QPProjector()
    G, hn = stacked(block)
    if h is None:
        h = torch.as_tensor(hn, dtype=v.dtype)
    return _ProjectFn.apply(v, h, torch.as_tensor(G, dtype=v.dtype), block, qp, tol)
