"""Reusable discrete constraints over a task/resource state.

The constraints read plain arrays from the state object by attribute name, so any domain whose
state carries them can declare the constraint without new code:

=================  ==========================================================================
attribute          meaning
=================  ==========================================================================
``load``           ``(R,)`` int, tasks currently running on each resource
``capacity``       ``(R,)`` int, how many tasks a resource may run at once
``available``      ``(R,)`` bool, resource is up (a broken-down resource takes nothing)
``task_type``      ``(T,)`` int, the type of each task
``eligible``       ``(n_types, R)`` bool, which resource may run which task type
``pred``           ``(T,)`` int, the task that must finish first (-1: none)
``finished``       ``(T,)`` bool, task has finished
``started``        ``(T,)`` bool, task has started (it cannot be assigned again)
``bound``          ``(T,)`` int, the resource a task must run on (-1: any); :class:`Binding` only
``reserved``       ``(R,)`` int, the task group a resource is reserved for (-1: none); ditto
``task_group``     ``(T,)`` int, the group (job) of each task; ditto
=================  ==========================================================================
"""

from __future__ import annotations

from typing import Any

import numpy as np

from cps_lirl._jit import njit
from cps_lirl.logic.spec import DiscreteConstraint, HybridAction


# ------------------------------------------------------------------------------------------------
# compiled counts (and the precedence mask): each equals its constraint's numpy definition (``violations_reference``,
# ``mask_reference``, kept beside it; ``tests/test_logic_kernels.py``). A projected step calls every mask and every
# count once, and each numpy call costs about a microsecond, more than its arithmetic; the masks of one or two
# numpy calls stay numpy (a compiled call costs about as much to dispatch)
# ------------------------------------------------------------------------------------------------
@njit
def _capacity_count(load: np.ndarray, capacity: np.ndarray, res: np.ndarray) -> int:
    n_res = capacity.shape[0]
    after = np.zeros(n_res, dtype=np.int64)
    bad = 0
    for i in range(res.shape[0]):
        if res[i] < 0 or res[i] >= n_res:
            bad += 1
        else:
            after[res[i]] += 1
    for r in range(n_res):
        over = load[r] + after[r] - capacity[r]
        if over > 0:
            bad += over
    return bad


@njit
def _precedence_mask(pred: np.ndarray, finished: np.ndarray, started: np.ndarray, tasks: np.ndarray) -> np.ndarray:
    out = np.empty(tasks.shape[0], dtype=np.bool_)
    for i in range(tasks.shape[0]):
        p = pred[tasks[i]]
        out[i] = (p < 0 or finished[p]) and not started[tasks[i]]
    return out


@njit
def _precedence_count(pred: np.ndarray, finished: np.ndarray, started: np.ndarray, tasks: np.ndarray) -> int:
    n = pred.shape[0]
    count = 0
    for i in range(tasks.shape[0]):
        t = tasks[i]
        if t < 0 or t >= n:
            count += 1
            continue
        p = pred[t]
        if not (p < 0 or finished[p]):
            count += 1
        if started[t]:
            count += 1
        for e in range(i):  # the same task assigned twice: every repeat after its first counts once
            if tasks[e] == t:
                count += 1
                break
    return count


@njit
def _eligibility_count(eligible: np.ndarray, task_type: np.ndarray, t: np.ndarray, r: np.ndarray) -> int:
    n_t, n_r = task_type.shape[0], eligible.shape[1]
    count = 0
    for i in range(t.shape[0]):
        if t[i] < 0 or t[i] >= n_t or r[i] < 0 or r[i] >= n_r:
            count += 1
        elif eligible[task_type[t[i]], r[i]] == 0:
            count += 1
    return count


@njit
def _availability_count(available: np.ndarray, r: np.ndarray) -> int:
    n_r = available.shape[0]
    count = 0
    for i in range(r.shape[0]):
        if r[i] < 0 or r[i] >= n_r or available[r[i]] == 0:
            count += 1
    return count


def _arr(a):
    """``a`` as an array (as is when it already is one: the kernels take the state's arrays without a copy)."""
    return a if type(a) is np.ndarray else np.asarray(a)


