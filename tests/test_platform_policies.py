"""The named policies on a natively parameterised scenario (platform/platform: no latent, no projection)."""

import numpy as np
import pytest

from cps_lirl.errors import UserError
from cps_lirl.experiments.run import evaluate


def test_random_policy_runs_on_platform_and_draws_allowed_slots():
    res = evaluate("platform/platform", policy="random", episodes=5, seed=3)
    assert len(res.episodes) == 5
    returns = [float(r["charts/episodic_return"]) for r in res.episodes]
    assert all(0.0 <= r <= 1.0 + 1e-9 for r in returns)  # Platform's return is the fraction of the course run
    again = evaluate("platform/platform", policy="random", episodes=5, seed=3)
    assert returns == [float(r["charts/episodic_return"]) for r in again.episodes]


def test_zero_latent_is_refused_on_platform():
    with pytest.raises(UserError, match="no latent"):
        evaluate("platform/platform", policy="zero-latent", episodes=1)
