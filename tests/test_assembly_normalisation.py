"""A scenario file without a ``normalisation`` block: its statistics are computed by the shipped files'
procedure on first use, cached by the file's hash and reused, so every printed objective is standardised."""

from __future__ import annotations

import contextlib
import errno
import hashlib
import importlib.util
import io
import json
import re
from pathlib import Path

import numpy as np
import pytest

import cps_lirl.domains.assembly.env as assembly_env
from cps_lirl.cli import main
from cps_lirl.domains.assembly import normalise
from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.experiments.run import evaluate

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = json.loads((ROOT / "scenarios" / "assembly" / "J10R3.json").read_text())
LOGGER = "cps_lirl.domains.assembly.normalise"


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """An empty normalisation cache of this test's own (the modes' cache stays the user's: it is warm)."""
    d = tmp_path / "norm-cache"
    monkeypatch.setenv("CPS_LIRL_NORMALISATION_CACHE", str(d))
    normalise.forget()
    yield d
    normalise.forget()


@pytest.fixture
def rollouts(monkeypatch):
    """Counts the rollout computations (the random episodes behind a block)."""
    calls = []
    real = assembly_env.rollout_statistics

    def counted(data, episodes, seed=0):
        calls.append((data["name"], episodes, seed))
        return real(data, episodes, seed)

    monkeypatch.setattr(assembly_env, "rollout_statistics", counted)
    return calls


def user_file(path: Path, jobs: int = 10, **changes) -> Path:
    data = {k: v for k, v in SHIPPED.items() if k != "normalisation"}
    data.update(name="user/line", jobs=jobs, **changes)
    path.write_text(json.dumps(data, indent=1))
    return path


def test_evaluate_on_a_file_without_the_block_prints_a_standardised_objective(tmp_path, cache, caplog, capsys):
    """The copy of J10R3 without its block gets 50 random episodes (seeds 0..49) of the procedure behind the
    shipped block (200 episodes, seeds 0..199): means within 3 standard errors, standard deviations within 25%;
    the random policy's objective is the shipped scenario's within 0.3 (same schedules), magnitude ~1."""
    f = user_file(tmp_path / "line.json")
    caplog.set_level("INFO", logger=LOGGER)
    assert main(["evaluate", str(f), "--policy", "random", "--episodes", "2"]) == 0
    out = capsys.readouterr().out
    lines = [r.getMessage() for r in caplog.records if r.name == LOGGER]
    digest = hashlib.sha256(f.read_bytes()).hexdigest()
    assert lines == [f"assembly: {f} has no normalisation block; computed from 50 random episodes (seeds 0..49) in "
                     f"{lines[0].split(' in ')[1].split(' s,')[0]} s, cached at {cache / (digest + '.json')}"]
    assert f"objective normalisation: computed (50 random episodes, seeds 0..49), cached at {cache}" in out
    printed = float(re.search(r"objective (-?[0-9.e+]+)", out).group(1))
    assert abs(printed) < 30  # the mixed-unit sum would be about -(0.5 * 40 s + 0.5 * 1900 J) ~ -1000

    n, ref = AssemblyEnv(f).sc.normalisation, SHIPPED["normalisation"]
    assert (n.episodes, n.seed, n.policy, n.source) == (50, 0, "random", "cached")  # written by the first use
    for key in ("makespan", "energy"):
        mean, std = getattr(n, f"{key}_mean"), getattr(n, f"{key}_std")
        assert abs(mean - ref[f"{key}_mean"]) < 3 * ref[f"{key}_std"] / np.sqrt(50)
        assert abs(std / ref[f"{key}_std"] - 1) < 0.25
    # the same schedules as on the shipped scenario, standardised by the computed statistics
    mine = evaluate(str(f), policy="random", episodes=2).summary()
    shipped = evaluate("assembly/J10R3", policy="random", episodes=2).summary()
    assert shipped["normalisation"].startswith("the scenario file's normalisation block (200 random episodes")
    assert mine["normalisation"].startswith(f"cached at {cache}")
    assert printed == pytest.approx(mine["mean"]["objective"], rel=1e-3)
    for a, b in zip(mine["episodes"], shipped["episodes"]):
        assert (a["makespan"], a["energy"]) == (b["makespan"], b["energy"])
        assert a["objective"] == pytest.approx(-(0.5 * (a["makespan"] - n.makespan_mean) / n.makespan_std
                                                 + 0.5 * (a["energy"] - n.energy_mean) / n.energy_std), abs=1e-9)
        # apart only through the statistics: std within 25%, means within 3 standard errors (0.42 std)
        assert abs(a["objective"] - b["objective"]) < 0.25 * abs(b["objective"]) + 0.43