class Capacity(DiscreteConstraint):
    """A resource runs at most ``capacity[r]`` tasks at once (1 for a single robot workcell)."""

    name = "capacity"

    def mask(self, state: Any, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        return np.asarray(state.load)[resources] < np.asarray(state.capacity)[resources]

    def violations(self, state: Any, action: HybridAction) -> int:
        return int(_capacity_count(_arr(state.load), _arr(state.capacity), action.pairs[:, 1]))

    def violations_reference(self, state: Any, action: HybridAction) -> int:
        n_res = len(state.capacity)
        res = action.pairs[:, 1]
        bad_idx = int(np.sum((res < 0) | (res >= n_res)))
        res = res[(res >= 0) & (res < n_res)]
        after = np.asarray(state.load) + np.bincount(res, minlength=n_res)
        return bad_idx + int(np.sum(np.maximum(after - np.asarray(state.capacity), 0)))


class Precedence(DiscreteConstraint):
    """A task starts only after its predecessor has finished, and only once."""

    name = "precedence"

    def mask(self, state: Any, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        return _precedence_mask(_arr(state.pred), _arr(state.finished), _arr(state.started), _arr(tasks))

    def violations(self, state: Any, action: HybridAction) -> int:
        return int(_precedence_count(_arr(state.pred), _arr(state.finished), _arr(state.started), action.pairs[:, 0]))

    def mask_reference(self, state: Any, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        pred = np.asarray(state.pred)[tasks]
        finished = np.asarray(state.finished)
        pred_done = np.where(pred < 0, True, finished[np.maximum(pred, 0)])
        return pred_done & ~np.asarray(state.started)[tasks]

    def violations_reference(self, state: Any, action: HybridAction) -> int:
        n = len(state.pred)
        tasks = action.pairs[:, 0]
        valid = (tasks >= 0) & (tasks < n)
        count = int(np.sum(~valid))
        tasks = tasks[valid]
        pred = np.asarray(state.pred)[tasks]
        finished = np.asarray(state.finished)
        pred_done = np.where(pred < 0, True, finished[np.maximum(pred, 0)])
        count += int(np.sum(~pred_done))
        count += int(np.sum(np.asarray(state.started)[tasks]))
        count += len(tasks) - len(np.unique(tasks))  # the same task assigned twice
        return count


class Eligibility(DiscreteConstraint):
    """Only resources listed for a task's type may run it."""

    name = "eligibility"

    def mask(self, state: Any, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        return np.asarray(state.eligible)[np.asarray(state.task_type)[tasks], resources]

    def violations(self, state: Any, action: HybridAction) -> int:
        p = action.pairs
        return int(_eligibility_count(_arr(state.eligible), _arr(state.task_type), p[:, 0], p[:, 1]))

    def violations_reference(self, state: Any, action: HybridAction) -> int:
        n_t, n_r = len(state.task_type), np.asarray(state.eligible).shape[1]
        t, r = action.pairs[:, 0], action.pairs[:, 1]
        valid = (t >= 0) & (t < n_t) & (r >= 0) & (r < n_r)
        ok = np.asarray(state.eligible)[np.asarray(state.task_type)[t[valid]], r[valid]]
        return int(np.sum(~valid)) + int(np.sum(~ok))


class Availability(DiscreteConstraint):
    """A resource that is down (broken, under repair) takes nothing."""

    name = "availability"

    def mask(self, state: Any, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        return np.asarray(state.available)[resources]

    def violations(self, state: Any, action: HybridAction) -> int:
        return int(_availability_count(_arr(state.available), action.pairs[:, 1]))

    def violations_reference(self, state: Any, action: HybridAction) -> int:
        n_r = len(state.available)
        r = action.pairs[:, 1]
        valid = (r >= 0) & (r < n_r)
        return int(np.sum(~valid)) + int(np.sum(~np.asarray(state.available)[r[valid]]))


class Binding(DiscreteConstraint):
    """Tasks bound to a resource run there; a resource reserved for a group takes only its tasks.

    Reads ``bound`` (T,) int, the resource a task must run on (-1: any), ``reserved`` (R,) int, the
    group a resource is reserved for (-1: none), and ``task_group`` (T,) int. The assembly env uses
    it for ``"routing": "same_workcell"``: a workpiece (group = job) is bound to the workcell its first
    operation runs on, and that workcell takes no other workpiece until this one's last operation
    has finished (the workpiece sits in the workcell's fixture).
    """

    name = "routing"

    def mask(self, state: Any, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        bound = np.asarray(state.bound)[tasks]
        res = np.asarray(state.reserved)[resources]
        return ((bound < 0) | (bound == resources)) & ((res < 0) | (res == np.asarray(state.task_group)[tasks]))

    def violations(self, state: Any, action: HybridAction) -> int:
        n_t, n_r = len(state.bound), len(state.reserved)
        t, r = action.pairs[:, 0], action.pairs[:, 1]
        valid = (t >= 0) & (t < n_t) & (r >= 0) & (r < n_r)
        t, r = t[valid], r[valid]
        bound = np.asarray(state.bound)[t]
        res = np.asarray(state.reserved)[r]
        group = np.asarray(state.task_group)[t]
        count = int(np.sum(~valid)) + int(np.sum((bound >= 0) & (bound != r))) + int(np.sum((res >= 0) & (res != group)))
        # two new groups onto one free resource at once (capacity > 1): the reservation admits one
        for rr in np.unique(r[res < 0]):
            count += max(len(np.unique(group[(r == rr) & (res < 0)])) - 1, 0)
        return count
