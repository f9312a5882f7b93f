"""The presets of the comparison runner (``cps-lirl compare --preset alpha|robustness|curves``): their cells are
runner cells (a rerun of a finished preset runs no cell, a cell run with other settings is refused), and a preset
run via ``compare --preset`` writes what ``cps-lirl sweep`` writes, with the same validation messages."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

import cps_lirl.experiments.curves as curves_mod
import cps_lirl.experiments.robustness as robustness_mod
import cps_lirl.experiments.sweep as sweep_mod
from cps_lirl.cli import main
from cps_lirl.experiments.presets import PRESETS, preset

#: tiny settings of each preset (the flags after ``sweep NAME`` / ``compare --preset NAME``)
TINY = {
    "alpha": ["--scales", "J10R3", "--alphas", "0.3", "--methods", "random,lirl-ddpg", "--seeds", "1",
              "--episodes", "1", "--set", "learning_starts=10000"],
    "robustness": ["--scale", "J10R3", "--noise", "0.5", "--breakdown", "", "--episodes-train", "1",
                   "--eval-episodes", "2", "--set", "learning_starts=10000"],
    "curves": ["--scale", "J10R3", "--agents", "lirl-ddpg", "--seeds", "1", "--episodes", "2", "--set",
               "learning_starts=20", "--checkpoint-every", "1", "--window", "1", "--terminal-episodes", "1"],
}
#: the preset's tables (files whose every column is a result, not a wall time)
TABLES = {"alpha": "results.md", "robustness": "results.csv", "curves": "curves.csv"}
#: another setting of a finished cell (a rerun with it is refused, naming the field)
OTHER = {"alpha": (["--episodes", "2"], "episodes"), "robustness": (["--eval-episodes", "3"], "eval_episodes"),
         "curves": (["--episodes", "3"], "episodes")}
#: what a cell calls to do its work (patched to fail: a rerun must not call it)
WORK = {"alpha": (sweep_mod, "evaluate"), "robustness": (robustness_mod, "evaluate"), "curves": (curves_mod, "train")}


def _sweep(name: str, out: Path, *extra: str) -> list[str]:
    return ["sweep", name, *TINY[name], "--out", str(out), "--no-progress", *extra]


def _preset(name: str, out: Path, *extra: str) -> list[str]:
    return ["compare", "--preset", name, *TINY[name], "--out", str(out), "--no-progress", *extra]


def _stamps(out: Path) -> dict[str, int]:
    return {str(p): p.stat().st_mtime_ns for d in ("cells", "runs", "exports") if (out / d).is_dir()
            for p in (out / d).rglob("*") if p.is_file()}


def _files(out: Path) -> list[str]:
    """Every file but the run directories' (named by the time they started)."""
    return sorted(str(f.relative_to(out)) for f in out.rglob("*") if f.is_file() and "runs" not in f.parts)


def _results_without_times(path: Path) -> list[dict[str, str]]:
    rows = list(csv.DictReader(path.open(newline="")))
    return [{k: v for k, v in r.items() if k != "wall_s"} for r in rows]


#: every preset; alpha's tiny run costs ~30 s of CPU (its first J10R3 episode with the physical checks)
ALL = [pytest.param(n, marks=pytest.mark.slow) if n == "alpha" else n for n in sorted(PRESETS)]


@pytest.mark.parametrize("name", ALL)
def test_a_preset_via_compare_writes_what_sweep_writes_and_a_rerun_runs_no_cell(name, tmp_path, monkeypatch,
                                                                                  capsys):
    via_sweep, via_compare = tmp_path / "sweep", tmp_path / "compare"
    assert main(_sweep(name, via_sweep)) == 0
    assert main(_preset(name, via_compare)) == 0
    p = preset(name)
    assert _files(via_sweep) == _files(via_compare)
    assert (via_compare / p.meta_file).is_file()
    table = TABLES[name]
    if table.endswith(".csv"):
        assert _results_without_times(via_sweep / table) == _results_without_times(via_compare / table)
    else:
        assert (via_sweep / table).read_text() == (via_compare / table).read_text()
    cells = [json.loads(f.read_text()) for f in (via_compare / "cells").rglob("*.json")]
    assert cells and all("identity" in c for c in cells)

    # a rerun of the finished preset runs no cell (neither command): nothing under cells/, runs/, exports/ changes
    before = _stamps(via_compare)
    module, fn = WORK[name]
    monkeypatch.setattr(module, fn, lambda *a, **k: pytest.fail(f"{name}: a finished cell ran again"))
    assert main(_preset(name, via_compare)) == 0
    assert main(_sweep(name, via_compare)) == 0
    assert _stamps(via_compare) == before

    # a finished cell run with other settings is refused (one line naming the field), nothing written
    before = {str(f): f.stat().st_mtime_ns for f in via_compare.rglob("*") if f.is_file()}
    capsys.readouterr()
    change, field = OTHER[name]
    assert main(_preset(name, via_compare, *change)) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and field in err, err
    assert {str(f): f.stat().st_mtime_ns for f in via_compare.rglob("*") if f.is_file()} == before


def test_robustness_cells_train_before_they_evaluate():
    from cps_lirl.experiments.robustness import RobustnessConfig, cells

    cs = cells(RobustnessConfig(noise=(0.5,), breakdown=(0.1,), seeds=2))
    train = [c for c in cs if c.stage == 0]
    assert sorted(c.name for c in train) == sorted(f"train/{lv}__s{s}" for lv in ("clean", "noise0.5", "fail0.1")
                                                   for s in (0, 1))
    ev = [c for c in cs if c.stage == 1]
    assert len(ev) == 2 * (2 * 2 + 1) and all(c.args[0] == "evaluate" for c in ev)
    assert len({c.name for c in cs}) == len(cs)


def test_alpha_free_planners_plan_in_the_first_stage():
    from cps_lirl.experiments.sweep import SweepConfig, cells

    cs = cells(SweepConfig(scales=("J10R3",), alphas=(0.3, 0.7), methods=("energy-opt", "dispatch")))
    assert [c.name for c in cs if c.stage == 0] == ["J10R3__a0.30__energy-opt__s0"]
    assert {c.name for c in cs if c.stage == 1} == {"J10R3__a0.70__energy-opt__s0", "J10R3__a0.30__dispatch__s0",
                                                    "J10R3__a0.70__dispatch__s0"}


@pytest.mark.parametrize("name, change, needle", [
    ("alpha", ["--episodes", "100,J99R9=5"], "episodes"),
    ("alpha", ["--methods", "nope"], "methods"),
    ("robustness", ["--agent", "nope"], "agent"),
    ("robustness", ["--jobs", "0"], "jobs"),
    ("curves", ["--seeds", "0"], "'seeds'"),
])
def test_compare_preset_gives_the_sweep_validation_messages(name, change, needle, tmp_path, capsys):
    errors = []
    for argv in (_sweep(name, tmp_path / "out", *change), _preset(name, tmp_path / "out", *change)):
        assert main(argv) == 2
        errors.append(capsys.readouterr().err.strip())
    assert errors[0] == errors[1] and len(errors[0].splitlines()) == 1 and needle in errors[0], errors
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_robustness_in_two_processes_matches_one(tmp_path):
    assert main(_sweep("robustness", tmp_path / "one")) == 0
    assert main(_preset("robustness", tmp_path / "two", "--jobs", "2")) == 0
    assert (tmp_path / "one" / "results.csv").read_text() == (tmp_path / "two" / "results.csv").read_text()
