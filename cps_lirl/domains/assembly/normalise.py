"""Normalisation statistics for an assembly scenario file that has no ``normalisation`` block.

The objective ``-(alpha (C - m_C) / s_C + (1 - alpha) (E - m_E) / s_E)`` needs the mean and standard
deviation of the makespan ``C`` [s] and the energy ``E`` [J] under the random feasible policy. The shipped
files carry them (``scripts/make_assembly_scenarios.py``); a user's file without the block gets them here,
by the same procedure, :func:`~cps_lirl.domains.assembly.env.rollout_statistics`: ``N`` episodes of the
``random`` policy (a uniform latent in ``[-1, 1]^d`` through the projection, trajectories decoded over the
whole box, ``trajectory_decode="box"``), episode ``i`` reset with seed ``i`` and its latents drawn from
``numpy.random.default_rng(i)``, ``i = 0 .. N-1``; means and standard deviations (``ddof = 1``) of the
episodes' makespans and energies. The env that rolls out is built from the parsed scenario with no block,
so its own objective is the raw one (it does not normalise itself, so nothing recurses).

``N`` (:func:`episodes_for`) is about 5,000 operations in all: ``ceil(5000 / (jobs * operations_per_job))``
clipped to ``[20, 50]`` (J10R3- and J20R3-size files: 50 episodes; J50R5 and J100R5: 20). Measured on the
2-core development machine under load, JIT kernels and trajectory modes already cached: J10R3-size 6.8 s
(4.5 s of CPU), J100R5-size 10.4 s (7.2 s of CPU), once per file; a cached file's statistics are read in
milliseconds. (A file whose arms, poses or payloads are new to the machine also pays the one-time energy
optima of its segments, about 1 s each, which any use of the file pays; see ``modes.py``.)

The result is cached by the SHA-256 of the file's bytes (what ``sha256sum FILE`` prints) at
``{cache}/{sha256}.json``: ``{cache}`` is ``$CPS_LIRL_NORMALISATION_CACHE`` if set, else
``$CPS_LIRL_CACHE/assembly-normalisation`` (``$CPS_LIRL_CACHE`` defaults to ``~/.cache/cps_lirl``, the
root of the project's other caches, e.g. the trajectory modes' energy optima). The entry is written
atomically (:mod:`cps_lirl.io`) with the procedure and ``N`` it was made with; an entry made another way
is recomputed. A changed file has another hash, hence new statistics. When the cache cannot be written
(read-only, not a directory) the statistics are computed and used uncached. Within a process each file's
statistics are computed or read once (:data:`_MEMO`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import math
import os
import time
from pathlib import Path
from typing import Any, Callable

from cps_lirl.domains.assembly.scenario import AssemblyScenario, Normalisation
from cps_lirl.errors import UserError
from cps_lirl.io import atomic_write_json
from cps_lirl.paths import cache_root

log = logging.getLogger(__name__)

PROCEDURE = "random-box-v1"  #: rollout_statistics: random latent, trajectory_decode="box", seeds 0..N-1
TARGET_OPERATIONS = 5000  #: operations rolled out in all (sets N)
MIN_EPISODES, MAX_EPISODES = 20, 50
SEED = 0

_MEMO: dict[str, Normalisation] = {}


def episodes_for(jobs: int, ops_per_job: int) -> int:
    """``N = ceil(5000 / (jobs * ops_per_job))`` clipped to ``[20, 50]``."""
    return int(min(MAX_EPISODES, max(MIN_EPISODES, math.ceil(TARGET_OPERATIONS / max(jobs * ops_per_job, 1)))))


def cache_dir() -> Path:
    """``$CPS_LIRL_NORMALISATION_CACHE`` if set, else ``$CPS_LIRL_CACHE/assembly-normalisation`` (default
    ``~/.cache/cps_lirl/assembly-normalisation``)."""
    own = os.environ.get("CPS_LIRL_NORMALISATION_CACHE")
    if own:
        return Path(own)
    return cache_root() / "assembly-normalisation"


def _seeds(seed: int, episodes: int) -> str:
    return f"{seed}..{seed + episodes - 1}" if episodes > 1 else str(seed)


#: ``rollout(data, episodes, seed) -> block``: :func:`cps_lirl.domains.assembly.env.rollout_statistics`, handed in
#: by its callers (the env builds on this module, so this module does not import the env)
Rollout = Callable[[dict[str, Any], int, int], dict[str, Any]]


def compute(data: dict[str, Any], rollout: Rollout, episodes: int | None = None, seed: int = SEED,
            where: str = "scenario") -> dict[str, Any]:
    """The normalisation block of a scenario dict (its own block, if any, ignored): ``episodes`` random
    episodes (default :func:`episodes_for`) with seeds ``seed .. seed + episodes - 1``, rolled out by
    ``rollout``."""
    if episodes is None:
        episodes = episodes_for(int(data["jobs"]), len(data["operations"]))
    try:
        return rollout({k: v for k, v in data.items() if k != "normalisation"}, int(episodes), int(seed))
    except RuntimeError as e:  # a random rollout that violates or cannot finish: the file's layout, not the user's call
        raise UserError(f"{where}: no normalisation block, and the random rollouts that would compute it failed "
                        f"({e}); add a normalisation block (makespan_mean/std, energy_mean/std)") from None


def _read_entry(path: Path, episodes: int) -> Normalisation | None:
    try:
        entry = json.loads(path.read_text())
        n = entry["normalisation"]
        if entry.get("procedure") != PROCEDURE or int(n["episodes"]) != episodes or int(n["seed"]) != SEED:
            return None
        return Normalisation(float(n["makespan_mean"]), float(n["makespan_std"]), float(n["energy_mean"]),
                             float(n["energy_std"]), int(n["episodes"]), int(n["seed"]), str(n["policy"]),
                             source="cached", cache=str(path))
    except (OSError, ValueError, KeyError, TypeError):
        return None


def ensure_normalisation(sc: AssemblyScenario, rollout: Rollout) -> AssemblyScenario:
    """``sc`` itself when it has a block or no file; else ``sc`` with the file's computed (or cached)
    statistics (rolled out by ``rollout``), stated in one log line."""
    if sc.normalisation is not None or sc.path is None:
        return sc
    try:
        raw = Path(sc.path).read_bytes()
    except OSError as e:
        raise UserError(f"scenario file {sc.path}: cannot be read ({e.strerror})") from None
    digest = hashlib.sha256(raw).hexdigest()
    if digest in _MEMO:
        return dataclasses.replace(sc, normalisation=_MEMO[digest])
    data = json.loads(raw)
    episodes = episodes_for(sc.jobs, sc.n_ops)
    seeds = _seeds(SEED, episodes)
    entry_path = cache_dir() / f"{digest}.json"
    norm = _read_entry(entry_path, episodes)
    head = f"assembly: {sc.path} has no normalisation block;"
    if norm is not None:
        log.info("%s using its statistics from %d random episodes (seeds %s), cached at %s", head, episodes, seeds,
                 entry_path)
    else:
        t0 = time.perf_counter()
        block = compute(data, rollout, episodes, SEED, where=str(sc.path))
        seconds = time.perf_counter() - t0
        try:
            atomic_write_json(entry_path, {"file": str(sc.path), "sha256": digest, "procedure": PROCEDURE,
                                           "seconds": round(seconds, 3), "normalisation": block})
            where, source, cache = f"cached at {entry_path}", "computed", str(entry_path)
        except OSError as e:
            where, source, cache = f"not cached ({cache_dir()} is not writable: {e.strerror or e})", "computed", ""
        log.info("%s computed from %d random episodes (seeds %s) in %.1f s, %s", head, episodes, seeds, seconds, where)
        norm = Normalisation(block["makespan_mean"], block["makespan_std"], block["energy_mean"], block["energy_std"],
                             block["episodes"], block["seed"], block["policy"], source=source, cache=cache)
    _MEMO[digest] = dataclasses.replace(norm, source="cached") if norm.cache else norm
    return dataclasses.replace(sc, normalisation=norm)


def forget() -> None:
    """Drop the in-process memo (the next use reads the cache, or computes)."""
    _MEMO.clear()
