"""The state-conditioned projection ``Pi_s(z) = (a_d, a_c)``.

The latent ``z`` has ``spec.n_features`` discrete entries (weights over candidate features) followed
by ``spec.n_continuous`` continuous entries.  Hostile latents are sanitised first: NaN -> 0,
+-inf and huge values -> clipped into the latent box [-1, 1].
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from cps_lirl._jit import njit
from cps_lirl.logic.spec import Block, HybridAction, HybridSpec, as_vector
from cps_lirl.projection import discrete
from cps_lirl.projection.discrete import full_assignment, scored_choice, slot_table
from cps_lirl.projection.qp import QPProjector, QPResult


@njit
def _clip_latent(z: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """``clip(offset + sanitised z, -1, 1)`` in one pass, where the sanitised ``z`` is NaN -> 0 and otherwise
    clipped into [-1, 1] (``offset`` empty: none)."""
    n = z.shape[0]
    out = np.empty(n)
    has = offset.shape[0] == n
    for i in range(n):
        v = z[i]
        if v != v:
            v = 0.0
        elif v > 1.0:
            v = 1.0
        elif v < -1.0:
            v = -1.0
        if has:
            v += offset[i]
            v = 1.0 if v > 1.0 else (-1.0 if v < -1.0 else v)
        out[i] = v
    return out


_NO_OFFSET = np.zeros(0)
_NO_SCORES = np.zeros(0)
_FLOATS = (np.dtype(np.float64), np.dtype(np.float32))


@njit
def latent_choice(z: np.ndarray, offset: np.ndarray, n_features: int, feasible: np.ndarray, tasks: np.ndarray,
                  resources: np.ndarray, features: np.ndarray, scores_in: np.ndarray, keys: np.ndarray,
                  vals: np.ndarray, allow_unassigned: bool, shortcut: bool):
    """The projection's discrete front in one compiled call (it runs every step): the sanitised latent
    (:func:`sanitize_latent`), then :func:`~cps_lirl.projection.discrete.scored_choice` with ``w`` its discrete
    part. Returns ``(z, n_feasible, chosen, pairs, done)``; where not ``done``, the caller runs the full
    assignment (``chosen`` and ``pairs`` are then empty)."""
    zz = _clip_latent(z, offset)
    idx, _, chosen, done = scored_choice(feasible, tasks, resources, features, zz[:n_features], scores_in,
                                         keys, vals, allow_unassigned, shortcut)
    k = chosen.shape[0]
    pairs = np.empty((k, 2), dtype=np.int64)
    for i in range(k):
        pairs[i, 0] = tasks[chosen[i]]
        pairs[i, 1] = resources[chosen[i]]
    return zz, idx.shape[0], chosen, pairs, done


def sanitize_latent(z: np.ndarray, dim: int, offset: np.ndarray | None = None) -> np.ndarray:
    """Map any array to a finite latent in [-1, 1]^dim (NaN -> 0, +-inf -> +-1); with ``offset``
    (a domain's default latent), ``clip(offset + sanitised z, -1, 1)``."""
    if not (type(z) is np.ndarray and z.ndim == 1 and z.dtype in _FLOATS):  # the kernel takes both as they are
        z = np.asarray(z, dtype=np.float64).reshape(-1)
    if z.shape[0] != dim:
        raise ValueError(f"latent has {z.shape[0]} entries, the projection expects {dim}")
    return _clip_latent(z, _NO_OFFSET if offset is None else offset)


def decode_block(block: Block, z_c: np.ndarray) -> np.ndarray:
    """The preliminary continuous point ``v = f_c(z)`` of a block (:meth:`Block.decode`)."""
    return block.decode(z_c)


@njit
def _encode_into(out: np.ndarray, offset: int, x: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
    """``out[offset:offset + n] = clip(encode_block(x), -1, 1)`` element by element, as numpy evaluates it."""
    for j in range(lo.shape[0]):
        span = hi[j] - lo[j]
        if not abs(span) > 1e-12:
            span = 1.0
        e = 2.0 * (x[j] - lo[j]) / span - 1.0
        out[offset + j] = min(max(e, -1.0), 1.0)


def encode_block(block: Block, x: np.ndarray) -> np.ndarray:
    """Inverse of the affine decode: a block point back into latent coordinates."""
    span = block.decode_hi - block.decode_lo  # may be negative (a decode box may run high to low)
    span = np.where(np.abs(span) > 1e-12, span, 1.0)
    return 2.0 * (np.asarray(x) - block.decode_lo) / span - 1.0


@dataclass
class Preference:
    """A non-learning controller's wish, executed through the same projection (so it is legal).

    Attributes:
        scores: one score per candidate pair of the decision point (replaces ``features @ w``);
            infeasible pairs are still masked out.
        continuous: ``f(blocks) -> list of preferred points``, one per block (replaces the latent
            decode); each is projected onto its block.
    """

    scores: np.ndarray | None = None
    continuous: Callable[[list[Block]], list[np.ndarray]] | None = None


@dataclass
class ProjectionResult:
    """What a projection returns.

    Attributes:
        action: the executed hybrid action (chosen pairs, one continuous point per block).
        chosen: indices of the chosen pairs in the decision point's candidates.
        status: ``ok``; ``empty`` when nothing is executed (no pair chosen and no block opened).
        qp: one :class:`QPResult` per block (solver status, residual, active set, time).
        residual: largest continuous violation over all blocks, from the blocks themselves.
        solve_time_s: wall time of the whole projection.
        n_candidates, n_feasible: size of the discrete universe and of its feasible part.
        executed_latent: the executed action written back in latent coordinates: the discrete
            weights as given, the first block's projected point encoded into the continuous part
            (for critics that learn on the executed action); with per-block latent offsets, the
            first block of each slice.
    """

    action: HybridAction
    chosen: np.ndarray
    status: str
    qp: list[QPResult] = field(default_factory=list)
    residual: float = 0.0
    solve_time_s: float = 0.0
    n_candidates: int = 0
    n_feasible: int = 0
    executed_latent: np.ndarray | None = None


class Projector:
    """Projects latents onto a spec's feasible hybrid actions.

    Args:
        spec: the domain's declaration.
        backend: QP backend, ``"osqp"`` or ``"piqp"``.
        eps: QP solver tolerance before the exact finish.

    A spec may fuse the discrete front with its blocks: a method ``choice_and_blocks(state, z, offset, cands,
    feasible, scores_in, keys, vals, shortcut, dual_iter)`` returns what :func:`latent_choice` returns on those
    arguments (``n_features`` the spec's, ``allow_unassigned`` the candidates') followed by
    :meth:`~cps_lirl.logic.spec.HybridSpec.decoded_blocks` of its pairs at the sanitised latent's continuous part
    where ``done`` (None elsewhere): one compiled call per step instead of two (the EV spec's; a compiled call costs
    several microseconds between two steps of a simulation). Its numbers must equal the two calls'
    (``tests/test_evgrid_env.py`` checks the EV spec's bit for bit).
    """

    def __init__(self, spec: HybridSpec, backend: str = "osqp", eps: float = 1e-3) -> None:
        self.spec = spec
        self.qp = QPProjector(backend=backend, eps=eps)
        #: the spec's fused front, where it has one (see the class docstring)
        self._fused = getattr(spec, "choice_and_blocks", None)

    @property
    def latent_dim(self) -> int:
        return self.spec.latent_dim

    def __call__(self, state: Any, z: np.ndarray) -> ProjectionResult:
        return self.project(state, z)

    def project(self, state: Any, z: np.ndarray | None, cands=None, feasible: np.ndarray | None = None,
                preference: Preference | None = None) -> ProjectionResult:
        """Project latent ``z`` (or a controller's ``preference``) onto the feasible hybrid actions.

        ``z`` is the policy's latent: a spec's :attr:`~cps_lirl.logic.spec.HybridSpec.latent_prior` is added
        here (``None``: the zero latent, i.e. the prior itself).

        ``cands`` / ``feasible`` may be passed when the caller has already built them for this state.
        """
        t0 = time.perf_counter()
        spec = self.spec
        if z is None:
            z = np.zeros(spec.latent_dim)
        elif not (type(z) is np.ndarray and z.ndim == 1 and z.dtype.char in "fd"):  # the kernel takes both as they are
            z = np.asarray(z, dtype=np.float64).reshape(-1)
        if z.shape[0] != spec.latent_dim:
            raise ValueError(f"latent has {z.shape[0]} entries, the projection expects {spec.latent_dim}")
        if cands is None:
            cands = spec.candidates(state)
        if feasible is None:
            feasible = spec.feasible_mask(state, cands)
        scores_in = _NO_SCORES
        if preference is not None and preference.scores is not None:
            scores_in = np.nan_to_num(np.asarray(preference.scores, dtype=np.float64), nan=0.0, posinf=1e6,
                                      neginf=-1e6).reshape(-1)
            if scores_in.shape[0] != len(cands):
                raise ValueError(f"preference has {scores_in.shape[0]} scores, the decision point {len(cands)} pairs")
        keys, vals = slot_table(cands)
        if not (type(feasible) is np.ndarray and feasible.dtype == np.bool_ and feasible.ndim == 1):
            feasible = np.asarray(feasible, dtype=np.bool_).reshape(-1)
        offset = _NO_OFFSET if spec.latent_prior is None else spec.latent_prior
        decoded = None  # the fused front's blocks (None: the spec's decoded_blocks below)
        fused = self._fused if preference is None or preference.continuous is None else None
        if fused is not None:
            z, n_feasible, chosen, pairs, done, decoded = fused(
                state, z, offset, cands, feasible, scores_in, keys, vals, discrete.SHORTCUT, self.qp.dual_iter)
        else:
            z, n_feasible, chosen, pairs, done = latent_choice(
                z, offset, spec.n_features, feasible, cands.tasks, cands.resources, cands.features, scores_in, keys,
                vals, bool(cands.allow_unassigned), discrete.SHORTCUT)
        z_c = z[spec.n_features:]
        if n_feasible == 0 and not spec.blocks_without_pairs:
            return ProjectionResult(HybridAction(pairs), chosen, "empty", solve_time_s=time.perf_counter() - t0,
                                    n_candidates=len(cands))
        if not done:  # the shortcut does not apply (rare): the scores again, and the full assignment
            idx, scores, _, _ = scored_choice(feasible, cands.tasks, cands.resources, cands.features,
                                              z[:spec.n_features], scores_in, keys, vals, False, False)
            chosen = full_assignment(cands, idx, scores, keys, vals)
            pairs = np.empty((len(chosen), 2), dtype=np.int64)
            pairs[:, 0] = cands.tasks[chosen]
            pairs[:, 1] = cands.resources[chosen]
        opens = len(chosen) or spec.blocks_without_pairs
        if preference is not None and preference.continuous is not None:
            blocks = spec.blocks(state, pairs) if opens else []
            vs = preference.continuous(blocks) if blocks else []
            qps = [self.qp.project(b, v) for b, v in zip(blocks, vs)]
        else:  # the blocks, their decoded points and perhaps the QP's first paths (one call where the spec can)
            if not opens:
                decoded = []
            elif decoded is None:  # no fused front, or the full assignment chose the pairs
                decoded = spec.decoded_blocks(state, pairs, z_c, self.qp.dual_iter)
            blocks = [d.block for d in decoded]
            qps = [self.qp.project(d.block, d.v, d.first) for d in decoded]
        action = HybridAction(pairs, [r.x for r in qps], blocks)
        residual = 0.0  # the largest block residual (NaN stays NaN)
        for r in qps:
            if not r.residual <= residual:
                residual = r.residual
        status = "ok" if len(chosen) or blocks else "empty"
        executed = z  # the kernel's own sanitised array (z_c, its view, is not read below)
        written: set[int] = set()
        if blocks and blocks[0].decoder is None:
            for b, q in zip(blocks, qps):
                if b.decoder is not None or b.latent_offset in written:
                    continue
                off = spec.n_features + b.latent_offset
                if off + b.n <= executed.shape[0] and q.x.shape[0] == b.n:
                    _encode_into(executed, off, q.x, b.decode_lo, b.decode_hi)
                else:  # a slice past the latent's end is cut as numpy cuts it
                    executed[off:off + b.n] = np.clip(encode_block(b, q.x), -1.0, 1.0)
                written.add(b.latent_offset)
        return ProjectionResult(action, chosen, status, qps, residual, time.perf_counter() - t0,
                                len(cands), n_feasible, executed)
