"""The assembly step's small per-decision array work, compiled (see :mod:`cps_lirl._jit`).

Each kernel here replaces a handful of numpy calls that ran at every decision point (each call costs about a
microsecond, more than its arithmetic); each computes exactly what its numpy definition does, element by element
and in the same order, so its results are bit-identical (``tests/test_assembly_kernels.py`` checks each against
its reference, kept beside it):

* :func:`candidate_arrays`: the candidate pairs and their features of
  :meth:`~cps_lirl.domains.assembly.spec.AssemblySpec.candidates` (reference: ``candidates_reference``):
  every unfinished job's next operation ``t = j K + job_next[j]`` on every workcell with a free slot, job-major,
  with the features ``1``, ``(K - op) / K``, ``-T_min / t_scale``, ``-E_fast / e_scale`` (tabulated),
  ``clip(now - job_ready[j], 0, 5 t_scale) / (5 t_scale)``, ``clip(now - idle_since[r], 0, 5 t_scale) /
  (5 t_scale)`` and ``op / max(K - 1, 1)``;
* :func:`observation_buffer`: the observation of :meth:`~cps_lirl.domains.assembly.env.AssemblyEnv._obs`
  (reference: :func:`observation_reference`), its six parts packed in one float32 buffer.
"""

from __future__ import annotations

import numpy as np

from cps_lirl._jit import njit


@njit
def candidate_arrays(job_next: np.ndarray, K: int, load: np.ndarray, capacity: np.ndarray, pose: np.ndarray,
                     feat_time: np.ndarray, feat_energy: np.ndarray, now: float, job_ready: np.ndarray,
                     idle_since: np.ndarray, span: float):
    """``(tasks, resources, features, free slots per workcell)`` of the candidates at a decision point (see the
    module docstring); ``span`` is ``5 t_scale``, ``feat_time`` / ``feat_energy`` the ``(R, K + 1, K)`` tables of
    features 2 and 3 by (workcell, pose, operation)."""
    J, R = job_next.shape[0], load.shape[0]
    nj = 0
    for j in range(J):
        if job_next[j] < K:
            nj += 1
    nf = 0
    for r in range(R):
        if load[r] < capacity[r]:
            nf += 1
    n = nj * nf
    tasks = np.empty(n, dtype=np.int64)
    res = np.empty(n, dtype=np.int64)
    feats = np.empty((n, 7))
    slots = np.empty(R, dtype=np.int64)
    for r in range(R):
        slots[r] = capacity[r] - load[r]
    i = 0
    for j in range(J):
        op = job_next[j]
        if op >= K:
            continue
        t = j * K + op
        f1 = (K - op) / K
        f6 = op / max(K - 1, 1)
        f4 = min(max(now - job_ready[j], 0.0), span) / span
        for r in range(R):
            if not load[r] < capacity[r]:
                continue
            p = pose[r]
            tasks[i] = t
            res[i] = r
            feats[i, 0] = 1.0
            feats[i, 1] = f1
            feats[i, 2] = feat_time[r, p, op]
            feats[i, 3] = feat_energy[r, p, op]
            feats[i, 4] = f4
            feats[i, 5] = min(max(now - idle_since[r], 0.0), span) / span
            feats[i, 6] = f6
            i += 1
    return tasks, res, feats, slots


@njit
def observation_buffer(job_next: np.ndarray, K: int, job_ready: np.ndarray, now: float, ts: float,
                       free_at: np.ndarray, pose: np.ndarray, available: np.ndarray, started: np.ndarray) -> np.ndarray:
    """The observation's parts in one float32 buffer: ``job_progress`` (J), ``job_busy`` (J), ``cell_busy`` (R),
    ``cell_pose`` (R), ``cell_available`` (R), ``progress`` (1), each value computed in float64 as the numpy
    definition does and rounded to float32 once."""
    J, R, T = job_next.shape[0], free_at.shape[0], started.shape[0]
    out = np.empty(2 * J + 3 * R + 1, dtype=np.float32)
    for j in range(J):
        out[j] = np.float32(min(job_next[j], K) / K)
        out[J + j] = np.float32(min(max((job_ready[j] - now) / ts, 0.0), 10.0))
    o = 2 * J
    for r in range(R):
        out[o + r] = np.float32(min(max((free_at[r] - now) / ts, 0.0), 10.0))
        out[o + R + r] = np.float32(pose[r] / K)
        out[o + 2 * R + r] = np.float32(1.0 if available[r] else 0.0)
    c = 0
    for t in range(T):
        if started[t]:
            c += 1
    out[o + 3 * R] = np.float32(c / T)
    return out


def observation_reference(s, K: int, ts: float) -> dict[str, np.ndarray]:
    """The observation of an :class:`~cps_lirl.domains.assembly.spec.AssemblyState` in numpy (the definition
    :func:`observation_buffer` computes, kept for the equality test)."""
    job_busy = np.clip((s.job_ready - s.now) / ts, 0.0, 10.0)
    return {
        "job_progress": (np.minimum(s.job_next, K) / K).astype(np.float32),
        "job_busy": job_busy.astype(np.float32),
        "cell_busy": np.clip((s.free_at - s.now) / ts, 0.0, 10.0).astype(np.float32),
        "cell_pose": (s.pose / K).astype(np.float32),
        "cell_available": s.available.astype(np.float32),
        "progress": np.array([s.started.mean()], dtype=np.float32),
    }
