"""The fast paths of the projection: the dual active-set QP over box + rows, and the small assignment.

Each is checked against hand-worked cases and against independent references: quadprog (Goldfarb-Idnani,
exact) and the benchmarks' SLSQP reference for the QP, the array path (the full assignment with
``linear_sum_assignment`` behind it) for the assignment.
"""

from __future__ import annotations

import numpy as np
import pytest
import quadprog

import cps_lirl.projection.discrete as discrete
from cps_lirl.logic import Block, Candidates, HybridSpec, SlotTable
from cps_lirl.projection import QPProjector
from cps_lirl.projection.first_paths import box_dual_projection
from cps_lirl.projection.reference import slsqp_projection


def exact(blk: Block, v: np.ndarray) -> np.ndarray:
    """Independent exact projection (quadprog solves min 1/2 x'x - v'x s.t. C'x >= d)."""
    n = blk.n
    C = np.vstack([-blk.A, np.eye(n), -np.eye(n)]).T
    d = np.concatenate([-blk.b, blk.lb, -blk.ub])
    return quadprog.solve_qp(np.eye(n), v, C, d, 0)[0]


def unit_box_block(A, b) -> Block:
    A = np.atleast_2d(np.asarray(A, dtype=float))
    return Block("hand", np.zeros(2), np.ones(2), A, np.asarray(b, dtype=float), np.array([0.1, 0.1]))


# ---------------------------------------------------------------------------------------------------
# the dual QP path, by hand: box [0, 1]^2 and the row x1 + 2 x2 <= 1
# ---------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("v, x, why", [
    # both free: x = v - lam (1, 2) on the row: 3 - 5 lam = 1, lam = 2/5
    ((1.0, 1.0), (0.6, 0.2), "interior of the box, on the row"),
    # x1 at its upper bound, x2 = 0.5 - 2 lam on the row: lam = 1/4, x2 = 0 -- the row is active at the
    # box corner (1, 0); the multipliers are not unique (any lam in [1/4, 1])
    ((2.0, 0.5), (1.0, 0.0), "row active at a box corner"),
    # far outside: the corner (1, 0) is closest along (1, 1) (multipliers lam in [5e5, 1e6 - 1])
    ((1e6, 1e6), (1.0, 0.0), "far outside, towards +inf"),
    # the box projection (1, 0) already meets the row (with equality): the rows are inactive
    ((1e6, -1e6), (1.0, 0.0), "box projection meets the row"),
])
def test_dual_path_hand_worked(v, x, why):
    blk = unit_box_block([1.0, 2.0], [1.0])
    r = QPProjector().project(blk, np.array(v))
    assert np.allclose(r.x, x, atol=1e-12, rtol=0), why
    assert r.status == "exact" and r.solver_status == "dual", (why, r.status, r.solver_status)
    assert r.residual <= 0.0
    assert np.allclose(exact(blk, np.array(v)), x, atol=1e-9)


def test_dual_path_duplicate_rows():
    v = np.array([1.0, 1.0])
    # the same row twice: the same answer as once
    r = QPProjector().project(unit_box_block([[1.0, 2.0], [1.0, 2.0]], [1.0, 1.0]), v)
    assert np.allclose(r.x, [0.6, 0.2], atol=1e-12) and r.status == "exact" and r.residual <= 0
    # a parallel, tighter copy decides: x1 + 2 x2 <= 0.8 gives lam = 0.44, x = (0.56, 0.12)
    r = QPProjector().project(unit_box_block([[1.0, 2.0], [2.0, 4.0]], [1.0, 1.6]), v)
    assert np.allclose(r.x, [0.56, 0.12], atol=1e-12) and r.status == "exact" and r.residual <= 0


def test_box_dual_projection_certifies_only_kkt_points():
    blk = unit_box_block([1.0, 2.0], [1.0])
    v = np.array([1.0, 1.0])
    x, viol, ok = box_dual_projection(v, blk.A, blk.b, blk.lb, blk.ub, max_iter=1)
    assert ok and np.allclose(x, [0.6, 0.2], atol=1e-12) and viol <= 1e-12
    # zero iterations allowed: nothing is certified unless the box projection already meets the rows
    x, viol, ok = box_dual_projection(v, blk.A, blk.b, blk.lb, blk.ub, max_iter=0)
    assert not ok


