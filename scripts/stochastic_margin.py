"""Learned policy against the best constant latent at the same env-step budget, on held-out episodes (issue 21).

Usage::

    python scripts/stochastic_margin.py assembly/J10R3 --env-opt time_noise=0.3 --out runs/margin-noise0.3
    python scripts/stochastic_margin.py assembly/J10R3 --env-opt breakdown_p=0.03 --out runs/margin-bd0.03
    python scripts/stochastic_margin.py assembly/J10R3 --smoke --out /tmp/margin-smoke     # seconds, for the test

Per seed ``s`` (``--seeds``, default 0-4), on one setting (scenario, ``--alpha``, ``--env-opt``):

* **learned**: ``lirl-ddpg`` trained for ``--episodes`` episodes with the options ``cps-lirl train`` starts it from
  (``registry.train_defaults``: assembly's ``warmup=episode, noise_type=episode, ...``), through
  :func:`cps_lirl.experiments.run.train` (``RUN/`` under ``OUT/runs/s{s}/``; its final greedy policy, no
  selection, as the train command). Its budget ``B_s`` is the env steps its training episodes played (the
  ``steps`` column of ``episodes.csv``). ``--init-search N`` (``RunConfig.init_search``): the learner first
  searches ``N`` episodes for a constant latent, starts there and trains ``--episodes`` more; ``B_s`` then counts
  the search's steps too (the replay buffer's transitions: the search's prefill plus training's).
  ``--select-every N --select-episodes K`` (``RunConfig.select_every``): every ``N`` episodes the greedy policy plays
  ``K`` selection episodes and the best checkpoint is evaluated; ``B_s`` counts those steps too
  (``best.json``'s ``selection_env_steps_total``).
* **constant**: the cross-entropy search of one constant latent (:func:`cps_lirl.agents.search.cem_search`, as
  ``scripts/latent_ceiling.py`` runs it; population ``--pop``, elite ``--elite``, initial std ``--init-std``), seeded
  by ``s``, each iteration's candidates on the same ``--cem-episodes`` fresh episode seeds
  (``run.episode_seed(s, run.SEARCH_EPISODE + ...)``, the seeds ``--init-search`` uses: apart from training and
  evaluation), stopped at the first episode that brings its env steps to ``B_s`` or past it: it gets at least the
  learner's budget, and less than one episode more. Its latent is the best candidate scored (the search's own
  definition of its result: the first maximum of the candidates' mean objectives); the mean of the last complete
  iteration's elite (where the search's Gaussian sits) is evaluated beside it.
* both evaluated greedily on the same held-out episodes, seeds ``--eval-seed .. --eval-seed + E - 1`` (``E`` =
  ``--eval-episodes``), beside ``random``, ``dispatch`` and ``zero-latent`` (``cps-lirl evaluate SCENARIO --policy
  NAME --seed S --episodes E`` with the setting's options; the same for every seed).

The measure is the env's standardised ``objective`` (higher is better: ``-(alpha (C - m_C)/s_C + (1 - alpha)
(E - m_E)/s_E)``). Per seed the margin is ``d_s = mean_e objective_learned(e) - mean_e objective_constant(e)`` over
the ``E`` held-out episodes; over the ``n`` seeds the mean ``d`` and the two-sided 95% Student-t interval ``d +-
t_{0.975, n-1} sd(d_s) / sqrt(n)`` (:func:`cps_lirl.experiments.stats.t_ci`). The target is **met** when the
interval's lower end is above 0 (so ``d > 0`` and 0 is outside the interval).

A second diagnostic per seed: the learned policy replayed greedily on the held-out episodes (its latents recorded;
the per-entry std over the states visited, averaged over the entries) and the mean of those latents played as a
constant on the same episodes. Where the policy scores as its own mean does, it does not use the state.

``--oracle-episodes K`` adds a diagnostic: on each of the first ``K`` held-out episode seeds a search of
``--oracle-budget`` episodes on that seed alone (a constant latent chosen with hindsight of the episode's draws),
against seed 0's best constant on the same episode. Its gain bounds what choosing the constant per episode can add
(including what it gains by fitting that episode's noise).

Writes (atomically, :mod:`cps_lirl.io`) ``OUT/setting.json`` (what defines the cells; a rerun with other settings
is refused in one line), one cell file per piece under ``OUT/cells/`` (a rerun skips what is there, a stopped
training resumes from its checkpoint), then ``OUT/margin.json`` and ``OUT/margin.md`` (the table).
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import logging
import sys
from pathlib import Path
from typing import Any, Callable

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:  # run as a file from a clone: the package beside it
    sys.path.insert(0, str(ROOT))

from cps_lirl.agents.search import cem_search  # noqa: E402
from cps_lirl.cliargs import _kv, seed_list  # noqa: E402
from cps_lirl.errors import UserError  # noqa: E402
from cps_lirl.experiments.run import (SEARCH_EPISODE, RunConfig, build_agent, build_env,  # noqa: E402
                                      episode_seed, evaluate, find_resumable, train)
from cps_lirl.experiments.rollout import run_episode  # noqa: E402
from cps_lirl.experiments.rundir import iter_rows  # noqa: E402
from cps_lirl.experiments.views import agent_act  # noqa: E402
from cps_lirl.experiments.stats import t_ci  # noqa: E402
from cps_lirl.io import atomic_write_json, atomic_write_text  # noqa: E402
from cps_lirl.registry import SCENARIOS, train_defaults  # noqa: E402

log = logging.getLogger("stochastic_margin")

AGENT = "lirl-ddpg"
METRIC = "objective"
#: the reference policies evaluated on the held-out episodes
REFERENCES = ("random", "dispatch", "zero-latent")
#: episode index offset of the oracle's per-episode searches in :func:`episode_seed` (apart from the main search)
ORACLE_EPISODE = 950_000
#: the smoke setting (seconds): every piece runs, none at a size that means anything
SMOKE = {"seeds": [0, 1], "episodes": 2, "eval_episodes": 2, "pop": 2, "elite": 1, "oracle_episodes": 2,
         "oracle_budget": 4}


def _latent_ceiling() -> Any:
    """``scripts/latent_ceiling.py`` as a module (its episode loop of a constant latent is reused, not copied)."""
    spec = importlib.util.spec_from_file_location("latent_ceiling", ROOT / "scripts" / "latent_ceiling.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


LC = _latent_ceiling()


class _Spent(Exception):
    """The search's env-step budget is spent (raised from its score function to stop it)."""


