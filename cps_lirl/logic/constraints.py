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

from cps_lirl.logic.spec import DiscreteConstraint, HybridAction


class Capacity(DiscreteConstraint):
    """A resource runs at most ``capacity[r]`` tasks at once (1 for a single robot workcell)."""

    name = "capacity"

    def mask(self, state: Any, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        return np.asarray(state.load)[resources] < np.asarray(state.capacity)[resources]

    def violations(self, state: Any, action: HybridAction) -> int:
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
        pred = np.asarray(state.pred)[tasks]
        finished = np.asarray(state.finished)
        pred_done = np.where(pred < 0, True, finished[np.maximum(pred, 0)])
        return pred_done & ~np.asarray(state.started)[tasks]

    def violations(self, state: Any, action: HybridAction) -> int:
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
