"""Feeder power flow: LinDistFlow and the backward/forward sweep against a hand-worked 2-bus case."""

from __future__ import annotations

import numpy as np
import pytest

from cps_lirl.domains.evgrid.feeder import SQRT3, Feeder


def two_bus() -> Feeder:
    # 0.4 kV, 1000 kVA base -> z_base = 0.16 ohm; r = 0.0016 ohm = 0.01 pu, x = 0.0032 ohm = 0.02 pu
    return Feeder([-1, 0], [0.0, 0.0016], [0.0, 0.0032], [np.inf, 1000.0], v_base_kv=0.4, s_base_kva=1000.0)


def test_units():
    f = two_bus()
    assert f.z_base == pytest.approx(0.16)
    assert f.i_base == pytest.approx(1000.0 / (SQRT3 * 0.4))
    assert f.r[1] == pytest.approx(0.01) and f.x[1] == pytest.approx(0.02)


def test_two_bus_hand_case():
    """Load P + jQ = 0.5 + j0.2 pu behind z = 0.01 + j0.02 pu from a 1.0 pu source.

    By hand (DistFlow, exact for one branch): with U = |V1|^2,
    U^2 + (2 (rP + xQ) - 1) U + (r^2 + x^2)(P^2 + Q^2) = 0
    2 (rP + xQ) = 2 (0.005 + 0.004) = 0.018,  (r^2 + x^2)(P^2 + Q^2) = 0.0005 * 0.29 = 0.000145
    U = (0.982 + sqrt(0.982^2 - 4 * 0.000145)) / 2 = (0.982 + sqrt(0.963744)) / 2 = 0.98185232
    |I|^2 = (P^2 + Q^2) / U = 0.29 / 0.98185232 = 0.29536,  losses = z |I|^2 = 0.0029536 + j0.0059072
    LinDistFlow: U = 1 - 0.018 = 0.982 (0.00015 pu^2 optimistic: it drops the losses).
    """
    f = two_bus()
    res = f.sweep([0.0, 0.5], [0.0, 0.2])
    assert res.converged
    U = (0.982 + np.sqrt(0.982 ** 2 - 4 * 0.000145)) / 2
    assert U == pytest.approx(0.98185232, abs=1e-8)
    assert res.v_mag[1] ** 2 == pytest.approx(U, abs=1e-12)
    i2 = 0.29 / U
    assert abs(res.i_branch[1]) ** 2 == pytest.approx(i2, rel=1e-10)
    assert res.losses.real == pytest.approx(0.01 * i2, rel=1e-10)
    assert res.losses.imag == pytest.approx(0.02 * i2, rel=1e-10)
    assert res.s_slack.real == pytest.approx(0.5 + 0.01 * i2, rel=1e-10)
    assert res.s_slack.imag == pytest.approx(0.2 + 0.02 * i2, rel=1e-10)
    U_lin, P, Q = f.lindistflow([0.0, 0.5], [0.0, 0.2])
    assert U_lin[1] == pytest.approx(0.982)
    assert P[1] == pytest.approx(0.5) and Q[1] == pytest.approx(0.2)
    # the linearisation error bound covers the true gap when |I| <= the bound's current
    bound = f.linearisation_error_bound(np.array([0.0, np.sqrt(i2) * 1.0001]))
    assert 0 <= U_lin[1] - U <= bound["du"][1]