def budgeted_search(env: Any, dim: int, budget: int, pop: int, elite: int, init_std: float, seed: int,
                    per_candidate: int = 1, seed_of: Callable[[int], int] | None = None) -> dict[str, Any]:
    """:func:`cem_search` of one constant latent, stopped once its episodes have played ``budget`` env steps.

    Each iteration ``i``'s candidates play episode seeds ``seed_of(i * per_candidate + k)``, ``k <
    per_candidate`` (default ``episode_seed(seed, SEARCH_EPISODE + .)``). The episode that brings the steps to
    ``budget`` or past it is the last; a candidate whose episodes were not all played is not scored. Returns the best
    scored candidate (the first maximum of the mean objective, the search's own rule), the mean of the last complete
    iteration's elite, the steps and episodes played."""
    seed_of = seed_of or (lambda k: episode_seed(seed, SEARCH_EPISODE + k))
    rng = np.random.default_rng(seed)
    played = {"steps": 0, "episodes": 0, "violations": 0.0, "last_episode_steps": 0}
    rows: list[tuple[int, np.ndarray, float]] = []  # (iteration, candidate, objective) of each episode played
    it = [-1]

    def seeds_of(i: int) -> list[int]:
        it[0] = i
        return [seed_of(i * per_candidate + k) for k in range(per_candidate)]

    def score(z: np.ndarray, s: int) -> dict[str, float]:
        if played["steps"] >= budget:
            raise _Spent
        m = LC.episode(env, z, s)
        played["steps"] += int(m["steps"])
        played["last_episode_steps"] = int(m["steps"])
        played["episodes"] += 1
        played["violations"] += float(m["violations"])
        rows.append((it[0], np.array(z, dtype=np.float64), float(m[METRIC])))
        return m

    iterations = budget // pop + 1  # every episode plays at least one step: the budget ends the search first
    try:
        cem_search(score, dim, iterations, pop, elite, init_std, key=METRIC, seeds_of=seeds_of, rng=rng)
        raise RuntimeError("budgeted_search: the iterations ended before the budget")  # not reachable (see above)
    except _Spent:
        pass
    cands: list[tuple[int, np.ndarray, float]] = []  # (iteration, z, mean objective) of complete candidates
    for k in range(0, len(rows) - per_candidate + 1, per_candidate):
        group = rows[k:k + per_candidate]
        cands.append((group[0][0], group[0][1], float(np.mean([g[2] for g in group]))))
    if not cands:
        raise UserError(f"stochastic_margin: a budget of {budget} env steps scores no candidate; "
                        "give more training episodes")
    best = max(range(len(cands)), key=lambda k: (cands[k][2], -k))  # the first maximum
    per_it: dict[int, list[tuple[np.ndarray, float]]] = {}
    for i, z, v in cands:
        per_it.setdefault(i, []).append((z, v))
    full = [i for i, c in per_it.items() if len(c) == pop]
    last = max(full) if full else None
    elite_mean = None
    if last is not None:
        zs = np.array([z for z, _ in per_it[last]])
        objs = np.array([v for _, v in per_it[last]])
        elite_mean = zs[np.argsort(objs)[-elite:]].mean(0)
    return {"latent": cands[best][1].tolist(), "score": cands[best][2],
            "elite_mean": None if elite_mean is None else elite_mean.tolist(),
            "iterations_complete": len(full), "candidates": len(cands), **played, "budget": int(budget),
            "history": [max(v for _, v in per_it[i]) for i in sorted(per_it)]}


