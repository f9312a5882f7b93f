"""The CLI and run directories: one-line errors, determinism, resume, export, the README's promises."""

from __future__ import annotations

import csv
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cps_lirl.cli import main
from cps_lirl.experiments.run import RunConfig, evaluate, train

ROOT = Path(__file__).resolve().parents[1]


def rows(run_dir: Path, name: str = "episodes.csv") -> list[dict[str, str]]:
    with open(run_dir / name, newline="") as f:
        return list(csv.DictReader(f))


def learning_columns(rs: list[dict[str, str]]) -> list[tuple]:
    keys = ("episode", "makespan", "energy", "objective", "return", "violations", "charts/steps")
    return [tuple(r[k] for k in keys) for r in rs]


# -- errors -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("argv, needle", [
    (["train", "assembly/J10R3", "--agent", "nope", "--episodes", "1"], "lirl-ddpg"),
    (["train", "assembly/nope", "--agent", "lirl-ddpg", "--episodes", "1"], "assembly/J10R3"),
    (["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--episodes", "1", "--alpha", "2"], "alpha"),
    (["evaluate", "assembly/J10R3", "--policy", "nope"], "random"),
    (["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--episodes", "1", "--set", "no_such_option=3"],
     "no_such_option"),
    (["evaluate", "assembly/J10R3", "--policy", "random", "--episodes", "1", "--time-limit", "5"], "time_limit"),
    (["train", "evgrid/default", "--agent", "lirl-ppo", "--episodes", "1", "--select-initial"], "select_initial"),
    (["sweep", "alpha", "--scales", "J10R3", "--episodes", "100,J99R9=5"], "episodes"),
    (["evaluate", "no/such/station.json", "--policy", "random"], "no/such/station.json: not found"),
    (["train", "no_line.json", "--agent", "lirl-ddpg", "--episodes", "1"], "no_line.json: not found"),
    (["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--episodes", "1", "--checkpoint-every", "0"],
     "field 'checkpoint_every' is 0"),
    (["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--episodes", "1", "--keep-checkpoints", "-1"],
     "field 'keep_checkpoints' is -1"),
])
def test_bad_input_is_one_line_naming_the_field_and_writes_nothing(argv, needle, tmp_path, capsys):
    code = main(argv + (["--out", str(tmp_path)] if argv[0] in ("train", "sweep") else []))
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1 and needle in err, err
    assert list(tmp_path.iterdir()) == []


# -- training runs --------------------------------------------------------------------------------------
@pytest.mark.parametrize("agent", ["lirl-ddpg", "lirl-td3"])
def test_training_is_deterministic_and_resume_continues_exactly(tmp_path, agent):
    cfg = lambda n: RunConfig(scenario="assembly/J10R3", agent=agent, episodes=n, seed=3, alpha=0.5,  # noqa: E731
                              checkpoint_every=2, agent_options={"learning_starts": 40, "batch_size": 32})
    straight = train(cfg(4), tmp_path / "a", progress=False)
    again = train(cfg(4), tmp_path / "b", progress=False)
    assert learning_columns(rows(straight)) == learning_columns(rows(again))

    first = train(cfg(2), tmp_path / "c", progress=False)
    assert len(rows(first)) == 2
    assert json.loads((first / "checkpoints" / "latest.json").read_text())["episodes_done"] == 2
    resumed = train(cfg(4), tmp_path / "c", resume=True, progress=False)
    assert resumed == first
    assert learning_columns(rows(resumed)) == learning_columns(rows(straight))
    cfg_saved = json.loads((resumed / "config.json").read_text())
    assert cfg_saved["run"]["scenario"] == "assembly/J10R3" and cfg_saved["run"]["alpha"] == 0.5
    assert all(float(r["violations"]) == 0 for r in rows(resumed))


def test_only_the_newest_checkpoints_are_kept_and_resume_reads_the_newest(tmp_path):
    cfg = lambda n, keep: RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=n, seed=2,  # noqa: E731
                                    checkpoint_every=1, keep_checkpoints=keep,
                                    agent_options={"learning_starts": 40, "batch_size": 32})
    names = lambda d: sorted(p.name for p in (d / "checkpoints").glob("ep*.pt"))  # noqa: E731
    every = train(cfg(5, 0), tmp_path / "all", progress=False)
    assert names(every) == [f"ep{i:06d}.pt" for i in range(1, 6)]
    kept = train(cfg(3, 2), tmp_path / "kept", progress=False)
    assert names(kept) == ["ep000002.pt", "ep000003.pt"]
    resumed = train(cfg(5, 2), tmp_path / "kept", resume=True, progress=False)
    assert names(resumed) == ["ep000004.pt", "ep000005.pt"]
    assert json.loads((resumed / "checkpoints" / "latest.json").read_text())["file"] == "ep000005.pt"
    assert (resumed / "final.pt").is_file()
    assert learning_columns(rows(resumed)) == learning_columns(rows(every))  # pruning changes no number


def test_selection_keeps_the_best_greedy_checkpoint_and_resumes_exactly(tmp_path):
    cfg = lambda n: RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=n, seed=1, alpha=0.5,  # noqa: E731
                              checkpoint_every=2, select_every=2, agent_options={"learning_starts": 40, "batch_size": 32})
    straight = train(cfg(6), tmp_path / "a", progress=False)
    scores = [(int(r["episodes_done"]), float(r["score"])) for r in rows(straight, "selection.csv")]
    assert [e for e, _ in scores] == [2, 4, 6]
    best = json.loads((straight / "best.json").read_text())
    assert best["score"] == max(sc for _, sc in scores)
    assert best["episodes_done"] == min(e for e, sc in scores if sc == best["score"])
    # the plant is deterministic: evaluating best.pt on any seed reproduces its selection score
    res = evaluate(str(straight), episodes=1).summary()["mean"]
    assert res["return"] == pytest.approx(best["score"], abs=1e-9)
    first = train(cfg(4), tmp_path / "b", progress=False)
    resumed = train(cfg(6), tmp_path / "b", resume=True, progress=False)
    assert (resumed / "selection.csv").read_text() == (straight / "selection.csv").read_text()
    assert json.loads((resumed / "best.json").read_text()) == best
    assert learning_columns(rows(resumed)) == learning_columns(rows(straight))


