"""Tests of the UR5 trajectory physics (cps_lirl.domains.assembly.robot)."""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET

import numpy as np
import pytest

pytest.importorskip("pinocchio")
pytest.importorskip("scipy")

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from scipy.interpolate import BSpline  # noqa: E402

from cps_lirl.domains.assembly.arm import ArmModel, MotorModel, find_urdf  # noqa: E402
from cps_lirl.domains.assembly.robot import PathDynamics, direct_energy  # noqa: E402
from cps_lirl.domains.assembly.timescaling import TimeScaling  # noqa: E402

HOME = np.array([0.0, -1.57, 1.57, -1.57, -1.57, 0.0])
# assembly moves from the home pose: pick at the conveyor, place at the fixture, screw-driving pose
GOALS = {
    "pick": HOME + np.array([1.5, -0.6, 0.8, 0.5, 0.0, 1.0]),
    "place": HOME + np.array([-2.0, 0.5, -0.7, 0.0, 0.5, 0.0]),
    "screw": HOME + np.array([1.2, -0.5, -0.8, 0.7, 0.3, 0.0]),
}


@functools.cache
def arm(velocity_scale: float = 1.0) -> ArmModel:
    return ArmModel("ur5", velocity_scale=velocity_scale)


@functools.cache
def path(name: str = "pick", payload: float = 2.0, velocity_scale: float = 1.0) -> PathDynamics:
    return PathDynamics(arm(velocity_scale), HOME, GOALS[name], payload)


# -- URDF -------------------------------------------------------------------------------------------
def test_velocity_limits_read_from_urdf() -> None:
    urdf = find_urdf("ur5")
    assert urdf.name == "ur5_robot.urdf" and urdf.is_file()
    a = arm()
    assert a.urdf_path == urdf and a.nq == 6 and a.model_name == "ur5"
    np.testing.assert_allclose(a.velocity_limits, [3.15, 3.15, 3.15, 3.2, 3.2, 3.2])
    # the same numbers straight from the file
    limits = {
        j.get("name"): float(j.find("limit").get("velocity"))
        for j in ET.parse(urdf).getroot().iter("joint")
        if j.get("type") in ("revolute", "continuous")
    }
    np.testing.assert_allclose(a.velocity_limits, [limits[n] for n in a.joint_names])
    np.testing.assert_allclose(a.effort_limits, [150, 150, 150, 28, 28, 28])
    np.testing.assert_allclose(ArmModel(velocity_scale=0.5).velocity_limits, 0.5 * a.velocity_limits)
    assert find_urdf("ur10").name == "ur10_robot.urdf" and find_urdf("ur3").is_file()
    with pytest.raises(FileNotFoundError, match="example-robot-data"):
        find_urdf("ur42")


# -- time scaling -----------------------------------------------------------------------------------
def test_basis_matches_scipy_bspline() -> None:
    rng = np.random.default_rng(0)
    sc = TimeScaling(8)
    assert sc.n_shape == 4
    assert np.all(np.diff(sc.full(sc.default_shape())) >= 0)
    taus = np.r_[0.0, rng.random(50), 1.0, sc.breakpoints]
    B0, B1, B2 = sc.basis(taus)
    for _ in range(5):
        sigma = sc.full(np.sort(rng.random(sc.n_shape)))
        spl = BSpline(sc.knots, sigma, 3)
        np.testing.assert_allclose(B0 @ sigma, spl(taus), atol=1e-10)
        np.testing.assert_allclose(B1 @ sigma, spl.derivative(1)(taus), atol=1e-10)
        np.testing.assert_allclose(B2 @ sigma, spl.derivative(2)(taus), atol=1e-10)
        np.testing.assert_allclose(sc.D1 @ sigma, spl.derivative(1).c[: sc.n_ctrl - 1], atol=1e-10)
        np.testing.assert_allclose(sc.D2 @ sigma, spl.derivative(2).c[: sc.n_ctrl - 2], atol=1e-10)
        # at rest at both ends
        assert abs(spl(0.0)) < 1e-12 and abs(spl(1.0) - 1) < 1e-12
        assert abs(spl.derivative()(0.0)) < 1e-12 and abs(spl.derivative()(1.0)) < 1e-12


