"""``cps-lirl evaluate ... --gui`` (:mod:`cps_lirl.domains.traffic.gui`): the replay written next to the export runs
in plain ``sumo`` and reproduces the evaluated episode's trips; with no display the command says so in one line,
writes the files and exits 0; with one it opens sumo-gui on them; other domains are refused before anything runs.
An episode after a warm-up replays from SUMO's begin: the warm-up's states are the first rows of ``signals.csv``."""

from __future__ import annotations

import csv
import json
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path
from types import SimpleNamespace

import pytest

pytest.importorskip("libsumo")

from cps_lirl.cli import main  # noqa: E402
from cps_lirl.domains.traffic.gui import (  # noqa: E402
    REPLAY_ID, has_display, programs_xml, recorded_runs, show, sumo_binary, write_replay,
)
from cps_lirl.errors import UserError  # noqa: E402


def _trips(path: Path) -> dict[str, float]:
    return {t.get("id"): float(t.get("duration")) for t in ET.parse(path).getroot().iter("tripinfo")}


def _write_signals(path: Path, rows: list[dict[str, str]]) -> None:
    path.write_text("time,tls_id,state\n" + "".join(f"{r['time']},{r['tls_id']},{r['state']}\n" for r in rows))


@pytest.mark.parametrize("policy, begin, extra", [
    ("max-pressure", 60, []), ("fixed-time", 0, ["start_window=200"]),
    ("max-pressure", 0, ["warmup=90"]), ("greedy", 30, ["start_window=200", "warmup=120"])])