def test_the_cache_is_written_once_and_reused(tmp_path, cache, rollouts, caplog):
    f = user_file(tmp_path / "small.json", jobs=4)
    caplog.set_level("INFO", logger=LOGGER)
    first = AssemblyEnv(f).sc.normalisation
    assert len(rollouts) == 1 and first.source == "computed" and first.episodes == 50
    entry = cache / f"{hashlib.sha256(f.read_bytes()).hexdigest()}.json"
    assert entry.is_file() and json.loads(entry.read_text())["normalisation"]["makespan_mean"] == first.makespan_mean
    stamp = entry.stat().st_mtime_ns
    AssemblyEnv(f)  # the same process: no second computation, no second line
    normalise.forget()  # a new process: reads the cache
    env = AssemblyEnv(f)
    again = env.sc.normalisation
    assert len(rollouts) == 1 and entry.stat().st_mtime_ns == stamp
    assert again.source == "cached" and again.cache == str(entry)
    assert (again.makespan_mean, again.makespan_std, again.energy_mean, again.energy_std) == \
           (first.makespan_mean, first.makespan_std, first.energy_mean, first.energy_std)
    assert env.objective_normalisation.startswith(f"cached at {entry} (50 random episodes, seeds 0..49)")
    msgs = [r.getMessage() for r in caplog.records if r.name == LOGGER]
    assert len(msgs) == 2 and "computed from 50 random episodes" in msgs[0] and "using its statistics" in msgs[1]
    # deterministic: the script, run afresh, prints the block the cache holds
    spec = importlib.util.spec_from_file_location("normalise_scenario", ROOT / "scripts" / "normalise_scenario.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    normalise.forget()
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert script.main([str(f)]) == 0
    assert json.loads(buf.getvalue())["normalisation"] == json.loads(entry.read_text())["normalisation"]
    assert len(rollouts) == 2


def test_a_changed_file_gets_a_new_entry(tmp_path, cache, rollouts):
    f = user_file(tmp_path / "small.json", jobs=4)
    before = AssemblyEnv(f).sc.normalisation
    data = json.loads(f.read_text())
    data["workcells"][2]["velocity_scale"] = 0.5  # a slower arm: longer random schedules
    f.write_text(json.dumps(data, indent=1))
    after = AssemblyEnv(f).sc.normalisation
    assert len(rollouts) == 2 and len(list(cache.glob("*.json"))) == 2
    assert after.source == "computed" and after.makespan_mean > before.makespan_mean


def test_a_read_only_cache_still_normalises(tmp_path, monkeypatch, rollouts, caplog):
    f = user_file(tmp_path / "small.json", jobs=4)
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setenv("CPS_LIRL_NORMALISATION_CACHE", str(blocker / "cache"))  # cannot be created (not a dir)
    normalise.forget()
    caplog.set_level("INFO", logger=LOGGER)
    env = AssemblyEnv(f)
    n = env.sc.normalisation
    assert n.source == "computed" and n.cache == "" and n.episodes == 50 and env.norm[1] == n.makespan_std
    assert "not cached" in caplog.records[-1].getMessage() and "not cached" in env.objective_normalisation
    AssemblyEnv(f)  # the same process does not roll out again
    assert len(rollouts) == 1

    def refuse(path, obj):  # a read-only file system (EROFS), as root's chmod would not give one
        raise OSError(errno.EROFS, "Read-only file system", str(path))

    monkeypatch.setenv("CPS_LIRL_NORMALISATION_CACHE", str(tmp_path / "ro"))
    monkeypatch.setattr(normalise, "atomic_write_json", refuse)
    normalise.forget()
    m = AssemblyEnv(f).sc.normalisation
    assert len(rollouts) == 2 and m.makespan_mean == n.makespan_mean and not (tmp_path / "ro").exists()
    assert "Read-only file system" in caplog.records[-1].getMessage()
    normalise.forget()


def test_shipped_scenarios_keep_their_block(cache, rollouts):
    env = AssemblyEnv("assembly/J10R3")
    assert env.sc.normalisation.source == "file" and env.sc.normalisation.episodes == 200
    assert env.norm == (SHIPPED["normalisation"]["makespan_mean"], SHIPPED["normalisation"]["makespan_std"],
                        SHIPPED["normalisation"]["energy_mean"], SHIPPED["normalisation"]["energy_std"])
    assert rollouts == [] and not cache.exists()


def test_episodes_rule():
    assert [normalise.episodes_for(j, 5) for j in (4, 10, 20, 50, 100)] == [50, 50, 50, 20, 20]


@pytest.mark.slow
def test_the_script_reproduces_the_shipped_block(tmp_path):
    """With the shipped file's 200 episodes the script's block is the shipped one (same procedure)."""
    f = user_file(tmp_path / "line.json")
    spec = importlib.util.spec_from_file_location("normalise_scenario", ROOT / "scripts" / "normalise_scenario.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    assert script.main([str(f), "--episodes", "200", "--write"]) == 0
    got, ref = json.loads(f.read_text())["normalisation"], SHIPPED["normalisation"]
    for key in ("makespan_mean", "makespan_std", "energy_mean", "energy_std"):
        assert got[key] == pytest.approx(ref[key], rel=1e-6)
    assert (got["episodes"], got["seed"]) == (200, 0)