def test_dual_path_damped_where_newton_cycles():
    """Box [0, 2] x [0, 1] x [0, 3], the row 2 x1 + x2 + 3 x3 <= 4, v = (4, 11, 1) far above the box.

    By hand: x(lam) = (clip(4 - 2 lam, 0, 2), clip(11 - lam, 0, 1), clip(1 - 3 lam, 0, 3)); on the row
    2 (4 - 2 lam) + 1 + 0 = 4 gives lam = 5/4 and x = (1.5, 1, 0) (x1 free, x2 at its upper bound, x3 at 0).
    Newton's step from the free set of v ({x3}) lands at lam = 4/9, where no variable is free; undamped, the
    free set then cycled and the method gave up. The line search on the dual reaches the certificate."""
    A, b = np.array([[2.0, 1.0, 3.0]]), np.array([4.0])
    lb, ub = np.zeros(3), np.array([2.0, 1.0, 3.0])
    v = np.array([4.0, 11.0, 1.0])
    x, viol, ok = box_dual_projection(v, A, b, lb, ub)
    assert ok and np.allclose(x, [1.5, 1.0, 0.0], atol=1e-12, rtol=0) and viol <= 1e-12
    blk = Block("hand", lb, ub, A, b, np.array([0.1, 0.1, 0.1]))
    r = QPProjector().project(blk, v)
    assert (r.status, r.solver_status) == ("exact", "dual") and r.residual <= 0.0
    assert np.allclose(exact(blk, v), [1.5, 1.0, 0.0], atol=1e-9)


def test_dual_path_certifies_most_requests_far_above_the_box():
    """EV-shaped blocks (non-negative rows, box [0, ub]) with every request above its bound, about half of them
    a hundred times the bound: the damped dual method certifies at least 45% of them (54% measured; 8% before
    the line search, every other block fell back to Goldfarb-Idnani), each the exact projection."""
    rng = np.random.default_rng(7)
    trials, certified = 400, 0
    for _ in range(trials):
        n, m = int(rng.integers(3, 30)), int(rng.integers(1, 6))
        A = np.abs(rng.normal(size=(m, n))) * (rng.random((m, n)) < 0.8)
        lb, ub = np.zeros(n), rng.uniform(0.1, 2.0, n)
        anchor = 0.05 * ub
        b = A @ anchor + rng.uniform(0.01, 0.5, m) * (A @ ub + 1e-3)
        v = ub + rng.uniform(0, 1, n) * rng.choice([1.0, 100.0], n)
        x, viol, ok = box_dual_projection(v, A, b, lb, ub)
        if ok:
            certified += 1
            ref = exact(Block("rand", lb, ub, A, b, anchor), v)
            assert np.max(np.abs(x - ref)) <= 1e-9 * (1.0 + np.max(np.abs(v)))
    assert certified >= 0.45 * trials, certified


def test_compiled_anchor_pull_is_the_python_pull():
    """``anchor_pull`` (step 5 inside ``first_paths``) against ``pull_to_anchor`` with ``Block.residual``: the same
    point to rounding, a residual of exactly 0, the anchor itself where x is the anchor; and it declines (the
    Python path raises) where the anchor is not strictly inside the rows."""
    from cps_lirl.projection.first_paths import anchor_pull
    from cps_lirl.projection.qp import pull_to_anchor

    rng = np.random.default_rng(11)
    for _ in range(300):
        n, m = int(rng.integers(1, 20)), int(rng.integers(1, 8))
        A = np.abs(rng.normal(size=(m, n)))
        lb, ub = np.zeros(n), rng.uniform(0.1, 2.0, n)
        anchor = 0.05 * ub
        b = A @ anchor + rng.uniform(0.01, 1.0, m)
        blk = Block("rand", lb, ub, A, b, anchor)
        x = ub * rng.uniform(0, 1, n)  # in the box; the rows may fail by any amount
        y, dist, done = anchor_pull(A, b, lb, ub, x, anchor)
        want, want_dist = pull_to_anchor(A, b, x, anchor, blk.residual)
        assert done and blk.residual(y) == 0.0
        np.testing.assert_allclose(y, want, rtol=0, atol=1e-12)
        assert abs(dist - want_dist) <= 1e-12 and abs(dist - np.linalg.norm(y - x)) <= 1e-12
    y, dist, done = anchor_pull(A, b, lb, ub, anchor.copy(), anchor)
    assert done and dist == 0.0 and np.array_equal(y, anchor)
    b_tight = A @ anchor  # the anchor on every row: not strictly inside
    _, _, done = anchor_pull(A, b_tight, lb, ub, ub.copy(), anchor)
    assert not done
    with pytest.raises(ValueError, match="not strictly feasible"):
        pull_to_anchor(A, b_tight, ub.copy(), anchor, None)


