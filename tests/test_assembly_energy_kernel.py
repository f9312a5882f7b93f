"""The compiled energy of an executed segment (:func:`~cps_lirl.domains.assembly.robot.path_energy`) against its
numpy definition :meth:`~cps_lirl.domains.assembly.robot.PathDynamics.energy`, to the stated tolerance (its sums run
in another order), and a seeded episode with the compiled energy against the same episode with the numpy energy
(the same decisions, observations and counts; rewards, energies and metrics to that tolerance)."""

from __future__ import annotations

import numpy as np
import pytest

from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.domains.assembly.motion import OperationMotion
from cps_lirl.domains.assembly.robot import path_energy

#: the compiled energy's stated tolerance against PathDynamics.energy
ENERGY_RTOL = 1e-12


def test_compiled_segment_energy_equals_numpy_energy_to_rounding():
    env = AssemblyEnv("assembly/J10R3")
    rng = np.random.default_rng(0)
    spec = env.spec_logic
    checked = 0
    for key in [(0, 0, 0), (1, 2, 3), (2, 5, 4), (0, 3, 1)]:
        for seg in spec.path(*key).segments:
            lb, ub = seg.bounds()
            xs = [lb + rng.uniform(0, 1, lb.shape) * (ub - lb) for _ in range(100)]
            xs += [lb.copy(), ub.copy(), seg.time_optimal(), seg.energy_optimal(), seg.anchor()]
            for x in xs:
                want = seg.energy(x)
                assert abs(seg.energy_compiled(x) - want) <= ENERGY_RTOL * abs(want)
                checked += 1
            # the regenerative motor (mechanical power not clipped at 0), through the kernel's own flag
            Q, x = seg._quad, xs[0]
            regen = path_energy(x, Q.P_flat, Q.p_flat, seg._table, seg.n_grid, seg.dq, Q.weights, seg._k,
                                seg._standby, True)
            seg._regen = True
            try:
                want = seg.energy(x)
            finally:
                seg._regen = False
            assert abs(regen - want) <= ENERGY_RTOL * abs(want)
    assert checked == 8 * 105


def test_episode_with_compiled_energy_is_the_numpy_episode_to_rounding(monkeypatch):
    """The same seeded episode with the executed energy compiled and in numpy: every observation, decision and
    violation count equal; rewards, energies and the episode's metrics within the stated tolerance."""
    def run():
        env = AssemblyEnv("assembly/J10R3")
        rng = np.random.default_rng(3)
        obs, _ = env.reset(seed=3)
        out = [(obs, None, None)]
        while True:
            obs, r, term, trunc, info = env.step(rng.uniform(-1, 1, env.action_space.shape))
            out.append((obs, r, info))
            if term or trunc:
                return out, [(rec.job, rec.op, rec.robot, rec.x.tobytes()) for rec in env.records]

    fast, fast_recs = run()
    monkeypatch.setattr(OperationMotion, "executed_energy", OperationMotion.energy)
    slow, slow_recs = run()
    assert len(fast) == len(slow) > 10 and fast_recs == slow_recs
    for (o1, r1, i1), (o2, r2, i2) in zip(fast, slow):
        assert all(o1[k].tobytes() == o2[k].tobytes() for k in o2)
        if r1 is None:
            continue
        assert r1 == pytest.approx(r2, rel=ENERGY_RTOL, abs=ENERGY_RTOL)
        assert i1["violations"] == i2["violations"] and i1["cost"] == i2["cost"] == 0
        assert i1["energy"] == pytest.approx(i2["energy"], rel=ENERGY_RTOL)
    m1, m2 = fast[-1][2]["episode_metrics"], slow[-1][2]["episode_metrics"]
    assert m1.keys() == m2.keys()
    for k in m2:
        assert m1[k] == pytest.approx(m2[k], rel=ENERGY_RTOL, abs=ENERGY_RTOL), k
