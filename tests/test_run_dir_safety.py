"""Run directories are data, not code (issue 24).

A checkpoint holds tensors, numbers, strings, lists and dicts and is read with ``weights_only=True``: a
pickle that would run code is refused in one line (exit status 2) and runs nothing; a checkpoint of
another agent or shape, or a scenario file changed since training, is one line naming the file and the
field; files are written with the permissions the umask gives.

``tests/data/legacy_checkpoints/*.pt`` are checkpoints written by the format-1 code (commit b815232:
numpy arrays, the generator state as a dict, PPO's pending ``Transition`` tuples) by agents with
``obs_dim=5, act_dim=3`` and the options in :data:`LEGACY`.
"""

from __future__ import annotations

import json
import os
import pickle
import shutil
from pathlib import Path

import numpy as np
import pytest
import torch

from cps_lirl.agents.base import Transition
from cps_lirl.agents.checkpoint import FORMAT, load_file, upgrade_checkpoint
from cps_lirl.agents.ddpg import DDPGAgent, TD3Agent
from cps_lirl.agents.ppo import PPOAgent
from cps_lirl.cli import main
from cps_lirl.errors import UserError
from cps_lirl.experiments.run import RunConfig, evaluate, train
from cps_lirl.io import atomic_write_json

ROOT = Path(__file__).resolve().parents[1]
LEGACY_DIR = ROOT / "tests" / "data" / "legacy_checkpoints"
SMALL_DDPG = dict(learning_starts=4, batch_size=4, actor_hidden=(8,), critic_state=8, critic_action=8, critic_merge=4,
                  buffer_size=50)
LEGACY = {"lirl-ddpg": (DDPGAgent, SMALL_DDPG), "lirl-td3": (TD3Agent, SMALL_DDPG),
          "lirl-ppo": (PPOAgent, dict(hidden=(8,), rollout_steps=6, minibatch_size=4, epochs=1))}


class _RunsCode:
    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def _payload(path: Path, marker: Path, zipped: bool) -> None:
    """A file that runs ``touch marker`` when unpickled: a torch zip file or a bare pickle."""
    obj = {"agent": "lirl-ddpg", "state": {"actor": _RunsCode(marker)}, "rng": {}, "steps": 0}
    if zipped:
        torch.save(obj, path)
    else:
        path.write_bytes(pickle.dumps(obj))


def _one_line(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    return err


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    """A small trained run (2 episodes, a checkpoint after each): copied by the tests that tamper with it."""
    out = tmp_path_factory.mktemp("runs")
    return train(RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=2, seed=1, checkpoint_every=1,
                           agent_options={"learning_starts": 40, "batch_size": 16}), out, progress=False)


@pytest.fixture
def run_copy(run_dir, tmp_path) -> Path:
    dst = tmp_path / run_dir.name
    shutil.copytree(run_dir, dst)
    return dst


def _walk(obj, where="ck"):
    if isinstance(obj, dict):
        for k, v in obj.items():
            assert isinstance(k, (str, int)), (where, k)
            yield from _walk(v, f"{where}.{k}")
    elif isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj):
            yield from _walk(v, f"{where}.{i}")
    else:
        yield where, obj


# -- code in a checkpoint never runs ------------------------------------------------------------------------
@pytest.mark.parametrize("zipped", [True, False], ids=["torch-zip", "bare-pickle"])
def test_a_pickle_payload_in_final_pt_and_checkpoints_does_not_run(run_copy, tmp_path, capsys, zipped):
    marker = tmp_path / "MARKER"
    for p in [run_copy / "final.pt", *sorted((run_copy / "checkpoints").glob("*.pt"))]:
        _payload(p, marker, zipped)
    assert main(["evaluate", str(run_copy), "--episodes", "1"]) == 2
    err = _one_line(capsys)
    assert "final.pt" in err and "refused" in err and "nothing in it was run" in err
    assert not marker.exists()
    # resuming reads checkpoints/ep000002.pt: refused as well
    assert main(["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--seed", "1", "--episodes", "3", "--resume",
                 "--out", str(run_copy), "--eval-episodes", "0", "--no-progress"]) == 2
    err = _one_line(capsys)
    assert "ep000002.pt" in err and "refused" in err
    assert not marker.exists()


