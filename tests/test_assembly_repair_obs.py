"""The assembly env's ``observation="repair"`` (issue 21): ``default`` plus each workcell's time to the end of its
repair; the dynamics and the default parts are those of ``default``'s env on the same seeded episode."""

from __future__ import annotations

import numpy as np

from cps_lirl.registry import make


def test_repair_time_observed_and_dynamics_unchanged():
    opts = dict(breakdown_p=0.3, time_noise=0.3)
    base, rep = make("assembly/J10R3", **opts), make("assembly/J10R3", observation="repair", **opts)
    assert set(rep.observation_space.spaces) == set(base.observation_space.spaces) | {"cell_repair"}
    rng = np.random.default_rng(0)
    ob, _ = base.reset(seed=7)
    orp, _ = rep.reset(seed=7)
    ts, seen_down, done = rep.spec_logic.t_scale, 0, False
    while not done:
        for k in ob:
            np.testing.assert_array_equal(ob[k], orp[k])
        s = rep.decision_state()
        down = ~s.available
        seen_down += int(down.any())
        want = np.where(down, np.clip((rep._repair_until - s.now) / ts, 0, 10), 0.0)  # noqa: SLF001 (the env's own)
        np.testing.assert_allclose(orp["cell_repair"], want, rtol=1e-6)
        assert np.all(orp["cell_repair"][down] > 0) and np.all(orp["cell_repair"][~down] == 0)
        assert rep.observation_space.contains(orp)
        z = rng.uniform(-1, 1, rep.action_space.shape).astype(np.float32)
        ob, r1, t1, _, i1 = base.step(z)
        orp, r2, t2, _, i2 = rep.step(z)
        assert r1 == r2 and t1 == t2
        done = t1
    assert seen_down > 0  # breakdowns happened at decision points (else the test says nothing)
    assert i1["episode_metrics"] == i2["episode_metrics"]