def latent_episodes(env: Any, z: Any, seeds: list[int]) -> list[dict[str, float]]:
    """The constant latent ``z`` on each of ``seeds`` (``latent_ceiling.episode``): objective, makespan, energy."""
    out = []
    for s in seeds:
        m = LC.episode(env, np.asarray(z, dtype=np.float64), s)
        out.append({"seed": s, **{k: float(m[k]) for k in (METRIC, "makespan", "energy", "steps", "violations")}})
    return out


def _rows(res: Any) -> list[dict[str, float]]:
    seed = int(res.settings["seed"])
    return [{"seed": seed + i, **{k: float(e[k]) for k in (METRIC, "makespan", "energy", "steps", "violations")}}
            for i, e in enumerate(res.episodes)]


def training_steps(run_dir: Path) -> int:
    """Env steps of a run's training episodes (``episodes.csv``'s ``steps``)."""
    return int(sum(float(r["steps"]) for r in iter_rows(run_dir / "episodes.csv")))


def buffer_steps(run_dir: Path, cfg: RunConfig) -> int:
    """Transitions in the final replay buffer of a run (its search's prefill and its training steps)."""
    env = build_env(cfg.scenario, cfg.alpha, **cfg.env_options)
    agent = build_agent(cfg.agent, env, cfg.seed, cfg.agent_options)
    agent.load(run_dir / "final.pt")
    if agent.buffer.full:
        raise RuntimeError(f"{run_dir}: the replay buffer is full; its steps are not countable from it")
    return len(agent.buffer)


def margin_summary(margins: list[float]) -> dict[str, Any]:
    """Mean of the per-seed margins, its two-sided 95% t interval, and whether the interval lies above 0."""
    ci = t_ci(margins)
    return {"margins": [float(m) for m in margins], "n": ci.n, "mean": ci.mean, "half_width": ci.half_width,
            "low": ci.low, "high": ci.high, "met": bool(ci.n >= 2 and ci.low > 0)}


# ------------------------------------------------------------------------------------------------
# the cells
# ------------------------------------------------------------------------------------------------
def _cell(path: Path, make: Callable[[], dict[str, Any]]) -> dict[str, Any]:
    if path.is_file():
        return json.loads(path.read_text())
    out = make()
    atomic_write_json(path, out)
    return out


