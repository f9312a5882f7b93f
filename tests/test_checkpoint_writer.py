"""Checkpoints written beside the training (``rundir.CheckpointWriter``): the files are the agent's state at the
episode it was saved (the same bytes as a synchronous save), ``latest.json`` names a complete file, old ones are
pruned, and an error of the background write reaches the training thread."""

from __future__ import annotations

import json

import pytest

from cps_lirl.experiments.rundir import CheckpointWriter, latest_checkpoint, write_checkpoint
from cps_lirl.experiments.run import build_agent
from cps_lirl.experiments.views import make_agent_env


@pytest.fixture()
def agent():
    env = make_agent_env("assembly/J10R3", "lirl-ddpg", 0.5)
    return build_agent("lirl-ddpg", env, 0, {"learning_starts": 40, "batch_size": 32}, "cpu")


def test_background_write_equals_a_synchronous_save_and_prunes(tmp_path, agent):
    (tmp_path / "a" / "checkpoints").mkdir(parents=True)
    (tmp_path / "b" / "checkpoints").mkdir(parents=True)
    with CheckpointWriter(tmp_path / "a", keep=2) as w:
        for n in (1, 2, 3):
            agent.steps = 100 * n  # the state changes between saves: each file must hold its own episode's
            w.save(agent, n)
            write_checkpoint(tmp_path / "b", agent.checkpoint_bytes(), n, keep=2)  # in this thread
    for d in ("a", "b"):
        names = sorted(p.name for p in (tmp_path / d / "checkpoints").glob("ep*.pt"))
        assert names == ["ep000002.pt", "ep000003.pt"]
        assert latest_checkpoint(tmp_path / d)[0] == 3
    for n in (2, 3):
        assert (tmp_path / "a" / "checkpoints" / f"ep{n:06d}.pt").read_bytes() == \
               (tmp_path / "b" / "checkpoints" / f"ep{n:06d}.pt").read_bytes()
    assert json.loads((tmp_path / "a" / "checkpoints" / "latest.json").read_text())["file"] == "ep000003.pt"


def test_an_error_of_the_write_is_raised_in_the_training_thread(tmp_path, agent):
    (tmp_path / "checkpoints").write_text("a file where the folder should be")  # the write fails
    w = CheckpointWriter(tmp_path, keep=2)
    w.save(agent, 1)
    with pytest.raises(OSError):
        w.wait()
    w.wait()  # raised once
    with pytest.raises(OSError):
        with CheckpointWriter(tmp_path) as w2:
            w2.save(agent, 1)