def test_compiled_small_solve_is_numpy_solve_or_least_squares():
    """``_solve_small`` (the dual method's working-row system) against ``np.linalg.solve`` on symmetric positive
    definite systems; where a working row repeats (``M`` singular, a pivot vanishes) a least-squares solution, which
    solves the consistent system to rounding (numba's ``lstsq`` keeps every singular value, numpy's default cuts
    the tiny ones, so the two pick different solutions)."""
    from cps_lirl.projection.first_paths import _solve_small

    rng = np.random.default_rng(12)
    for _ in range(300):
        k = int(rng.integers(1, 8))
        G = rng.normal(size=(k, k + int(rng.integers(0, 4))))
        M, rhs = G @ G.T, rng.normal(size=k)
        np.testing.assert_allclose(_solve_small(M, rhs), np.linalg.solve(M, rhs), rtol=1e-8, atol=1e-10)
    for _ in range(100):
        k = int(rng.integers(2, 7))
        AW = rng.normal(size=(k, k + 2))
        AW[int(rng.integers(1, k))] = AW[0]  # a working row twice: M = AW AW^T is singular
        M = AW @ AW.T
        rhs = M @ rng.normal(size=k)  # in M's range: least squares solves it
        x = _solve_small(M, rhs)
        assert np.all(np.isfinite(x)) and np.max(np.abs(M @ x - rhs)) <= 1e-9 * (1.0 + np.max(np.abs(M)) * np.max(np.abs(x)))


def _dual_slope_reference(y0, c, lb, ub, cb, t):
    """The slope of the dual along a multiplier step, written with numpy: ``c . clip(y0 - t c, lb, ub) - cb``."""
    return float(c @ np.clip(y0 - t * c, lb, ub) - cb)


def test_compiled_dual_line_search_is_the_root_of_the_numpy_slope():
    """``_dual_slope`` against its numpy definition, and ``_dual_line_step`` maximises the concave dual on [0, 1]: its
    slope (non-increasing in ``t``) is zero there, or non-positive at 0, or non-negative at 1 (to rounding; where
    the slope is flat at zero any point of the flat part is a maximum)."""
    from cps_lirl.projection.first_paths import _dual_line_step, _dual_slope

    rng = np.random.default_rng(13)
    inside = 0
    for _ in range(500):
        n = int(rng.integers(1, 12))
        lb = -rng.uniform(0, 2, n)
        ub = rng.uniform(0, 2, n)
        y0, c = rng.normal(0, 2, n), rng.normal(size=n) * (rng.random(n) < 0.8)
        cb = _dual_slope_reference(y0, c, lb, ub, 0.0, rng.uniform(-0.5, 1.5))  # a root near [0, 1] or past it
        scale = 1.0 + float(np.abs(c) @ np.maximum(np.abs(lb), np.abs(ub))) + abs(cb)
        for t in (0.0, 0.3, 1.0, float(rng.uniform())):
            assert abs(_dual_slope(y0, c, lb, ub, cb, t) - _dual_slope_reference(y0, c, lb, ub, cb, t)) <= 1e-12 * scale
        t = _dual_line_step(y0, c, lb, ub, cb)
        tol = 1e-9 * scale
        g0, g1 = _dual_slope_reference(y0, c, lb, ub, cb, 0.0), _dual_slope_reference(y0, c, lb, ub, cb, 1.0)
        assert 0.0 <= t <= 1.0
        if g0 > tol:
            assert t > 0.0
        if g1 < -tol:
            assert t < 1.0
        if t == 0.0:
            assert g0 <= tol
        elif t == 1.0:
            assert g1 >= -tol
        else:
            inside += 1
            assert abs(_dual_slope_reference(y0, c, lb, ub, cb, t)) <= tol
    assert inside >= 100


