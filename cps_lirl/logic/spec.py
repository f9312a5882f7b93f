"""Declarative hybrid-action specifications: the one place a scenario's logic is written.

A *spec* declares, for one domain, which hybrid actions are feasible in a state:

* discrete constraints (:class:`DiscreteConstraint`) restrict which (task, resource) pairs may be
  chosen at a decision point and how many tasks a resource may take;
* continuous constraints (:class:`ContinuousConstraint`) contribute linear inequalities
  ``A x <= b`` on the continuous variables of a :class:`Block`, conditioned on the discrete choice.

Both the projector (:mod:`cps_lirl.projection`) and the independent :class:`Checker` read the same
declaration: the projector asks each constraint for its ``mask`` / ``rows``, the checker asks each
constraint to count ``violations`` of an executed :class:`HybridAction`.  The checker never calls
the projector.

A domain provides a :class:`HybridSpec` subclass that says what the candidate pairs and their
scoring features are (``candidates``) and which continuous blocks a discrete choice opens
(``blocks``).  Everything else (decoding a latent, assignment, QP, checking) is generic.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Hashable, Mapping, NamedTuple, Sequence

import numpy as np

from cps_lirl._jit import njit

if TYPE_CHECKING:  # the projection imports this module
    from cps_lirl.projection.first_paths import FirstPaths

#: Absolute tolerance the checker uses on every continuous inequality.
CHECK_TOL = 1e-9


class SlotTable(Mapping):
    """Free slots per resource held as two int arrays: a read-only mapping ``resource -> free slots`` like a dict,
    that the projection reads as arrays without converting (a spec builds it every step).

    Args:
        resources: ``(k,)`` distinct resource ids.
        counts: ``(k,)`` free slots of each (truncated to int).
    """

    __slots__ = ("resources", "counts")

    def __init__(self, resources: Any, counts: Any) -> None:
        self.resources = np.asarray(resources, dtype=np.int64).reshape(-1)
        self.counts = np.asarray(counts, dtype=np.int64).reshape(-1)
        if self.resources.shape != self.counts.shape:
            raise ValueError(f"SlotTable: {self.resources.shape[0]} resources but {self.counts.shape[0]} counts")
        r = self.resources
        if not (r[1:] > r[:-1]).all() and np.unique(r).shape[0] != r.shape[0]:  # increasing ids are distinct
            raise ValueError("SlotTable: resources must be distinct")

    @classmethod
    def from_kernel(cls, resources: np.ndarray, counts: np.ndarray) -> "SlotTable":
        """A table from a compiled builder's arrays, without the constructor's conversions and checks (a spec
        builds one every step): the builder guarantees ``resources`` and ``counts`` 1-D int64 of one length,
        ``resources`` distinct."""
        t = object.__new__(cls)
        t.resources, t.counts = resources, counts
        return t

    def __getitem__(self, r: int) -> int:
        hit = np.flatnonzero(self.resources == r)
        if hit.size == 0:
            raise KeyError(r)
        return int(self.counts[hit[0]])

    def __iter__(self):
        return iter(self.resources.tolist())

    def __len__(self) -> int:
        return self.resources.shape[0]


@dataclass
class Candidates:
    """The discrete decision universe at one decision point.

    Attributes:
        tasks: ``(k,)`` task index of each candidate pair (domain-defined numbering).
        resources: ``(k,)`` resource index of each candidate pair.
        features: ``(k, n_features)`` scoring features of each pair; the latent's discrete part is
            a weight vector over these columns (score = features @ w).  Features should be scaled
            to roughly [-1, 1].
        slots: mapping resource index -> number of tasks it may still take at this decision point
            (its free capacity); resources absent from the mapping take none. A dict, or a
            :class:`SlotTable` (arrays, read without conversion).
        allow_unassigned: if True a task may stay unassigned; a pair is then chosen only if its
            score is positive (the assignment includes one zero-score "stay" option per task).
    """

    tasks: np.ndarray
    resources: np.ndarray
    features: np.ndarray
    slots: Mapping[int, int]
    allow_unassigned: bool = False

    def __post_init__(self) -> None:
        self.tasks = np.asarray(self.tasks, dtype=np.int64).reshape(-1)
        self.resources = np.asarray(self.resources, dtype=np.int64).reshape(-1)
        feats = np.asarray(self.features, dtype=np.float64)
        self.features = feats.reshape(len(self.tasks), feats.shape[-1] if feats.ndim == 2 else -1)
        if len(self.resources) != len(self.tasks):
            raise ValueError("Candidates: tasks and resources must have the same length")

    @classmethod
    def from_kernel(cls, tasks: np.ndarray, resources: np.ndarray, features: np.ndarray, slots: Mapping[int, int],
                    allow_unassigned: bool = False) -> "Candidates":
        """Candidates from a compiled builder's arrays, without the constructor's conversions (a spec builds them
        every step): the builder guarantees ``tasks`` and ``resources`` 1-D int64 of one length and ``features``
        2-D float64 with a row per pair."""
        c = object.__new__(cls)
        d = c.__dict__
        d["tasks"], d["resources"], d["features"], d["slots"] = tasks, resources, features, slots
        d["allow_unassigned"] = allow_unassigned
        return c

    def __len__(self) -> int:
        return len(self.tasks)


def as_vector(a: Any) -> np.ndarray:
    """``a`` as a 1-D float64 array (as is when it already is one: blocks are built and projected every step,
    and a numpy call costs microseconds there)."""
    if type(a) is np.ndarray and a.dtype == np.float64 and a.ndim == 1:
        return a
    return np.asarray(a, dtype=np.float64).reshape(-1)


@dataclass
class Block:
    """A group of continuous variables opened by a discrete choice, with its feasible polytope.

    The feasible set is ``{x : A x <= b, lb <= x <= ub}``.  ``A``'s sparsity pattern must depend
    only on ``pattern`` (same key, same structural non-zeros): the projector compiles one QP per
    key and only updates the numbers.

    Attributes:
        pattern: hashable key identifying the structure (variable count, rows, non-zeros).
        lb, ub: ``(n,)`` bounds (finite).
        A: ``(m, n)`` inequality matrix (``m`` may be 0).
        b: ``(m,)`` right-hand side.
        anchor: a strictly feasible point (every row holds with slack); the projector falls back
            towards it so that solver tolerances never leak into an executed action.
        decode_lo, decode_hi: the box a latent in [-1, 1] is rescaled into before projecting
            (defaults to ``lb``/``ub``).
        decoder: optional ``f(z_c) -> v`` replacing the affine rescale (for blocks whose size is
            not the latent's, e.g. one power set-point per connected car).
        label: who the block belongs to (e.g. the chosen pair), for records.
        latent_offset: where the block's slice starts in the latent's continuous part (default 0:
            every block reads the same leading entries; a spec with one slice per resource sets it).

    A compiled builder that already guarantees what the constructor checks makes its blocks with
    :meth:`from_kernel`.
    """

    pattern: Hashable
    lb: np.ndarray
    ub: np.ndarray
    A: np.ndarray
    b: np.ndarray
    anchor: np.ndarray
    decode_lo: np.ndarray | None = None
    decode_hi: np.ndarray | None = None
    decoder: Callable[[np.ndarray], np.ndarray] | None = None
    label: Any = None
    latent_offset: int = 0

    def __post_init__(self) -> None:
        self.lb = as_vector(self.lb)
        self.ub = as_vector(self.ub)
        n = self.lb.shape[0]
        A = self.A
        if not (type(A) is np.ndarray and A.dtype == np.float64 and A.ndim == 2 and A.shape[1] == n):
            A = np.asarray(A, dtype=np.float64).reshape(-1, n)
        self.A = A
        self.b = as_vector(self.b)
        self.anchor = as_vector(self.anchor)
        if self.decode_lo is None:
            self.decode_lo = self.lb
        if self.decode_hi is None:
            self.decode_hi = self.ub
        if self.A.shape[0] != self.b.shape[0]:
            raise ValueError("Block: A and b have different row counts")
        bad = _bounds_error(self.lb, self.ub)  # compiled: a block is built every step
        if bad == 1:
            raise ValueError("Block: bounds must be finite")
        if bad == 2:
            raise ValueError("Block: lb > ub")

    @classmethod
    def from_kernel(cls, pattern: Hashable, lb: np.ndarray, ub: np.ndarray, A: np.ndarray, b: np.ndarray,
                    anchor: np.ndarray, decoder: Callable[[np.ndarray], np.ndarray] | None = None,
                    label: Any = None) -> "Block":
        """A block from a compiled builder's arrays, without the constructor's conversions and checks (a block is
        built every step, and they cost more than the kernel's arithmetic there).

        The builder guarantees what ``__post_init__`` would establish: ``lb``, ``ub``, ``b``, ``anchor``
        1-D float64, ``A`` 2-D float64 with ``n`` columns and ``b``'s row count, the bounds finite with
        ``lb <= ub`` (:func:`_bounds_error` is 0); the decode box is ``lb``/``ub``.
        """
        blk = object.__new__(cls)
        d = blk.__dict__
        d["pattern"], d["lb"], d["ub"], d["A"], d["b"], d["anchor"] = pattern, lb, ub, A, b, anchor
        d["decode_lo"], d["decode_hi"], d["decoder"], d["label"] = lb, ub, decoder, label
        d["latent_offset"] = 0
        return blk

    @property
    def n(self) -> int:
        return self.lb.shape[0]

    def decode(self, z_c: np.ndarray) -> np.ndarray:
        """The preliminary continuous point ``v = f_c(z)`` from the latent's continuous part: the
        :attr:`decoder`'s, else the affine rescale of the block's slice into ``decode_lo``..``decode_hi``."""
        if self.decoder is not None:
            return as_vector(self.decoder(z_c))
        n, off = self.lb.shape[0], self.latent_offset
        if z_c.shape[0] < off + n:
            raise ValueError(f"block needs {n} continuous latent entries from {off}, latent has {z_c.shape[0]}")
        lo, hi = self.decode_lo, self.decode_hi
        if (type(z_c) is np.ndarray and z_c.dtype == np.float64 and z_c.ndim == 1 and type(lo) is np.ndarray
                and type(hi) is np.ndarray and lo.dtype == hi.dtype == np.float64 and lo.shape == hi.shape == (n,)):
            return _affine_decode(z_c, off, lo, hi)  # compiled: a block is decoded every step
        return lo + 0.5 * (z_c[off:off + n] + 1.0) * (hi - lo)

    def residual(self, x: np.ndarray) -> float:
        """Largest violation of any row or bound at ``x`` (0 when feasible).

        The one definition of "feasible" the projection's exact paths and every status decide by: the rows
        are evaluated by :func:`row_violation` (a fixed summation order), so a point the projection
        accepted as exact has residual exactly 0 here.
        """
        x = np.asarray(x, dtype=np.float64).reshape(-1)
        if x.shape[0] != self.lb.shape[0]:
            raise ValueError(f"Block.residual: x has {x.shape[0]} entries, the block has {self.lb.shape[0]}")
        return float(_residual(self.A, self.b, self.lb, self.ub, x))


@njit
def _affine_decode(z_c: np.ndarray, off: int, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """:meth:`Block.decode`'s affine rescale ``lo + 0.5 (z_c[off:off + n] + 1) (hi - lo)``, element by element as
    numpy evaluates it (the same numbers, one call instead of five)."""
    n = lo.shape[0]
    v = np.empty(n)
    for j in range(n):
        v[j] = lo[j] + 0.5 * (z_c[off + j] + 1.0) * (hi[j] - lo[j])
    return v


@njit
def _bounds_error(lb: np.ndarray, ub: np.ndarray) -> int:
    """0 when every bound is finite and ``lb <= ub``; 1 a bound is not finite; 2 some ``lb > ub``."""
    for j in range(lb.shape[0]):
        if not (np.isfinite(lb[j]) and np.isfinite(ub[j])):
            return 1
    for j in range(lb.shape[0]):
        if lb[j] > ub[j]:
            return 2
    return 0


@njit
def row_violation(A: np.ndarray, b: np.ndarray, x: np.ndarray) -> float:
    """``max(A x - b)`` (``-inf`` without rows), each row summed left to right: the row product
    :meth:`Block.residual` and the projection's exact paths share, so they never disagree by rounding."""
    r = -np.inf
    for i in range(A.shape[0]):
        s = 0.0
        for j in range(A.shape[1]):
            s += A[i, j] * x[j]
        s -= b[i]
        if s > r or s != s:
            r = s
    return r


@njit
def _residual(A: np.ndarray, b: np.ndarray, lb: np.ndarray, ub: np.ndarray, x: np.ndarray) -> float:
    """:meth:`Block.residual`: the largest of 0, ``lb - x``, ``x - ub`` and the rows' violation (NaN stays NaN)."""
    r = 0.0
    for j in range(x.shape[0]):
        d = max(lb[j] - x[j], x[j] - ub[j])
        if d > r or d != d:
            r = d
    if A.shape[0]:
        rv = row_violation(A, b, x)
        if rv > r or rv != rv:
            r = rv
    return r


class DecodedBlock(NamedTuple):
    """One entry of :meth:`HybridSpec.decoded_blocks`: what the projector projects, and where.

    Attributes:
        block: the continuous block.
        v: its preliminary point ``Block.decode(z_c)``.
        first: the QP's first paths at ``v`` where the spec's kernel ran them
            (:class:`~cps_lirl.projection.first_paths.FirstPaths`), else None.
    """

    block: Block
    v: np.ndarray
    first: FirstPaths | None = None


@dataclass
class HybridAction:
    """An executed hybrid action: chosen (task, resource) pairs and one vector per block."""

    pairs: np.ndarray  # (k, 2) int: task, resource
    x: list[np.ndarray] = field(default_factory=list)
    blocks: list[Block] = field(default_factory=list)

    def __post_init__(self) -> None:
        p = self.pairs
        if not (type(p) is np.ndarray and p.dtype == np.int64 and p.ndim == 2 and p.shape[1] == 2):
            self.pairs = np.asarray(p, dtype=np.int64).reshape(-1, 2)


class DiscreteConstraint(abc.ABC):
    """A predicate on the discrete part, declared once.

    ``mask`` filters candidate pairs for the projector; ``violations`` counts how often an executed
    action breaks the rule, from the state alone (the checker's path).
    """

    name: str = "discrete"

    @abc.abstractmethod
    def mask(self, state: Any, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        """Boolean array: which candidate pairs satisfy this constraint individually."""

    @abc.abstractmethod
    def violations(self, state: Any, action: HybridAction) -> int:
        """Number of violations of this constraint by ``action`` in ``state``."""


class ContinuousConstraint(abc.ABC):
    """Linear inequalities on one block's continuous variables, conditioned on the discrete choice."""

    name: str = "continuous"

    @abc.abstractmethod
    def violations(self, state: Any, action: HybridAction) -> int:
        """Number of violated rows (or physical limits) over all blocks of ``action``."""


class HybridSpec(abc.ABC):
    """A domain's declaration of its feasible hybrid actions.

    Subclasses set ``discrete`` and ``continuous`` (lists of constraints), ``n_features`` (columns
    of :attr:`Candidates.features`), ``n_continuous`` (latent entries for the continuous part) and
    implement :meth:`candidates` and :meth:`blocks`.
    """

    discrete: Sequence[DiscreteConstraint] = ()
    continuous: Sequence[ContinuousConstraint] = ()
    n_features: int = 0
    n_continuous: int = 0
    #: a default latent added to every latent before it is projected (``clip(prior + z, -1, 1)``, see
    #: :func:`~cps_lirl.projection.projector.sanitize_latent`); None: the latent is projected as given
    latent_prior: np.ndarray | None = None
    #: whether :meth:`blocks` may open blocks when no pair is chosen (e.g. the powers of cars already plugged in):
    #: the projector then asks for them at every decision point, not only when a pair is chosen
    blocks_without_pairs: bool = False

    @property
    def latent_dim(self) -> int:
        return self.n_features + self.n_continuous

    @abc.abstractmethod
    def candidates(self, state: Any) -> Candidates:
        """All pairs the domain considers at this decision point (before constraint masks)."""

    @abc.abstractmethod
    def blocks(self, state: Any, pairs: np.ndarray) -> list[Block]:
        """The continuous blocks the chosen pairs open, with their polytopes."""

    def decoded_blocks(self, state: Any, pairs: np.ndarray, z_c: np.ndarray,
                       dual_iter: int = 0) -> list[DecodedBlock]:
        """:meth:`blocks` with each block's preliminary point ``Block.decode(z_c)`` (what the projector projects)
        and ``first``, None here.

        A spec whose blocks come from a compiled kernel may compute the points in the same call (they must
        equal ``Block.decode``'s) and, with ``dual_iter`` > 0, also the QP's first paths on them: ``first`` is
        then the :class:`~cps_lirl.projection.first_paths.FirstPaths` that
        :func:`~cps_lirl.projection.first_paths.first_paths` ``(v, A, b, lb, ub, anchor, dual_iter)`` gives (its
        kernel, :func:`~cps_lirl.projection.first_paths.first_paths_kernel`, called from the spec's, and the
        numbers named by ``FirstPaths.from_kernel``), which the projector hands
        to :meth:`~cps_lirl.projection.qp.QPProjector.project`."""
        return [DecodedBlock(b, b.decode(z_c)) for b in self.blocks(state, pairs)]

    def feasible_mask(self, state: Any, cands: Candidates) -> np.ndarray:
        """AND of every discrete constraint's mask (the constraints after the first that leaves none feasible are not
        asked)."""
        ok = None
        if len(cands) == 0:
            return np.ones(0, dtype=bool)
        for c in self.discrete:
            m = c.mask(state, cands.tasks, cands.resources)
            if not (type(m) is np.ndarray and m.dtype == np.bool_):
                m = np.asarray(m, dtype=bool)
            if ok is None:
                ok = m.copy()  # a mask may be an array the constraint keeps
            else:
                np.logical_and(ok, m, out=ok)
            if not np.count_nonzero(ok):  # (a quarter of ndarray.any's cost)
                break
        return np.ones(len(cands), dtype=bool) if ok is None else ok


class Checker:
    """Independent checker: counts violations of every declared constraint by an executed action.

    It evaluates the constraints' own ``violations`` methods on the state and the action; it never
    calls the projector and never trusts a solver status.
    """

    def __init__(self, spec: HybridSpec) -> None:
        self.spec = spec
        self.names = [c.name for c in (*spec.discrete, *spec.continuous)]
        if len(set(self.names)) != len(self.names):
            raise ValueError(f"Checker: duplicate constraint names {self.names}")

    def violations(self, state: Any, action: HybridAction) -> dict[str, int]:
        """Named violation counts (every declared constraint appears, 0 when satisfied)."""
        out: dict[str, int] = {}
        for c in (*self.spec.discrete, *self.spec.continuous):
            out[c.name] = int(c.violations(state, action))
        return out

    def total(self, state: Any, action: HybridAction) -> int:
        return sum(self.violations(state, action).values())


@njit
def _row_count(A: np.ndarray, b: np.ndarray, lb: np.ndarray, ub: np.ndarray, x: np.ndarray, tol: float) -> int:
    """One block's term of :func:`block_row_violations_reference`, compiled: 1 when ``x`` has a non-finite entry,
    else the bounds ``x < lb - tol``, ``x > ub + tol`` and rows ``A x > b + tol`` it breaks (each row summed left
    to right)."""
    n = x.shape[0]
    for j in range(n):
        if not np.isfinite(x[j]):
            return 1
    count = 0
    for j in range(n):
        if x[j] < lb[j] - tol:
            count += 1
    for j in range(n):
        if x[j] > ub[j] + tol:
            count += 1
    for i in range(A.shape[0]):
        s = 0.0
        for j in range(n):
            s += A[i, j] * x[j]
        if s > b[i] + tol:
            count += 1
    return count


def block_row_violations(blocks: Sequence[Block], xs: Sequence[np.ndarray], tol: float = CHECK_TOL) -> int:
    """Count violated rows and bounds of declared blocks at executed points (checker helper): per block 1 when
    ``x`` has the wrong shape or a non-finite entry, else each violated bound and row (a compiled count per block,
    :func:`_row_count`; equal to :func:`block_row_violations_reference` but where a row lands within rounding of
    ``b + tol``)."""
    count = 0
    for blk, x in zip(blocks, xs):
        if not (type(x) is np.ndarray and x.dtype == np.float64):
            x = np.asarray(x, dtype=np.float64)
        if x.shape != blk.lb.shape:
            count += 1
            continue
        count += _row_count(blk.A, blk.b, blk.lb, blk.ub, x, tol)
    return count


def block_row_violations_reference(blocks: Sequence[Block], xs: Sequence[np.ndarray], tol: float = CHECK_TOL) -> int:
    """:func:`block_row_violations` in numpy (its definition, kept for the equality test)."""
    count = 0
    for blk, x in zip(blocks, xs):
        x = np.asarray(x, dtype=np.float64)
        if x.shape != blk.lb.shape or not np.all(np.isfinite(x)):
            count += 1
            continue
        count += int(np.sum(x < blk.lb - tol)) + int(np.sum(x > blk.ub + tol))
        if blk.A.shape[0]:
            count += int(np.sum(blk.A @ x > blk.b + tol))
    return count
