"""Learning curves over seeds (``cps-lirl sweep curves``): statistics by hand, a tiny run, resume, bad input."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

import cps_lirl.experiments.curves as curves_mod
from cps_lirl.cli import main
from cps_lirl.experiments.curves import SummaryParams, curve_statistics, episodes_to_fraction, smooth


# -- statistics, against hand-worked curves ---------------------------------------------------------------
# Two seeds, N = 6 episodes, negative returns, W = 2, K = 2, q = 0.95 (worked in docs/experiments.md):
#   A = [-10, -2, 0, 0, -1, -1]   m_A = [-10, -6, -1, 0, -0.5, -1]     I_A = -6, F_A = -1,   theta = -1.25  -> 3
#   B = [-8, -8, 0, -4, 0, -3]    m_B = [-8, -8, -4, -2, -2, -1.5]     I_B = -8, F_B = -1.5, theta = -1.825 -> 6
#   mean curve [-9, -7, -2.5, -1, -1.25, -1.25], I = -7, F = -1.25, theta = -1.5375 -> 4
#   sigma = std([-1, -1.5], ddof=1) = 0.5 / sqrt(2)
A = [-10, -2, 0, 0, -1, -1]
B = [-8, -8, 0, -4, 0, -3]
P = SummaryParams(window=2, terminal=2, fraction=0.95)


def test_smooth_is_a_trailing_mean():
    assert smooth(A, 2).tolist() == [-10, -6, -1, 0, -0.5, -1]
    assert smooth([1, 2, 3, 4], 3).tolist() == [1, 1.5, 2, 3]
    assert smooth([1, 2, 3], 1).tolist() == [1, 2, 3]


def test_episodes_to_95_and_terminal_std_by_hand():
    st = curve_statistics(np.array([A, B], dtype=float), P)
    assert st["curve_mean"].tolist() == [-9, -7, -2.5, -1, -1.25, -1.25]
    assert st["initial_return_per_seed"] == [-6, -8] and st["terminal_return_per_seed"] == [-1, -1.5]
    assert st["initial_return"] == -7 and st["final_return"] == -1.25
    assert st["threshold"] == pytest.approx(-1.5375)
    assert st["episodes_to_fraction_per_seed"] == [3, 6]
    assert st["episodes_to_fraction"] == 4
    assert st["episodes_to_fraction_seed_mean"] == 4.5
    assert st["terminal_std"] == pytest.approx(0.5 / np.sqrt(2))
    assert st["curve_std"][0] == pytest.approx(np.std([-10, -8], ddof=1))


def test_episodes_to_95_stays_is_affine_invariant_and_can_be_undefined():
    assert episodes_to_fraction([0, 10, 5, 10], 0, 10) == 4  # reached at 2, fell below at 3: it must stay
    assert episodes_to_fraction([9.6, 10], 0, 10) == 1
    assert episodes_to_fraction([0, 10, 0], 0, 10) is None  # ends below the level
    assert episodes_to_fraction([5, 4, 3], 5, 3) is None  # no improvement
    st = curve_statistics(3 * np.array([A, B], dtype=float) + 100, P)  # same shape, positive returns
    assert st["episodes_to_fraction_per_seed"] == [3, 6] and st["episodes_to_fraction"] == 4
    assert st["terminal_std"] == pytest.approx(3 * 0.5 / np.sqrt(2))
    # W = K: the smoothed curve ends at the terminal return, so an improving curve always reaches the level
    st = curve_statistics(np.array([A, B], dtype=float), SummaryParams(window=2, terminal=2))
    assert st["curve_mean"][-1] == st["final_return"]
    one = curve_statistics(np.array([A], dtype=float), P)
    assert one["terminal_std"] is None and np.isnan(one["curve_std"]).all()


# -- a tiny real run ------------------------------------------------------------------------------------------
def tiny(out: Path, *extra: str) -> list[str]:
    return ["sweep", "curves", "--scale", "J10R3", "--agents", "lirl-ddpg", "--seeds", "2", "--episodes", "3",
            "--set", "learning_starts=20", "--checkpoint-every", "1", "--window", "2", "--terminal-episodes", "1",
            "--out", str(out), "--no-progress", *extra]


def returns(run_dir: Path) -> list[float]:
    with (run_dir / "episodes.csv").open(newline="") as f:
        return [float(r["charts/episodic_return"]) for r in csv.DictReader(f)]


def snapshot(out: Path) -> dict[str, int]:
    return {str(p): p.stat().st_mtime_ns for d in ("runs", "cells", "exports") for p in (out / d).rglob("*")
            if p.is_file()}


def test_tiny_run_writes_everything_reruns_nothing_and_resumes(tmp_path, monkeypatch):
    out = tmp_path / "curves"
    assert main(tiny(out)) == 0
    for name in ("curves.csv", "summary.json", "summary.md", "learning_curves.png", "curves.json"):
        assert (out / name).is_file(), name
    assert (out / "learning_curves.png").stat().st_size > 10_000
    s = json.loads((out / "summary.json").read_text())
    a = s["agents"]["lirl-ddpg"]
    assert a["seeds"] == [0, 1] and a["n_seeds"] == 2 and s["window"] == 2 and s["terminal_episodes"] == 1
    assert a["train_violations_total"] == 0 and a["eval"]["violations_total"] == 0
    cells = {c: json.loads((out / "cells" / f"lirl-ddpg__s{c}.json").read_text()) for c in (0, 1)}
    r = np.array([returns(out / cells[c]["run"]) for c in (0, 1)])
    assert r.shape == (2, 3)
    with (out / "curves.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    assert [int(x["episode"]) for x in rows] == [1, 2, 3] and all(x["n"] == "2" for x in rows)
    assert [float(x["raw_mean"]) for x in rows] == pytest.approx(r.mean(axis=0).tolist())
    assert [float(x["mean"]) for x in rows] == pytest.approx((smooth(r[0], 2) + smooth(r[1], 2)) / 2)
    assert a["terminal_return_per_seed"] == pytest.approx(r[:, -1].tolist())
    assert a["terminal_std"] == pytest.approx(float(np.std(r[:, -1], ddof=1)))
    assert a["eval"]["charts/episodic_return"]["per_seed"] == pytest.approx(
        [cells[c]["evaluation"][0]["charts/episodic_return"] for c in (0, 1)])
    assert (out / cells[0]["export"]).is_file()
    assert "| lirl-ddpg | 2 |" in (out / "summary.md").read_text()

    # a rerun trains and evaluates nothing: no run, cell or export file is touched
    before = snapshot(out)
    monkeypatch.setattr(curves_mod, "train", lambda *a, **k: pytest.fail("retrained a finished run"))
    assert main(tiny(out)) == 0
    assert snapshot(out) == before
    monkeypatch.undo()

    # the summary is regenerated from the runs alone, with other summary parameters
    for name in ("curves.csv", "summary.json", "summary.md", "learning_curves.png"):
        (out / name).unlink()
    assert main(["sweep", "curves", "--out", str(out), "--summarise-only", "--window", "1"]) == 0
    with (out / "curves.csv").open(newline="") as f:
        assert [float(x["mean"]) for x in csv.DictReader(f)] == pytest.approx(r.mean(axis=0).tolist())

    # an interrupted run (seed 1 cut off after episode 2; the newest two checkpoints are kept) resumes from its
    # checkpoint and repeats itself
    run1 = out / cells[1]["run"]
    (out / "cells" / "lirl-ddpg__s1.json").unlink()
    (run1 / "final.pt").unlink()
    (run1 / "checkpoints" / "latest.json").write_text(json.dumps({"episodes_done": 2, "file": "ep000002.pt"}))
    assert main(tiny(out)) == 0
    assert returns(run1) == r[1].tolist()
    assert json.loads((out / "cells" / "lirl-ddpg__s1.json").read_text())["run"] == cells[1]["run"]

    # the same directory with a different run-defining field: one line naming it, nothing written
    before = {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file()}
    argv = tiny(out)
    argv[argv.index("--episodes") + 1] = "5"
    assert main(argv) == 2
    assert {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file()} == before


@pytest.mark.parametrize("change, needle", [
    (("--agents", "nope"), "'agents'"),
    (("--seeds", "0"), "'seeds'"),
    (("--scale", "J7R1"), "'scale'"),
    (("--episodes", "0"), "'episodes'"),
    (("--jobs", "0"), "'jobs'"),
    (("--set", "no_such_option=1"), "no_such_option"),
    (("--env-opt", "no_such_env_option=1"), "no_such_env_option"),
    (("--alpha", "1.5"), "'alpha'"),
    (("--window", "0"), "'window'"),
])
def test_bad_input_is_one_line_naming_the_field_and_writes_nothing(change, needle, tmp_path, capsys):
    argv = tiny(tmp_path / "c")
    flag, value = change
    if flag in argv and flag != "--set":
        argv[argv.index(flag) + 1] = value
    else:
        argv += [flag, value]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err, err
    assert list(tmp_path.iterdir()) == []


def test_summarise_only_without_runs_is_one_line(tmp_path, capsys):
    assert main(["sweep", "curves", "--out", str(tmp_path), "--summarise-only"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "'out'" in err


@pytest.mark.slow
def test_two_jobs_give_the_same_curves_as_one(tmp_path):
    assert main(tiny(tmp_path / "one")) == 0
    assert main(tiny(tmp_path / "two", "--jobs", "2")) == 0
    assert (tmp_path / "one" / "curves.csv").read_text() == (tmp_path / "two" / "curves.csv").read_text()
