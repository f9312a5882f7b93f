#!/usr/bin/env bash
# Set up a virtual environment for cps-lirl on a fresh machine.
#   scripts/setup.sh [VENV_DIR]     (default: .venv)
# torch is pinned to the CPU build through scripts/constraints.txt: an unpinned torch may pull a
# multi-GB CUDA build.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${1:-$here/.venv}"
python3 -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --upgrade pip
"$venv/bin/python" -m pip install --quiet -c "$here/scripts/constraints.txt" torch==2.13.0
"$venv/bin/python" -m pip install --quiet -c "$here/scripts/constraints.txt" -e "$here[all]"
# compile the numba kernels once, into their on-disk cache (else the first run pays it: about a minute);
# the shipped scenarios' trajectory modes ship with the package (cps_lirl/domains/assembly/segment_modes.json)
OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" "$venv/bin/cps-lirl" warmup
echo "cps-lirl set up in $venv"
