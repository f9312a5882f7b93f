"""Observations of the assembly env, chosen by name (``--env-opt observation=NAME``), built from the decision
state (:class:`~cps_lirl.domains.assembly.spec.AssemblyState`). Times are on the env's time scale ``ts`` (the
spec's ``t_scale``: the mean time-optimal operation duration); ``J`` jobs, ``R`` workcells, ``K`` operations per job,
``T = J K`` tasks, ``p_j = min(job_next_j, K) / K`` (operations of job ``j`` started over ``K``),
``b_j = clip((job_ready_j - now) / ts, 0, 10)`` (time until job ``j``'s running operation ends) and
``c_r = clip((free_at_r - now) / ts, 0, 10)`` (time until workcell ``r`` is free).

``default`` (one entry per job and per workcell; the spaces depend on ``J`` and ``R``): ``job_progress`` (J,)
``p_j``; ``job_busy`` (J,) ``b_j``; ``cell_busy`` (R,) ``c_r``; ``cell_pose`` (R,) index of the pose the arm(s) stand
at / K; ``cell_available`` (R,) 1 if the workcell is up; ``progress`` (1,) share of the tasks started. One compiled
call (:func:`~cps_lirl.domains.assembly.kernels.observation_buffer`), its parts views of one buffer; equal to its
numpy definition :func:`~cps_lirl.domains.assembly.kernels.observation_reference`.

``repair`` (for breakdowns, ``breakdown_p > 0``): ``default``'s parts plus ``cell_repair`` (R,)
``clip((repair_until_r - now) / ts, 0, 10)``, the time until workcell ``r``'s repair ends (0 while it is up).
``default`` shows *that* a workcell is down (``cell_available``) but not for how long: a down workcell's
``cell_busy`` is 0 (its interrupted operation freed it). The dynamics are the same under every observation (a
seeded episode with the same actions plays the same schedule).

``portable``: 21 numbers whatever ``J``, ``R`` and ``K`` (pooled summaries; nothing indexed by job, workcell or
operation), so that one policy acts on every instance of a family (``assembly/family``) and on files it never saw
(``cps-lirl evaluate RUN --scenario FILE``); the action side is already size-free (``AssemblySpec.latent_dim``).
In order:

* ``progress`` (2,): share of the ``T`` tasks started; share finished;
* ``job_stage`` (4,): share of the jobs with ``p_j = 0`` (not started), ``0 < p_j < 1/2``, ``1/2 <= p_j < 1``,
  ``p_j = 1`` (every operation started); they sum to 1;
* ``job_progress`` (3,): mean, min and max over the jobs of ``p_j``;
* ``job_busy`` (3,): mean and max over the jobs of ``b_j`` (in ``[0, 10]``); share of the jobs with ``b_j > 0``;
* ``job_ready`` (1,): share of the jobs waiting for a workcell (``p_j < 1`` and ``b_j = 0``: the next operation
  can start now);
* ``cells`` (3,): share of the workcells running an operation; share available (not broken down); share with
  the arm(s) at home (pose 0);
* ``cell_busy`` (3,): mean, min and max over the workcells of ``c_r`` (in ``[0, 10]``);
* ``clock`` (1,): ``clip(now / (ts T / R), 0, 10)``, the clock over the nominal makespan (each workcell running its
  share ``T / R`` of the tasks at one time scale each);
* ``jobs_per_cell`` (1,): ``clip(J / (10 R), 0, 10)``, the jobs per workcell over 10.

Each value is computed in float64 and rounded to float32 once: one compiled call (:func:`portable_buffer`, its parts
views of one buffer: about 5 us a call against 55 us for the numpy definition, J10R3 and J100R5, load average
1.9 on 2 cores), bit-identical to the numpy definition
:func:`portable_reference` (``tests/test_assembly_family.py``): shares are counts over ``J``, ``R`` or ``T``, the mean
job progress is ``sum_j min(job_next_j, K) / (K J)``, the mean busy times are summed job by job (workcell by
workcell) in order.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from cps_lirl._jit import njit
from cps_lirl.domains.assembly.kernels import observation_buffer
from cps_lirl.errors import ConfigError

OBSERVATIONS = ("default", "portable", "repair")

#: ``portable``'s parts and their upper bounds (every lower bound is 0)
PORTABLE_PARTS: tuple[tuple[str, tuple[float, ...]], ...] = (
    ("progress", (1.0, 1.0)),
    ("job_stage", (1.0, 1.0, 1.0, 1.0)),
    ("job_progress", (1.0, 1.0, 1.0)),
    ("job_busy", (10.0, 10.0, 1.0)),
    ("job_ready", (1.0,)),
    ("cells", (1.0, 1.0, 1.0)),
    ("cell_busy", (10.0, 10.0, 10.0)),
    ("clock", (10.0,)),
    ("jobs_per_cell", (10.0,)),
)


def check_observation(name: str, where: str = "env") -> str:
    if name not in OBSERVATIONS:
        raise ConfigError(where, "observation", f"is {name!r}", OBSERVATIONS)
    return name


def observation_space(name: str, J: int, R: int) -> spaces.Dict:  # noqa: N803 (the docstring's sizes)
    """The ``Dict`` space of observation ``name`` for ``J`` jobs and ``R`` workcells (``portable``: the same for
    every ``J`` and ``R``)."""
    if check_observation(name) == "portable":
        return spaces.Dict({k: spaces.Box(np.zeros(len(hi), np.float32), np.array(hi, np.float32), dtype=np.float32)
                            for k, hi in PORTABLE_PARTS})
    repair = {"cell_repair": spaces.Box(0.0, 10.0, (R,), np.float32)} if name == "repair" else {}
    return spaces.Dict({**repair,
        "job_progress": spaces.Box(0.0, 1.0, (J,), np.float32),
        "job_busy": spaces.Box(0.0, 10.0, (J,), np.float32),
        "cell_busy": spaces.Box(0.0, 10.0, (R,), np.float32),
        "cell_pose": spaces.Box(0.0, 1.0, (R,), np.float32),
        "cell_available": spaces.Box(0.0, 1.0, (R,), np.float32),
        "progress": spaces.Box(0.0, 1.0, (1,), np.float32),
    })


def default_observation(s, K: int, ts: float) -> dict[str, np.ndarray]:  # noqa: N803
    """``default`` (module docstring), one compiled call."""
    J, R = s.job_next.shape[0], s.free_at.shape[0]  # noqa: N806
    buf = observation_buffer(s.job_next, K, s.job_ready, float(s.now), ts, s.free_at, s.pose, s.available, s.started)
    o = 2 * J
    return {"job_progress": buf[:J], "job_busy": buf[J:o], "cell_busy": buf[o:o + R],
            "cell_pose": buf[o + R:o + 2 * R], "cell_available": buf[o + 2 * R:o + 3 * R], "progress": buf[o + 3 * R:]}


@njit
def portable_buffer(job_next: np.ndarray, K: int, job_ready: np.ndarray, now: float, ts: float,  # noqa: N803
                    free_at: np.ndarray, pose: np.ndarray, available: np.ndarray, running: np.ndarray,
                    started: np.ndarray, finished: np.ndarray) -> np.ndarray:
    """``portable``'s 21 entries in the order of :data:`PORTABLE_PARTS` (module docstring), one float32 buffer."""
    J, R, T = job_next.shape[0], free_at.shape[0], started.shape[0]  # noqa: N806
    n_started, n_finished = 0, 0
    for t in range(T):
        if started[t]:
            n_started += 1
        if finished[t]:
            n_finished += 1
    st0, st1, st2, st3, busy, ready, ops = 0, 0, 0, 0, 0, 0, 0
    pmin, pmax, bsum, bmax = 1.0, 0.0, 0.0, 0.0
    for j in range(J):
        k = min(job_next[j], K)
        ops += k
        p = k / K
        b = min(max((job_ready[j] - now) / ts, 0.0), 10.0)
        if p == 0:
            st0 += 1
        elif p < 0.5:
            st1 += 1
        elif p < 1:
            st2 += 1
        else:
            st3 += 1
        pmin, pmax = min(pmin, p), max(pmax, p)
        bsum += b
        bmax = max(bmax, b)
        if b > 0:
            busy += 1
        elif p < 1:
            ready += 1
    n_run, n_up, n_home = 0, 0, 0
    csum, cmin, cmax = 0.0, 10.0, 0.0
    for r in range(R):
        c = min(max((free_at[r] - now) / ts, 0.0), 10.0)
        csum += c
        cmin, cmax = min(cmin, c), max(cmax, c)
        if running[r] >= 0:
            n_run += 1
        if available[r]:
            n_up += 1
        if pose[r] == 0:
            n_home += 1
    vals = (n_started / T, n_finished / T, st0 / J, st1 / J, st2 / J, st3 / J, ops / (K * J), pmin, pmax, bsum / J,
            bmax, busy / J, ready / J, n_run / R, n_up / R, n_home / R, csum / R, cmin, cmax,
            min(max(now / (ts * T / R), 0.0), 10.0), min(J / (10.0 * R), 10.0))
    out = np.empty(21, dtype=np.float32)
    for i in range(21):
        out[i] = np.float32(vals[i])
    return out


