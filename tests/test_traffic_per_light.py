"""Per-intersection metrics (``metrics["per_light"]``, :class:`~cps_lirl.domains.traffic.monitor.LightMetrics`):
recomputed from the exported SUMO lane data and the record, checked against the network-wide metrics and against an
independent per-second count in plain SUMO; and the traffic figures drawn from them (per-intersection bars and the
phase timeline) carry the record's values."""

from __future__ import annotations

import csv
import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("libsumo")

from cps_lirl.domains.traffic.monitor import MONITORED, is_green  # noqa: E402
from cps_lirl.domains.traffic.network import read_network  # noqa: E402
from cps_lirl.experiments.run import evaluate  # noqa: E402


@pytest.fixture(scope="module")
def mp_export(tmp_path_factory):
    """max-pressure on grid3x5, 300 s from begin 60 (15 lights)."""
    d = tmp_path_factory.mktemp("per_light_mp")
    res = evaluate("traffic/grid3x5", policy="max-pressure", episodes=1, export=d,
                   env_options={"horizon": 300, "begin": 60})
    return d, res.episodes[0]


def _lanes(path: Path) -> dict[str, dict[str, float]]:  # the test's own reading of SUMO's laneData output
    out: dict[str, dict[str, float]] = {}
    for lane in ET.parse(path).getroot().iter("lane"):
        acc = out.setdefault(lane.get("id"), {"timeLoss": 0.0, "left": 0.0, "waitingTime": 0.0})
        for k in acc:
            acc[k] += float(lane.get(k))
    return out


def test_per_light_is_recomputed_from_the_exported_lane_data(mp_export):
    d, m = mp_export
    meta = json.loads((d / "metrics.json").read_text())
    pl = meta["metrics"]["per_light"]
    assert pl == m["per_light"]
    net = read_network(d / "grid3x5.net.xml")
    assert list(pl) == [it.tls_id for it in net.intersections] and len(pl) == 15
    lanes = _lanes(d / "lanedata.xml")
    zero = {"timeLoss": 0.0, "left": 0.0, "waitingTime": 0.0}
    for it in net.intersections:
        row = pl[it.tls_id]
        loss = sum(lanes.get(ln, zero)["timeLoss"] for ln in it.approach_lanes)
        served = sum(lanes.get(ln, zero)["left"] for ln in it.in_lanes)
        assert row["served"] == served and row["time_loss_s"] == pytest.approx(loss, rel=1e-12)
        assert row["delay"] == pytest.approx(loss / served if served else 0.0, rel=1e-12)
        assert row["throughput"] == pytest.approx(served * 3600 / 300, rel=1e-12)
    assert sum(r["served"] for r in pl.values()) > 300 and sum(r["time_loss_s"] for r in pl.values()) > 0
    # the queue per light is sampled where the network's is: its mean over the lights is the network's queue
    assert np.mean([r["queue"] for r in pl.values()]) == pytest.approx(m["queue"], rel=1e-12)
    assert all(r["queue_max"] >= r["queue"] >= 0 for r in pl.values())
    assert max(r["queue_max"] for r in pl.values()) >= 1
    # green share: the recorded seconds of each green state; with clearance, the whole episode
    by_tls: dict[str, list[str]] = {}
    for r in csv.DictReader((d / "signals.csv").open()):
        by_tls.setdefault(r["tls_id"], []).append(r["state"])
    for tid, states in by_tls.items():
        share = pl[tid]["green_share"]
        assert len(states) == 300
        assert share == pytest.approx({st: states.count(st) / 300 for st in set(states) if is_green(st)})
        assert pl[tid]["clearance_share"] == pytest.approx(sum(not is_green(s) for s in states) / 300)
    assert meta["begin_s"] == 60 and meta["sumo"]["seed"] is not None


def test_time_loss_and_served_against_a_per_second_count_in_plain_sumo(mp_export, tmp_path):
    """The episode replayed in plain SUMO (traffic.gui's replay), every second every vehicle's lane and cumulative
    time loss read: vehicles moving from a controlled incoming lane into the junction are the light's ``served``,
    exactly; the time loss gained on the approach lanes (each step's gain split between the lane at its start and at
    its end) is the lane data's to within 15 % (SUMO's laneData weighs each step by the vehicle's mean speed on the
    lane, the trip device by its end speed: 8-9 % more in laneData on this run)."""
    import shutil

    import libsumo  # lazy: optional extra [sumo]

    from cps_lirl.domains.traffic.gui import write_replay  # lazy: the module under test elsewhere

    d, m = mp_export
    copy = tmp_path / "export"
    shutil.copytree(d, copy)
    rep = write_replay(copy)
    libsumo.start(["sumo", "-c", str(rep.sumocfg)])
    loss: dict[str, float] = {}
    left: dict[str, int] = {}
    last_loss: dict[str, float] = {}
    last_lane: dict[str, str] = {}
    try:
        for _ in range(300):
            libsumo.simulationStep()
            for v in libsumo.vehicle.getIDList():
                tl, ln = libsumo.vehicle.getTimeLoss(v), libsumo.vehicle.getLaneID(v)
                gain, before = tl - last_loss.get(v, 0.0), last_lane.get(v, ln)
                loss[ln] = loss.get(ln, 0.0) + gain / 2
                loss[before] = loss.get(before, 0.0) + gain / 2
                if before != ln and ln.startswith(":"):
                    left[before] = left.get(before, 0) + 1
                last_loss[v], last_lane[v] = tl, ln
    finally:
        libsumo.close()
    net = read_network(copy / "grid3x5.net.xml")
    ours = theirs = 0.0
    for it in net.intersections:
        row = m["per_light"][it.tls_id]
        assert row["served"] == sum(left.get(ln, 0) for ln in it.in_lanes), it.tls_id
        ours += row["time_loss_s"]
        theirs += sum(loss.get(ln, 0.0) for ln in it.approach_lanes)
    assert theirs > 0 and ours == pytest.approx(theirs, rel=0.15)


