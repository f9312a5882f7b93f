"""Declarative constraints, checker and projection on hand-worked cases."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
import torch

from cps_lirl.logic import Availability, Block, Candidates, Capacity, Checker, Eligibility, HybridAction, Precedence
from cps_lirl.projection import QPProjector, assign
from cps_lirl.projection.torch_layer import project_torch


def toy_state() -> SimpleNamespace:
    """3 tasks (job 0: tasks 0 -> 1; job 1: task 2), 2 resources; resource 1 is down."""
    return SimpleNamespace(
        load=np.array([0, 0]), capacity=np.array([1, 1]), available=np.array([True, False]),
        task_type=np.array([0, 1, 0]), eligible=np.array([[True, True], [False, True]]),
        pred=np.array([-1, 0, -1]), finished=np.array([False, False, False]),
        started=np.array([False, False, False]),
    )


def test_constraint_masks_hand_worked():
    s = toy_state()
    tasks = np.array([0, 0, 1, 1, 2, 2])
    res = np.array([0, 1, 0, 1, 0, 1])
    assert Capacity().mask(s, tasks, res).tolist() == [True] * 6
    assert Precedence().mask(s, tasks, res).tolist() == [True, True, False, False, True, True]
    assert Eligibility().mask(s, tasks, res).tolist() == [True, True, False, True, True, True]
    assert Availability().mask(s, tasks, res).tolist() == [True, False, True, False, True, False]


def test_checker_counts_each_rule_independently():
    s = toy_state()

    class Spec:
        discrete = (Capacity(), Precedence(), Eligibility(), Availability())
        continuous = ()

    chk = Checker(Spec())
    ok = HybridAction(np.array([[0, 0]]))
    assert chk.violations(s, ok) == {"capacity": 0, "precedence": 0, "eligibility": 0, "availability": 0}
    # task 1 before task 0 finished, on resource 0 (not eligible for type 1), plus task 2 on the same resource
    bad = HybridAction(np.array([[1, 0], [2, 0]]))
    v = chk.violations(s, bad)
    assert v == {"capacity": 1, "precedence": 1, "eligibility": 1, "availability": 0}
    assert chk.violations(s, HybridAction(np.array([[2, 1]])))["availability"] == 1
    assert chk.violations(s, HybridAction(np.array([[0, 0], [0, 0]])))["precedence"] >= 1  # same task twice


def test_assignment_is_joint_not_greedy():
    # greedy "best pair first" takes (t0, r0)=10 then (t1, r1)=1 -> 11; the assignment takes 9 + 8 = 17
    cands = Candidates(tasks=[0, 0, 1, 1], resources=[0, 1, 0, 1], features=np.eye(4), slots={0: 1, 1: 1})
    scores = np.array([10.0, 9.0, 8.0, 1.0])
    chosen = assign(cands, np.ones(4, bool), scores)
    assert chosen.tolist() == [1, 2]


def test_assignment_respects_mask_and_fills_every_slot():
    cands = Candidates(tasks=[0, 1, 2, 0, 1, 2], resources=[0, 0, 0, 1, 1, 1], features=np.zeros((6, 1)),
                       slots={0: 1, 1: 1})
    feas = np.array([True, False, False, False, False, True])
    chosen = assign(cands, feas, np.array([-5.0, 9, 9, 9, 9, -3.0]))
    assert chosen.tolist() == [0, 5]  # negative scores still fill both slots (non-delay)


def test_assignment_allow_unassigned_keeps_only_positive_scores():
    cands = Candidates(tasks=[0, 1], resources=[0, 1], features=np.zeros((2, 1)), slots={0: 1, 1: 1},
                       allow_unassigned=True)
    assert assign(cands, np.ones(2, bool), np.array([0.5, -0.5])).tolist() == [0]


def test_assignment_capacity_k():
    cands = Candidates(tasks=[0, 1, 2], resources=[0, 0, 0], features=np.zeros((3, 1)), slots={0: 2})
    assert assign(cands, np.ones(3, bool), np.array([1.0, 3.0, 2.0])).tolist() == [1, 2]


def test_assignment_one_free_slot_matches_linear_sum_assignment():
    # one free slot: the best feasible pair, ties to the lowest index -- what the full assignment picks
    from scipy.optimize import linear_sum_assignment

    rng = np.random.default_rng(0)
    for trial in range(400):
        k = int(rng.integers(1, 10))
        res = rng.integers(0, 2, k)
        slots = {0: 1, 1: 0} if trial % 3 else {0: 1}
        cands = Candidates(tasks=np.arange(k), resources=res, features=np.zeros((k, 1)), slots=slots)
        feas = rng.random(k) < 0.7
        scores = rng.integers(-2, 3, k).astype(float) if trial % 2 else rng.normal(size=k)
        ok = np.flatnonzero(feas & (res == 0))
        chosen = assign(cands, feas, scores)
        if ok.size == 0:
            assert chosen.size == 0
            continue
        rows, _ = linear_sum_assignment(-scores[ok][:, None])
        assert chosen.tolist() == [int(ok[rows[0]])]


def halfplane_block() -> Block:
    # {x1 + x2 <= 1, 0 <= x <= 2}
    return Block("hp", np.zeros(2), 2 * np.ones(2), np.array([[1.0, 1.0]]), np.array([1.0]), np.array([0.25, 0.25]))


@pytest.mark.parametrize("backend", ["osqp", "piqp"])
def test_qp_hand_worked(backend):
    qp = QPProjector(backend=backend)
    blk = halfplane_block()
    r = qp.project(blk, np.array([1.0, 1.0]))
    assert np.allclose(r.x, [0.5, 0.5], atol=1e-12)
    assert r.residual <= 0 and r.status == "exact"
    r = qp.project(blk, np.array([2.0, -1.0]))  # corner: x2 at its bound 0, then x1 = 1
    assert np.allclose(r.x, [1.0, 0.0], atol=1e-12)
    r = qp.project(blk, np.array([0.1, 0.2]))  # interior: itself, no solve
    assert r.status == "interior" and np.array_equal(r.x, [0.1, 0.2])


def test_box_closed_form():
    blk = Block("box", -np.ones(3), np.ones(3), np.zeros((0, 3)), np.zeros(0), np.zeros(3))
    r = QPProjector().project(blk, np.array([3.0, -0.5, -7.0]))
    assert r.status == "box" and r.x.tolist() == [1.0, -0.5, -1.0]


def test_nonfinite_input_is_safe():
    r = QPProjector().project(halfplane_block(), np.array([np.nan, np.inf]))
    assert r.residual <= 0 and np.all(np.isfinite(r.x))


def test_kkt_gradient_gradcheck():
    rng = np.random.default_rng(3)
    A = rng.normal(size=(6, 4))
    blk = Block("gc", -3 * np.ones(4), 3 * np.ones(4), A, np.abs(rng.normal(size=6)) + 0.2, np.zeros(4))
    qp = QPProjector()
    for _ in range(5):
        v = torch.tensor(rng.normal(size=4) * 2, dtype=torch.float64, requires_grad=True)
        x = project_torch(v, blk, qp)
        n_active = int(np.sum(np.abs(blk.A @ x.detach().numpy() - blk.b) < 1e-9))
        assert torch.autograd.gradcheck(lambda vv: project_torch(vv, blk, qp), (v,), eps=1e-6, atol=1e-5)
        if n_active:
            # moving along an active row's normal does not move the projection
            g = torch.autograd.functional.jacobian(lambda vv: project_torch(vv, blk, qp), v)
            assert torch.linalg.matrix_rank(g).item() < 4


def test_compiled_row_violation_sums_each_row_left_to_right():
    """``row_violation`` (the row product of ``Block.residual`` and the QP's exact paths) against its numpy
    definition bit for bit: each row's products accumulated left to right (``np.cumsum``), minus ``b``, the
    largest of them (NaN propagates, ``-inf`` without rows)."""
    from cps_lirl.logic.spec import row_violation

    rng = np.random.default_rng(5)
    for trial in range(500):
        n, m = int(rng.integers(1, 30)), int(rng.integers(0, 12))
        A, b, x = rng.normal(size=(m, n)), rng.normal(size=m), rng.normal(0, 1e3, n) * rng.choice([1e-8, 1.0, 1e8], n)
        if trial % 10 == 0:
            x[int(rng.integers(0, n))] = np.nan
        want = float(np.max(np.cumsum(A * x, axis=1)[:, -1] - b)) if m else -np.inf
        got = row_violation(A, b, x)
        assert got == want or (np.isnan(got) and np.isnan(want)), (trial, got, want)


def test_block_residual_is_the_largest_bound_or_row_violation():
    rng = np.random.default_rng(3)
    for _ in range(200):
        n, m = int(rng.integers(1, 6)), int(rng.integers(0, 4))
        lb = rng.uniform(-1, 0, n)
        blk = Block("r", lb, lb + rng.uniform(0, 2, n), rng.normal(size=(m, n)), rng.normal(size=m), lb)
        x = rng.normal(0, 2, n)
        rows = (blk.A @ x - blk.b).max(initial=0.0)
        expect = max(0.0, float(np.max(blk.lb - x)), float(np.max(x - blk.ub)), float(rows))
        assert blk.residual(x) == pytest.approx(expect, abs=1e-12)
    x = np.array([np.nan, 0.0])
    assert np.isnan(halfplane_block().residual(x))
    with pytest.raises(ValueError, match="x has 3 entries"):
        halfplane_block().residual(np.zeros(3))
    with pytest.raises(ValueError, match="finite"):
        Block("b", np.array([0.0, -np.inf]), np.ones(2), np.zeros((0, 2)), np.zeros(0), np.zeros(2))
    with pytest.raises(ValueError, match="lb > ub"):
        Block("b", np.array([0.0, 2.0]), np.ones(2), np.zeros((0, 2)), np.zeros(0), np.zeros(2))
