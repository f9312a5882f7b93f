"""Radial distribution feeder power flow in numpy (balanced three-phase, per-phase equivalent; the sweep's
iterations compiled).

Two models of the same network:

* :meth:`Feeder.lindistflow` -- the linear model used *inside* the projection (LinDistFlow: squared
  voltages, flows are sums of downstream injections, losses neglected).  Everything is linear in the
  bus injections, so a constraint on voltage, line flow or transformer power becomes rows ``A x <= b``.
* :meth:`Feeder.sweep` -- the nonlinear model used by the *checker* (backward/forward sweep with
  constant-power loads, complex voltages, losses included).

Conventions: bus 0 is the slack (the grid side of the station transformer, voltage ``v0`` pu).
Every other bus ``j`` is fed by exactly one branch, numbered ``j`` as well (its child end), from
``parent[j]``.  The transformer is an ordinary branch (its series impedance referred to the low
voltage side).  Injections are *loads*: positive ``p``/``q`` draw power.  Per-unit bases: ``s_base_kva``
(three-phase) and ``v_base_kv`` (line-to-line); ``z_base = v^2 / s``, ``i_base = s / (sqrt(3) v)``.

The exact DistFlow relation for the branch into bus ``j`` (sending-end flows ``P, Q``, squared current
``l``) is ``U_j = U_parent - 2 (r P + x Q) + (r^2 + x^2) l``.  With ``P = P_lin + dP_ds + r l`` (loads
downstream, plus losses of the branches downstream, plus the branch's own loss) this is
``U_j = U_parent - 2 (r P_lin + x Q_lin) - 2 (r dP_ds + x dQ_ds) - (r^2 + x^2) l`` -- every term
LinDistFlow drops lowers the voltage.  :meth:`Feeder.linearisation_error_bound` turns bounds on the
branch currents into a bound on that error (used for the projection's margins).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cps_lirl._jit import njit

SQRT3 = float(np.sqrt(3.0))


@dataclass
class FlowResult:
    """Solution of the nonlinear power flow (one case, or a batch along the first axis).

    Attributes:
        v: complex bus voltages [pu], ``(..., B)``; ``v[..., 0]`` is the slack.
        v_mag: ``|v|`` [pu].
        i_branch: complex branch currents [pu], ``(..., B)`` (entry ``j``: the branch into bus ``j``;
            entry 0 is 0).
        s_send: complex sending-end power of each branch [pu] (``s_send[..., j]`` = flow into the branch
            feeding ``j`` at its parent end).
        s_slack: complex power drawn from the slack [pu] (= sum of sending-end flows of the root's branches).
        losses: complex total series losses [pu].
        iterations: sweeps used; converged: whether the voltage update fell below the tolerance.
    """

    v: np.ndarray
    v_mag: np.ndarray
    i_branch: np.ndarray
    s_send: np.ndarray
    s_slack: np.ndarray
    losses: np.ndarray
    iterations: int
    converged: bool


class Feeder:
    """A radial feeder.

    Args:
        parent: ``(B,)`` parent bus of each bus; ``parent[0] == -1`` (the slack), every other entry a bus
            index; the graph must be a tree rooted at 0.
        r_ohm, x_ohm: ``(B,)`` series resistance / reactance of the branch into each bus [ohm, per phase]
            (entry 0 ignored).
        ampacity_a: ``(B,)`` thermal current limit of each branch [A] (entry 0 ignored; ``inf`` = none).
        v_base_kv: line-to-line base voltage [kV].
        s_base_kva: three-phase base power [kVA].
        names: optional bus names (for messages).
    """

    def __init__(self, parent, r_ohm, x_ohm, ampacity_a, v_base_kv: float, s_base_kva: float = 1000.0,
                 names: list[str] | None = None) -> None:
        parent = np.asarray(parent, dtype=np.int64).reshape(-1)
        B = parent.shape[0]
        self.n_bus = B
        self.names = list(names) if names is not None else [str(i) for i in range(B)]
        if B < 2:
            raise ValueError("Feeder: needs the slack bus and at least one more bus")
        if parent[0] != -1:
            raise ValueError("Feeder: bus 0 must be the slack (parent -1)")
        if np.any(parent[1:] < 0) or np.any(parent[1:] >= B) or np.any(parent[1:] == np.arange(1, B)):
            raise ValueError("Feeder: every bus but the slack needs a parent bus index other than itself")
        self.parent = parent
        # path matrix: path[j, l] = 1 if branch l lies on the path from the slack to bus j
        path = np.zeros((B, B))
        depth = np.zeros(B, dtype=np.int64)
        for j in range(1, B):
            k, seen = j, 0
            while k != 0:
                path[j, k] = 1.0
                k = parent[k]
                seen += 1
                if seen > B:
                    raise ValueError(f"Feeder: bus {self.names[j]!r} is not connected to the slack (cycle)")
            depth[j] = seen
        self.path = path  # (B, B)
        self.down = path.T.copy()  # down[l, k] = 1 if bus k is at or below branch l's child end
        self.depth = depth
        self.order = np.argsort(depth, kind="stable")  # parents before children
        self.v_base_kv = float(v_base_kv)
        self.s_base_kva = float(s_base_kva)
        self.z_base = (self.v_base_kv ** 2) / (self.s_base_kva / 1000.0)  # ohm
        self.i_base = self.s_base_kva / (SQRT3 * self.v_base_kv)  # A
        self.r_ohm = np.asarray(r_ohm, dtype=np.float64).reshape(B).copy()
        self.x_ohm = np.asarray(x_ohm, dtype=np.float64).reshape(B).copy()
        self.r_ohm[0] = self.x_ohm[0] = 0.0
        if np.any(self.r_ohm < 0) or np.any(self.x_ohm < 0):
            raise ValueError("Feeder: branch resistance and reactance must be >= 0")
        self.ampacity_a = np.asarray(ampacity_a, dtype=np.float64).reshape(B).copy()
        self.ampacity_a[0] = np.inf
        self.r = self.r_ohm / self.z_base
        self.x = self.x_ohm / self.z_base
        self.z = self.r + 1j * self.x
        # LinDistFlow sensitivities: U = U0 - 2 (R p + X q),  R[j, k] = sum of r over the common path
        self.R = path @ np.diag(self.r) @ path.T
        self.X = path @ np.diag(self.x) @ path.T
        self.children = [np.flatnonzero(parent == j) for j in range(B)]
        self.leaves = np.array([j for j in range(1, B) if len(self.children[j]) == 0], dtype=np.int64)

    # -- unit helpers ---------------------------------------------------------------------------------
    def kw_to_pu(self, kw):
        return np.asarray(kw, dtype=np.float64) / self.s_base_kva

    def amps_to_pu(self, a):
        return np.asarray(a, dtype=np.float64) / self.i_base

    # -- linear model ---------------------------------------------------------------------------------
    def lindistflow(self, p, q, v0: float = 1.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Linear model: squared voltages ``U`` (B,), branch flows ``P, Q`` (B,) [pu] for loads ``p, q`` [pu]."""
        p = np.asarray(p, dtype=np.float64)
        q = np.asarray(q, dtype=np.float64)
        U = v0 ** 2 - 2.0 * (p @ self.R.T + q @ self.X.T)
        return U, p @ self.path, q @ self.path

    # -- nonlinear model ------------------------------------------------------------------------------
    def sweep(self, p, q, v0: float = 1.0, tol: float = 1e-12, max_iter: int = 100) -> FlowResult:
        """Backward/forward sweep for constant-power loads ``p + jq`` [pu] at every bus (batched on axis 0).

        Backward: load currents ``conj(s / v)``, branch currents = sums over the subtree.  Forward:
        ``v = v0 - path @ (z * i_branch)``.  Iterates until the largest voltage change is below ``tol``.
        The iterations run in a compiled kernel along the tree (:func:`_sweep_kernel`, one case at a time:
        the checker runs it every step); a batch converges when every case does.
        """
        p = np.asarray(p, dtype=np.float64)
        q = np.asarray(q, dtype=np.float64)
        batch = p.ndim == 2
        p2 = np.ascontiguousarray(p if batch else p[None, :])
        q2 = np.ascontiguousarray(np.broadcast_to(q if batch else q[None, :], p2.shape))
        if p2.shape[1] != self.n_bus:
            raise ValueError(f"Feeder.sweep: loads have {p2.shape[1]} buses, the feeder {self.n_bus}")
        v = np.empty(p2.shape, dtype=np.complex128)
        i_br = np.empty(p2.shape, dtype=np.complex128)
        it, converged = 0, True
        for k in range(p2.shape[0]):
            v[k], i_br[k], it_k, ok_k = _sweep_kernel(p2[k], q2[k], float(v0), float(tol), int(max_iter),
                                                       self.order, self.parent, self.z)
            it, converged = max(it, it_k), converged and ok_k
        # sending-end power of branch l = v_parent * conj(i_l)
        par = np.where(self.parent < 0, 0, self.parent)
        s_send = v[:, par] * np.conj(i_br)
        s_send[:, 0] = 0.0
        roots = self.children[0]
        s_slack = s_send[:, roots].sum(axis=1)
        losses = (self.z[None, :] * np.abs(i_br) ** 2).sum(axis=1)
        out = FlowResult(v, np.abs(v), i_br, s_send, s_slack, losses, it, converged)
        if not batch:
            out = FlowResult(v[0], np.abs(v[0]), i_br[0], s_send[0], s_slack[0], losses[0], it, converged)
        return out

    # -- error bound of the linear model --------------------------------------------------------------
    def linearisation_error_bound(self, i_max_pu) -> dict[str, np.ndarray]:
        """Worst-case gap between LinDistFlow and the exact flow when each branch current is at most ``i_max_pu``.

        Returns:
            ``du`` (B,): LinDistFlow overestimates ``U_j = |v_j|^2`` by at most ``du[j]``;
            ``dp_down``/``dq_down`` (B,): active / reactive losses of the branches strictly below branch
            ``j`` (what the exact receiving-end flow of branch ``j`` adds to the linear flow);
            ``dp_total``/``dq_total``: all losses (what the slack delivers on top of the linear sum).
        """
        i2 = np.asarray(i_max_pu, dtype=np.float64) ** 2
        i2 = np.where(np.isfinite(i2), i2, 0.0)
        i2[0] = 0.0
        lp, lq = self.r * i2, self.x * i2  # per-branch loss bounds
        # losses at or below branch l, minus its own: strictly downstream
        dp_down = self.down @ lp - lp
        dq_down = self.down @ lq - lq
        per_branch = 2.0 * (self.r * dp_down + self.x * dq_down) + (self.r ** 2 + self.x ** 2) * i2
        du = self.path @ per_branch
        return {"du": du, "dp_down": dp_down, "dq_down": dq_down, "dp_total": np.array(lp.sum()),
                "dq_total": np.array(lq.sum())}


@njit
def _sweep_kernel(p: np.ndarray, q: np.ndarray, v0: float, tol: float, max_iter: int, order: np.ndarray,
                  parent: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray, int, bool]:
    """The iterations of :meth:`Feeder.sweep` for one case along the tree (``order``: parents before children):
    backward, each branch current is its bus's load current plus its children's branch currents; forward,
    ``v_j = v_parent - z_j i_j`` (the matrix form's ``v0 - path @ (z * i)``, summed along the path).
    Returns ``(v, i_branch, iterations, converged)``."""
    B = p.shape[0]
    s = np.empty(B, dtype=np.complex128)
    for j in range(B):
        s[j] = complex(p[j], q[j])
    s[0] = 0.0  # the slack bus carries no load of its own
    v = np.full(B, complex(v0, 0.0))
    v_new = np.empty(B, dtype=np.complex128)
    i_br = np.zeros(B, dtype=np.complex128)
    converged = False
    it = 0
    for it in range(1, max_iter + 1):
        for j in range(B):
            i_br[j] = np.conj(s[j] / v[j])
        for k in range(B - 1, 0, -1):  # children before parents
            j = order[k]
            i_br[parent[j]] += i_br[j]
        i_br[0] = 0.0
        v_new[0] = v0
        for k in range(1, B):
            j = order[k]
            v_new[j] = v_new[parent[j]] - z[j] * i_br[j]
        dv = 0.0
        finite = True
        for j in range(B):
            d = abs(v_new[j] - v[j])
            if d > dv or d != d:
                dv = d
            v[j] = v_new[j]
            if not (np.isfinite(v[j].real) and np.isfinite(v[j].imag)):
                finite = False
        if not finite:
            break
        if dv < tol:
            converged = True
            break
    return v, i_br, it, converged


__all__ = ["SQRT3", "Feeder", "FlowResult"]
