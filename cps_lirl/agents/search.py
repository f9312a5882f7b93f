"""Cross-entropy search for the best *constant* latent: a start for a learner, and a diagnostic.

A constant latent ``z`` is a state-blind policy: the env projects the same ``z`` at every decision
point, so every executed action is still feasible and state-dependent through the projection (the
features, the decoded blocks), but the policy reads nothing. The cross-entropy method (CEM) samples a
population of latents around a Gaussian, scores each by the return of whole episodes, and refits the
Gaussian to the best (the elite). Its best latent is

* a lower bound on what the parametrisation (features, decoding, projection) can express
  (``scripts/latent_ceiling.py``), and
* a start for a learner (``RunConfig.init_search``): the policy starts at the latent found and learns
  state-dependent corrections from there; the search's episodes are ordinary experience (every
  transition is a projected, feasible step) and fill an off-policy learner's replay buffer.

The search is seeded on its own (``numpy.random.default_rng([seed, SEARCH_STREAM])``): it never draws
from the agent's or torch's random state. All candidates of one iteration play the same episode seeds
(common random numbers, so that a stochastic plant ranks them fairly).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

from cps_lirl.errors import ConfigError

#: stream id mixed into the search's seed (keeps its draws apart from every other consumer of the seed)
SEARCH_STREAM = 0x5EA
#: floor of the per-entry std after each refit (keeps the search from collapsing onto one point)
STD_FLOOR = 0.03


@dataclass
class SearchResult:
    """What :func:`cem_search` found.

    Attributes:
        latent: the best latent scored (in the latent box).
        score: its mean score.
        metrics: its episodes' mean metrics (numbers only; ``violations`` summed).
        history: the best score of each iteration.
        episodes: episodes played.
        violations: violations summed over every episode played (0 under a projection).
    """

    latent: np.ndarray
    score: float
    metrics: dict[str, float]
    history: list[float] = field(default_factory=list)
    episodes: int = 0
    violations: float = 0.0

    def summary(self) -> dict[str, Any]:
        return {"score": self.score, "latent": [float(x) for x in self.latent], "history": self.history,
                "episodes": self.episodes, "violations": self.violations, "metrics": self.metrics}


def check_search(episodes: int, pop: int, elite: int, init_std: float, where: str = "search") -> None:
    """A clear error for a bad search setting (names the field and the allowed values)."""
    if not isinstance(pop, int) or pop < 2:
        raise ConfigError(where, "pop", f"is {pop!r}", "an integer >= 2")
    if not isinstance(elite, int) or not 1 <= elite < pop:
        raise ConfigError(where, "elite", f"is {elite!r} with pop {pop}", f"an integer in [1, {pop - 1}]")
    if not isinstance(episodes, int) or episodes < pop:
        raise ConfigError(where, "episodes", f"is {episodes!r} with pop {pop}",
                          f"an integer >= pop ({pop}); it is rounded down to whole iterations of pop episodes")
    if not (isinstance(init_std, (int, float)) and init_std > 0):
        raise ConfigError(where, "init_std", f"is {init_std!r}", "a positive number")


def cem_search(score: Callable[[np.ndarray, int], dict[str, float]], dim: int, iterations: int, pop: int = 16,
               elite: int = 4, init_std: float = 0.5, seed: int = 0, mean: np.ndarray | None = None,
               key: str = "charts/episodic_return", seeds_of: Callable[[int], Sequence[int]] | None = None,
               rng: np.random.Generator | None = None) -> SearchResult:
    """CEM over constant latents in ``[-1, 1]^dim``.

    Args:
        score: ``score(z, episode_seed) -> metrics`` of one episode played with ``z`` (``key`` is maximised).
        dim: latent size.
        iterations: refits; ``iterations * pop * len(seeds_of(i))`` episodes in all.
        pop, elite: population and elite size per iteration.
        init_std: the initial per-entry std around ``mean`` (default: 0, the domain's default latent).
        seed: the search's seed (see the module docstring).
        key: the metric maximised (higher is better).
        seeds_of: episode seeds of iteration ``i`` (default ``[i]``); every candidate of the iteration plays them.
        rng: draw from this generator instead of the one ``seed`` makes.
    """
    check_search(iterations * pop, pop, elite, init_std)
    rng = np.random.default_rng([int(seed), SEARCH_STREAM]) if rng is None else rng
    mu = np.zeros(dim) if mean is None else np.clip(np.asarray(mean, dtype=np.float64), -1.0, 1.0)
    sd = np.full(dim, float(init_std))
    seeds_of = seeds_of or (lambda i: [i])
    best = SearchResult(mu.copy(), -np.inf, {})
    for it in range(iterations):
        Z = np.clip(mu + sd * rng.standard_normal((pop, dim)), -1.0, 1.0)
        seeds = list(seeds_of(it))
        scored = []
        for z in Z:
            ms = [score(z, s) for s in seeds]
            m = {k: float(np.mean([x[k] for x in ms])) for k in ms[0] if isinstance(ms[0][k], (int, float))}
            viol = float(sum(x.get("violations", 0.0) for x in ms))
            m["violations"] = viol
            best.violations += viol
            best.episodes += len(seeds)
            scored.append(m)
        objs = np.array([m[key] for m in scored])
        k = int(np.argmax(objs))
        if objs[k] > best.score:
            best.latent, best.score, best.metrics = Z[k].copy(), float(objs[k]), scored[k]
        top = Z[np.argsort(objs)[-elite:]]
        mu, sd = top.mean(0), top.std(0) + STD_FLOOR
        best.history.append(float(objs.max()))
    return best


__all__ = ["SEARCH_STREAM", "SearchResult", "cem_search", "check_search"]