def portable_observation(s, K: int, ts: float) -> dict[str, np.ndarray]:  # noqa: N803
    """``portable`` (module docstring), one compiled call, its parts views of one buffer."""
    buf = portable_buffer(s.job_next, K, s.job_ready, float(s.now), ts, s.free_at, s.pose, s.available, s.running,
                          s.started, s.finished)
    out, o = {}, 0
    for k, hi in PORTABLE_PARTS:
        out[k] = buf[o:o + len(hi)]
        o += len(hi)
    return out


def portable_reference(s, K: int, ts: float) -> dict[str, np.ndarray]:  # noqa: N803
    """``portable`` in numpy (the definition :func:`portable_buffer` computes, kept for the equality test)."""
    J, R, T = s.job_next.shape[0], s.free_at.shape[0], s.started.shape[0]  # noqa: N806
    now = float(s.now)
    k = np.minimum(s.job_next, K)
    p = k / K
    b = np.clip((s.job_ready - now) / ts, 0.0, 10.0)
    c = np.clip((s.free_at - now) / ts, 0.0, 10.0)
    parts = {
        "progress": (np.count_nonzero(s.started) / T, np.count_nonzero(s.finished) / T),
        "job_stage": tuple(np.count_nonzero(m) / J for m in (p == 0, (p > 0) & (p < 0.5), (p >= 0.5) & (p < 1), p >= 1)),
        "job_progress": (int(k.sum()) / (K * J), p.min(), p.max()),
        "job_busy": (sum(b.tolist()) / J, b.max(), np.count_nonzero(b > 0) / J),
        "job_ready": (np.count_nonzero((p < 1) & (b == 0)) / J,),
        "cells": (np.count_nonzero(s.running >= 0) / R, np.count_nonzero(s.available) / R,
                  np.count_nonzero(s.pose == 0) / R),
        "cell_busy": (sum(c.tolist()) / R, c.min(), c.max()),
        "clock": (min(max(now / (ts * T / R), 0.0), 10.0),),
        "jobs_per_cell": (min(J / (10.0 * R), 10.0),),
    }
    return {key: np.array(v, dtype=np.float64).astype(np.float32) for key, v in parts.items()}


def repair_observation(s, K: int, ts: float, repair_until: np.ndarray) -> dict[str, np.ndarray]:  # noqa: N803
    """``repair`` (module docstring): ``default`` plus ``cell_repair`` from the env's repair ends (``inf``: up)."""
    left = np.where(np.isfinite(repair_until), repair_until - float(s.now), 0.0)
    return {**default_observation(s, K, ts), "cell_repair": np.clip(left / ts, 0.0, 10.0).astype(np.float32)}


def observe(name: str, s, K: int, ts: float,  # noqa: N803
            repair_until: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Observation ``name`` of the decision state ``s`` (``repair`` reads the env's ``repair_until``, per workcell the
    time its repair ends, ``inf`` while it is up)."""
    if name == "portable":
        return portable_observation(s, K, ts)
    if name == "repair":
        return repair_observation(s, K, ts, repair_until)
    return default_observation(s, K, ts)


__all__ = ["OBSERVATIONS", "PORTABLE_PARTS", "check_observation", "default_observation", "observation_space",
           "observe", "portable_buffer", "portable_observation", "portable_reference", "repair_observation"]
