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

Each value is computed in float64 and rounded to float32 once.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from cps_lirl.domains.assembly.kernels import observation_buffer
from cps_lirl.errors import ConfigError

OBSERVATIONS = ("default", "portable")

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
    return spaces.Dict({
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


def portable_observation(s, K: int, ts: float) -> dict[str, np.ndarray]:  # noqa: N803
    """``portable`` (module docstring), in numpy."""
    J, R, T = s.job_next.shape[0], s.free_at.shape[0], s.started.shape[0]  # noqa: N806
    now = float(s.now)
    p = np.minimum(s.job_next, K) / K
    b = np.clip((s.job_ready - now) / ts, 0.0, 10.0)
    c = np.clip((s.free_at - now) / ts, 0.0, 10.0)
    parts = {
        "progress": (s.started.mean(), s.finished.mean()),
        "job_stage": (np.mean(p == 0), np.mean((p > 0) & (p < 0.5)), np.mean((p >= 0.5) & (p < 1)), np.mean(p >= 1)),
        "job_progress": (p.mean(), p.min(), p.max()),
        "job_busy": (b.mean(), b.max(), np.mean(b > 0)),
        "job_ready": (np.mean((p < 1) & (b == 0)),),
        "cells": (np.mean(s.running >= 0), np.mean(s.available), np.mean(s.pose == 0)),
        "cell_busy": (c.mean(), c.min(), c.max()),
        "clock": (min(max(now / (ts * T / R), 0.0), 10.0),),
        "jobs_per_cell": (min(J / (10.0 * R), 10.0),),
    }
    return {k: np.array(v, dtype=np.float64).astype(np.float32) for k, v in parts.items()}


def observe(name: str, s, K: int, ts: float) -> dict[str, np.ndarray]:  # noqa: N803
    """Observation ``name`` of the decision state ``s``."""
    return portable_observation(s, K, ts) if name == "portable" else default_observation(s, K, ts)


__all__ = ["OBSERVATIONS", "PORTABLE_PARTS", "check_observation", "default_observation", "observation_space",
           "observe", "portable_observation"]
