"""Presets of the comparison runner: experiments whose cells run through one mechanism.

``cps-lirl compare --preset alpha|robustness|curves [the preset's flags]`` (the same as ``cps-lirl sweep
alpha|robustness|curves [flags]``). A *preset* is a module (:data:`PRESETS`) with a configuration built from
its flags, a function that turns the configuration into :class:`Cell` s, ``run_cell`` (one cell) and
``summarise`` (its documented outputs, from the cell files alone). :func:`run_grid` runs the cells as
``cps-lirl compare`` runs its own:

* a cell's file is ``cells/{name}.json`` (a name may hold a folder: ``cells/train/...``, a stage's
  intermediate cells, which the summaries do not read), written atomically with the cell's ``identity``
  when it is done; a rerun skips every cell whose file exists, and a finished cell whose identity differs
  from the configuration's (another budget, other options) is a one-line error, not silently reused (a
  cell file without an identity, written before the presets, is reused as it is);
* a learner killed mid-training resumes from its checkpoint (the presets' ``run_cell`` trains with
  ``resume=True``);
* the cells run through :func:`cps_lirl.experiments.pool.run_cells` (``jobs`` at once, each in its own
  process; the backend where the pool has one), stage by stage: every cell of stage ``k`` is done before
  a cell of stage ``k + 1`` starts (robustness trains its policies before evaluating them, the alpha sweep
  plans its alpha-free planners once before the other alphas reuse the plan);
* one progress bar over all cells (finished ones counted from the start), one log line per cell.
"""

from __future__ import annotations

import importlib
import inspect
import json
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, NamedTuple, Sequence

from tqdm.auto import tqdm

from cps_lirl.errors import ConfigError, UserError
from cps_lirl.experiments.pool import run_cells
from cps_lirl.io import atomic_write_json

log = logging.getLogger(__name__)

#: preset name -> the module that defines it (a module-level ``PRESET``); imported when used (torch)
PRESETS = {"alpha": "cps_lirl.experiments.sweep", "robustness": "cps_lirl.experiments.robustness",
           "curves": "cps_lirl.experiments.curves"}
#: every experiment the runner runs: the presets and compare's own grid (methods x scenarios x seeds x axis)
RUNNERS = {**PRESETS, "compare": "cps_lirl.experiments.compare"}


class Cell(NamedTuple):
    """One cell of a preset."""

    name: str
    """Its file is ``cells/{name}.json``."""
    args: tuple
    """``run_cell(out, cfg, *args)`` (picklable)."""
    identity: dict[str, Any]
    """What a finished cell's file must match to be reused (JSON values)."""
    stage: int = 0
    """Cells of a stage run after every cell of the stages before."""


@dataclass(frozen=True)
class Preset:
    """What the runner needs of an experiment."""

    name: str
    """``compare --preset NAME``."""
    title: str
    """How the log lines and the progress bar name it."""
    meta_file: str
    """The configuration's file in the experiment directory."""
    run_cell: Callable[..., dict[str, Any]]
    """``run_cell(out, cfg, *cell.args) -> row``: runs one cell and returns its row (the runner writes it)."""
    dump: Callable[[Any], dict[str, Any]]
    """The configuration as JSON values (the meta file, and what a worker process gets)."""
    load: Callable[[dict[str, Any]], Any]
    """The configuration from :attr:`dump`'s dict."""
    describe: Callable[[dict[str, Any]], str]
    """One log line of a finished cell's row."""
    unit: str = "cell"
    """The progress bar's unit."""


def preset(name: str) -> Preset:
    """The preset ``name`` (its module imported now)."""
    return importlib.import_module(RUNNERS[name]).PRESET


def cell_file(out: Path, name: str) -> Path:
    return out / "cells" / f"{name}.json"


def finished(p: Preset, out: Path, cell: Cell) -> bool:
    """The cell's file exists (and was run with this identity: otherwise a one-line error)."""
    path = cell_file(out, cell.name)
    if not path.is_file():
        return False
    saved = json.loads(path.read_text()).get("identity")
    now = json.loads(json.dumps(cell.identity))
    if saved is not None and saved != now:
        diff = sorted(k for k in set(now) | set(saved) if saved.get(k) != now.get(k))
        raise UserError(f"{p.name}: finished cell {cell.name} was run with other {', '.join(diff)} "
                        f"({ {k: saved.get(k) for k in diff} }, now { {k: now.get(k) for k in diff} }); "
                        "give another --out or remove that cell file")
    return True


def _run_and_write(p: Preset, out: Path, cfg: Any, name: str, args: tuple, identity: dict[str, Any],
                   stage: int = 0) -> dict[str, Any]:
    row = {**p.run_cell(out, cfg, *args), "identity": identity}
    atomic_write_json(cell_file(out, name), row)
    return row


def _cell_in_child(preset_name: str, out: str, meta: dict[str, Any], *cell: Any) -> dict[str, Any]:
    """A cell in a worker process; errors come back as plain one-line ``UserError``s."""
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    p = preset(preset_name)
    try:
        return _run_and_write(p, Path(out), p.load(meta), *cell)
    except UserError as e:
        raise UserError(str(e)) from None  # ConfigError's own __init__ does not survive pickling


def run_grid(p: Preset, cfg: Any, out: str | Path, cells: Sequence[Cell], jobs: int = 1, progress: bool = True,
             backend: str | None = None, address: str | None = None) -> Path:
    """Run every cell of ``cells`` whose file is missing, stage by stage; writes the meta file; returns ``out``.

    ``cfg`` is the preset's configuration, already validated; ``backend`` / ``address``: the pool's (None: local).
    """
    out = Path(out)
    extra: dict[str, Any] = {}
    if backend is not None or address is not None:
        if "backend" not in inspect.signature(run_cells).parameters:
            raise UserError(f"{p.name}: --backend {backend}: this cell pool runs local processes only")
        if backend not in (None, "local", "ray"):
            raise ConfigError(p.name, "backend", f"is {backend!r}", ["local", "ray"])
        extra = {"backend": backend or "local", "address": address, "out": out}
    names = [c.name for c in cells]
    if len(set(names)) != len(names):
        raise ValueError(f"{p.name}: two cells share a name")
    done_before = [c for c in cells if finished(p, out, c)]
    todo = [c for c in cells if c not in done_before]
    (out / "cells").mkdir(parents=True, exist_ok=True)
    meta = p.dump(cfg)
    atomic_write_json(out / p.meta_file, meta)
    log.info("%s: %d %ss, %d done, %d to run (%d at once)", p.title, len(cells), p.unit, len(done_before), len(todo),
             min(jobs, max(len(todo), 1)))
    bar: Any = None
    if progress:
        bar = tqdm(total=len(cells), initial=len(done_before), desc=p.title, unit=p.unit, dynamic_ncols=True)

    def done(row: dict[str, Any]) -> None:
        log.info("%s", p.describe(row))
        if bar is not None:
            bar.update(1)

    try:
        for stage in sorted({c.stage for c in todo}):
            for c in todo:
                if c.stage == stage:
                    cell_file(out, c.name).parent.mkdir(parents=True, exist_ok=True)
            run_cells([c for c in todo if c.stage == stage], jobs, lambda *c: _run_and_write(p, out, cfg, *c),
                      _cell_in_child, (p.name, str(out), meta), done, bar, lambda *c: c[0], **extra)
    finally:
        if bar is not None:
            bar.close()
    return out


__all__ = ["PRESETS", "Cell", "Preset", "finished", "preset", "run_grid"]
