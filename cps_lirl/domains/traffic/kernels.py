"""The traffic spec's compiled kernel: every candidate phase's max-red admissibility, green-time bounds and features.

:func:`phase_numbers` is :meth:`~cps_lirl.domains.traffic.spec.TrafficSpec.limits_reference` and
:meth:`~cps_lirl.domains.traffic.spec.TrafficSpec.phase_features_reference` in one ``njit`` call over the phase
table's arrays: at a decision point the reference spends most of its time in the max-red schedule's Python loop
(about 120 us of a 220 us projection on grid3x5), which runs at every decision of every light. The numbers are the
reference's to the bit (``tests/test_traffic_kernels.py``): the schedule picks the same program greens (the
reference compares bit masks in urgency order as integers; here the same order, link by link), the grid rounding is
the same expression, and the features' sums are sums of whole vehicle counts, exact in any order.
"""

from __future__ import annotations

import math

import numpy as np

from cps_lirl._jit import njit


@njit
def _up(x: float, d: float) -> float:
    return math.ceil(x / d - 1e-9) * d


@njit
def _down(x: float, d: float) -> float:
    return math.floor(x / d + 1e-9) * d


@njit
def phase_numbers(green: np.ndarray, served: np.ndarray, leaves: np.ndarray, cover_ptr: np.ndarray,
                  cover_idx: np.ndarray, phase_lanes: np.ndarray, vehicle: np.ndarray, link_in: np.ndarray,
                  link_out: np.ndarray, current: int, elapsed: float, now: float, red_since: np.ndarray,
                  green_now: np.ndarray, lane_queue: np.ndarray, lane_count: np.ndarray, out_count: np.ndarray,
                  switch_s: float, cycle_step: float, min_green: float, max_green: float, max_red: float,
                  decision_s: float):
    """``(ok, lb, ub, features)`` of every candidate phase (see the module doc and ``TrafficSpec.limits``).

    ``min_green`` .. ``decision_s`` are the light's rules (``PhaseTable.rules``; they scale the features too).
    ``cover_ptr`` / ``cover_idx``: for link ``j`` the program greens
    serving it, ``cover_idx[cover_ptr[j]:cover_ptr[j + 1]]`` in ``PhaseTable.cover``'s order.
    """
    k, n = green.shape
    inf = np.inf
    deadline = np.empty(n)
    for j in range(n):
        deadline[j] = now + max_red if green_now[j] else red_since[j] + max_red
    sw = np.zeros(k)
    if current >= 0:
        for p in range(k):
            sw[p] = switch_s if leaves[current, p] else 0.0
        sw[current] = 0.0
    lb = np.empty(k)
    ub = np.empty(k)
    gain_ok = np.empty(k, dtype=np.bool_)
    for p in range(k):
        m = inf
        for j in range(n):
            if green[p, j] and not green_now[j] and served[j] and deadline[j] < m:
                m = deadline[j]
        gain_ok[p] = m >= (now + sw[p]) - 1e-9
        lb[p] = _up(min_green + sw[p], decision_s) - sw[p]
        ub[p] = _down(max_green + sw[p], decision_s) - sw[p]
    if current >= 0:
        lb[current] = _up(min_green, decision_s)
        ub[current] = _down(max_green - elapsed, decision_s)
    # the earliest-deadline-first schedule after each phase: links in urgency order (rank 0 the earliest deadline)
    order = np.argsort(deadline, kind="mergesort")
    wait = np.empty(n, dtype=np.bool_)
    slack = np.empty(k)
    for p in range(k):
        e_min = (now + sw[p]) + lb[p]
        for r in range(n):
            j = order[r]
            wait[r] = served[j] and not green[p, j]
        kk, sl, r0 = 0, inf, 0
        while True:
            while r0 < n and not wait[r0]:
                r0 += 1
            if r0 == n:
                break
            j = order[r0]  # the most urgent link still waiting
            v = deadline[j] - ((e_min + kk * cycle_step) + switch_s)
            if v < sl:
                sl = v
            # of the program greens serving j, the one whose waiting links come first in urgency order
            best = cover_idx[cover_ptr[j]]
            for c in range(cover_ptr[j] + 1, cover_ptr[j + 1]):
                q = cover_idx[c]
                for r in range(r0, n):
                    if wait[r]:
                        a, b = green[best, order[r]], green[q, order[r]]
                        if a != b:
                            if b:
                                best = q
                            break
            for r in range(r0, n):
                if green[best, order[r]]:
                    wait[r] = False
            kk += 1
        slack[p] = sl
    ok = np.empty(k, dtype=np.bool_)
    for p in range(k):
        if math.isfinite(slack[p]):
            ub[p] = min(ub[p], lb[p] + _down(slack[p], decision_s))
        ok[p] = gain_ok[p] and slack[p] >= -1e-9 and ub[p] >= lb[p] - 1e-9
        ub[p] = max(ub[p], lb[p])
    # features (TrafficSpec.phase_features_reference's columns)
    n_in = lane_queue.shape[0]
    total_q, total_press = 0.0, 0.0
    for i in range(n_in):
        total_q += lane_queue[i]
    press_link = np.zeros(n)
    for j in range(n):
        if vehicle[j]:
            press_link[j] = lane_count[link_in[j]] - out_count[link_out[j]]
        total_press += abs(press_link[j])
    feats = np.empty((k, 6))
    span = max(max_green - min_green, 1.0)
    for p in range(k):
        q, pr, age, cnt = 0.0, 0.0, 0.0, 0
        for i in range(n_in):
            q += phase_lanes[p, i] * lane_queue[i]
        for j in range(n):
            if green[p, j]:
                pr += press_link[j]
                cnt += 1
                a = 0.0 if green_now[j] else now - red_since[j]
                if a > age:
                    age = a
        vals = (q / max(1.0, total_q), pr / (1.0 + total_press), 1.0 if p == current else 0.0,
                age / max_red, (ub[p] - lb[p]) / span, cnt / n)
        for c in range(6):
            feats[p, c] = min(max(vals[c], -1.0), 1.0)
    return ok, lb, ub, feats
