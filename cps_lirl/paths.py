"""Where the project's data lives (scenario files ship in the repository's ``scenarios/``; what is computed once per
machine goes under :func:`cache_root`)."""

from __future__ import annotations

import os
from pathlib import Path

from cps_lirl.errors import UserError


def scenarios_dir() -> Path:
    """``$CPS_LIRL_SCENARIOS`` if set, else ``<repo>/scenarios`` next to the package."""
    env = os.environ.get("CPS_LIRL_SCENARIOS")
    root = Path(env) if env else Path(__file__).resolve().parent.parent / "scenarios"
    if not root.is_dir():
        raise UserError(f"scenario directory {root} does not exist (set CPS_LIRL_SCENARIOS to the repository's scenarios/)")
    return root


def scenario_file(name: str, suffix: str = ".json") -> Path:
    """File of scenario ``domain/name`` (e.g. ``assembly/J10R3`` -> scenarios/assembly/J10R3.json)."""
    path = scenarios_dir() / f"{name}{suffix}"
    if not path.is_file():
        raise UserError(f"scenario file {path} not found for scenario {name!r}")
    return path


def cache_root() -> Path:
    """``$CPS_LIRL_CACHE`` if set, else ``~/.cache/cps_lirl``: the per-machine caches (trajectory modes, normalisation
    statistics, generated instances) each have a folder under it."""
    root = os.environ.get("CPS_LIRL_CACHE")
    return Path(root) if root else Path.home() / ".cache" / "cps_lirl"