def test_three_bus_chain_matches_distflow_and_bound():
    f = Feeder([-1, 0, 1, 1], [0, 0.002, 0.01, 0.008], [0, 0.006, 0.004, 0.003], [np.inf, 900, 300, 300], 0.4, 500.0)
    p = np.array([0.0, 0.05, 0.2, 0.15])
    q = np.array([0.0, 0.02, 0.04, 0.03])
    res = f.sweep(p, q)
    assert res.converged
    # power balance: slack = loads + losses
    assert res.s_slack == pytest.approx(complex(p.sum(), q.sum()) + res.losses, rel=1e-10)
    # DistFlow identity on every branch: U_j = U_i - 2 Re(z* S_send) + |z|^2 |I|^2
    U = res.v_mag ** 2
    for j in range(1, 4):
        i = f.parent[j]
        s = res.s_send[j]
        lhs = U[i] - 2 * (f.r[j] * s.real + f.x[j] * s.imag) + abs(f.z[j]) ** 2 * abs(res.i_branch[j]) ** 2
        assert U[j] == pytest.approx(lhs, abs=1e-12)
    U_lin, _, _ = f.lindistflow(p, q)
    bound = f.linearisation_error_bound(np.abs(res.i_branch) * 1.0001)
    gap = U_lin - U
    assert np.all(gap >= -1e-14)
    assert np.all(gap <= bound["du"] + 1e-14)
    loss_p_bound = bound["dp_total"]
    assert res.losses.real <= loss_p_bound


def test_batch_equals_single():
    f = Feeder([-1, 0, 1], [0, 0.002, 0.01], [0, 0.006, 0.004], [np.inf, 900, 300], 0.4, 500.0)
    P = np.array([[0, 0.1, 0.2], [0, 0.0, 0.05]])
    Q = 0.3 * P
    batch = f.sweep(P, Q)
    for k in range(2):
        one = f.sweep(P[k], Q[k])
        np.testing.assert_allclose(batch.v[k], one.v, atol=1e-13)


def test_bad_topology():
    with pytest.raises(ValueError, match="slack"):
        Feeder([0, 0], [0, 0.1], [0, 0.1], [1, 1], 0.4)
    with pytest.raises(ValueError, match="cycle"):
        Feeder([-1, 2, 1], [0, 0.1, 0.1], [0, 0.1, 0.1], [1, 1, 1], 0.4)
    with pytest.raises(ValueError, match=">= 0"):
        Feeder([-1, 0], [0, -0.1], [0, 0.1], [1, 1], 0.4)


def matrix_sweep(f: Feeder, p, q, v0: float = 1.0, tol: float = 1e-12, max_iter: int = 100):
    """The sweep in its matrix form (the definition the compiled kernel sums along the tree)."""
    s = (np.asarray(p, dtype=float) + 1j * np.asarray(q, dtype=float)).copy()
    s[0] = 0.0
    v = np.full(s.shape, complex(v0))
    for it in range(1, max_iter + 1):
        i_br = np.conj(s / v) @ f.path
        i_br[0] = 0.0
        v_new = v0 - (i_br * f.z) @ f.path.T
        v_new[0] = v0
        dv = float(np.max(np.abs(v_new - v)))
        v = v_new
        if dv < tol:
            return v, i_br, it, True
    return v, i_br, max_iter, False


def test_compiled_sweep_equals_the_matrix_form():
    """On random radial feeders (and the large station's) with loads up to near voltage collapse: the same voltages
    and currents to 1e-12, the same iteration count to one, the same convergence verdict."""
    from cps_lirl.domains.evgrid.station import load_station
    from cps_lirl.paths import scenario_file

    rng = np.random.default_rng(5)
    feeders = [load_station(scenario_file("evgrid/large")).grid.feeder]
    for _ in range(30):
        B = int(rng.integers(2, 25))
        parent = np.r_[-1, [int(rng.integers(0, j)) for j in range(1, B)]]
        feeders.append(Feeder(parent, np.r_[0, rng.uniform(1e-4, 0.02, B - 1)], np.r_[0, rng.uniform(1e-4, 0.02, B - 1)],
                              np.full(B, np.inf), 0.4, 1000.0))
    checked = 0
    for f in feeders:
        for scale in (0.01, 0.3, 1.0):
            p = rng.uniform(0, scale, f.n_bus)
            q = 0.3 * p
            res = f.sweep(p, q)
            v, i_br, it, ok = matrix_sweep(f, p, q)
            assert res.converged == ok
            if ok:
                np.testing.assert_allclose(res.v, v, rtol=0, atol=1e-12)
                np.testing.assert_allclose(res.i_branch, i_br, rtol=1e-12, atol=1e-12)
                assert abs(res.iterations - it) <= 1
                checked += 1
    assert checked > 60
