"""Trajectory modes of the assembly operations, from the physics, for the schedulers.

An operation on workcell ``r`` whose arm stands at pose ``p`` (0 home, ``k + 1`` goal of op ``k``) is
the motion :meth:`AssemblySpec.path(r, p, k) <cps_lirl.domains.assembly.env.AssemblySpec.path>`: an
approach segment (depends on ``p``: the schedulers' sequence-dependent setup) and a transfer
segment. A *mode* fixes both segments' parameters ``(T, shape)``; mode tables give, per
``(r, p, k, m)``, the decision ``x`` (10 numbers), the duration ``T_a + T_t`` [s] and the energy [J]
computed by the same :class:`~cps_lirl.domains.assembly.robot.PathDynamics` the env executes. In a multi-arm
workcell (:class:`~cps_lirl.domains.assembly.env.CellMotion`) a mode sets every arm's segments to mode ``m``
(10 numbers per arm), and duration and energy are the cell operation's (slowest arm plus machine
step; motions, waiting arms, machine).

Kinds of table:

* ``"time"``: one mode, each segment time-optimal (fastest feasible; the LP of the physics);
* ``"energy"``: one mode, each segment energy-optimal (:meth:`PathDynamics.energy_optimal`);
* ``"grid"``: ``n_modes`` modes per segment sorted by duration, spanning ``[T_min, T_max]``: the
  time-optimal point, ``n_modes - 4`` durations evenly between ``T_min`` and the energy-optimal
  duration ``T_E``, the energy-optimal point, the midpoint of ``[T_E, T_max]`` and ``T_max``; the
  shape at each intermediate duration minimises the energy at that duration (SLSQP, warm-started
  along increasing T as in :meth:`PathDynamics.energy_curve`). Mode ``m`` of an operation is mode
  ``m`` of both its segments.

The energy-optimal point costs about a second per segment, so segment modes are looked up by a fingerprint
of the segment's physics (arm, poses, payload, limits, ``T_min`` and the energy at the time-optimal point), in
this order: the process's memo; the table shipped with the package (:data:`SHIPPED_FILE`: the ``energy`` modes
of every segment of the shipped scenarios, about 40 KB, written by ``cps-lirl warmup --write-shipped-modes`` and
checked against a fresh computation by ``tests/test_shipped_modes.py``); the disk
cache (``$CPS_LIRL_CACHE`` or ``~/.cache/cps_lirl``); else computed and written to the disk cache. A found entry
is used only if its first mode is feasible for the segment (``is_feasible(x, tol=1e-7)``). Segments are computed
when first asked for (the env's block of an operation, the planners' tables), so a user's scenario pays for the
segments its episodes touch, once per machine.
"""

from __future__ import annotations

import hashlib
import json
import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from cps_lirl.io import atomic_write_json
from cps_lirl.paths import cache_root

log = logging.getLogger(__name__)

CACHE_VERSION = "modes-v1"
KINDS = ("time", "energy", "grid")
#: the segment modes of the shipped scenarios: ``{"version", "entries": {"<kind>-<fingerprint>": x rows}}``
SHIPPED_FILE = Path(__file__).resolve().parent / "segment_modes.json"


def cache_dir() -> Path:
    return cache_root()


def shipped_entries(path: Path | None = None) -> dict[str, list[list[float]]]:
    """The shipped table's entries (read once per process; empty when the file is missing, unreadable or of
    another :data:`CACHE_VERSION`)."""
    path = SHIPPED_FILE if path is None else Path(path)
    got = _SHIPPED.get(path)
    if got is None:
        try:
            data = json.loads(path.read_text())
            got = data["entries"] if data.get("version") == CACHE_VERSION else {}
        except (OSError, ValueError, KeyError, AttributeError):
            got = {}
        if not isinstance(got, dict):
            got = {}
        _SHIPPED[path] = got
    return got


_SHIPPED: dict[Path, dict[str, list[list[float]]]] = {}


def segment_key(seg: Any, kind: str, n_modes: int = 8) -> str:
    """``"<kind>-<fingerprint>"``: the name of a segment's modes in the shipped table and the disk cache."""
    return f"{kind}-{_fingerprint(seg, n_modes if kind == 'grid' else 1)}"


def _usable(X: Any, seg: Any) -> np.ndarray | None:
    """``X`` as a float array if it is a table of the segment's decisions with a feasible first mode, else None."""
    try:
        X = np.asarray(X, dtype=float)
    except (TypeError, ValueError):
        return None
    if X.ndim != 2 or X.shape[1] != seg.dim or not seg.is_feasible(X[0], tol=1e-7):
        return None
    return X


def _fingerprint(seg: Any, n_modes: int) -> str:
    x_t = seg.time_optimal()
    parts = [CACHE_VERSION, repr(seg.arm), seg.arm.velocity_limits.round(9).tolist(),
             seg.arm.accel_limits.round(9).tolist(), seg.q_start.round(9).tolist(), seg.q_goal.round(9).tolist(),
             round(seg.payload_kg, 9), round(seg.duration_ratio, 9), round(seg.T_min, 9),
             round(float(seg.energy(x_t)), 6), int(n_modes)]
    return hashlib.sha256(json.dumps(parts).encode()).hexdigest()[:24]