# -- arm model --------------------------------------------------------------------------------------
def test_payload_changes_gravity_torque() -> None:
    a = arm()
    g0, g2 = a.gravity_torque(HOME, 0.0), a.gravity_torque(HOME, 2.0)
    assert abs(g2[1] - g0[1]) > 5.0 and abs(g2[2] - g0[2]) > 5.0  # ~2 kg * 9.81 * 0.4 m
    assert a.holding_power(HOME, 2.0) > a.holding_power(HOME, 0.0)
    np.testing.assert_allclose(a.rnea(HOME, np.zeros(6), np.zeros(6), 2.0), g2, atol=1e-12)
    assert a.model_for(2.0)[0] is a.model_for(2.0)[0]  # cached per payload
    np.testing.assert_allclose(a.gravity_torque(HOME, 0.0), g0)  # base model untouched
    with pytest.raises(ValueError):
        a.gravity_torque(HOME, -1.0)


# -- path dynamics ----------------------------------------------------------------------------------
@pytest.mark.parametrize("name,payload", [("pick", 0.5), ("place", 3.0), ("screw", 1.5)])
def test_path_energy_matches_direct_rnea(name: str, payload: float) -> None:
    p = path(name, payload)
    rng = np.random.default_rng(len(name))
    xs = [p.time_optimal(), p.anchor()]
    lb, ub = p.bounds()
    xs.append(p.pull_inside(lb + rng.random(p.dim) * (ub - lb)))
    for x in xs:
        e, ref = p.energy(x), direct_energy(p.arm, p, x, n=1501)
        assert abs(e - ref) <= 5e-3 * ref, (name, x, e, ref)
    np.testing.assert_allclose(p.energy_batch(np.array(xs)), [p.energy(x) for x in xs], rtol=1e-12)


def test_polytope_structure_and_reference_points() -> None:
    p = path("pick")
    n = p.scaling.n_ctrl
    A, b = p.polytope()
    assert A.shape == (4 * n - 10, p.dim) and b.shape == (4 * n - 10,)
    # the same row structure for a path that does not move joints 0, 4 and 5, or not at all
    for goal in (HOME + np.array([0.0, 0.6, -0.9, 0.4, 0.0, 0.0]), HOME):
        q = PathDynamics(arm(), HOME, goal, 1.0)
        assert q.polytope()[0].shape == A.shape
    x_t, x_a = p.time_optimal(), p.anchor()
    assert p.T_min == x_t[0] and p.T_max == pytest.approx(4.0 * p.T_min)
    assert p.is_feasible(x_t, tol=0.0) and p.check(x_t)["ok"]
    assert np.all(A @ x_a < b) and p.T_min < x_a[0] < p.T_max
    assert np.all((x_a[1:] > 0) & (x_a[1:] < 1))
    # time-optimal: some limit is reached (to within the conservatism of the hull bound)
    chk = p.check(x_t)
    assert max(chk["vel_ratio"], chk["acc_ratio"]) > 0.95
    # fixed point: re-solving with T_ref = T_min does not move T_min
    from scipy.optimize import linprog

    res = linprog(np.r_[1.0, np.zeros(p.dim - 1)], A_ub=A, b_ub=b, bounds=list(zip(*p.bounds())))
    assert res.status == 0 and res.x[0] == pytest.approx(p.T_min, rel=1e-6)


def test_samples_rest_to_rest() -> None:
    p = path("place", 3.0)
    smp = p.samples(p.anchor(), n=9)
    assert smp["t"][0] == 0.0 and smp["t"][-1] == pytest.approx(p.anchor()[0])
    np.testing.assert_allclose(smp["q"][0], HOME, atol=1e-12)
    np.testing.assert_allclose(smp["q"][-1], GOALS["place"], atol=1e-12)
    np.testing.assert_allclose(smp["qd"][[0, -1]], 0.0, atol=1e-12)
    assert all(smp[k].shape == (9, 6) for k in ("q", "qd", "qdd"))