def test_the_installed_command_refuses_a_payload_with_status_2(run_copy, tmp_path):
    import subprocess
    import sys

    marker = tmp_path / "MARKER"
    _payload(run_copy / "final.pt", marker, zipped=True)
    exe = Path(sys.executable).with_name("cps-lirl")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "cps_lirl.cli"]
    p = subprocess.run([*cmd, "evaluate", str(run_copy), "--episodes", "1"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 2, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and "final.pt" in p.stderr
    assert not marker.exists()


def test_checkpoints_hold_only_tensors_numbers_strings_lists_and_dicts(run_dir):
    for p in [run_dir / "final.pt", *sorted((run_dir / "checkpoints").glob("*.pt"))]:
        ck = torch.load(p, weights_only=True)
        assert ck["format"] == FORMAT and ck["agent"] == "lirl-ddpg"
        json.loads(ck["config"]), json.loads(ck["rng"])
        for where, leaf in _walk(ck):
            assert leaf is None or isinstance(leaf, (torch.Tensor, bool, int, float, str)), (where, type(leaf))


# -- a checkpoint of another agent or shape, a changed scenario: one line --------------------------------------
def test_a_checkpoint_of_another_agent_or_scenario_is_refused_in_one_line(run_copy, capsys):
    ppo = PPOAgent(4, 2, seed=0, device="cpu")
    ppo.save(run_copy / "final.pt")
    assert main(["evaluate", str(run_copy), "--episodes", "1"]) == 2
    err = _one_line(capsys)
    assert "final.pt" in err and "'agent'" in err and "lirl-ppo" in err
    # the same agent on a scenario with another observation size: the first layer's shape
    cfg = json.loads((run_copy / "config.json").read_text())["agent_config"]
    other = DDPGAgent(7, 17, seed=0, device="cpu", **{k: v for k, v in cfg.items() if k == "actor_hidden"})
    other.save(run_copy / "final.pt")
    assert main(["evaluate", str(run_copy), "--episodes", "1"]) == 2
    err = _one_line(capsys)
    assert "final.pt" in err and "state.actor.net.0.weight" in err and "shape" in err


def test_a_checkpoint_that_is_not_one_is_one_line(run_copy, capsys):
    (run_copy / "final.pt").write_bytes(b"not a checkpoint")
    assert main(["evaluate", str(run_copy), "--episodes", "1"]) == 2
    assert "final.pt" in _one_line(capsys)
    torch.save({"state": {"actor": {"net.0.weight": torch.zeros(3)}}, "agent": "lirl-ddpg", "format": FORMAT},
               run_copy / "final.pt")
    assert main(["evaluate", str(run_copy), "--episodes", "1"]) == 2
    assert "state.actor.net.0.weight" in _one_line(capsys)
    # an optimiser moment of the wrong shape (checked once loaded: a fresh optimiser has none to compare)
    ck = torch.load(run_copy / "checkpoints" / "ep000002.pt", weights_only=True)
    ck["state"]["opt_a"]["state"][0]["exp_avg"] = torch.zeros(2, 2)
    torch.save(ck, run_copy / "final.pt")
    assert main(["evaluate", str(run_copy), "--episodes", "1"]) == 2
    assert "state.opt_a.state" in _one_line(capsys)
    # a checkpoint pointer that points out of checkpoints/
    (run_copy / "final.pt").unlink()
    (run_copy / "checkpoints" / "latest.json").write_text(json.dumps({"episodes_done": 2, "file": "../x.pt"}))
    assert main(["evaluate", str(run_copy), "--episodes", "1"]) == 2
    assert "latest.json" in _one_line(capsys)


def test_a_scenario_file_changed_since_training_is_one_line(tmp_path, capsys):
    sc = tmp_path / "line.json"
    shutil.copy(ROOT / "scenarios" / "assembly" / "J10R3.json", sc)
    run = train(RunConfig(scenario=str(sc), agent="lirl-ddpg", episodes=1, seed=0,
                          agent_options={"learning_starts": 40, "batch_size": 16}), tmp_path / "runs", progress=False)
    saved = json.loads((run / "config.json").read_text())["scenario_hash"]
    assert set(saved["files"]) == {"scenario"} and len(saved["sha256"]) == 64
    assert main(["evaluate", str(run), "--episodes", "1"]) == 0
    capsys.readouterr()
    sc.write_text(sc.read_text() + "\n")  # any byte counts
    assert main(["evaluate", str(run), "--episodes", "1"]) == 2
    err = _one_line(capsys)
    assert "config.json" in err and "scenario_hash.files.scenario" in err and "line.json" in err


def test_a_run_from_before_scenario_hashes_is_used_with_a_warning(run_copy, caplog):
    cfg = json.loads((run_copy / "config.json").read_text())
    del cfg["scenario_hash"]
    (run_copy / "config.json").write_text(json.dumps(cfg))
    with caplog.at_level("WARNING"):
        res = evaluate(str(run_copy), episodes=1)
    assert res.episodes[0]["violations"] == 0
    assert any("scenario_hash" in r.getMessage() for r in caplog.records)


# -- old checkpoints ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(LEGACY))
def test_format_1_checkpoints_load_safely_and_upgrade_to_the_same_agent(name, tmp_path):
    cls, opts = LEGACY[name]
    src = LEGACY_DIR / f"{name}.pt"
    with pytest.raises(Exception):
        torch.load(src, weights_only=True)  # numpy arrays inside: not plain weights
    a = cls(5, 3, seed=9, device="cpu", **opts)
    a.load(src)
    up = tmp_path / f"{name}.pt"
    shutil.copy(src, up)
    assert main(["upgrade-checkpoint", str(up)]) == 0 and not upgrade_checkpoint(up)
    assert torch.load(up, weights_only=True)["format"] == FORMAT and not load_file(up)[1]
    b = cls(5, 3, seed=7, device="cpu", **opts)
    b.load(up)
    assert a.steps == b.steps > 0
    for (wa, x), (wb, y) in zip(_walk(a.state_dict()), _walk(b.state_dict())):
        assert wa == wb
        assert torch.equal(x, y) if isinstance(x, torch.Tensor) else x == y, wa
    obs = np.linspace(-1, 1, 5, dtype=np.float32)
    assert all(np.array_equal(a.act(obs), b.act(obs)) for _ in range(3))


def test_ppo_pending_trajectories_round_trip_exactly(tmp_path):
    rng = np.random.default_rng(3)

    def tr(done: bool, executed: bool) -> Transition:
        return Transition(rng.standard_normal(5).astype(np.float32), rng.uniform(-1, 1, 3).astype(np.float32),
                          float(rng.standard_normal()), rng.standard_normal(5).astype(np.float32), done, False,
                          float(rng.random()), rng.uniform(-1, 1, 3).astype(np.float32) if executed else None)

    opts = dict(hidden=(8,), rollout_steps=12, minibatch_size=4, epochs=2)
    a = PPOAgent(5, 3, seed=1, device="cpu", **opts)
    ts = [tr(i == 3, i % 2 == 0) for i in range(20)]
    streams = [None, "tl1", ("env", 2), 0]
    for i, t in enumerate(ts[:9]):
        a.observe(t, stream=streams[i % 4])
    a.save(tmp_path / "ppo.pt")
    b = PPOAgent(5, 3, seed=5, device="cpu", **opts)
    b.load(tmp_path / "ppo.pt")
    assert list(b._streams) == list(a._streams) and b._n == a._n and len(b._ready) == len(a._ready)
    for i, t in enumerate(ts[9:], start=9):  # both reach the update with the same rollout
        a.observe(t, stream=streams[i % 4])
        b.observe(t, stream=streams[i % 4])
    for x, y in zip(a.mu.parameters(), b.mu.parameters()):
        assert torch.equal(x, y)
    assert torch.equal(a.gen.get_state(), b.gen.get_state())


# -- permissions ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("mask, mode", [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_written_files_get_the_permissions_the_umask_gives(tmp_path, mask, mode):
    old = os.umask(mask)
    try:
        p = atomic_write_json(tmp_path / "sub" / "x.json", {"a": 1})
        assert os.stat(p).st_mode & 0o777 == mode
        assert not list(p.parent.glob(".*.tmp"))
    finally:
        os.umask(old)


def test_run_files_and_exports_are_group_readable_under_umask_022(run_copy, tmp_path):
    old = os.umask(0o022)
    try:
        export = tmp_path / "export"
        evaluate(str(run_copy), episodes=1, export=export)
        files = [*export.iterdir(), run_copy / "evaluation.json"]
        run = train(RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=1, seed=0,
                              agent_options={"learning_starts": 40, "batch_size": 16}), tmp_path / "r", progress=False)
        files += [run / "config.json", run / "final.pt", run / "episodes.csv", *(run / "checkpoints").iterdir()]
    finally:
        os.umask(old)
    assert len(files) >= 6
    for f in files:
        assert os.stat(f).st_mode & 0o777 == 0o644, f


def test_the_scenario_hash_covers_the_files_that_define_each_kind_of_scenario():
    from cps_lirl.experiments.rundir import scenario_hash

    roles = lambda name, opts=None: {r: f["path"] for r, f in scenario_hash(name, opts)["files"].items()}  # noqa: E731
    assert roles("assembly/J10R3") == {"scenario": "scenarios/assembly/J10R3.json"}
    assert roles("assembly/elevator-7") == {"scenario": "scenarios/assembly/elevator-pilot.json"}  # generated from it
    assert roles("evgrid/default-parallel") == {"scenario": "scenarios/evgrid/default.json"}
    spider = {"net": "scenarios/sumo/spider/spider.net.xml", "routes": "scenarios/sumo/spider/spider.rou.xml"}
    assert roles("traffic/spider") == spider
    by_path = {"net": "sumo/spider/spider.net.xml", "routes": "sumo/spider/spider.rou.xml"}
    assert roles("traffic", by_path) == spider
    assert scenario_hash("traffic", by_path)["sha256"] == scenario_hash("traffic/spider")["sha256"]
    assert scenario_hash("traffic/grid3x5")["sha256"] != scenario_hash("traffic/grid3x5-heavy")["sha256"]
