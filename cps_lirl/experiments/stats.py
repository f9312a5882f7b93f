"""Statistics of a comparison: Student-t intervals over seeds, normalised scores, IQM with stratified bootstrap.

The aggregate follows rliable's definitions (Agarwal et al. 2021, ``rliable/metrics.py`` and ``library.py``):

* the interquartile mean (IQM) is the 25 %-trimmed mean of every run's score on every task pooled
  (``scipy.stats.trim_mean(scores, 0.25, axis=None)``);
* its confidence interval comes from a *stratified* bootstrap: each replicate resamples the runs (seeds)
  of every task with replacement, separately per task, and recomputes the IQM; the interval is the
  percentile interval of the replicates;
* the probability of improvement ``P(X > Y)`` is, per task, the Mann-Whitney statistic of X's runs
  against Y's (ties count one half), averaged over the tasks both methods ran; its interval resamples
  X's and Y's runs independently per task.

rliable itself is not used: rliable 1.2.0 needs ``arch<8``, and arch 7.2 does not import beside pandas 3
(``deprecate_kwarg() missing 1 required positional argument``), so the functions below are ours,
written from those definitions. Same inputs and seed, same numbers.
"""

from __future__ import annotations

from typing import NamedTuple, Sequence

import numpy as np
from scipy import stats


class MeanCI(NamedTuple):
    """A mean with its two-sided 95 % Student-t interval over ``n`` samples (NaN half-width for n < 2)."""

    mean: float
    half_width: float
    n: int

    @property
    def low(self) -> float:
        return self.mean - self.half_width

    @property
    def high(self) -> float:
        return self.mean + self.half_width


def t_ci(values: Sequence[float], confidence: float = 0.95) -> MeanCI:
    """Mean and Student-t half-width ``t_{(1+c)/2, n-1} * s / sqrt(n)`` (``s``: sample std, ddof 1)."""
    x = np.asarray([float(v) for v in values], dtype=float)
    n = int(x.size)
    if n == 0:
        return MeanCI(float("nan"), float("nan"), 0)
    mean = float(x.mean())
    if n < 2:
        return MeanCI(mean, float("nan"), n)
    half = float(stats.t.ppf(0.5 + confidence / 2, n - 1) * x.std(ddof=1) / np.sqrt(n))
    return MeanCI(mean, half, n)


def normalise(value: float, zero: float, one: float) -> float:
    """``(value - zero) / (one - zero)``; NaN where the two references coincide (nothing to scale by)."""
    if not np.isfinite(one - zero) or one == zero:
        return float("nan")
    return (value - zero) / (one - zero)


def iqm(scores: np.ndarray) -> float:
    """Interquartile mean of every entry (runs x tasks pooled), as rliable's ``aggregate_iqm``."""
    return float(stats.trim_mean(np.asarray(scores, dtype=float), proportiontocut=0.25, axis=None))


class Interval(NamedTuple):
    point: float
    low: float
    high: float


def _resample(rng: np.random.Generator, scores: np.ndarray, reps: int) -> np.ndarray:
    """``reps`` stratified resamples of ``scores`` (runs x tasks): the runs of each task drawn with replacement."""
    n, m = scores.shape
    idx = rng.integers(0, n, size=(reps, n, m))
    return np.take_along_axis(np.broadcast_to(scores, (reps, n, m)), idx, axis=1)


def stratified_bootstrap_iqm(scores: np.ndarray, reps: int = 2000, confidence: float = 0.95,
                             seed: int = 0) -> Interval:
    """IQM of ``scores`` (runs x tasks) with the percentile interval of a stratified bootstrap (our own
    implementation of rliable's ``get_interval_estimates(..., aggregate_iqm)``; see the module docstring)."""
    scores = np.asarray(scores, dtype=float)
    if scores.ndim != 2 or scores.size == 0:
        raise ValueError(f"scores must be a non-empty runs x tasks matrix, got shape {scores.shape}")
    rng = np.random.default_rng(seed)
    boot = stats.trim_mean(_resample(rng, scores, reps).reshape(reps, -1), 0.25, axis=1)
    a = (1 - confidence) / 2 * 100
    lo, hi = np.percentile(boot, [a, 100 - a])
    return Interval(iqm(scores), float(lo), float(hi))