def _grid(seg: Any, n_modes: int, use_cache: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """``(n_modes, dim)`` decisions sorted by duration and their energies (see the module doc); the energy-optimal
    point is the segment's ``energy`` mode (shipped or cached where ``use_cache``: the same computation)."""
    x_t, x_e = seg.time_optimal(), segment_modes(seg, "energy", use_cache=use_cache)[0]
    T_min, T_e, T_max = seg.T_min, float(x_e[0]), seg.T_max
    n_low = n_modes - 4
    xs = [x_t]
    z = x_t[1:].copy()
    for T in np.linspace(T_min, T_e, n_low + 2)[1:-1]:
        z, _ = seg.best_shape(float(T), z)
        xs.append(np.r_[T, z])
    xs.append(x_e)
    z = x_e[1:].copy()
    for T in (0.5 * (T_e + T_max), T_max):
        z, _ = seg.best_shape(float(T), z)
        xs.append(np.r_[T, z])
    X = np.array(xs)
    return X, np.array([seg.energy(x) for x in X])


def segment_modes(seg: Any, kind: str, n_modes: int = 8, use_cache: bool = True) -> np.ndarray:
    """Decisions ``(M, dim)`` of one segment for a table kind (``M = 1`` for time/energy); ``use_cache=False``
    computes them (no shipped table, no disk cache)."""
    if kind == "time":
        return seg.time_optimal()[None, :]
    if kind not in ("energy", "grid"):
        raise ValueError(f"unknown mode table kind {kind!r}; allowed: {', '.join(KINDS)}")
    if kind == "grid" and n_modes < 4:
        raise ValueError(f"n_modes is {n_modes}; the grid needs at least 4 (time-opt, energy-opt, 2 slower)")
    n = n_modes if kind == "grid" else 1
    mem = _MEMO.get((id(seg), kind, n))
    if mem is not None and mem[0] is seg:  # the memo holds the segment, so its id is not reused
        return mem[1]
    key = segment_key(seg, kind, n)
    path = cache_dir() / "assembly-modes" / f"{key}.json"
    X = None
    if use_cache:
        got = shipped_entries().get(key)
        X = None if got is None else _usable(got, seg)
    if X is None and use_cache and path.is_file():
        try:
            X = _usable(json.loads(path.read_text())["x"], seg)
        except (OSError, ValueError, KeyError):
            X = None
    if X is None:
        X = seg.energy_optimal()[None, :] if kind == "energy" else _grid(seg, n_modes, use_cache)[0]
        if use_cache:
            path.parent.mkdir(parents=True, exist_ok=True)
            atomic_write_json(path, {"kind": kind, "n_modes": n, "x": X.tolist()})
    _MEMO[(id(seg), kind, n)] = (seg, X)
    return X


_MEMO: dict[tuple[int, str, int], tuple[Any, np.ndarray]] = {}


@dataclass
class ModeTable:
    """Per ``(r, p, k, m)``: decision ``x`` (10 per arm), duration [s], energy [J]; ``eligible (R, K)``."""

    kind: str
    x: np.ndarray  # (R, P, K, M, 10 * arms)
    duration: np.ndarray  # (R, P, K, M)
    energy: np.ndarray  # (R, P, K, M)
    eligible: np.ndarray  # (R, K) bool
    hold_w: np.ndarray  # (R, P) holding power at each pose [W]
    build_s: float

    @property
    def n_modes(self) -> int:
        return int(self.duration.shape[-1])


def mode_table(spec: Any, kind: str, n_modes: int = 8, use_cache: bool = True) -> ModeTable:
    """The mode table of an :class:`~cps_lirl.domains.assembly.env.AssemblySpec`."""
    t0 = time.perf_counter()
    K = spec.K
    R, P = spec.sc.n_workcells, K + 1
    M = n_modes if kind == "grid" else 1
    X = np.zeros((R, P, K, M, spec.slice))
    D = np.zeros((R, P, K, M))
    E = np.zeros((R, P, K, M))
    elig = np.zeros((R, K), dtype=bool)
    for r, cell in enumerate(spec.sc.workcells):
        elig[r, list(cell.eligible_ops)] = True
        for p in range(P):
            for k in range(K):
                if not elig[r, k] and spec.sc.multi_arm:  # no motion of that shape on this cell
                    continue
                path = spec.path(r, p, k)
                # every segment (approach and transfer of each arm) at its mode m
                seg_x = [segment_modes(seg, kind, n_modes, use_cache) for seg in path.segments]
                for m in range(M):
                    x = np.concatenate([xs[m] for xs in seg_x])
                    X[r, p, k, m, :len(x)] = x
                    D[r, p, k, m] = path.duration(x)
                    E[r, p, k, m] = path.energy(x)
    dt = time.perf_counter() - t0
    log.info("mode table %s (%d modes) for %s in %.1f s", kind, M, spec.sc.name, dt)
    return ModeTable(kind, X, D, E, elig, np.asarray(spec.hold_w, dtype=float), dt)
