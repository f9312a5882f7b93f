"""Running an experiment's cells one after the other, in worker processes, or as Ray tasks (what the sweeps share).

Backends: ``local`` (this process, or ``jobs`` spawned processes) and ``ray``
(:mod:`cps_lirl.experiments.ray_backend`: a Ray cluster or a local Ray instance; imported only then).
"""

from __future__ import annotations

import multiprocessing as mp
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from pathlib import Path
from typing import Any, Callable, Sequence


def run_cells(todo: Sequence[tuple], jobs: int, here: Callable[..., dict[str, Any]],
              child: Callable[..., dict[str, Any]], child_args: tuple, done: Callable[[dict[str, Any]], None],
              bar: Any = None, name: Callable[..., str] | None = None, *, backend: str = "local",
              address: str | None = None, out: str | Path | None = None) -> None:
    """Run every cell of ``todo``; ``done(row)`` as each finishes.

    With ``jobs == 1`` (or one cell) ``here(*cell)`` runs in this process; otherwise ``child(*child_args,
    *cell)`` runs in up to ``jobs`` spawned worker processes (``child`` must be a module-level function,
    ``child_args`` picklable). Each worker runs one cell and exits (``max_tasks_per_child=1``), so a cell's result
    does not depend on the cells that ran before it: libsumo (SUMO 1.28) does not always repeat a seeded run that
    follows another in the same process, while the first run of a process, like the ``sumo`` binary, always does
    (``scripts/check_sumo_determinism.py``). The first failing cell raises here and the cells not yet started are
    cancelled; finished cells have written their own files, so a rerun resumes.

    ``backend="ray"``: every cell is a Ray task ``child(*child_args, *cell)`` (at ``address``, or on a local
    instance of ``jobs`` CPUs); ``out`` is the experiment folder (``str(out)`` one of ``child_args``) and
    ``name(*cell)`` the cell's name (:func:`cps_lirl.experiments.ray_backend.run_cells_ray`).
    """
    if backend == "ray":
        if out is None or name is None:
            raise ValueError("run_cells(backend='ray') needs out= (the experiment folder) and name= (a cell's name)")
        from cps_lirl.experiments.ray_backend import run_cells_ray  # lazy: Ray only when asked for

        run_cells_ray(todo, jobs, child, child_args, done, out=out, name=name, address=address)
        return
    if backend != "local":
        raise ValueError(f"run_cells: backend {backend!r} (allowed: local, ray)")
    if jobs == 1 or len(todo) <= 1:
        for c in todo:
            if bar is not None and name is not None:
                bar.set_postfix_str(name(*c))
            done(here(*c))
        return
    with ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("spawn"), max_tasks_per_child=1) as ex:
        futs = [ex.submit(child, *child_args, *c) for c in todo]
        try:
            pending = set(futs)
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)  # report each cell as it ends
                for f in finished:
                    done(f.result())  # a failed cell raises here; the others are cancelled
        except BaseException:
            for f in futs:
                f.cancel()
            raise


__all__ = ["run_cells"]
