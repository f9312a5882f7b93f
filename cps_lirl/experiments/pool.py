"""Running an experiment's cells one after the other or in worker processes (what the sweeps share)."""

from __future__ import annotations

import multiprocessing as mp
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any, Callable, Sequence


def run_cells(todo: Sequence[tuple], jobs: int, here: Callable[..., dict[str, Any]],
              child: Callable[..., dict[str, Any]], child_args: tuple, done: Callable[[dict[str, Any]], None],
              bar: Any = None, name: Callable[..., str] | None = None) -> None:
    """Run every cell of ``todo``; ``done(row)`` as each finishes.

    With ``jobs == 1`` (or one cell) ``here(*cell)`` runs in this process; otherwise ``child(*child_args,
    *cell)`` runs in up to ``jobs`` spawned worker processes (``child`` must be a module-level function,
    ``child_args`` picklable). The first failing cell raises here and the cells not yet started are
    cancelled; finished cells have written their own files, so a rerun resumes.
    """
    if jobs == 1 or len(todo) <= 1:
        for c in todo:
            if bar is not None and name is not None:
                bar.set_postfix_str(name(*c))
            done(here(*c))
        return
    with ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("spawn")) as ex:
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