def probability_of_improvement(x: np.ndarray, y: np.ndarray) -> float:
    """``P(X > Y)`` averaged over tasks: per task the share of (x run, y run) pairs with x > y, ties one half.
    ``x``, ``y``: runs x tasks over the same tasks (the run counts may differ)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if x.shape[1] != y.shape[1]:
        raise ValueError(f"x and y cover {x.shape[1]} and {y.shape[1]} tasks")
    gt = (x[:, None, :] > y[None, :, :]).mean(axis=(0, 1))
    eq = (x[:, None, :] == y[None, :, :]).mean(axis=(0, 1))
    return float(np.mean(gt + 0.5 * eq))


def stratified_bootstrap_poi(x: np.ndarray, y: np.ndarray, reps: int = 2000, confidence: float = 0.95,
                             seed: int = 0) -> Interval:
    """:func:`probability_of_improvement` with a percentile interval (X's and Y's runs resampled per task)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    rng = np.random.default_rng(seed)
    bx, by = _resample(rng, x, reps), _resample(rng, y, reps)
    gt = (bx[:, :, None, :] > by[:, None, :, :]).mean(axis=(1, 2))
    eq = (bx[:, :, None, :] == by[:, None, :, :]).mean(axis=(1, 2))
    boot = (gt + 0.5 * eq).mean(axis=1)
    a = (1 - confidence) / 2 * 100
    lo, hi = np.percentile(boot, [a, 100 - a])
    return Interval(probability_of_improvement(x, y), float(lo), float(hi))


class Profile(NamedTuple):
    """A performance profile: per threshold ``taus[k]`` the fraction of runs above it, with its band."""

    taus: np.ndarray
    fraction: np.ndarray
    low: np.ndarray
    high: np.ndarray


def score_distribution(scores: np.ndarray, taus: Sequence[float]) -> np.ndarray:
    """Per ``tau`` the fraction of all entries of ``scores`` (runs x tasks pooled) strictly above it
    (rliable's ``run_score_deviation`` at each ``tau``)."""
    x = np.asarray(scores, dtype=float).reshape(-1)
    t = np.asarray(taus, dtype=float).reshape(-1)
    return (x[None, :] > t[:, None]).mean(axis=1)


def performance_profile(scores: np.ndarray, taus: Sequence[float], reps: int = 2000, confidence: float = 0.95,
                        seed: int = 0) -> Profile:
    """:func:`score_distribution` of ``scores`` (runs x tasks) with per-``tau`` percentile intervals of a
    stratified bootstrap (our own implementation of rliable's ``create_performance_profile(score_dict, tau_list)``
    with its defaults; see the module docstring)."""
    scores = np.asarray(scores, dtype=float)
    if scores.ndim != 2 or scores.size == 0:
        raise ValueError(f"scores must be a non-empty runs x tasks matrix, got shape {scores.shape}")
    t = np.asarray(taus, dtype=float).reshape(-1)
    rng = np.random.default_rng(seed)
    boot = _resample(rng, scores, reps).reshape(reps, -1)
    fractions = np.stack([(boot > tau).mean(axis=1) for tau in t], axis=1)  # reps x taus
    a = (1 - confidence) / 2 * 100
    lo, hi = np.percentile(fractions, [a, 100 - a], axis=0)
    return Profile(t, score_distribution(scores, t), lo, hi)


__all__ = ["Interval", "MeanCI", "Profile", "iqm", "normalise", "performance_profile", "probability_of_improvement",
           "score_distribution", "stratified_bootstrap_iqm", "stratified_bootstrap_poi", "t_ci"]
