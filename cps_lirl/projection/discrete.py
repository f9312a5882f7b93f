"""Discrete projection: the best feasible assignment of tasks to resource slots.

Scores ``u = features @ w`` are decoded from the latent's discrete part ``w``.  Feasible pairs are
those every declared discrete constraint admits; at one decision point each task takes at most one
resource and each resource at most its free slots.  Maximising the summed score over that set is
a linear assignment (``scipy.optimize.linear_sum_assignment``); several idle resources are assigned
together, never "first pair first".

Without ``allow_unassigned`` the assignment has maximum cardinality first (every free slot that
can be filled is filled: a non-delay decision), then maximum score.  With it, each task also has a
zero-score "stay" option, so a pair is chosen only when its score is positive.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

from cps_lirl.logic.spec import Candidates

#: up to this many feasible pairs :func:`assign` runs its plain-Python path first
SMALL = 64


def assign(cands: Candidates, feasible: np.ndarray, scores: np.ndarray) -> np.ndarray:
    """Indices (into ``cands``) of the chosen pairs.

    Args:
        cands: the decision point's candidate pairs and free slots.
        feasible: boolean mask of pairs admitted by every discrete constraint.
        scores: finite score per pair.

    Returns:
        ``(k,)`` int array of chosen candidate indices, feasible by construction.
    """
    idx = np.flatnonzero(feasible)
    if idx.size == 0 or not cands.slots:
        return np.zeros(0, dtype=np.int64)
    if idx.size <= SMALL:
        fast = _assign_small(cands, idx, scores)
        if fast is not None:
            return fast
    res = cands.resources[idx]
    # free slots of every pair's resource, from a dense table over the resource ids (resources absent
    # from ``slots`` have none; negative counts count as none)
    n_map = len(cands.slots)
    keys = np.fromiter(cands.slots.keys(), np.int64, n_map)
    vals = np.maximum(np.fromiter(cands.slots.values(), np.int64, n_map), 0)  # truncates like int()
    lo = min(int(min(cands.slots)), 0)
    size = int(max(cands.slots)) - lo + 2  # the last entry stays 0: every resource outside the table
    free = np.zeros(size, dtype=np.int64)
    free[keys - lo] = vals
    r_pos = np.minimum(np.maximum(res - lo, -1), size - 1)
    keep = free[r_pos] > 0
    if not keep.all():
        if not keep.any():
            return np.zeros(0, dtype=np.int64)
        idx, res, r_pos = idx[keep], res[keep], r_pos[keep]
    tasks = cands.tasks[idx]
    s = np.asarray(scores, dtype=np.float64)[idx]
    if not cands.allow_unassigned:
        used = np.zeros(free.shape[0], dtype=bool)
        used[r_pos] = True
        if int(free[used].sum()) == 1:
            # one free slot: the best feasible pair; ties go to the lowest index, as linear_sum_assignment's
            return idx[[int(np.argmax(s))]]
    fast = _row_maxima_fit(tasks, r_pos, s, free, cands.allow_unassigned)
    if fast is not None:
        return np.sort(idx[fast])
    # the full assignment: columns are the free slots of every resource among the feasible pairs
    res_ids = np.unique(res)
    slots = free[res_ids - lo]
    n_cols = int(slots.sum())
    col_start = np.concatenate([[0], np.cumsum(slots)])[:-1]
    task_ids, row_of = np.unique(tasks, return_inverse=True)
    n_rows = len(task_ids)
    big = 1.0 + 4.0 * (float(np.sum(np.abs(s))) + 1.0)
    cost = np.full((n_rows, n_cols), big)
    owner = np.full((n_rows, n_cols), -1, dtype=np.int64)
    # each (task, resource) pair fills every free slot column of its resource
    r_pos = np.searchsorted(res_ids, res)
    reps = slots[r_pos]
    pair_rep = np.repeat(np.arange(len(idx)), reps)
    offs = np.arange(len(pair_rep)) - np.repeat(np.cumsum(reps) - reps, reps)
    cols = col_start[r_pos][pair_rep] + offs
    cost[row_of[pair_rep], cols] = -s[pair_rep]
    owner[row_of[pair_rep], cols] = idx[pair_rep]
    if cands.allow_unassigned:
        stay = np.full((n_rows, n_rows), big)
        np.fill_diagonal(stay, 0.0)
        cost = np.hstack([cost, stay])
        owner = np.hstack([owner, np.full((n_rows, n_rows), -1, dtype=np.int64)])
    rows, cols = linear_sum_assignment(cost)
    chosen = owner[rows, cols]
    keep = (chosen >= 0) & (cost[rows, cols] < big)
    return np.sort(chosen[keep])


def _assign_small(cands: Candidates, idx: np.ndarray, scores: np.ndarray) -> np.ndarray | None:
    """:func:`assign` for a few feasible pairs, in plain Python (numpy's per-call cost dominates there).

    The same decisions as the array path: pairs onto resources without a free slot are dropped; without
    ``allow_unassigned`` a single free slot takes the best pair (lowest index on a tie); otherwise the
    row-maxima shortcut of :func:`_row_maxima_fit` (tasks in increasing order, each its best pair, ties to
    the lowest resource, only where a slot is left).  Returns None where the full assignment must run.
    """
    slots = cands.slots
    il = idx.tolist()
    tl = cands.tasks[idx].tolist()
    rl = cands.resources[idx].tolist()
    sl = np.asarray(scores, dtype=np.float64)[idx].tolist()
    allow = cands.allow_unassigned
    left: dict[int, int] = {}
    # one pass: drop pairs onto resources without a free slot; keep each task's best score and its pairs
    # at that score (in candidate order; sorted by resource below); and the overall best pair
    best: dict[int, float] = {}
    at_best: dict[int, list[tuple[int, int]]] = {}
    top = -1
    for k, r in enumerate(rl):
        n = left.get(r)
        if n is None:
            n = left[r] = max(int(slots.get(r, 0)), 0)
        if n <= 0:
            continue
        if top < 0 or sl[k] > sl[top]:
            top = k
        t, sc = tl[k], sl[k]
        b = best.get(t)
        if b is None or sc > b:
            best[t] = sc
            at_best[t] = [(r, k)]
        elif sc == b:
            at_best[t].append((r, k))
    if top < 0:
        return np.zeros(0, dtype=np.int64)
    n_slots = sum(n for n in left.values() if n > 0)  # free slots of the resources among the kept pairs
    if not allow and n_slots == 1:
        return np.array([il[top]], dtype=np.int64)
    if not allow and len(best) > n_slots:
        return None
    chosen: list[int] = []
    need = 0
    for t in sorted(best):
        if allow and not best[t] > 0.0:
            continue
        need += 1
        for r, k in sorted(at_best[t]):
            if left[r] > 0:
                left[r] -= 1
                chosen.append(il[k])
                break
    if len(chosen) < need:
        return None
    chosen.sort()
    return np.array(chosen, dtype=np.int64)


def _row_maxima_fit(tasks: np.ndarray, r_pos: np.ndarray, s: np.ndarray, free: np.ndarray,
                    allow_unassigned: bool) -> np.ndarray | None:
    """Exact shortcut: every task gets one of its best options, when those fit the free slots together.

    A task's options are its pairs (and, with ``allow_unassigned``, staying at score 0, preferred on a
    tie). The sum of the row maxima bounds every assignment's score, so an assignment that gives every
    task a row maximum is optimal (and of maximum cardinality without ``allow_unassigned``: every task
    is assigned). Tied best pairs (identical resources) are filled greedily, lowest resource first.
    ``r_pos`` is each pair's position in ``free`` (free slots per resource, ordered like the resource ids).
    Returns local pair indices, or None when the shortcut does not apply (then the full assignment runs).
    """
    o = np.lexsort((r_pos, -s, tasks))
    ts, ss = tasks[o], s[o]
    n = len(o)
    first_task = np.empty(n, dtype=bool)
    first_task[0] = True
    np.not_equal(ts[1:], ts[:-1], out=first_task[1:])
    start = np.flatnonzero(first_task)
    if not allow_unassigned:
        used = np.zeros(free.shape[0], dtype=bool)
        used[r_pos] = True
        if len(start) > int(free[used].sum()):
            return None  # more tasks than free slots: not every task can have its best option
    task_no = np.cumsum(first_task)
    best = ss[start][task_no - 1]
    is_best = ss == best  # the pairs achieving their task's maximum
    if allow_unassigned:
        is_best &= best > 0.0
    need = int(np.count_nonzero(ss[start] > 0.0)) if allow_unassigned else len(start)
    if need == 0:
        return np.zeros(0, dtype=np.int64)
    k_best = np.flatnonzero(is_best)
    left = free.tolist()
    chosen: list[int] = []
    done = -1
    for k, t, r in zip(k_best.tolist(), task_no[k_best].tolist(), r_pos[o[k_best]].tolist()):
        if t == done or left[r] <= 0:
            continue
        left[r] -= 1
        chosen.append(int(o[k]))
        done = t
    if len(chosen) < need:
        return None
    return np.asarray(chosen, dtype=np.int64)