def learned_cell(a: argparse.Namespace, opts: dict[str, Any], seed: int, out: Path) -> dict[str, Any]:
    def make() -> dict[str, Any]:
        agent_opts = train_defaults(a.scenario, AGENT)
        cfg = RunConfig(scenario=a.scenario, agent=AGENT, episodes=a.episodes, seed=seed, alpha=a.alpha,
                        env_options=dict(opts), agent_options=agent_opts, init_search=a.init_search,
                        init_search_pop=a.pop, select_every=a.select_every, select_episodes=a.select_episodes)
        parent = out / "runs" / f"s{seed}"
        run_dir = train(cfg, out=parent, resume=find_resumable(parent, cfg) is not None, progress=False)
        res = evaluate(str(run_dir), episodes=a.eval_episodes, seed=a.eval_seed)
        steps = training_steps(run_dir)
        search = buffer_steps(run_dir, cfg) - steps if a.init_search else 0
        select = (int(json.loads((run_dir / "best.json").read_text())["selection_env_steps_total"])
                  if a.select_every else 0)
        return {"seed": seed, "run": str(run_dir), "agent_options": agent_opts, "train_steps": steps + search + select,
                "init_search_steps": search, "selection_steps": select, "train_episodes": a.episodes,
                "eval": _rows(res)}

    return _cell(out / "cells" / f"learned__s{seed}.json", make)


def constant_cell(a: argparse.Namespace, env: Any, seed: int, budget: int, out: Path) -> dict[str, Any]:
    def make() -> dict[str, Any]:
        res = budgeted_search(env, env.action_space.shape[0], budget, a.pop, a.elite, a.init_std, seed,
                              a.cem_episodes)
        eval_seeds = list(range(a.eval_seed, a.eval_seed + a.eval_episodes))
        res["eval"] = latent_episodes(env, res["latent"], eval_seeds)
        if res["elite_mean"] is not None:
            res["eval_elite_mean"] = latent_episodes(env, res["elite_mean"], eval_seeds)
        return {"seed": seed, **res}

    return _cell(out / "cells" / f"constant__s{seed}.json", make)


def policy_mean_cell(a: argparse.Namespace, env: Any, L: dict[str, Any], out: Path) -> dict[str, Any]:
    """The learned policy of ``L`` replayed on the held-out episodes: its objective, the spread of its latents over
    the states, and their mean as a constant latent on the same episodes (module docstring)."""
    def make() -> dict[str, Any]:
        run = Path(L["run"])
        cfg = RunConfig(**json.loads((run / "config.json").read_text())["run"])
        agent_env = build_env(cfg.scenario, cfg.alpha, **cfg.env_options)  # the run's observation
        agent = build_agent(cfg.agent, agent_env, cfg.seed, cfg.agent_options)
        agent.load(run / ("best.pt" if cfg.select_every and (run / "best.pt").is_file() else "final.pt"))  # as evaluate
        act = agent_act(agent, explore=False)
        zs: list[np.ndarray] = []
        greedy, stds = [], []
        for e in L["eval"]:
            ep: list[np.ndarray] = []
            m = run_episode(agent_env, lambda o, i: ep.append(np.asarray(act(o, i), np.float64)) or ep[-1], e["seed"])
            greedy.append(float(m[METRIC]))
            stds.append(float(np.std(np.array(ep), axis=0).mean()))
            zs.extend(ep)
        z_mean = np.mean(np.array(zs), axis=0)
        seeds = [e["seed"] for e in L["eval"]]
        return {"seed": L["seed"], "greedy": greedy, "state_std": float(np.mean(stds)), "mean_latent": z_mean.tolist(),
                "mean_latent_eval": latent_episodes(env, z_mean, seeds)}

    return _cell(out / "cells" / f"policy_mean__s{L['seed']}.json", make)


def reference_cell(a: argparse.Namespace, opts: dict[str, Any], policy: str, out: Path) -> dict[str, Any]:
    def make() -> dict[str, Any]:
        res = evaluate(a.scenario, policy=policy, episodes=a.eval_episodes, seed=a.eval_seed, alpha=a.alpha,
                       env_options=dict(opts))
        return {"policy": policy, "eval": _rows(res)}

    return _cell(out / "cells" / f"ref__{policy}.json", make)