def _first_paths_reference(blk: Block, v: np.ndarray, dual_iter: int):
    """Steps 1-3 (and 5 after 3) written with numpy and the Python projection functions:
    ``(x, viol, certified, path, pull)``."""
    from cps_lirl.projection.first_paths import QPPath
    from cps_lirl.projection.qp import pull_to_anchor

    if not np.all(np.isfinite(v)):
        return v, np.inf, False, QPPath.NONFINITE, 0.0
    if blk.residual(v) <= 0.0:
        return v, 0.0, True, QPPath.INTERIOR, 0.0
    if blk.A.shape[0] == 0:
        return np.clip(v, blk.lb, blk.ub), 0.0, True, QPPath.BOX, 0.0
    if dual_iter <= 0:
        return v, np.inf, False, QPPath.DUAL_OTHER, 0.0
    x, viol, ok = box_dual_projection(v, blk.A, blk.b, blk.lb, blk.ub, dual_iter)
    if ok and viol <= 0.0 and blk.residual(x) <= 0.0:
        return x, viol, ok, QPPath.DUAL_EXACT, 0.0
    if ok:
        y, pull = pull_to_anchor(blk.A, blk.b, x, blk.anchor, blk.residual)
        return y, viol, ok, QPPath.DUAL_PULLED, pull
    return x, viol, ok, QPPath.DUAL_OTHER, 0.0


def test_compiled_first_paths_equal_their_numpy_definition():
    """``first_paths`` (one compiled call) against ``_first_paths_reference`` on random blocks and hostile points
    (inside, NaN and inf entries, no rows, the dual method off): a named result with the same path, violation,
    certificate and point (the pulled point and its distance to rounding)."""
    from cps_lirl.projection.first_paths import FirstPaths, QPPath, first_paths

    rng = np.random.default_rng(14)
    seen: set[QPPath] = set()
    for trial in range(1500):
        blk, v = random_block(rng, ("grid", "general", "far", "dup", "corner")[trial % 5])
        if trial % 7 == 0:  # a point inside
            v = blk.anchor + 0.5 * (rng.uniform(blk.lb, blk.ub) - blk.anchor)
        if trial % 11 == 0:
            v = v.copy()
            v[int(rng.integers(0, blk.n))] = (np.nan, np.inf, -np.inf)[trial % 3]
        if trial % 13 == 0:  # no rows
            blk = Block("box", blk.lb, blk.ub, np.zeros((0, blk.n)), np.zeros(0), blk.anchor)
        dual_iter = 0 if trial % 17 == 0 else 12
        got = first_paths(v, blk.A, blk.b, blk.lb, blk.ub, blk.anchor, dual_iter)
        x, viol, certified, path, pull = _first_paths_reference(blk, v, dual_iter)
        assert isinstance(got, FirstPaths) and got.path is path, (trial, got.path, path)
        assert (got.viol, got.certified) == (viol, certified), (trial, path)
        seen.add(path)
        if path == QPPath.DUAL_PULLED:  # the two pulls shrink their step apart: the same point to rounding
            tol = 1e-10 * (1.0 + float(np.max(np.abs(x))))
            np.testing.assert_allclose(got.x, x, rtol=0, atol=tol)
            assert blk.residual(got.x) == 0.0 and abs(got.pull - pull) <= tol
        else:
            assert np.array_equal(got.x, x, equal_nan=True) and got.pull == 0.0
    assert seen == set(QPPath), seen  # every path (the pulled one about a quarter of the time)


def random_block(rng, kind: str) -> tuple[Block, np.ndarray]:
    n = int(rng.integers(1, 12))
    m = int(rng.integers(1, 8))
    if kind == "grid":  # like the EV rows: non-negative, a box [0, ub], v inside the box or above it
        A = np.abs(rng.normal(size=(m, n))) * (rng.random((m, n)) < 0.8)
        lb, ub = np.zeros(n), rng.uniform(0.1, 2.0, n)
        anchor = 0.05 * ub
        b = A @ anchor + rng.uniform(0.01, 1.0, m) * (A @ ub + 1e-3)
        v = ub * rng.uniform(-0.2, 1.5, n)
    else:
        A = rng.normal(size=(m, n))
        lb, ub = -rng.uniform(0, 2, n), rng.uniform(0, 2, n)
        anchor = (lb + ub) / 2
        b = A @ anchor + rng.uniform(0.05, 1.0, m)
        v = rng.normal(size=n) * (100.0 if kind == "far" else 3.0)
    if m > 1 and kind in ("dup", "grid") and rng.random() < 0.5:
        A[1] = A[0] * rng.choice([1.0, 2.0])  # a duplicate or parallel row
        b[1] = b[0] * rng.choice([1.0, 2.0, 0.9])
        b[1] = max(b[1], A[1] @ anchor + 1e-3)
    if kind == "corner":  # the first row passes through the box corner that maximises it
        b[0] = A[0] @ np.where(A[0] > 0, ub, lb)
    return Block("rand", lb, ub, A, b, anchor), v