def test_no_display_writes_a_replay_that_plain_sumo_reproduces(policy, begin, extra, tmp_path, monkeypatch, capsys):
    """max-pressure from begin 60; fixed-time from a start drawn in a 200 s window (SUMO begins there); after a
    warm-up (the net's programs, then the take-over's clearance) from begin 0, and from a start drawn in a window:
    the replay starts at SUMO's begin and shows the warm-up's recorded states first."""
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    out = tmp_path / "export"
    rc = main(["evaluate", "traffic/grid3x5", "--policy", policy, "--episodes", "1", "--horizon", "240",
               "--begin", str(begin), "--env-opt", "tripinfo=true", *[f"--env-opt={x}" for x in extra],
               "--export", str(out), "--gui"])
    assert rc == 0
    said = [ln for ln in capsys.readouterr().out.splitlines() if "sumo-gui" in ln]
    assert len(said) == 1 and said[0].startswith("no display (DISPLAY and WAYLAND_DISPLAY unset)")
    cfg, add = out / "replay.sumocfg", out / "replay.add.xml"
    assert cfg.is_file() and add.is_file() and (out / "evaluation.json").is_file()
    assert f"sumo-gui -c {cfg}" in said[0]
    meta = json.loads((out / "metrics.json").read_text())
    assert meta["begin_s"] > 0  # the replay starts where the episode's SUMO run did
    warmup = int(meta["warmup_s"])
    sumo_begin = meta["begin_s"] - warmup
    assert meta["sumo"]["begin"] == sumo_begin and (sumo_begin > begin) == ("start_window=200" in extra)
    times = sorted({int(r["time"]) for r in csv.DictReader((out / "signals.csv").open())})
    assert times == list(range(-warmup, 240))  # the warm-up's seconds before 0, the time of the take-over
    logics = ET.parse(add).getroot().findall("tlLogic")
    assert len(logics) == 15 and {t.get("programID") for t in logics} == {REPLAY_ID}
    assert {t.get("offset") for t in logics} == {f"{sumo_begin:g}"}
    assert {sum(int(p.get("duration")) for p in t.iter("phase")) for t in logics} == {warmup + 240}
    # the replay, in plain sumo, gives every vehicle the evaluated episode's trip
    done = subprocess.run([str(sumo_binary()), "-c", str(cfg)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    ran, again = _trips(out / "tripinfo.xml"), _trips(out / "replay.tripinfo.xml")
    assert len(ran) > 50 and set(ran) == set(again)
    assert all(ran[v] == again[v] for v in ran)  # to the tripinfo's precision
    m = meta["metrics"]
    if warmup:  # the warm-up's arrivals are replayed too, and are still left out of the episode's metrics
        assert m["warmup_arrived"] > 0 and m["arrived"] == len(ran) - m["warmup_arrived"]
        rows = list(csv.DictReader((out / "signals.csv").open()))
        warm, episode = rows[: 15 * warmup], rows[15 * warmup:]
        assert all(int(r["time"]) < 0 for r in warm) and int(episode[0]["time"]) == 0
        # the control: each light's warm-up states one second early (the last one held) give other trips
        early = {}
        for r in warm:
            early.setdefault(r["tls_id"], []).append(r["state"])
        for r in warm:
            seq = early[r["tls_id"]]
            r["state"] = seq[min(int(r["time"]) + warmup + 1, warmup - 1)]
        _write_signals(out / "signals.csv", warm + episode)
        write_replay(out)
        subprocess.run([str(sumo_binary()), "-c", str(cfg)], capture_output=True, timeout=300, check=True)
        shifted = _trips(out / "replay.tripinfo.xml")
        assert set(shifted) != set(ran) or any(ran[v] != shifted[v] for v in ran)
        _write_signals(out / "signals.csv", episode)  # as an export made before the warm-up's rows
        with pytest.raises(UserError, match=f"without the {warmup} s warm-up's signal states"):
            write_replay(out)


def test_runs_of_equal_states_become_phases(tmp_path):
    csv_path = tmp_path / "signals.csv"
    rows = ["time,tls_id,state"]
    for t in range(8):  # as the env writes it: every light at t, then t + 1
        rows += [f"{t},a,{'Gr' if t < 3 else 'yr' if t < 5 else 'rG'}", f"{t},b,G"]
    csv_path.write_text("\n".join(rows) + "\n")
    runs = recorded_runs(csv_path)
    assert runs == {"a": [("Gr", 3), ("yr", 2), ("rG", 3)], "b": [("G", 8)]}
    root = ET.fromstring(programs_xml(runs, 25200))
    a = root.find("tlLogic[@id='a']")
    assert a.get("offset") == "25200" and a.get("type") == "static"
    assert [(p.get("state"), p.get("duration")) for p in a.iter("phase")] == [("Gr", "3"), ("yr", "2"), ("rG", "3")]
    csv_path.write_text("time,tls_id,state\n0,a,G\n2,a,G\n")
    with pytest.raises(UserError, match="expected t=1"):
        recorded_runs(csv_path)
    # after a warm-up of 2 s: its rows at -2 and -1, the episode's from 0
    csv_path.write_text("time,tls_id,state\n-2,a,G\n-1,a,y\n0,a,y\n1,a,r\n")
    assert recorded_runs(csv_path, -2) == {"a": [("G", 1), ("y", 2), ("r", 1)]}
    with pytest.raises(UserError, match="at t=-2, expected t=0"):
        recorded_runs(csv_path)


def test_with_a_display_sumo_gui_opens_the_replay(tmp_path, monkeypatch):
    from cps_lirl.experiments.run import evaluate  # lazy: only here

    out = tmp_path / "export"
    evaluate("traffic/grid3x5", policy="fixed-time", episodes=1, export=out, env_options={"horizon": 60})
    calls = []
    line = show(out, environ={"DISPLAY": ":0"}, run=lambda cmd: calls.append(cmd) or SimpleNamespace(returncode=0))
    assert len(calls) == 1 and Path(calls[0][0]).name == "sumo-gui" and calls[0][1:3] == ["-c", str(out / "replay.sumocfg")]
    assert "sumo-gui closed" in line
    with pytest.raises(UserError, match="sumo-gui exited with status 1"):
        show(out, environ={"WAYLAND_DISPLAY": "wayland-0"}, run=lambda cmd: SimpleNamespace(returncode=1))
    assert has_display({"DISPLAY": ":1"}) and not has_display({"DISPLAY": ""})
    (out / "metrics.json").write_text('{"horizon_s": 60}')
    with pytest.raises(UserError, match="no 'sumo' inputs"):
        write_replay(out)


def test_gui_refuses_another_domain_before_anything_runs(tmp_path, capsys):
    rc = main(["evaluate", "assembly/elevator-pilot", "--policy", "line0-first", "--episodes", "1", "--gui",
               "--export", str(tmp_path / "x")])
    assert rc == 2 and not (tmp_path / "x").exists()
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--gui" in err and "not a traffic scenario" in err


def test_sumo_gui_replays_the_episode_under_a_virtual_display(tmp_path):
    """Where Xvfb is installed (``apt-get install xvfb``): the command ``show`` runs, in a virtual X display, at no
    delay and quitting at the end, gives the episode's trips."""
    import shutil  # lazy: only here

    if shutil.which("xvfb-run") is None:
        pytest.skip("xvfb-run not installed (apt-get install xvfb)")
    from cps_lirl.experiments.run import evaluate  # lazy: only here

    out = tmp_path / "export"
    evaluate("traffic/grid3x5", policy="max-pressure", episodes=1, export=out,
             env_options={"horizon": 120, "begin": 30, "tripinfo": True})

    def in_xvfb(cmd: list[str]):
        fast = [c if c != "100" else "0" for c in cmd]  # GUI_OPTIONS' --delay 100 -> 0
        return subprocess.run(["xvfb-run", "-a", *fast, "--quit-on-end"], capture_output=True, timeout=300)

    line = show(out, environ={"DISPLAY": ":virtual"}, run=in_xvfb)
    assert line.startswith("sumo-gui closed")
    ran, again = _trips(out / "tripinfo.xml"), _trips(out / "replay.tripinfo.xml")
    assert len(ran) > 20 and set(ran) == set(again) and max(abs(ran[v] - again[v]) for v in ran) <= 1.0


def test_the_figures_of_a_warmup_export_start_at_the_take_over(tmp_path):
    """``cps-lirl plot`` of an export after a warm-up draws the episode's rows (time 0 on), not the warm-up's
    negative times wrapped onto its end."""
    pytest.importorskip("matplotlib")
    from cps_lirl.experiments.domain_plots import figures  # lazy: optional extra [plot]
    from cps_lirl.experiments.run import evaluate  # lazy: only here

    out = tmp_path / "export"
    evaluate("traffic/grid3x5", policy="max-pressure", episodes=1, export=out, env_options={"horizon": 60,
                                                                                          "warmup": 40})
    rows = list(csv.DictReader((out / "signals.csv").open()))
    assert int(rows[0]["time"]) == -40 and int(rows[-1]["time"]) == 59
    figs = dict(figures(out))
    img = figs["Signal phases"].axes[0].get_images()[0]
    first = [r["state"] for r in rows if r["tls_id"] == rows[0]["tls_id"] and int(r["time"]) >= 0]
    assert tuple(img.get_extent()[:2]) == (0, 60) and img.get_array().shape == (len(first[0]), 60)
    timeline = figs["Phase timeline"].axes[1]
    for tid in {r["tls_id"] for r in rows}:  # each light's bars cover the episode's 60 s, from 0
        bars = [(p.vertices[:, 0].min(), p.vertices[:, 0].max()) for c in timeline.collections
                if c.get_label().startswith(f"{tid} ") for p in c.get_paths()]
        assert min(a for a, _ in bars) == 0 and sum(b - a for a, b in bars) == 60, tid
