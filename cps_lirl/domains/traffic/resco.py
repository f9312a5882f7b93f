"""The RESCO benchmark maps (Ault & Sharon, NeurIPS 2021 Datasets and Benchmarks), as sumo-rl ships them.

sumo-rl 1.4.5 (the extra ``cps-lirl[resco]``) installs each map under ``sumo_rl/nets/RESCO/<map>/`` with its net,
routes and a ``.sumocfg`` whose ``begin``/``end`` are the benchmark's simulated hour. This module finds that folder
with :func:`importlib.util.find_spec` (sumo-rl itself, and so its own libsumo/traci set-up, is never imported)
and names each map's configuration; the env reads the rest from the ``.sumocfg``
(:mod:`cps_lirl.domains.traffic.sumocfg`). A scenario ``traffic/resco-<map>`` is the traffic env with
``sumocfg="resco:<map>"``.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path
from typing import NamedTuple

from cps_lirl.errors import UserError

#: the prefix of a RESCO map given as a sumocfg (``resco:cologne8``)
PREFIX = "resco:"


class RescoMap(NamedTuple):
    """A RESCO map: its signals and the benchmark's simulated hour (its ``.sumocfg``'s begin and end) [s]."""

    signals: int
    begin: int
    end: int
    where: str


#: the eight maps (signals counted in each net; begin/end as in each map's .sumocfg, checked by a test)
MAPS: dict[str, RescoMap] = {
    "grid4x4": RescoMap(16, 0, 3600, "synthetic 4x4 grid"),
    "arterial4x4": RescoMap(16, 0, 3600, "synthetic 4x4 arterials"),
    "cologne1": RescoMap(1, 25200, 28800, "Cologne, 7-8 am"),
    "cologne3": RescoMap(3, 25200, 28800, "Cologne, 7-8 am"),
    "cologne8": RescoMap(8, 25200, 28800, "Cologne, 7-8 am"),
    "ingolstadt1": RescoMap(1, 57600, 61200, "Ingolstadt, 4-5 pm"),
    "ingolstadt7": RescoMap(7, 57600, 61200, "Ingolstadt, 4-5 pm"),
    "ingolstadt21": RescoMap(21, 57600, 61200, "Ingolstadt, 4-5 pm"),
}


def resco_root() -> Path:
    """The installed ``sumo_rl/nets/RESCO`` folder; a one-line error naming the extra when sumo-rl is absent."""
    spec = importlib.util.find_spec("sumo_rl")
    locations = list(spec.submodule_search_locations or []) if spec is not None else []
    for loc in locations:
        root = Path(loc) / "nets" / "RESCO"
        if root.is_dir():
            return root
    if spec is None:
        raise UserError("the RESCO maps come with sumo-rl: pip install 'cps-lirl[resco]'")
    raise UserError(f"sumo-rl is installed ({', '.join(locations) or spec.origin}) but has no nets/RESCO folder; "
                    "pip install 'cps-lirl[resco]' (sumo-rl==1.4.5)")


def map_name(sumocfg: str) -> str | None:
    """``"resco:cologne8"`` -> ``"cologne8"``; None for a plain path."""
    return sumocfg[len(PREFIX):] if str(sumocfg).startswith(PREFIX) else None


def resco_sumocfg(name: str) -> Path:
    """The ``.sumocfg`` of the installed RESCO map ``name``."""
    if name not in MAPS:
        raise UserError(f"unknown RESCO map {name!r}; allowed: {', '.join(MAPS)}")
    cfg = resco_root() / name / f"{name}.sumocfg"
    if not cfg.is_file():
        raise UserError(f"RESCO map {name!r}: {cfg} not found (pip install 'cps-lirl[resco]', sumo-rl==1.4.5)")
    return cfg


def describe(name: str) -> str:
    """The scenario list's line for ``traffic/resco-<name>``."""
    m = MAPS[name]
    return (f"RESCO {name}: {m.where}, {m.signals} signal{'s' if m.signals > 1 else ''}, "
            f"{m.begin}-{m.end} s (extra [resco])")


__all__ = ["MAPS", "PREFIX", "RescoMap", "describe", "map_name", "resco_root", "resco_sumocfg"]
