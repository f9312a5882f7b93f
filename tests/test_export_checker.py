"""scripts/check_assembly_export.py, the outside view of an exported schedule: real exports pass it, and each
kind of tampering with the files is caught (so passing it means something)."""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import pytest

from cps_lirl.experiments.run import evaluate

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

from check_assembly_export import Arms, check_dir, main  # noqa: E402


@pytest.fixture(scope="module")
def exports(tmp_path_factory):
    out = {}
    for scenario, policy in (("assembly/J10R3", "dispatch"), ("assembly/elevator-pilot", "line0-first")):
        d = tmp_path_factory.mktemp(policy)
        res = evaluate(scenario, policy=policy, episodes=1, alpha=0.5, export=d, env_options={"physical_check": True})
        assert res.episodes[0]["violations"] == 0
        out[policy] = d
    return out


def _edit(src: Path, dst: Path, fn, name: str = "schedule.json") -> Path:
    shutil.copytree(src, dst)
    data = json.loads((dst / name).read_text())
    fn(data)
    (dst / name).write_text(json.dumps(data))
    return dst


def test_exports_pass(exports, capsys):
    assert main([str(exports["dispatch"]), str(exports["line0-first"]), "--dense", "50"]) == 0
    lines = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert [r["ok"] for r in lines[:2]] == [True, True]
    assert lines[0]["operations"] == 50 and lines[0]["workcells"] == 3 and lines[0]["samples"] > 0
    assert 0 < lines[-1]["vel_ratio"] <= 1 + 1e-9 and 0 < lines[-1]["effort_ratio"] <= 1


def _fails(d: Path, text: str) -> None:
    res = check_dir(d, Arms([]), 50)
    assert not res["ok"] and any(text in f for f in res["first_failures"]), res["first_failures"]


def test_precedence_and_capacity_are_checked(exports, tmp_path):
    def early(s):
        op1 = next(o for o in s["operations"] if o["job"] == 0 and o["op"] == 1)
        op0 = next(o for o in s["operations"] if o["job"] == 0 and o["op"] == 0)
        op1["start"] = op0["end"] - 0.5
    _fails(_edit(exports["dispatch"], tmp_path / "a", early), "starts before operation 0 ends")

    def overlap(s):
        seq = sorted((o for o in s["operations"] if o["robot"] == 0), key=lambda o: o["start"])
        seq[1]["start"] = seq[0]["end"] - 0.1
    _fails(_edit(exports["dispatch"], tmp_path / "b", overlap), "overlap")


def test_a_faster_trajectory_breaks_the_limits(exports, tmp_path):
    def faster(s):
        for o in s["operations"]:
            for seg in o["trajectory"]["segments"]:
                seg["T"] *= 0.5
    _fails(_edit(exports["dispatch"], tmp_path / "a", faster), "of an acceleration limit")


def test_limits_must_be_the_urdfs(exports, tmp_path):
    def looser(r):
        for w in r["workcells"]:
            w["velocity_limits"] = [2 * v for v in w["velocity_limits"]]
    _fails(_edit(exports["dispatch"], tmp_path / "a", looser, "robot.json"), "not the URDF's times velocity_scale")


def test_pose_jumps_and_energy_sums_are_checked(exports, tmp_path):
    def jump(s):
        o = next(o for o in s["operations"] if o["robot"] == 1 and o["job"] == max(
            p["job"] for p in s["operations"] if p["robot"] == 1))
        o["q_start"][0] += 0.3
    _fails(_edit(exports["dispatch"], tmp_path / "a", jump), "does not start where it stood")

    def energy(s):
        s["operations"][3]["energy"] += 1.0
    _fails(_edit(exports["dispatch"], tmp_path / "b", energy), "energy_ops")

    def arm_jump(s):
        s["operations"][-1]["arms"][1]["q_start"][2] -= 0.2
    _fails(_edit(exports["line0-first"], tmp_path / "c", arm_jump), "does not start where it stood")
