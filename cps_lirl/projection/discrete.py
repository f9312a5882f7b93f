"""Discrete projection: the best feasible assignment of tasks to resource slots.

Scores ``u = features @ w`` are decoded from the latent's discrete part ``w``.  Feasible pairs are
those every declared discrete constraint admits; at one decision point each task takes at most one
resource and each resource at most its free slots.  Maximising the summed score over that set is
a linear assignment (``scipy.optimize.linear_sum_assignment``); several idle resources are assigned
together, never "first pair first".

Without ``allow_unassigned`` the assignment has maximum cardinality first (every free slot that
can be filled is filled: a non-delay decision), then maximum score.  With it, each task also has a
zero-score "stay" option, so a pair is chosen only when its score is positive.

Most decision points never need the full assignment: when every task can take one of its best
options at once, that choice is optimal (the sum of the row maxima bounds every assignment). A compiled
kernel (:func:`_best_options`) tries that first, in one pass over the feasible pairs; only where it
does not apply is the cost matrix built and ``linear_sum_assignment`` run.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

from cps_lirl._jit import njit
from cps_lirl.logic.spec import Candidates, SlotTable, as_vector

#: whether :func:`assign` tries the compiled best-options shortcut first (the tests switch it off to compare)
SHORTCUT = True


def slot_table(cands: Candidates) -> tuple[np.ndarray, np.ndarray]:
    """The free slots of ``cands`` as two int arrays ``(resources, counts)`` (counts truncated like ``int()``)."""
    if type(cands.slots) is SlotTable:
        return cands.slots.resources, cands.slots.counts
    n_map = len(cands.slots)
    return (np.fromiter(cands.slots.keys(), np.int64, n_map), np.fromiter(cands.slots.values(), np.int64, n_map))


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
    keys, vals = slot_table(cands)
    scores = as_vector(scores)
    if SHORTCUT:
        chosen, done = _best_options(idx, cands.tasks, cands.resources, scores, keys, vals,
                                     bool(cands.allow_unassigned))
        if done:
            return chosen
    return full_assignment(cands, idx, scores, keys, vals)


def full_assignment(cands: Candidates, idx: np.ndarray, scores: np.ndarray, keys: np.ndarray,
                    vals: np.ndarray) -> np.ndarray:
    """The optimal assignment by ``linear_sum_assignment`` over the feasible pairs ``idx`` (:func:`assign`
    without the shortcut; ``keys``/``vals`` from :func:`slot_table`)."""
    if idx.size == 0 or keys.size == 0:
        return np.zeros(0, dtype=np.int64)
    # free slots of every pair's resource, from a dense table over the resource ids (resources absent
    # from ``slots`` have none; negative counts count as none)
    res = cands.resources[idx]
    vals = np.maximum(vals, 0)
    lo = min(int(keys.min()), 0)
    size = int(keys.max()) - lo + 2  # the last entry stays 0: every resource outside the table
    free = np.zeros(size, dtype=np.int64)
    free[keys - lo] = vals
    r_pos = np.minimum(np.maximum(res - lo, -1), size - 1)
    keep = free[r_pos] > 0
    if not keep.all():
        if not keep.any():
            return np.zeros(0, dtype=np.int64)
        idx, res = idx[keep], res[keep]
    tasks = cands.tasks[idx]
    s = np.asarray(scores, dtype=np.float64)[idx]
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


@njit
def scored_choice(feasible: np.ndarray, tasks: np.ndarray, resources: np.ndarray, features: np.ndarray,
                  w: np.ndarray, scores_in: np.ndarray, keys: np.ndarray, vals: np.ndarray, allow_unassigned: bool,
                  shortcut: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray, bool]:
    """The compiled front of an assignment from a latent: ``(idx, scores, chosen, done)``.

    ``idx`` are the feasible pairs; ``scores`` is ``scores_in`` when it has one entry per pair, else
    ``features @ w`` on the feasible pairs (0 elsewhere; each row summed left to right); ``chosen, done``
    are :func:`_best_options` (``done`` False without ``shortcut``: then, as when the shortcut does not apply,
    :func:`full_assignment` of ``idx`` and ``scores`` is the answer).
    """
    n = feasible.shape[0]
    idx = np.flatnonzero(feasible)
    if scores_in.shape[0] == n:
        scores = scores_in
    else:
        scores = np.zeros(n)
        for k in idx:
            s = 0.0
            for j in range(w.shape[0]):
                s += features[k, j] * w[j]
            scores[k] = s
    if idx.shape[0] == 0 or keys.shape[0] == 0:
        return idx, scores, np.zeros(0, dtype=np.int64), True
    if not shortcut:
        return idx, scores, np.zeros(0, dtype=np.int64), False
    chosen, done = _best_options(idx, tasks, resources, scores, keys, vals, allow_unassigned)
    return idx, scores, chosen, done


@njit
def _best_options(idx: np.ndarray, tasks: np.ndarray, resources: np.ndarray, scores: np.ndarray, keys: np.ndarray,
                  vals: np.ndarray, allow_unassigned: bool) -> tuple[np.ndarray, bool]:
    """The exact shortcut of :func:`assign`: ``(chosen candidate indices, True)``, or ``(_, False)`` where the
    full assignment must run.

    Pairs onto a resource without a free slot (absent from ``keys``/``vals``, or a count <= 0) are
    dropped. Without ``allow_unassigned`` a single free slot takes the best pair (the lowest index on a
    tie, as ``linear_sum_assignment``). Otherwise every task, in increasing order, takes one of its best
    pairs (ties to the lowest resource that still has a slot), and with ``allow_unassigned`` only a task
    whose best score is positive (staying scores 0 and wins a tie). The result is optimal when every task
    that should be served is served (the row maxima are then reached together); without
    ``allow_unassigned`` more tasks than free slots, or a task left without a slot, returns False.
    """
    lo = 0
    hi = 0
    for i in range(keys.shape[0]):
        lo = min(lo, keys[i])
        hi = max(hi, keys[i])
    size = hi - lo + 2  # the last entry stays 0: every resource outside the table
    free = np.zeros(size, dtype=np.int64)
    for i in range(keys.shape[0]):
        free[keys[i] - lo] = max(vals[i], 0)
    n = idx.shape[0]
    kept = np.empty(n, dtype=np.int64)
    pos = np.empty(n, dtype=np.int64)
    used = np.zeros(size, dtype=np.bool_)
    n_kept = 0
    top = -1
    for j in range(n):
        k = idx[j]
        p = resources[k] - lo
        if p < 0 or p >= size:
            p = size - 1
        if free[p] <= 0:
            continue
        kept[n_kept] = k
        pos[n_kept] = p
        n_kept += 1
        used[p] = True
        if top < 0 or scores[k] > scores[top]:
            top = k
    none = np.zeros(0, dtype=np.int64)
    if n_kept == 0:
        return none, True
    n_slots = 0
    for p in range(size):
        if used[p]:
            n_slots += free[p]
    if not allow_unassigned and n_slots == 1:
        out = np.empty(1, dtype=np.int64)
        out[0] = top
        return out, True
    kept = kept[:n_kept]
    pos = pos[:n_kept]
    order = np.argsort(tasks[kept], kind="mergesort")
    n_tasks = 0
    for j in range(n_kept):
        if j == 0 or tasks[kept[order[j]]] != tasks[kept[order[j - 1]]]:
            n_tasks += 1
    if not allow_unassigned and n_tasks > n_slots:
        return none, False
    chosen = np.empty(n_tasks, dtype=np.int64)
    n_chosen = 0
    need = 0
    j = 0
    while j < n_kept:
        t = tasks[kept[order[j]]]
        e = j
        best = scores[kept[order[j]]]
        while e < n_kept and tasks[kept[order[e]]] == t:
            best = max(best, scores[kept[order[e]]])
            e += 1
        if allow_unassigned and not best > 0.0:
            j = e
            continue
        need += 1
        pick = -1
        for q in range(j, e):
            u = order[q]
            k = kept[u]
            if scores[k] != best or free[pos[u]] <= 0:
                continue
            if pick < 0 or pos[u] < pos[pick] or (pos[u] == pos[pick] and k < kept[pick]):
                pick = u
        if pick >= 0:
            free[pos[pick]] -= 1
            chosen[n_chosen] = kept[pick]
            n_chosen += 1
        j = e
    if n_chosen < need:
        return none, False
    return np.sort(chosen[:n_chosen]), True
