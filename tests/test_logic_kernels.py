"""The logic's compiled counts and masks against their numpy definitions: each discrete constraint's
``violations`` (and the precedence mask) on random states with hostile pairs (out of range, repeated), the
checker's row count on random blocks (non-finite and wrong-shaped points, points on and just past the bounds),
a block's affine decode and the projector's encode of the executed point."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from cps_lirl.logic.constraints import Availability, Capacity, Eligibility, Precedence
from cps_lirl.logic.spec import Block, HybridAction, block_row_violations, block_row_violations_reference
from cps_lirl.projection.projector import _encode_into, encode_block


def _state(rng, T=12, R=4, K=3):
    pred = np.where(np.arange(T) % K == 0, -1, np.arange(T) - 1)
    return SimpleNamespace(
        load=rng.integers(0, 3, R), capacity=rng.integers(1, 3, R), available=rng.random(R) < 0.7,
        task_type=np.arange(T) % K, eligible=rng.random((K, R)) < 0.6, pred=pred,
        finished=rng.random(T) < 0.4, started=rng.random(T) < 0.3)


@pytest.mark.parametrize("constraint", [Capacity(), Precedence(), Eligibility(), Availability()],
                         ids=lambda c: c.name)
def test_compiled_counts_equal_their_numpy_definitions(constraint):
    rng = np.random.default_rng(7)
    seen = set()
    for _ in range(400):
        s = _state(rng)
        k = int(rng.integers(0, 6))
        pairs = np.column_stack([rng.integers(-2, 15, k), rng.integers(-1, 6, k)]).astype(np.int64)
        if k > 1 and rng.random() < 0.3:
            pairs[1] = pairs[0]  # the same pair twice
        a = HybridAction(pairs)
        got, want = constraint.violations(s, a), constraint.violations_reference(s, a)
        assert type(got) is int and got == want, (pairs, got, want)
        seen.add(want)
    assert len(seen) > 2  # the cases reach several counts, not only 0


def test_compiled_precedence_mask_equals_its_numpy_definition():
    rng = np.random.default_rng(8)
    c = Precedence()
    for _ in range(200):
        s = _state(rng)
        tasks = rng.integers(0, 12, 20)
        res = rng.integers(0, 4, 20)
        got, want = c.mask(s, tasks, res), c.mask_reference(s, tasks, res)
        assert got.dtype == np.bool_ and np.array_equal(got, want)


def _block(rng, n=5, m=7):
    lb = rng.uniform(-1, 0, n)
    ub = lb + rng.uniform(0.1, 2, n)
    A = rng.normal(size=(m, n))
    anchor = 0.5 * (lb + ub)
    b = A @ anchor + rng.uniform(0.01, 1, m)
    return Block("k", lb, ub, A, b, anchor)


def test_compiled_row_count_equals_its_numpy_definition():
    rng = np.random.default_rng(9)
    seen = set()
    for _ in range(300):
        blks = [_block(rng) for _ in range(int(rng.integers(1, 4)))]
        xs = []
        for blk in blks:
            kind = rng.integers(0, 6)
            x = blk.lb + rng.uniform(-0.3, 1.3, blk.n) * (blk.ub - blk.lb)
            if kind == 1:
                x[rng.integers(0, blk.n)] = np.nan
            elif kind == 2:
                x = np.r_[x, 0.0]  # wrong shape
            elif kind == 3:
                x = blk.ub + 0.5e-9  # past the bounds by less than the tolerance
            elif kind == 4:
                x = x.tolist()  # not an array
            xs.append(x)
        got, want = block_row_violations(blks, xs), block_row_violations_reference(blks, xs)
        assert got == want
        seen.add(want)
    assert len(seen) > 3


def test_compiled_decode_and_encode_equal_their_numpy_definitions():
    rng = np.random.default_rng(10)
    for _ in range(200):
        blk = _block(rng)
        blk.decode_lo = blk.lb + rng.uniform(0, 0.1, blk.n)
        blk.decode_hi = blk.ub - rng.uniform(0, 0.1, blk.n)
        if rng.random() < 0.2:
            blk.decode_hi[0] = blk.decode_lo[0]  # a zero span: encode divides by 1 there
        blk.latent_offset = int(rng.integers(0, 3))
        z_c = rng.uniform(-1, 1, blk.n + 3)
        off, n = blk.latent_offset, blk.n
        want = blk.decode_lo + 0.5 * (z_c[off:off + n] + 1.0) * (blk.decode_hi - blk.decode_lo)
        assert blk.decode(z_c).tobytes() == want.tobytes()
        x = blk.lb + rng.uniform(-0.2, 1.2, n) * (blk.ub - blk.lb)
        out, ref = np.zeros(n + 9), np.zeros(n + 9)
        _encode_into(out, 4, x, blk.decode_lo, blk.decode_hi)
        ref[4:4 + n] = np.clip(encode_block(blk, x), -1.0, 1.0)
        assert out.tobytes() == ref.tobytes()
    with pytest.raises(ValueError, match="continuous latent entries"):
        blk.decode(np.zeros(1))
