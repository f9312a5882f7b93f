"""A family of reducer-assembly instances drawn from a seed (the training and held-out instances of
``assembly/family``; ``scripts/make_assembly_family.py`` writes them as scenario files).

Instance ``seed`` (:func:`instance`), drawn from ``numpy.random.default_rng(seed)`` in this order:

* ``jobs`` uniform over ``8 .. 30`` and ``R`` workcells uniform over ``2 .. 6``;
* each workcell's arm and speed override uniform over :data:`ROBOTS`, the arms and overrides the shipped
  reducer files use (``ur5`` at 1.0 and 0.8, ``ur10`` at 1.0 and 0.8) and ``ur3`` at 1.0;
* eligibility: each (workcell, operation) pair eligible with probability :data:`ELIGIBLE_P`; then each operation
  eligible nowhere is made eligible on one workcell drawn uniformly, and each workcell left with no operation
  gets one operation drawn uniformly (so every operation runs somewhere and every workcell can run something).

Everything else is the shipped reducer's (``scenarios/assembly/J10R3.json``): the five operations (pick and goal
poses, payloads), the arms' home pose, the acceleration limits and duration ratio, ``alpha = 0.5``. The files
have no ``normalisation`` block: the env computes it on first use and caches it by the file's content hash
(:mod:`~cps_lirl.domains.assembly.normalise`). A seed gives the same file, byte for byte.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Iterable

import numpy as np

from cps_lirl.io import atomic_write_json
from cps_lirl.paths import scenario_file

#: (arm, velocity_scale) a workcell draws from
ROBOTS: tuple[tuple[str, float], ...] = (("ur3", 1.0), ("ur5", 1.0), ("ur5", 0.8), ("ur10", 1.0), ("ur10", 0.8))
JOBS = (8, 30)  #: jobs, inclusive range
WORKCELLS = (2, 6)  #: workcells, inclusive range
ELIGIBLE_P = 0.7  #: probability that a workcell may run an operation (before the repairs)
BASE = "assembly/J10R3"  #: the shipped file whose operations, home pose and limits every instance shares


def instance_name(seed: int) -> str:
    return f"assembly/generated-{int(seed)}"


def instance(seed: int) -> dict[str, Any]:
    """The scenario dict of instance ``seed`` (module docstring), without a normalisation block."""
    if int(seed) < 0:
        raise ValueError(f"seed {seed}: expected an integer >= 0")
    base = json.loads(scenario_file(BASE).read_text())
    K = len(base["operations"])  # noqa: N806
    home = base["workcells"][0]["home"]
    rng = np.random.default_rng(int(seed))
    jobs = int(rng.integers(JOBS[0], JOBS[1] + 1))
    R = int(rng.integers(WORKCELLS[0], WORKCELLS[1] + 1))  # noqa: N806
    robots = [ROBOTS[int(i)] for i in rng.integers(0, len(ROBOTS), size=R)]
    elig = rng.random((R, K)) < ELIGIBLE_P
    for op in range(K):
        if not elig[:, op].any():
            elig[int(rng.integers(0, R)), op] = True
    for r in range(R):
        if not elig[r].any():
            elig[r, int(rng.integers(0, K))] = True
    cells = [{"robot": arm, "home": list(home), "eligible_ops": [int(o) for o in np.flatnonzero(elig[r])],
              "velocity_scale": float(v)} for r, (arm, v) in enumerate(robots)]
    mix = ", ".join(f"{c['robot']}@{c['velocity_scale']:g}" for c in cells)
    return {
        "name": instance_name(seed),
        "description": f"generated reducer assembly (seed {int(seed)}): {jobs} jobs x {R} workcells ({mix}), "
                       f"{K} operations per reducer, random eligibility",
        "jobs": jobs,
        "operations": base["operations"],
        "workcells": cells,
        "robot": base["robot"],
        "motor": base.get("motor", {}),
        "alpha": 0.5,
        "generator": {"module": __name__, "seed": int(seed)},
    }


def write_instance(directory: str | Path, seed: int) -> Path:
    """Write instance ``seed`` to ``directory/generated-<seed>.json`` (atomically) unless that file already holds it;
    returns the path."""
    path = Path(directory) / f"generated-{int(seed)}.json"
    data = instance(seed)
    try:
        if json.loads(path.read_text()) == data:
            return path
    except (OSError, ValueError):
        pass
    return atomic_write_json(path, data)


def write_family(directory: str | Path, seeds: Iterable[int]) -> list[Path]:
    """:func:`write_instance` for each seed."""
    return [write_instance(directory, s) for s in seeds]


__all__ = ["ELIGIBLE_P", "JOBS", "ROBOTS", "WORKCELLS", "instance", "instance_name", "write_family", "write_instance"]
