"""The cell pool of the sweeps: cells are reported as they end (progress), a failing cell stops the run."""

from __future__ import annotations

import time

import pytest

from cps_lirl.experiments.pool import run_cells


def test_cells_are_reported_as_they_finish_not_at_the_end():
    t0 = time.monotonic()
    seen: list[float] = []
    run_cells([(3.0,), (0.0,), (0.0,)], 2, time.sleep, time.sleep, (), lambda row: seen.append(time.monotonic() - t0))
    assert len(seen) == 3
    assert seen[0] < seen[-1] - 1.0  # the short cells came back while the long one still ran


def test_a_failing_cell_raises_and_serial_runs_in_process():
    with pytest.raises(ValueError):
        run_cells([("1",), ("x",)], 2, int, int, (), lambda row: None)
    rows: list = []
    run_cells([("1",), ("2",)], 1, int, None, (), rows.append)
    assert rows == [1, 2]


def test_each_worker_runs_one_cell_so_no_cell_follows_another_in_its_process():
    """Four cells on two workers run in four processes (``max_tasks_per_child=1``): nothing a cell leaves in its
    process (libsumo's state after a simulation) reaches the next cell."""
    import os  # lazy: only this test reads process ids

    pids: list[int] = []
    run_cells([(), (), (), ()], 2, os.getpid, os.getpid, (), pids.append)
    assert len(pids) == 4 and len(set(pids)) == 4 and os.getpid() not in pids
