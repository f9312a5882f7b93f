"""The assembly step's compiled kernels (:mod:`cps_lirl.domains.assembly.kernels`) against their numpy
definitions, bit for bit: the candidates (and the feasible mask over them) and the observation, at the decision
points of seeded random episodes (with breakdowns and idling too)."""

from __future__ import annotations

import numpy as np
import pytest

from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.domains.assembly.kernels import observation_reference


def _states(env: AssemblyEnv, seed: int, steps: int):
    """The env at its first ``steps`` decision points of a seeded random episode (restarted at its end)."""
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    for i in range(steps):
        yield env
        _, _, term, trunc, _ = env.step(rng.uniform(-1, 1, env.action_space.shape))
        if term or trunc:
            env.reset(seed=seed + i + 1)


@pytest.mark.parametrize("scenario,options", [("assembly/J10R3", {}), ("assembly/elevator-pilot", {}),
                                              ("assembly/J10R3", {"breakdown_p": 0.2, "allow_idle": True})])
def test_candidates_and_observation_equal_their_numpy_definitions(scenario, options):
    env = AssemblyEnv(scenario, **options)
    spec = env.spec_logic
    for e in _states(env, 5, 150):
        s = e.state
        got, ref = spec.candidates(s), spec.candidates_reference(s)
        assert got.tasks.dtype == ref.tasks.dtype and np.array_equal(got.tasks, ref.tasks)
        assert np.array_equal(got.resources, ref.resources)
        assert got.features.shape == ref.features.shape and got.features.tobytes() == ref.features.tobytes()
        assert dict(got.slots) == dict(ref.slots) and got.allow_unassigned == ref.allow_unassigned
        assert np.array_equal(spec.feasible_mask(s, got), spec.feasible_mask(s, ref))
        obs, want = e._obs(), observation_reference(s, e.K, spec.t_scale)
        assert list(obs) == list(want)
        for k in want:
            assert obs[k].dtype == want[k].dtype and obs[k].shape == want[k].shape, k
            assert obs[k].tobytes() == want[k].tobytes(), k
        assert e.observation_space.contains(obs)