def test_per_light_violations_sum_to_the_totals():
    """Raw random actions on grid3x5 break rules at many lights: each light's counts add up to the totals."""
    res = evaluate("traffic/grid3x5", policy="raw-random", episodes=1, env_options={"horizon": 120})
    m = res.episodes[0]
    pl = m["per_light"]
    assert m["violations"] > 0 and sum(r["violations"] > 0 for r in pl.values()) >= 2
    for k in MONITORED:
        assert sum(r[f"violations/{k}"] for r in pl.values()) == m[f"violations/{k}"], k
    assert sum(r["violations"] for r in pl.values()) == m["violations"]
    assert all(r["violations"] == sum(r[f"violations/{k}"] for k in MONITORED) for r in pl.values())


def test_figures_carry_the_per_light_values_and_the_runs(mp_export, tmp_path):
    pytest.importorskip("matplotlib")
    from cps_lirl.cli import main  # lazy: matplotlib behind it
    from cps_lirl.experiments.domain_plots import (  # lazy: matplotlib
        CLEARANCE_COLOURS, figure_bytes, figures, state_kind, state_runs,
    )

    d, m = mp_export
    figs = dict(figures(d))
    assert list(figs) == ["Waiting and queue", "Signal phases", "Per intersection", "Phase timeline"]
    delay_ax, queue_ax = figs["Per intersection"].axes
    pl = m["per_light"]
    assert [b.get_height() for b in delay_ax.patches] == pytest.approx([r["delay"] for r in pl.values()])
    heights = [b.get_height() for b in queue_ax.patches]
    assert heights == pytest.approx([r["queue"] for r in pl.values()] + [r["queue_max"] for r in pl.values()])
    assert [t.get_text() for t in queue_ax.get_xticklabels()] == list(pl)
    # the timeline: the network queue of timeseries.csv, and one bar per run of equal states per light
    q_ax, tl_ax = figs["Phase timeline"].axes
    ts = list(csv.DictReader((d / "timeseries.csv").open()))
    assert list(q_ax.get_lines()[0].get_ydata()) == [float(r["queue"]) for r in ts]
    by_tls: dict[str, list[tuple[int, str]]] = {}
    for r in csv.DictReader((d / "signals.csv").open()):
        by_tls.setdefault(r["tls_id"], []).append((int(r["time"]), r["state"]))
    first = next(iter(by_tls))
    runs = state_runs(by_tls[first])
    assert sum(n for _, n, _ in runs) == 300 and len(runs) > 5
    bars = {c.get_label(): c for c in tl_ax.collections}
    for kind in ("green", "yellow", "red"):
        want = [(t0, n) for t0, n, st in runs if state_kind(st) == kind]
        if not want:
            assert f"{first} {kind}" not in bars
            continue
        got = [tuple(p.vertices[0:3:2, 0]) for p in bars[f"{first} {kind}"].get_paths()]
        assert [(a, b - a) for a, b in got] == [(float(t0), float(n)) for t0, n in want], kind
    yellow = bars.get(f"{first} yellow")
    assert yellow is not None and tuple(yellow.get_facecolor()[0][:3]) == pytest.approx(
        tuple(int(CLEARANCE_COLOURS["yellow"][k:k + 2], 16) / 255 for k in (1, 3, 5)))
    # two different runs draw different figures; the CLI writes them
    other = tmp_path / "ft"
    evaluate("traffic/grid3x5", policy="fixed-time", episodes=1, export=other, env_options={"horizon": 300, "begin": 60})
    for title in ("Per intersection", "Phase timeline"):
        assert figure_bytes(figs[title]) != figure_bytes(dict(figures(other))[title])
    assert main(["plot", str(other), "--out", str(tmp_path / "figs")]) == 0
    assert {p.name for p in (tmp_path / "figs").iterdir()} >= {"per-intersection.png", "phase-timeline.png"}
