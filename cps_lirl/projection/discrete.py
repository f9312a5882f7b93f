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
    if idx.size == 0:
        return idx
    tasks = cands.tasks[idx]
    res = cands.resources[idx]
    # columns: one per free slot of each resource that appears among the feasible pairs
    slots = np.array([max(int(cands.slots.get(int(r), 0)), 0) for r in np.unique(res)], dtype=np.int64)
    res_ids = np.unique(res)
    keep = slots[np.searchsorted(res_ids, res)] > 0
    if not keep.any():
        return np.zeros(0, dtype=np.int64)
    idx, tasks, res = idx[keep], tasks[keep], res[keep]
    n_cols = int(slots.sum())
    if n_cols == 1 and not cands.allow_unassigned:
        # one free slot: the best feasible pair; ties go to the lowest index, as linear_sum_assignment's
        s1 = np.asarray(scores, dtype=np.float64)[idx]
        return idx[[int(np.argmax(s1))]]
    col_start = np.concatenate([[0], np.cumsum(slots)])[:-1]
    task_ids, row_of = np.unique(tasks, return_inverse=True)
    n_rows = len(task_ids)
    s = np.asarray(scores, dtype=np.float64)[idx]
    fast = _row_maxima_fit(tasks, res, s, res_ids, slots, cands.allow_unassigned)
    if fast is not None:
        return np.sort(idx[fast])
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


def _row_maxima_fit(tasks: np.ndarray, res: np.ndarray, s: np.ndarray, res_ids: np.ndarray, slots: np.ndarray,
                       allow_unassigned: bool) -> np.ndarray | None:
    """Exact shortcut: every task gets one of its best options, when those fit the free slots together.

    A task's options are its pairs (and, with ``allow_unassigned``, staying at score 0, preferred on a
    tie). The sum of the row maxima bounds every assignment's score, so an assignment that gives every
    task a row maximum is optimal (and of maximum cardinality without ``allow_unassigned``: every task
    is assigned). Tied best pairs (identical resources) are filled greedily, lowest resource first.
    Returns local pair indices, or None when the shortcut does not apply (then the full assignment runs).
    """
    if not allow_unassigned and len(np.unique(tasks)) > int(slots.sum()):
        return None  # more tasks than free slots: not every task can have its best option
    o = np.lexsort((res, -s, tasks))
    ts, ss = tasks[o], s[o]
    n = len(o)
    first_task = np.empty(n, dtype=bool)
    first_task[0] = True
    np.not_equal(ts[1:], ts[:-1], out=first_task[1:])
    start = np.flatnonzero(first_task)
    task_no = np.cumsum(first_task)
    best = ss[start][task_no - 1]
    is_best = ss == best  # the pairs achieving their task's maximum
    if allow_unassigned:
        is_best &= best > 0.0
    need = int(np.count_nonzero(ss[start] > 0.0)) if allow_unassigned else len(start)
    if need == 0:
        return np.zeros(0, dtype=np.int64)
    k_best = np.flatnonzero(is_best)
    task_of = task_no[k_best]
    r_of = np.searchsorted(res_ids, res[o[k_best]])
    free = slots.tolist()
    chosen: list[int] = []
    done = -1
    for k, t, r in zip(k_best.tolist(), task_of.tolist(), r_of.tolist()):
        if t == done or free[r] <= 0:
            continue
        free[r] -= 1
        chosen.append(int(o[k]))
        done = t
    if len(chosen) < need:
        return None
    return np.asarray(chosen, dtype=np.int64)
