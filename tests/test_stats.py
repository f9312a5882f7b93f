"""The performance profile (rliable's score distribution with a stratified-bootstrap band) on hand-worked cases."""

from __future__ import annotations

import numpy as np
import pytest

from cps_lirl.experiments.stats import performance_profile, score_distribution


def test_score_distribution_by_hand():
    # 2 runs x 2 tasks: the four scores 0, 0.5, 1, 2
    scores = np.array([[0.0, 1.0], [0.5, 2.0]])
    taus = [-1.0, 0.0, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0]
    # strictly above tau: all 4 | 0.5,1,2 | 0.5,1,2 | 1,2 | 2 | 2 | none | none
    expected = [1.0, 0.75, 0.75, 0.5, 0.25, 0.25, 0.0, 0.0]
    np.testing.assert_array_equal(score_distribution(scores, taus), expected)
    prof = performance_profile(scores, taus, reps=300, seed=1)
    np.testing.assert_array_equal(prof.taus, taus)
    np.testing.assert_array_equal(prof.fraction, expected)
    assert np.all(prof.low <= prof.fraction + 1e-12) and np.all(prof.fraction <= prof.high + 1e-12)
    # below every score and above every score no resample can differ: the band is the point
    assert (prof.low[0], prof.high[0]) == (1.0, 1.0) and (prof.low[-1], prof.high[-1]) == (0.0, 0.0)


def test_profile_band_resamples_within_each_task():
    # task 0: both runs 0, task 1: both runs 1. A stratified resample keeps 2 entries of each task, so at
    # tau = 0.5 every replicate has exactly half its entries above: a zero-width band (an unstratified
    # resample of the 4 pooled entries would spread from 0 to 1)
    scores = np.array([[0.0, 1.0], [0.0, 1.0]])
    prof = performance_profile(scores, [0.5], reps=500, seed=0)
    assert (prof.fraction[0], prof.low[0], prof.high[0]) == (0.5, 0.5, 0.5)


def test_profile_band_of_one_task_by_hand():
    # one task, runs 0 and 1, tau 0.5: a resample of the 2 runs holds 0, 1 or 2 ones with probability 1/4, 1/2,
    # 1/4, so the fraction above is 0, 0.5 or 1; the 2.5 % and 97.5 % points of that are 0 and 1
    prof = performance_profile(np.array([[0.0], [1.0]]), [0.5], reps=4000, seed=7)
    assert prof.fraction[0] == 0.5
    assert (prof.low[0], prof.high[0]) == (0.0, 1.0)


def test_profile_is_non_increasing_and_seeded():
    rng = np.random.default_rng(0)
    scores = rng.normal(size=(5, 3))
    taus = np.linspace(-3, 3, 61)
    a = performance_profile(scores, taus, reps=200, seed=4)
    b = performance_profile(scores, taus, reps=200, seed=4)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    assert np.all(np.diff(a.fraction) <= 0) and np.all(np.diff(a.low) <= 1e-12) and np.all(np.diff(a.high) <= 1e-12)
    with pytest.raises(ValueError, match="runs x tasks"):
        performance_profile(np.array([1.0, 2.0]), taus)
