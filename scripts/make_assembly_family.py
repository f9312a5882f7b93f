"""Write generated reducer-assembly instances as scenario files (:mod:`cps_lirl.domains.assembly.generate`).

Usage::

    python scripts/make_assembly_family.py OUT_DIR --seeds 1000-1019 [--seeds 5 ...]

Writes ``OUT_DIR/generated-<seed>.json`` for each seed (atomically; a seed gives the same file byte for byte),
without a normalisation block: the env computes it on first use and caches it by the file's hash. Prints the
paths with each instance's jobs and workcells. ``assembly/family`` trains on seeds ``0 .. family_size - 1``
(``--env-opt family_seed=S`` shifts them); held-out instances are seeds outside that range.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from cps_lirl.cliargs import seed_list
from cps_lirl.domains.assembly.generate import instance, write_instance


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path, help="directory of the scenario files")
    ap.add_argument("--seeds", action="append", required=True, type=seed_list,
                    help="seeds: N, N-M or a comma list (repeatable)")
    args = ap.parse_args(argv)
    for seed in [s for seeds in args.seeds for s in seeds]:
        path = write_instance(args.out, seed)
        d = instance(seed)
        print(f"{path}  jobs {d['jobs']}, workcells {len(d['workcells'])}: {d['description'].split(': ', 1)[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