@pytest.mark.parametrize("kind", ["grid", "general", "far", "dup", "corner"])
def test_projection_on_random_instances_matches_exact_reference(kind):
    rng = np.random.default_rng({"grid": 0, "general": 1, "far": 2, "dup": 3, "corner": 4}[kind])
    qp = QPProjector()
    n_dual = n_exact = n_eligible = 0
    trials = 300
    for _ in range(trials):
        blk, v = random_block(rng, kind)
        r = qp.project(blk, v)
        assert blk.residual(r.x) <= 0.0 and r.residual <= 0.0  # never infeasible, not even by rounding
        ref = exact(blk, v)
        scale = 1.0 + float(np.max(np.abs(v)))
        if r.status == "exact":
            n_exact += 1
            assert np.max(np.abs(r.x - ref)) <= 1e-9 * scale, (kind, r.solver_status)
        if blk.A.shape[0] <= 2 * blk.n and r.status != "interior":  # where the dual path goes first
            n_eligible += 1
            n_dual += r.solver_status == "dual"
        # the dual method alone: whatever it certifies is the projection
        x, _, ok = box_dual_projection(v, blk.A, blk.b, blk.lb, blk.ub)
        if ok:
            assert np.max(np.abs(x - ref)) <= 1e-9 * scale
    # v a hundred times outside a dense polytope: the solution is a vertex with many active rows and
    # bounds; the dual path certifies a quarter, the solver's path most of the rest (the others are
    # pulled: feasible, not exact -- the fallback's known limit)
    assert n_exact >= (0.6 if kind == "far" else 0.9) * trials
    if kind == "grid":
        assert n_dual >= 0.9 * n_eligible  # the EV-shaped instances take the fast path


def test_evgrid_blocks_match_slsqp_and_exact_reference():
    from cps_lirl.domains.evgrid.env import EVGridEnv
    from cps_lirl.projection.projector import decode_block, sanitize_latent

    env = EVGridEnv("evgrid/large", horizon=288)
    spec = env.spec_logic
    rng = np.random.default_rng(5)
    env.reset(seed=5)
    active = 0
    for _ in range(400):
        z = rng.uniform(-1, 1, env.action_space.shape)
        _, _, term, trunc, info = env.step(z)
        assert info["cost"] == 0
        res = env.last_projection
        zc = sanitize_latent(spec.effective_latent(z), spec.latent_dim)[spec.n_features:]
        for blk, q in zip(res.action.blocks, res.qp):
            if q.status == "interior":
                continue
            active += 1
            v = decode_block(blk, zc)
            assert np.max(np.abs(q.x - exact(blk, v))) <= 1e-8
            if active <= 20:
                x_ref, ok, _ = slsqp_projection(blk, v)
                assert ok and np.max(np.abs(q.x - x_ref)) <= 1e-6
        if term or trunc:
            env.reset(seed=6)
    assert active >= 30


# ---------------------------------------------------------------------------------------------------
# the compiled best-options shortcut against the full assignment
# ---------------------------------------------------------------------------------------------------
def _check_assignment(cands, feas, chosen):
    """Only feasible pairs, each task at most once, no resource over its free slots."""
    assert np.all(feas[chosen])
    assert len(set(cands.tasks[chosen].tolist())) == len(chosen)
    for r in set(cands.resources[chosen].tolist()):
        assert int(np.sum(cands.resources[chosen] == r)) <= max(int(cands.slots.get(r, 0)), 0)


