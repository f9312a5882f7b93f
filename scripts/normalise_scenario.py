"""Compute an assembly scenario file's normalisation block (random-rollout makespan and energy statistics).

Usage::

    python scripts/normalise_scenario.py FILE [--episodes N] [--seed S] [--write]

Prints the block as JSON. The procedure is the one behind the shipped files' blocks and the one a file
without a block gets automatically on first use (:mod:`cps_lirl.domains.assembly.normalise`): ``N`` episodes
of the random feasible policy (uniform latent through the projection, ``trajectory_decode="box"``), seeds
``S .. S + N - 1``; the default ``N`` is the automatic path's (``ceil(5000 / (jobs * operations_per_job))``
clipped to [20, 50]) and ``S`` = 0, so without options it prints what the automatic path caches. ``--write``
puts the block into FILE (atomically, other keys kept), after which the file uses it as a shipped file does.
A block already in FILE is ignored for the computation (and replaced by ``--write``).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from pathlib import Path

from cps_lirl.domains.assembly.env import rollout_statistics
from cps_lirl.domains.assembly.normalise import SEED, compute, episodes_for
from cps_lirl.domains.assembly.scenario import load_scenario
from cps_lirl.errors import UserError
from cps_lirl.io import atomic_write_json


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file", type=Path, help="assembly scenario file (JSON)")
    ap.add_argument("--episodes", type=int, default=None, help="random episodes (default: the automatic path's N)")
    ap.add_argument("--seed", type=int, default=SEED, help="seed of the first episode (default 0)")
    ap.add_argument("--write", action="store_true", help="write the block into FILE")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    try:
        if args.episodes is not None and args.episodes < 1:
            raise UserError(f"--episodes {args.episodes}: expected a positive integer")
        sc = load_scenario(args.file)  # validates the file; its block, if any, is not used
        n = args.episodes or episodes_for(sc.jobs, sc.n_ops)
        data = json.loads(args.file.read_text())
        t0 = time.perf_counter()
        block = compute(data, rollout_statistics, n, args.seed, where=str(args.file))
        logging.info("%s: %d random episodes (seeds %d..%d) in %.1f s", args.file, n, args.seed, args.seed + n - 1,
                     time.perf_counter() - t0)
    except UserError as e:
        print(f"normalise_scenario: error: {e}", file=sys.stderr)
        return 2
    print(json.dumps({"normalisation": block}, indent=1))
    if args.write:
        atomic_write_json(args.file, {**data, "normalisation": block})
        logging.info("%s: normalisation block written", args.file)
    return 0


if __name__ == "__main__":
    sys.exit(main())