_unit = st.floats(0.0, 1.0, allow_nan=False)


@settings(max_examples=40, deadline=None)
@given(
    which=st.sampled_from([("pick", 2.0, 1.0), ("screw", 0.5, 0.3), ("place", 3.0, 0.5)]),
    u=st.lists(_unit, min_size=5, max_size=5),
    w=st.tuples(_unit, _unit, _unit),
)
def test_polytope_is_sound(which: tuple[str, float, float], u: list[float], w: tuple) -> None:
    """Every point of polytope + bounds satisfies the limits on the whole continuous trajectory."""
    p = path(*which)
    lb, ub = p.bounds()
    x_rand = p.pull_inside(lb + np.asarray(u) * (ub - lb))  # boundary point when u is infeasible
    lam = np.asarray(w) + 1e-9
    lam /= lam.sum()
    x = lam[0] * p.time_optimal() + lam[1] * p.anchor() + lam[2] * x_rand
    assert p.is_feasible(x, tol=1e-12)
    chk = p.check(x, n=400)
    assert chk["vel_ratio"] <= 1 + 1e-9 and chk["acc_ratio"] <= 1 + 1e-9, chk
    assert chk["s_min"] >= -1e-12 and chk["s_max"] <= 1 + 1e-12


def test_check_detects_violations() -> None:
    # velocity-limited: speed override 0.3 on a long move
    p = path("screw", 0.5, 0.3)
    x = p.time_optimal()
    A, b = p.polytope()
    nm = nv = p.scaling.n_ctrl - 3
    vel_rows = slice(nm, nm + nv)
    assert np.max((A @ x - b)[vel_rows]) > -1e-9  # a velocity row is active at the optimum
    bad = x.copy()
    bad[0] *= 0.9
    assert np.max((A @ bad - b)[vel_rows]) > 0  # the faster point violates a velocity row ...
    assert p.check(bad)["vel_ratio"] > 1.0  # ... and really exceeds a joint speed limit
    assert not p.check(bad)["ok"]
    # acceleration-limited move at full speed: shortening T breaks an acceleration limit
    q = path("pick")
    bad = q.time_optimal()
    bad[0] *= 0.9
    assert q.check(bad)["acc_ratio"] > 1.0 and not q.is_feasible(bad)


def test_energy_is_u_shaped_in_duration() -> None:
    p = path("pick", 2.0)
    Ts, E = p.energy_curve(n=13)
    k = int(np.argmin(E))
    assert 0 < k < len(Ts) - 1, E
    assert E[0] > 1.1 * E[k] and E[-1] > 1.1 * E[k], E
    x = p.energy_optimal()
    assert p.T_min < x[0] < p.T_max and p.is_feasible(x) and p.check(x)["ok"]
    assert p.energy(x) <= E.min() + 1e-6
    # slow side is dominated by holding power: the extra energy per extra second is about it
    slope = (E[-1] - E[-2]) / (Ts[-1] - Ts[-2])
    hold = 0.5 * (p.arm.holding_power(HOME, 2.0) + p.arm.holding_power(GOALS["pick"], 2.0))
    assert 0.3 * hold < slope < 3.0 * hold


def test_regen_and_standby_change_energy() -> None:
    base = path("pick", 2.0)
    x = base.anchor()
    regen = PathDynamics(ArmModel(motor=MotorModel(regen=True)), HOME, GOALS["pick"], 2.0)
    assert regen.energy(x) < base.energy(x)
    hot = PathDynamics(ArmModel(motor=MotorModel(standby_w=11.0)), HOME, GOALS["pick"], 2.0)
    assert hot.energy(x) == pytest.approx(base.energy(x) + 10.0 * x[0], rel=1e-9)
