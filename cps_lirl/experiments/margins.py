"""The train command's closing comparison: the trained policy against the random feasible policy and the domain's
rule on the same evaluation episodes.

After ``cps-lirl train`` has evaluated its greedy policy (``E`` episodes from seed ``S``, so episode ``i`` runs
on seed ``S + i``), :func:`reference_margins` evaluates each reference policy of the scenario's domain
(:data:`MARGIN_POLICIES`: ``random``, the uniform latent through the projection, and the domain's rule) through the
same :func:`~cps_lirl.experiments.run.evaluate` on the same ``E`` seeds, alpha and env options, which is what
``cps-lirl evaluate SCENARIO --policy NAME --episodes E --seed S`` prints. The margin of each metric is

    margin = mean_trained - mean_reference

over those episodes: on the domain metric (:func:`~cps_lirl.experiments.compare_tables.domain_metric`: assembly
``objective``, evgrid ``revenue``, traffic ``delay``) with its sense (``+`` is better for the first two, ``-``
for delay), and on the domain's physical metrics (:data:`MARGIN_METRICS`: assembly makespan and energy, where a
negative difference is shorter / less). Traffic is not compared by default: each reference episode is a full SUMO
simulation, as long as the trained policy's (``mode="on"`` runs it there too). The result is written to
``RUN/margins.json`` and printed by :func:`margin_lines`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, NamedTuple

from cps_lirl.errors import ConfigError, UserError
from cps_lirl.experiments.compare_tables import domain_metric
from cps_lirl.experiments.run import EvalResult, evaluate
from cps_lirl.io import atomic_write_json
from cps_lirl.registry import SCENARIOS

#: per domain the reference policies of the summary: the random feasible policy and the domain's rule
MARGIN_POLICIES = {"assembly": ("random", "dispatch"), "evgrid": ("random", "edf"),
                   "traffic": ("random", "max-pressure")}
#: domains compared with ``mode="auto"``: where a reference episode costs about what a training episode does
CHEAP_DOMAINS = ("assembly", "evgrid")
#: per domain the metrics whose differences follow the domain metric's: (key, unit)
MARGIN_METRICS = {"assembly": (("makespan", "s"), ("energy", "J")),
                  "evgrid": (("energy_delivered_kwh", "kWh"), ("unsatisfied_cars", "cars")),
                  "traffic": (("trip_time", "s"), ("throughput", "veh/h"))}
MODES = ("auto", "on", "off")


class Margin(NamedTuple):
    """One reference policy on the trained policy's evaluation episodes."""

    policy: str
    """The reference policy's registered name."""
    mean: dict[str, float]
    """Its episode metrics' means over those episodes."""
    seeds: list[int]
    """The episodes' seeds (the trained policy's)."""
    diff: dict[str, float]
    """``trained mean - reference mean`` of the domain metric and each of :data:`MARGIN_METRICS`."""
    episodes: list[dict[str, float]]
    """Its per-episode values of those metrics, in seed order."""
    skipped: str = ""
    """Why it was not run (the policy's one-line error, e.g. a station-wide EV rule on the per-charger env); then
    ``mean``, ``diff`` and ``episodes`` are empty."""


def margin_policies(scenario: str, mode: str = "auto") -> tuple[str, ...]:
    """The reference policies compared on ``scenario``: none with ``mode="off"``, those of
    :data:`MARGIN_POLICIES` with ``"on"``, with ``"auto"`` only in :data:`CHEAP_DOMAINS`."""
    if mode not in MODES:
        raise ConfigError("train", "margins", f"is {mode!r}", MODES)
    domain = SCENARIOS.entry(scenario).domain
    if mode == "off" or (mode == "auto" and domain not in CHEAP_DOMAINS):
        return ()
    return MARGIN_POLICIES.get(domain, ())


def reference_margins(scenario: str, trained: EvalResult, alpha: float | None, env_options: dict[str, Any],
                      mode: str = "auto", out: Path | None = None) -> list[Margin]:
    """Each reference policy of ``scenario`` (:func:`margin_policies`) evaluated on ``trained``'s seeds and episode
    count, with ``alpha`` and ``env_options`` (the run's); written to ``out/margins.json`` when ``out`` is given."""
    policies = margin_policies(scenario, mode)
    if not policies:
        return []
    seed, n = int(trained.settings["seed"]), int(trained.settings["episodes"])
    domain = SCENARIOS.entry(scenario).domain
    keys = (domain_metric(domain)[0],) + tuple(k for k, _ in MARGIN_METRICS.get(domain, ()))
    mine = trained.summary()["mean"]
    out_rows = []
    for name in policies:
        try:
            ref = evaluate(scenario, policy=name, episodes=n, seed=seed, alpha=alpha, env_options=env_options)
        except UserError as e:  # the reference does not run on this env: said, the others still compared
            out_rows.append(Margin(name, {}, [seed + i for i in range(n)], {}, [], str(e)))
            continue
        mean = ref.summary()["mean"]
        diff = {k: mine[k] - mean[k] for k in keys if k in mine and k in mean}
        eps = [{k: float(e[k]) for k in keys if k in e} for e in ref.episodes]
        out_rows.append(Margin(name, mean, [seed + i for i in range(n)], diff, eps))
    if out is not None:
        atomic_write_json(Path(out) / "margins.json", {
            "scenario": scenario, "seeds": out_rows[0].seeds, "trained": {k: mine[k] for k in keys if k in mine},
            "trained_episodes": [{k: float(e[k]) for k in keys if k in e} for e in trained.episodes],
            "references": {m.policy: {"mean": m.mean, "diff": m.diff, "episodes": m.episodes}
                           | ({"skipped": m.skipped} if m.skipped else {}) for m in out_rows}})
    return out_rows


def _seeds(seeds: list[int]) -> str:
    return f"seed {seeds[0]}" if len(seeds) == 1 else f"seeds {seeds[0]}-{seeds[-1]}"


def margin_lines(scenario: str, margins: list[Margin]) -> list[str]:
    """The summary's lines: each reference's domain metric and physical metrics on the same episodes, then the
    trained policy's margins (``+1.76 over random, +2.70 over dispatch``; trained minus reference)."""
    if not margins:
        return []
    domain = SCENARIOS.entry(scenario).domain
    metric, sense = domain_metric(domain)
    units = dict(MARGIN_METRICS.get(domain, ()))
    lines = []
    for m in margins:
        if m.skipped:
            lines.append(f"{m.policy}: not compared ({m.skipped})")
            continue
        parts = [f"{k} {m.mean[k]:.4g}" for k in (metric, *units) if k in m.mean]
        lines.append(f"{m.policy} on the same {len(m.seeds)} episodes ({_seeds(m.seeds)}): {', '.join(parts)}")
    better = "higher" if sense > 0 else "lower"
    ran = [m for m in margins if not m.skipped]
    if not ran:
        return lines
    head = ", ".join(f"{m.diff[metric]:+.2f} over {m.policy}" for m in ran if metric in m.diff)
    lines.append(f"trained policy, {metric} ({better} is better): {head}")
    for k, unit in units.items():
        if all(k in m.diff for m in ran):
            lines.append(f"  {k}: " + ", ".join(f"{m.diff[k]:+.4g} {unit} against {m.policy}" for m in ran))
    return lines