def test_ppo_trains_without_violations(tmp_path):
    run = train(RunConfig(scenario="assembly/J10R3", agent="lirl-ppo", episodes=2, seed=0), tmp_path, progress=False)
    rs = rows(run)
    assert len(rs) == 2 and all(float(r["violations"]) == 0 for r in rs)
    assert (run / "final.pt").exists()


def test_cli_train_then_evaluate_run_dir_with_export(tmp_path, capsys):
    assert main(["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--episodes", "2", "--out", str(tmp_path),
                 "--eval-episodes", "0", "--no-progress"]) == 0
    out = capsys.readouterr().out
    run_dir = Path(re.search(r"run directory: (\S+)", out).group(1))
    export = tmp_path / "export"
    assert main(["evaluate", str(run_dir), "--episodes", "2", "--export", str(export), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["mean"]["violations"] == 0
    sched = json.loads((export / "schedule.json").read_text())
    ops = sched["operations"]
    assert len(ops) == 10 * 5
    # independent of the project: a workcell runs one operation at a time, a job's operations in order
    for key in ("robot", "job"):
        by: dict = {}
        for o in ops:
            by.setdefault(o[key], []).append((o["start"], o["end"], o["op"]))
        for spans in by.values():
            spans.sort()
            for (s0, e0, op0), (s1, e1, op1) in zip(spans, spans[1:]):
                assert s1 >= e0 - 1e-9
                if key == "job":
                    assert op1 == op0 + 1
    assert abs(max(o["end"] for o in ops) - summary["episodes"][0]["makespan"]) < 1e-6
    assert summary["exported"] and abs(sched["makespan"] - summary["episodes"][0]["makespan"]) < 1e-9
    # evaluating again with other settings keeps the first record; evaluation.json is the latest
    assert main(["evaluate", str(run_dir), "--episodes", "1", "--seed", "7", "--alpha", "0.9", "--json"]) == 0
    second = json.loads(capsys.readouterr().out)
    kept = json.loads((run_dir / "evaluations" / "seed10000_n2.json").read_text())
    assert kept["episodes"] == summary["episodes"] and kept["settings"]["episodes"] == 2
    again = json.loads((run_dir / "evaluations" / "seed7_n1_alpha0.9.json").read_text())
    assert again["episodes"] == second["episodes"] and again["settings"] == {"seed": 7, "episodes": 1, "alpha": 0.9,
                                                                             "env_options": {}}
    assert json.loads((run_dir / "evaluation.json").read_text())["episodes"] == second["episodes"]


def test_raw_random_shows_the_checker_can_fail(capsys):
    assert main(["evaluate", "assembly/J10R3", "--policy", "raw-random", "--episodes", "1", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["mean"]["violations"] > 0


# -- the README ----------------------------------------------------------------------------------------
def readme() -> str:
    return (ROOT / "README.md").read_text()


def test_ci_runs_the_test_command_written_in_the_readme():
    blocks = re.findall(r"```bash\n(.*?)```", readme(), flags=re.S)
    test_cmd = next(line for b in blocks for line in b.splitlines() if "pytest" in line)
    ci = (ROOT / ".ci" / "run").read_text()
    assert test_cmd.strip() in ci


def test_readme_main_command_names_registered_things():
    from cps_lirl.registry import AGENTS, SCENARIOS

    blocks = re.findall(r"```bash\n(.*?)```", readme(), flags=re.S)
    main_cmd = next(line for b in blocks for line in b.splitlines() if "cps-lirl train" in line)
    parts = main_cmd.split("cps-lirl", 1)[1].split()
    assert parts[0] == "train" and parts[1] in SCENARIOS and parts[parts.index("--agent") + 1] in AGENTS


def test_readme_python_example_runs():
    code = re.search(r"```python\n(.*?)```", readme(), flags=re.S).group(1)
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT, timeout=300)


def test_a_scenario_file_path_works_and_a_malformed_one_names_the_field(tmp_path, capsys):
    data = json.loads((ROOT / "scenarios" / "assembly" / "J10R3.json").read_text())
    good = tmp_path / "line.json"
    good.write_text(json.dumps(data))
    assert main(["evaluate", str(good), "--policy", "random", "--episodes", "1", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["mean"]["violations"] == 0
    data["operations"][0]["payload_kg"] = -1
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(data))
    assert main(["evaluate", str(bad), "--policy", "random", "--episodes", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "payload_kg" in err and "allowed" in err


def test_zero_latent_policy_is_the_latent_zero_through_the_projection():
    from cps_lirl.domains.assembly.env import AssemblyEnv

    res = evaluate("assembly/J10R3", policy="zero-latent", episodes=1, seed=7, alpha=0.5).summary()["mean"]
    env = AssemblyEnv("assembly/J10R3", alpha=0.5)
    env.reset(seed=7)
    done = False
    while not done:
        _, _, term, trunc, info = env.step(np.zeros(env.action_space.shape, np.float32))
        done = term or trunc
    m = info["episode_metrics"]
    assert res["violations"] == 0 and res["objective"] == pytest.approx(m["objective"], abs=1e-12)
