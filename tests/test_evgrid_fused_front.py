"""The EV spec's fused front (``EVSpec.choice_and_blocks``, one compiled call: the projector's discrete front and the
power block) equals the two calls it replaces bit for bit, and the projection through it equals the projection
without it: pairs, executed latent, set-points, statuses (issue 22)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.projection import discrete
from cps_lirl.projection.discrete import slot_table
from cps_lirl.projection.projector import _NO_SCORES, Preference, Projector, latent_choice

BATTERY = {"bus": "lv", "power_kw": 50, "energy_kwh": 100, "soc_initial": 0.5, "soc_min": 0.1, "soc_max": 0.9,
           "efficiency": 0.95, "power_factor": 1.0}


def _same_result(a, b) -> None:
    assert a.status == b.status and a.n_feasible == b.n_feasible and a.n_candidates == b.n_candidates
    np.testing.assert_array_equal(a.chosen, b.chosen)
    np.testing.assert_array_equal(a.action.pairs, b.action.pairs)
    np.testing.assert_array_equal(a.executed_latent, b.executed_latent)
    assert len(a.qp) == len(b.qp)
    for qa, qb in zip(a.qp, b.qp):
        assert (qa.status, qa.solver_status, qa.residual, qa.pull) == (qb.status, qb.solver_status, qb.residual,
                                                                       qb.pull)
        np.testing.assert_array_equal(qa.x, qb.x)
    for ba, bb in zip(a.action.blocks, b.action.blocks):
        for f in ("lb", "ub", "A", "b", "anchor"):
            np.testing.assert_array_equal(getattr(ba, f), getattr(bb, f))


@pytest.mark.parametrize("scenario,opts,seed", [("evgrid/large", [], 5), ("evgrid/default", [], 6),
                                                ("evgrid/default", [f"battery={json.dumps(BATTERY)}"], 7)])
def test_fused_front_equals_the_two_calls(scenario, opts, seed):
    env = EVGridEnv(scenario, station_opt=opts) if scenario == "evgrid/large" else EVGridEnv(
        scenario, horizon=96, station_opt=opts)  # large: the whole day (its queues need the full assignment)
    spec = env.spec_logic
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    two_calls = Projector(spec)
    two_calls._fused = None  # latent_choice, then decoded_blocks
    seen = set()
    done = False
    k = 0
    while not done:
        z = rng.uniform(-1, 1, env.action_space.shape).astype(np.float32)
        if k % 7 == 3:  # hostile entries are sanitised the same way
            z[rng.integers(0, len(z), 2)] = rng.choice([np.nan, np.inf, -np.inf, 1e9])
        k += 1
        s = env.state
        cands, feas = env._cands
        keys, vals = slot_table(cands)
        # the kernel against the two calls, bit for bit
        zz, nf, chosen, pairs, ok, decoded = spec.choice_and_blocks(
            s, z, spec.latent_prior, cands, feas, _NO_SCORES, keys, vals, discrete.SHORTCUT, 12)
        want = latent_choice(z, spec.latent_prior, spec.n_features, feas, cands.tasks, cands.resources,
                             cands.features, _NO_SCORES, keys, vals, bool(cands.allow_unassigned), discrete.SHORTCUT)
        np.testing.assert_array_equal(zz, want[0])
        assert nf == want[1] and ok == want[4]
        np.testing.assert_array_equal(chosen, want[2])
        np.testing.assert_array_equal(pairs, want[3])
        seen.add(("done" if ok else "full assignment", bool(len(pairs))))
        if ok:
            ref = spec.decoded_blocks(s, pairs, zz[spec.n_features:], 12)
            assert len(decoded) == len(ref)
            for d, r in zip(decoded, ref):
                np.testing.assert_array_equal(d.v, r.v)
                np.testing.assert_array_equal(d.block.b, r.block.b)
                np.testing.assert_array_equal(d.block.A, r.block.A)
                np.testing.assert_array_equal(d.block.anchor, r.block.anchor)
                np.testing.assert_array_equal(d.block.label["phi"], r.block.label["phi"])
                np.testing.assert_array_equal(d.block.label["chargers"], r.block.label["chargers"])
                assert (d.first.viol, d.first.certified, d.first.path, d.first.pull) == (
                    r.first.viol, r.first.certified, r.first.path, r.first.pull)
                np.testing.assert_array_equal(d.first.x, r.first.x)
                np.testing.assert_array_equal(d.block.decode(zz[spec.n_features:]), r.v)
        else:
            assert decoded is None
        # the whole projection with and without the fused front; a controller's scores go through it too
        _same_result(env.projector.project(s, z, cands, feas), two_calls.project(s, z, cands, feas))
        if len(cands) and k % 5 == 0:
            pref = Preference(scores=rng.normal(size=len(cands)))
            _same_result(env.projector.project(s, None, cands, feas, preference=pref),
                         two_calls.project(s, None, cands, feas, preference=pref))
        _, _, done, trunc, info = env.step(z)
        assert info["cost"] == 0
        done = done or trunc
    assert ("done", True) in seen and ("done", False) in seen  # plug-ins and steps without one
    if scenario == "evgrid/large":  # and steps whose pairs the full assignment chose (the block built after it)
        assert any(kind == "full assignment" for kind, _ in seen)
