"""Build once what every run would otherwise build in its first episode: ``cps-lirl warmup`` (``scripts/setup.sh``
runs it).

* **Compiled kernels.** numba compiles a kernel on its first call for each argument type and caches it on disk
  (``cache=True``, :mod:`cps_lirl._jit`); numba's ahead-of-time compiler (``numba.pycc``) is deprecated, so the
  warm-up compiles ahead by calling: it plays ``steps`` steps of each scenario in ``scenarios`` (default
  :data:`WARM_SCENARIOS`) with a seeded random latent, as float32 (a policy's action) and float64 (a controller's)
  on alternate steps, then a step with a preference-free zero latent, so every kernel of the projection, the
  logic and the domain's simulation is compiled for the types the runs pass and lands in numba's cache. A kernel
  a run reaches that the warm-up did not compiles there, once, as before.
* **Trajectory modes.** The energy-optimal segment modes of the shipped assembly scenarios ship with
  the package (:data:`cps_lirl.domains.assembly.modes.SHIPPED_FILE`); ``--write-shipped-modes`` recomputes that
  file (every segment of every path of :data:`SHIPPED_ASSEMBLY`, ``kinds`` of table; about a second per segment
  and kind) for a maintainer after a change to the physics (``cps-lirl warmup --write-shipped-modes``).
"""

from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from cps_lirl.domains.assembly import modes
from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.domains.base import is_multiagent
from cps_lirl.io import atomic_write_json
from cps_lirl.registry import SCENARIOS, make

log = logging.getLogger(__name__)

#: the scenarios whose episodes the warm-up plays (assembly: the README's main job; evgrid: its kernels)
WARM_SCENARIOS = ("assembly/J10R3", "evgrid/default")
#: the assembly scenarios whose segment modes ship with the package
SHIPPED_ASSEMBLY = ("assembly/J10R3", "assembly/J20R3", "assembly/J50R5", "assembly/J100R5", "assembly/elevator-pilot",
                    "assembly/elevator-20")


def _latent(env: Any, agent: str | None, rng: np.random.Generator, step: int) -> np.ndarray:
    space = env.action_space(agent) if agent is not None else env.action_space
    z = rng.uniform(-1.0, 1.0, space.shape)
    return z.astype(np.float32) if step % 2 == 0 else z.astype(np.float64)


def play(name: str, steps: int = 60, seed: int = 0) -> tuple[int, float]:
    """Play up to ``steps`` steps of scenario ``name`` with random latents (see the module doc); ``(steps played,
    seconds)``."""
    t0 = time.perf_counter()
    env = make(name)
    rng = np.random.default_rng(seed)
    n = 0
    try:
        if is_multiagent(env):
            env.reset(seed=seed)
            while n < steps and env.agents:
                env.step({a: _latent(env, a, rng, n) for a in env.agents})
                n += 1
        else:
            env.reset(seed=seed)
            done = False
            while n < steps and not done:
                _, _, term, trunc, _ = env.step(_latent(env, None, rng, n) if n else np.zeros(env.action_space.shape))
                done = bool(term or trunc)
                n += 1
    finally:
        env.close()
    return n, time.perf_counter() - t0


def shipped_modes(scenarios: Sequence[str] = SHIPPED_ASSEMBLY, kinds: Sequence[str] = ("energy",),
                  n_modes: int = 8) -> dict[str, list[list[float]]]:
    """Every segment's modes of every path ``(r, p, k)`` of the assembly ``scenarios``, computed afresh (no shipped
    table, no disk cache), by :func:`cps_lirl.domains.assembly.modes.segment_key`."""
    entries: dict[str, list[list[float]]] = {}
    for name in scenarios:
        t0 = time.perf_counter()
        env = make(name)
        if not isinstance(env.unwrapped, AssemblyEnv):
            raise ValueError(f"{name} is not an assembly scenario")
        spec = env.unwrapped.spec_logic
        n_before = len(entries)
        for r, cell in enumerate(spec.sc.workcells):
            for p in range(spec.K + 1):
                for k in range(spec.K):
                    if k not in cell.eligible_ops and spec.sc.multi_arm:  # no motion of that shape (modes.mode_table)
                        continue
                    for seg in spec.path(r, p, k).segments:
                        for kind in kinds:
                            key = modes.segment_key(seg, kind, n_modes)
                            if key not in entries:
                                entries[key] = modes.segment_modes(seg, kind, n_modes, use_cache=False).tolist()
        log.info("shipped modes: %s, %d new entries in %.1f s", name, len(entries) - n_before, time.perf_counter() - t0)
    return entries


def write_shipped_modes(path: Path | None = None, scenarios: Sequence[str] = SHIPPED_ASSEMBLY,
                        kinds: Sequence[str] = ("energy",)) -> Path:
    """Recompute and write the shipped segment-mode table (default :data:`modes.SHIPPED_FILE`)."""
    path = modes.SHIPPED_FILE if path is None else Path(path)
    entries = shipped_modes(scenarios, kinds)
    return atomic_write_json(path, {"version": modes.CACHE_VERSION, "kinds": list(kinds), "scenarios": list(scenarios),
                                    "made_by": "cps-lirl warmup --write-shipped-modes",
                                    "entries": dict(sorted(entries.items()))})


def warm_up(names: Sequence[str] = WARM_SCENARIOS, steps: int = 60) -> list[tuple[str, int, float]]:
    """:func:`play` each scenario (unknown names fail loudly, with the known ones, before anything is built);
    ``(name, steps played, seconds)`` each."""
    for name in names:
        SCENARIOS.entry(name)
    return [(name, *play(name, max(1, int(steps)))) for name in names]