def test_best_options_shortcut_is_as_good_as_the_full_assignment(monkeypatch):
    rng = np.random.default_rng(7)
    cases = []
    for trial in range(3000):
        T, R = int(rng.integers(1, 6)), int(rng.integers(1, 7))
        tasks, res = np.repeat(np.arange(T), R), np.tile(np.arange(R), T)
        if trial % 3 == 0:
            perm = rng.permutation(len(tasks))
            tasks, res = tasks[perm], res[perm]
        if trial % 5 == 0:
            res = res + int(rng.integers(-2, 3))  # resources outside the slot table
        slots = {int(r): int(rng.integers(-1, 3)) for r in range(-1, R + 1) if rng.random() < 0.7}
        cands = Candidates(tasks, res, np.zeros((len(tasks), 1)), slots, allow_unassigned=bool(trial % 2))
        feas = rng.random(len(tasks)) < 0.7
        scores = rng.integers(-2, 3, len(tasks)).astype(float) if trial % 4 else rng.normal(size=len(tasks))
        cases.append((cands, feas, scores, discrete.assign(cands, feas, scores)))
    monkeypatch.setattr(discrete, "SHORTCUT", False)
    for cands, feas, scores, fast in cases:
        full = discrete.assign(cands, feas, scores)
        _check_assignment(cands, feas, fast)
        _check_assignment(cands, feas, full)
        assert scores[fast].sum() == pytest.approx(scores[full].sum(), abs=1e-9)
        if not cands.allow_unassigned:
            assert len(fast) == len(full)  # maximum cardinality first


def test_compiled_scores_equal_their_numpy_definition():
    """``scored_choice``'s scores against their numpy definition bit for bit: each feasible pair's features times
    ``w`` accumulated left to right (``np.cumsum``), 0 on the infeasible ones; a preference's scores as given."""
    rng = np.random.default_rng(8)
    no_slots = np.zeros(0, dtype=np.int64)
    for _ in range(300):
        k, F = int(rng.integers(1, 40)), int(rng.integers(1, 9))
        features, w = rng.normal(size=(k, F)), rng.normal(size=F)
        feasible = rng.random(k) < 0.7
        tasks, res = rng.integers(0, 5, k), rng.integers(0, 4, k)
        idx, scores, _, _ = discrete.scored_choice(feasible, tasks, res, features, w, np.zeros(0), no_slots, no_slots,
                                                   False, True)
        want = np.where(feasible, np.cumsum(features * w, axis=1)[:, -1], 0.0)
        assert np.array_equal(idx, np.flatnonzero(feasible)) and np.array_equal(scores, want)
        given = rng.normal(size=k)
        _, scores, _, _ = discrete.scored_choice(feasible, tasks, res, features, w, given, no_slots, no_slots, False,
                                                 True)
        assert np.array_equal(scores, given)


def test_best_options_ties_go_to_the_lowest_resource_and_index():
    # two tasks with equal best scores on resources 2 and 0 (one slot each): each takes the lowest free one
    cands = Candidates(tasks=[1, 1, 0, 0], resources=[2, 0, 2, 0], features=np.zeros((4, 1)), slots={0: 1, 2: 1})
    assert discrete.assign(cands, np.ones(4, bool), np.array([1.0, 1.0, 1.0, 1.0])).tolist() == [0, 3]
    # one free slot: the best pair, the lowest index on a tie
    cands = Candidates(tasks=[0, 1, 2], resources=[0, 0, 0], features=np.zeros((3, 1)), slots={0: 1})
    assert discrete.assign(cands, np.ones(3, bool), np.array([1.0, 2.0, 2.0])).tolist() == [1]


def test_compiled_latent_sanitiser_and_ev_decoder_equal_their_numpy_definitions():
    from cps_lirl.domains.evgrid.kernels import N_CONTINUOUS, _decode_powers
    from cps_lirl.projection.projector import sanitize_latent

    rng = np.random.default_rng(4)
    z = rng.normal(0, 2, 400)
    z[rng.integers(0, 400, 40)] = np.nan
    z[rng.integers(0, 400, 20)] = np.inf
    z[rng.integers(0, 400, 20)] = -np.inf
    z[rng.integers(0, 400, 10)] = 1e300
    ref = np.clip(np.nan_to_num(z, nan=0.0, posinf=1.0, neginf=-1.0), -1.0, 1.0)
    assert np.array_equal(sanitize_latent(z, 400), ref)
    prior = rng.uniform(-1, 1, 400)
    assert np.array_equal(sanitize_latent(z, 400, prior), np.clip(prior + ref, -1.0, 1.0))
    with pytest.raises(ValueError, match="expects 3"):
        sanitize_latent(z, 3)
    phi, ub, w = rng.uniform(-1, 1, (7, N_CONTINUOUS)), rng.uniform(0, 50, 7), rng.uniform(-1, 1, N_CONTINUOUS + 2)
    assert np.allclose(_decode_powers(phi, ub, 600.0, w),
                       np.minimum(np.maximum(ub + 600.0 * (phi @ w[:N_CONTINUOUS]), 0.0), ub + 600.0), atol=1e-9)