def oracle_cell(a: argparse.Namespace, env: Any, k: int, z_best: list[float], out: Path) -> dict[str, Any]:
    """Held-out episode ``k``: ``--oracle-budget`` episodes of a search on its seed alone, started at ``z_best``
    (seed 0's best constant), against ``z_best`` on the same episode."""
    def make() -> dict[str, Any]:
        s = a.eval_seed + k
        r = cem_search(lambda z, sd: LC.episode(env, z, sd), env.action_space.shape[0], max(a.oracle_budget // a.pop, 1),
                       a.pop, a.elite, a.init_std, mean=np.asarray(z_best), key=METRIC, seeds_of=lambda _i: [s],
                       rng=np.random.default_rng([ORACLE_EPISODE, k]))
        base = latent_episodes(env, z_best, [s])[0][METRIC]
        return {"episode_seed": s, "oracle": r.score, "oracle_latent": [float(x) for x in r.latent],
                "best_constant": base, "gain": r.score - base, "episodes": r.episodes}

    return _cell(out / "cells" / f"oracle__e{k}.json", make)


def oracle_cross(env: Any, oracle: list[dict[str, Any]], out: Path) -> dict[str, Any]:
    """Each oracle latent on every oracle episode: where the latent searched on episode ``k`` does as well on the
    others as on ``k``, its gain is a better search, not a choice that depends on the episode."""
    def make() -> dict[str, Any]:
        seeds = [o["episode_seed"] for o in oracle]
        M = [[r[METRIC] for r in latent_episodes(env, o["oracle_latent"], seeds)] for o in oracle]
        n = len(seeds)
        own = float(np.mean([M[i][i] for i in range(n)]))
        other = float(np.mean([M[i][j] for i in range(n) for j in range(n) if i != j])) if n > 1 else float("nan")
        return {"seeds": seeds, "matrix": M, "own_episode_mean": own, "other_episodes_mean": other,
                "best_constant_mean": float(np.mean([o["best_constant"] for o in oracle]))}

    return _cell(out / "cells" / "oracle__cross.json", make)


# ------------------------------------------------------------------------------------------------
# the table
# ------------------------------------------------------------------------------------------------
def _mean(rows: list[dict[str, float]], key: str = METRIC) -> float:
    return float(np.mean([r[key] for r in rows]))


def summarise(a: argparse.Namespace, opts: dict[str, Any], learned: list[dict], const: list[dict],
              refs: dict[str, dict], oracle: list[dict], cross: dict[str, Any] | None = None) -> dict[str, Any]:
    per_seed = []
    for L, C in zip(learned, const):
        if [r["seed"] for r in L["eval"]] != [r["seed"] for r in C["eval"]]:
            raise RuntimeError(f"seed {L['seed']}: the learned and the constant policy were evaluated on other episodes")
        row = {"seed": L["seed"], "learned": _mean(L["eval"]), "constant": _mean(C["eval"]),
               "constant_search_score": C["score"], "train_steps": L["train_steps"], "search_steps": C["steps"],
               "search_episodes": C["episodes"], "learned_makespan": _mean(L["eval"], "makespan"),
               "learned_energy": _mean(L["eval"], "energy"), "constant_makespan": _mean(C["eval"], "makespan"),
               "constant_energy": _mean(C["eval"], "energy"),
               "violations": sum(r["violations"] for r in L["eval"] + C["eval"]) + C["violations"]}
        row["margin"] = row["learned"] - row["constant"]
        if "policy_mean" in L:
            row["policy_state_std"] = L["policy_mean"]["state_std"]
            row["policy_mean_latent"] = _mean(L["policy_mean"]["mean_latent_eval"])
            row["replay_matches"] = L["policy_mean"]["greedy"] == [e[METRIC] for e in L["eval"]]
        if "eval_elite_mean" in C:
            row["elite_mean"] = _mean(C["eval_elite_mean"])
            row["margin_strongest"] = row["learned"] - max(row["constant"], row["elite_mean"])
        per_seed.append(row)
    out: dict[str, Any] = {
        "scenario": a.scenario, "alpha": a.alpha, "env_options": opts, "agent": AGENT,
        "agent_options": learned[0]["agent_options"] if learned else {}, "episodes": a.episodes,
        "eval_seeds": [a.eval_seed, a.eval_seed + a.eval_episodes - 1], "metric": METRIC + " (higher is better)",
        "per_seed": per_seed, "margin": margin_summary([r["margin"] for r in per_seed]),
        "references": {p: _mean(c["eval"]) for p, c in refs.items()},
        "learned": t_ci([r["learned"] for r in per_seed])._asdict(),
        "constant": t_ci([r["constant"] for r in per_seed])._asdict()}
    if per_seed and all("margin_strongest" in r for r in per_seed):
        out["margin_strongest"] = margin_summary([r["margin_strongest"] for r in per_seed])
    for p, c in refs.items():
        out.setdefault("learned_over", {})[p] = margin_summary([r["learned"] - _mean(c["eval"]) for r in per_seed])
    if oracle:
        out["oracle"] = {"episodes": oracle, "mean_gain": float(np.mean([o["gain"] for o in oracle])), "cross": cross}
    return out


def markdown(s: dict[str, Any]) -> str:
    opts = ", ".join(f"{k}={v}" for k, v in s["env_options"].items()) or "clean"
    lines = [f"# {s['scenario']} ({opts}): {s['agent']} after {s['episodes']} episodes against the best constant latent",
             "", f"Held-out episodes, seeds {s['eval_seeds'][0]}-{s['eval_seeds'][1]}; {s['metric']}; train options: "
             + ", ".join(f"{k}={v}" for k, v in s["agent_options"].items()), "",
             "| seed | learned | best constant | margin | CEM elite mean | learned policy's mean latent | latent std over "
             "states | train steps | search steps (episodes) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in s["per_seed"]:
        em = f"{r['elite_mean']:.3f}" if "elite_mean" in r else "-"
        pm = f"{r['policy_mean_latent']:.3f} | {r['policy_state_std']:.3f}" if "policy_mean_latent" in r else "- | -"
        lines.append(f"| {r['seed']} | {r['learned']:.3f} | {r['constant']:.3f} | {r['margin']:+.3f} | {em} | {pm} | "
                     f"{r['train_steps']} | {r['search_steps']} ({r['search_episodes']}) |")
    m = s["margin"]
    lines += ["", f"Margin (learned - best constant) over {m['n']} seeds: {m['mean']:+.3f}, 95% t interval "
              f"[{m['low']:+.3f}, {m['high']:+.3f}]: target **{'met' if m['met'] else 'not met'}**."]
    if "margin_strongest" in s:
        ms = s["margin_strongest"]
        lines.append(f"Against the stronger of the best candidate and the elite mean per seed: {ms['mean']:+.3f} "
                     f"[{ms['low']:+.3f}, {ms['high']:+.3f}].")
    lines += ["", "References on the same episodes: " + ", ".join(f"{p} {v:.3f}" for p, v in s["references"].items())
              + f"; learned {s['learned']['mean']:.3f} +- {s['learned']['half_width']:.3f}, best constant "
              f"{s['constant']['mean']:.3f} +- {s['constant']['half_width']:.3f} (mean and 95% half-width over seeds)."]
    if "oracle" in s:
        g = [f"{o['gain']:+.3f}" for o in s["oracle"]["episodes"]]
        lines.append(f"Per-episode search (hindsight) over seed 0's best constant: {', '.join(g)} "
                     f"(mean {s['oracle']['mean_gain']:+.3f}).")
        c = s["oracle"]["cross"]
        if c is not None:
            lines.append(f"Each per-episode latent on its own episode {c['own_episode_mean']:.3f}, on the other "
                         f"{len(c['seeds']) - 1} {c['other_episodes_mean']:.3f}; seed 0's best constant on them "
                         f"{c['best_constant_mean']:.3f}.")
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------------------------
def parse(argv: list[str] | None = None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario")
    ap.add_argument("--out", required=True, help="output directory (resumable)")
    ap.add_argument("--env-opt", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--alpha", type=float, default=None)
    ap.add_argument("--seeds", type=seed_list, default=[0, 1, 2, 3, 4], metavar="SEEDS", help="e.g. 0-4 (default)")
    ap.add_argument("--episodes", type=int, default=150, help="training episodes of the learner (default 150)")
    ap.add_argument("--eval-episodes", type=int, default=30, help="held-out episodes (default 30)")
    ap.add_argument("--eval-seed", type=int, default=20_000, help="first held-out episode seed (default 20000)")
    ap.add_argument("--pop", type=int, default=16, help="search population per iteration (default 16)")
    ap.add_argument("--elite", type=int, default=4, help="search elite (default 4)")
    ap.add_argument("--init-std", type=float, default=0.5, help="search's initial std around z = 0 (default 0.5)")
    ap.add_argument("--cem-episodes", type=int, default=1, help="episodes per candidate per iteration (default 1)")
    ap.add_argument("--init-search", type=int, default=0, metavar="N",
                    help="the learner first searches N episodes for its start (counted in its budget; default 0)")
    ap.add_argument("--select-every", type=int, default=0, metavar="N",
                    help="the learner's greedy selection every N episodes (its steps counted in its budget; default 0)")
    ap.add_argument("--select-episodes", type=int, default=1, metavar="K", help="episodes per selection score")
    ap.add_argument("--oracle-episodes", type=int, default=0, metavar="K",
                    help="diagnostic: a search on each of the first K held-out episodes alone (default 0: off)")
    ap.add_argument("--oracle-budget", type=int, default=160, help="episodes of each per-episode search")
    ap.add_argument("--smoke", action="store_true", help="a seconds-long run of every piece (for the test)")
    a = ap.parse_args(argv)
    if a.smoke:
        for k, v in SMOKE.items():
            setattr(a, k, v)
    if a.episodes < 1 or a.eval_episodes < 1 or a.cem_episodes < 1:
        ap.error("--episodes, --eval-episodes and --cem-episodes must be positive integers")
    if SCENARIOS.entry(a.scenario).domain != "assembly":
        ap.error(f"scenario {a.scenario!r} is not an assembly scenario")
    return a


#: the defaults of setting keys added after the first runs (a setting.json without them was run at these)
OLDER = {"init_search": 0, "select_every": 0, "select_episodes": 1}
SETTING_KEYS = ("scenario", "alpha", "episodes", "eval_episodes", "eval_seed", "pop", "elite", "init_std",
                "cem_episodes", "oracle_budget", "init_search", "select_every", "select_episodes")


def main(argv: list[str] | None = None) -> dict[str, Any]:
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(message)s")
    a = parse(argv)
    opts = _kv(a.env_opt, "--env-opt")
    out = Path(a.out)
    setting = {k: getattr(a, k) for k in SETTING_KEYS} | {"env_options": opts}
    sp = out / "setting.json"
    if sp.is_file():
        saved = json.loads(sp.read_text())
        for k, v in setting.items():
            if saved.get(k, OLDER.get(k)) != v:  # (files written before a key was added: its default)
                raise UserError(f"stochastic_margin: {out} holds cells with {k}={saved.get(k)!r}, not {v!r}; "
                                "give another --out")
    else:
        atomic_write_json(sp, setting)
    env = build_env(a.scenario, a.alpha, **opts)
    learned, const = [], []
    for s in a.seeds:
        L = learned_cell(a, opts, s, out)
        log.info("seed %d: learned %.4f (%d train steps)", s, _mean(L["eval"]), L["train_steps"])
        C = constant_cell(a, env, s, L["train_steps"], out)
        log.info("seed %d: constant %.4f (%d search steps, %d episodes)", s, _mean(C["eval"]), C["steps"],
                 C["episodes"])
        P = policy_mean_cell(a, env, L, out)
        L = {**L, "policy_mean": P}
        learned.append(L)
        const.append(C)
    refs = {p: reference_cell(a, opts, p, out) for p in REFERENCES}
    oracle = [oracle_cell(a, env, k, const[0]["latent"], out) for k in range(min(a.oracle_episodes, a.eval_episodes))]
    cross = oracle_cross(env, oracle, out) if oracle else None
    s = summarise(a, opts, learned, const, refs, oracle, cross)
    atomic_write_json(out / "margin.json", s)
    atomic_write_text(out / "margin.md", markdown(s))
    print(markdown(s))
    return s


if __name__ == "__main__":
    try:
        main()
    except UserError as e:
        raise SystemExit(f"error: {e}") from None