def test_evgrid_projects_the_connected_cars_powers_when_no_pair_is_chosen():
    """``blocks_without_pairs``: with nobody waiting, the projector still opens and projects the power block."""
    from cps_lirl.domains.evgrid.env import EVGridEnv

    env = EVGridEnv("evgrid/default")
    env.reset(seed=3)
    rng = np.random.default_rng(0)
    seen = 0
    for _ in range(288):
        before = env.state.car_at.copy()  # the state is advanced in place by the step
        z = rng.uniform(-1, 1, env.action_space.shape)
        _, _, term, trunc, _ = env.step(z)
        res = env.last_projection
        if res is not None and len(res.chosen) == 0 and np.any(before >= 0):
            seen += 1
            assert res.status == "ok" and len(res.action.blocks) == 1
            blk = res.action.blocks[0]
            assert np.array_equal(blk.label["chargers"], np.flatnonzero(before >= 0))
            assert blk.residual(res.action.x[0]) <= 1e-9
        if term or trunc:
            break
    assert seen > 20


class _NoBlocks(HybridSpec):
    """A spec with only a discrete part, for the projector's discrete front."""

    n_continuous = 0

    def __init__(self, n_features: int, prior=None) -> None:
        self.n_features = n_features
        self.latent_prior = prior

    def candidates(self, state):  # pragma: no cover - the tests pass candidates
        raise NotImplementedError

    def blocks(self, state, pairs):
        return []


def test_projector_discrete_front_equals_the_assignment_of_its_definition():
    """The compiled front (sanitise + prior, scores on the feasible pairs, shortcut or full assignment) against
    ``assign`` of ``features @ w`` with ``w`` from :func:`sanitize_latent`; dict and SlotTable slots alike."""
    from cps_lirl.projection.projector import Projector, sanitize_latent

    rng = np.random.default_rng(11)
    n_full = 0
    for trial in range(1500):
        T, R, F = int(rng.integers(1, 6)), int(rng.integers(1, 7)), int(rng.integers(1, 4))
        tasks, res = np.repeat(np.arange(T), R), np.tile(np.arange(R), T)
        slots = {int(r): int(rng.integers(-1, 3)) for r in range(R) if rng.random() < 0.8}
        if trial % 2:
            slots = SlotTable(list(slots), list(slots.values()))
        cands = Candidates(tasks, res, rng.normal(size=(len(tasks), F)), slots, allow_unassigned=bool(trial % 3 == 0))
        feas = rng.random(len(tasks)) < 0.7
        prior = rng.uniform(-1, 1, F) if trial % 4 == 0 else None
        z = rng.normal(0, 1.5, F)
        z[rng.random(F) < 0.1] = np.nan
        w = sanitize_latent(z, F, prior)
        want = discrete.assign(cands, feas, cands.features @ w)
        res_ = Projector(_NoBlocks(F, prior)).project(None, z, cands, feas)
        _check_assignment(cands, feas, res_.chosen)
        assert np.array_equal(res_.executed_latent if res_.status == "ok" else w, w)
        s = cands.features @ w
        assert s[res_.chosen].sum() == pytest.approx(s[want].sum(), abs=1e-9)
        assert len(res_.chosen) == len(want)
        assert np.array_equal(res_.action.pairs, np.stack([tasks[res_.chosen], res[res_.chosen]], axis=1))
        assert res_.n_feasible == int(feas.sum())
        n_full += not discrete._best_options(np.flatnonzero(feas), cands.tasks, cands.resources, s,
                                             *discrete.slot_table(cands), cands.allow_unassigned)[1]
    assert n_full >= 20  # the full assignment behind the shortcut is exercised too


def test_slot_table_is_a_mapping_and_rejects_bad_input():
    t = SlotTable([3, 0, 5], [1, 2.7, 0])
    assert dict(t) == {3: 1, 0: 2, 5: 0} and len(t) == 3 and t[0] == 2 and 4 not in t
    with pytest.raises(KeyError):
        t[4]
    with pytest.raises(ValueError, match="2 resources but 3 counts"):
        SlotTable([0, 1], [1, 1, 1])
    with pytest.raises(ValueError, match="distinct"):
        SlotTable([1, 1], [1, 1])
