"""``cps_lirl.experiments.domain_plots`` and ``cps-lirl plot``: per domain a short real episode is exported, its
figures are checked against the record's own files (bars per operation, the power line's peak, the cars' energy,
the signal states), and the CLI writes PNG and SVG files for an export and for a run directory."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from matplotlib.colors import to_rgba  # noqa: E402

from cps_lirl.cli import main  # noqa: E402
from cps_lirl.errors import UserError  # noqa: E402
from cps_lirl.experiments.domain_plots import STATE_COLOURS, figures, slug  # noqa: E402
from cps_lirl.experiments.run import RunConfig, evaluate, train  # noqa: E402


def _csv(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def _line(ax, label: str):
    found = [ln for ln in ax.get_lines() if ln.get_label() == label]
    assert len(found) == 1, [ln.get_label() for ln in ax.get_lines()]
    return found[0]


def _stairs(ax, label: str):
    found = [p for p in ax.patches if p.get_label() == label]
    assert len(found) == 1, [p.get_label() for p in ax.patches]
    return found[0]


def _by_title(figs) -> dict:
    titles = [t for t, _ in figs]
    assert len(set(titles)) == len(titles) and all(slug(t) for t in titles)
    for _, fig in figs:
        assert fig.axes and all(ax.has_data() for ax in fig.axes)
    return dict(figs)


@pytest.fixture(scope="module")
def assembly_export(tmp_path_factory):
    d = tmp_path_factory.mktemp("assembly")
    evaluate("assembly/elevator-pilot", policy="line0-first", episodes=1, export=d)
    return d


#: a replayed morning: 10 cars in the first 2 hours of a 3-hour episode, some leave short, two stay past its end
SESSIONS = """session_id,arrival,departure,energy_kwh,max_power_kw,connector
C0,2.0,90.0,20.0,50.0,ccs
C1,5.5,40.0,60.0,50.0,ccs
C2,10.0,200.0,30.0,11.0,type2
C3,12.0,70.0,15.0,11.0,type2
C4,30.0,95.0,45.0,150.0,ccs
C5,41.0,60.0,25.0,11.0,type2
C6,55.0,300.0,40.0,50.0,chademo
C7,70.0,160.0,12.0,11.0,type2
C8,88.0,150.0,35.0,150.0,ccs
C9,115.0,170.0,8.0,11.0,type2
"""


@pytest.fixture(scope="module")
def evgrid_export(tmp_path_factory):
    d = tmp_path_factory.mktemp("evgrid")
    sessions = d / "replay.csv"
    sessions.write_text(SESSIONS)
    evaluate("evgrid/default", policy="edf", episodes=1, export=d / "export",
             env_options={"horizon": 36, "sessions": str(sessions)})
    return d / "export"


@pytest.fixture(scope="module")
def traffic_export(tmp_path_factory):
    pytest.importorskip("libsumo")
    d = tmp_path_factory.mktemp("traffic")  # spider: 11 signals, more than the 4 shown
    evaluate("traffic/spider", policy="max-pressure", episodes=1, export=d, env_options={"horizon": 120})
    return d


@pytest.fixture(scope="module")
def platform_export(tmp_path_factory):
    import cps_lirl

    d = tmp_path_factory.mktemp("platform")
    env = cps_lirl.make("platform/platform")
    env.reset(seed=2)
    for k in range(8):  # short runs, then a leap: several decisions of two kinds
        slot = 2 if k == 7 else 0
        _, _, term, trunc, _ = env.step({"slot": slot, "params": np.full((3, 1), -0.5 if slot == 0 else 1.0,
                                                                          np.float32)})
        if term or trunc:
            break
    env.export_record(d)
    return d


def test_assembly_gantt_and_energy(assembly_export):
    sched = json.loads((assembly_export / "schedule.json").read_text())
    ops = sched["operations"]
    figs = _by_title(figures(assembly_export))
    assert list(figs) == ["Schedule per workcell", "Energy per workcell"]
    (gantt,) = figs["Schedule per workcell"].axes
    bars = gantt.containers[0]
    assert len(bars) == len(ops) == 15
    for bar, o in zip(bars, ops):  # each bar spans its operation on its workcell's row
        assert bar.get_x() == pytest.approx(o["start"]) and bar.get_width() == pytest.approx(o["end"] - o["start"])
        assert bar.get_y() + bar.get_height() / 2 == pytest.approx(o["robot"])
    (mk,) = [ln for ln in gantt.get_lines()]
    assert mk.get_xdata()[0] == pytest.approx(max(o["end"] for o in ops)) == pytest.approx(sched["makespan"])
    (energy,) = figs["Energy per workcell"].axes
    heights = [b.get_height() for b in energy.containers[0]]
    cells = sorted({o["robot"] for o in ops})
    assert len(heights) == len(cells) == 2
    scale = {"[kJ]": 1e3, "[J]": 1.0}[energy.get_ylabel().split()[-1]]
    for r in cells:
        assert heights[r] * scale == pytest.approx(sum(o["energy"] for o in ops if o["robot"] == r))


def test_evgrid_power_voltage_chargers_cars(evgrid_export):
    feeder = _csv(evgrid_export / "feeder.csv")
    limits = json.loads((evgrid_export / "limits.json").read_text())
    metrics = json.loads((evgrid_export / "metrics.json").read_text())["metrics"]
    figs = _by_title(figures(evgrid_export))
    assert list(figs) == ["Station power", "Bus voltage", "Power per charger", "Cars served"]
    (ax,) = figs["Station power"].axes
    p = _stairs(ax, "transformer P [kW]").get_data().values
    assert p.max() == max(float(r["transformer_kw"]) for r in feeder) and len(p) == len(feeder) == 36
    assert _line(ax, "rating 315 kVA").get_ydata()[0] == limits["transformer_kva"]
    assert ax.get_xlim() == (0.0, 36 * 5 * 60.0)  # seconds from midnight, 5-minute steps
    assert ax.xaxis.get_major_formatter()(3 * 3600, 0) == "3:00"
    (ax,) = figs["Bus voltage"].axes
    v = _stairs(ax, "lowest bus voltage").get_data().values
    assert v.min() == min(float(r["min_voltage_pu"]) for r in feeder)
    band = [ln.get_ydata()[0] for ln in ax.get_lines()]
    assert band == limits["voltage_pu"]
    (ax,) = figs["Power per charger"].axes
    rows = _csv(evgrid_export / "charging.csv")
    per_step = np.zeros(36)
    for r in rows:
        per_step[int(r["step"])] += float(r["power_kw"])
    assert per_step.max() > 0
    top = np.max([c.get_paths()[0].vertices[:, 1].max() for c in ax.collections])
    assert top == pytest.approx(per_step.max())
    (ax,) = figs["Cars served"].axes
    delivered = next(c for c in ax.containers if c.get_label() == "delivered")
    requested = next(c for c in ax.containers if c.get_label() == "requested")
    sessions = _csv(evgrid_export / "sessions.csv")
    arrived = [s for s in sessions if float(s["arrival"]) < 36 * 5]
    assert len(requested) == len(delivered) == len(arrived) == metrics["arrivals"] == 10
    assert sorted(b.get_height() for b in requested) == pytest.approx(sorted(float(s["energy_kwh"]) for s in arrived))
    assert sum(b.get_height() for b in delivered) == pytest.approx(metrics["energy_delivered_kwh"], abs=1e-3)
    green = to_rgba("#2ca02c")  # fully charged: as many as the env counted completed
    assert sum(tuple(b.get_facecolor()) == green for b in delivered) == metrics["completed"] == 7


def test_traffic_waiting_queue_and_phases(traffic_export):
    ts = _csv(traffic_export / "timeseries.csv")
    meta = json.loads((traffic_export / "metrics.json").read_text())
    assert [int(r["time"]) for r in ts] == list(range(0, 120, 10))
    # the series is sampled where the queue metric is: the mean halting per intersection is the metric
    signals = _csv(traffic_export / "signals.csv")
    n_tls = len({r["tls_id"] for r in signals})
    halt = np.array([float(r["halting"]) for r in ts])
    assert n_tls == 11 and halt.mean() / n_tls == pytest.approx(meta["metrics"]["queue"], rel=1e-12)
    assert [float(r["queue"]) for r in ts] == pytest.approx(halt / n_tls, rel=1e-5)
    figs = _by_title(figures(traffic_export))
    assert list(figs) == ["Waiting and queue", "Signal phases", "Per intersection", "Phase timeline"]
    wait_ax, queue_ax = figs["Waiting and queue"].axes
    halting = _line(queue_ax, "halting (approach lanes)")
    assert list(halting.get_ydata()) == [float(r["halting"]) for r in ts] and max(halting.get_ydata()) > 0
    assert list(_line(wait_ax, "mean waiting (approach lanes)").get_ydata()) == [float(r["mean_waiting_s"])
                                                                                 for r in ts]
    phase_axes = figs["Signal phases"].axes
    assert len(phase_axes) == 4  # max_intersections of 11
    first = signals[0]["tls_id"]
    states = [r["state"] for r in signals if r["tls_id"] == first]
    img = phase_axes[0].images[0].get_array()
    assert img.shape == (len(states[0]), 120)
    letters = list(STATE_COLOURS)
    for t in (0, 37, 119):  # the colour index of every link at a few seconds is its SUMO letter
        assert [letters[int(k)] for k in img[:, t]] == list(states[t])
    assert len(figures(traffic_export, max_intersections=2)[1][1].axes) == 2
    with pytest.raises(UserError, match="max_intersections"):
        figures(traffic_export, max_intersections=0)


def test_platform_trajectory(platform_export):
    rows = _csv(platform_export / "episode.csv")
    assert len(rows) >= 3 and {r["action"] for r in rows} >= {"run"}
    figs = _by_title(figures(platform_export))
    assert list(figs) == ["Trajectory"]
    path_ax, x_ax, param_ax = figs["Trajectory"].axes
    assert list(path_ax.get_lines()[0].get_xdata()) == [float(r["x"]) for r in rows]
    assert list(x_ax.get_lines()[0].get_ydata()) == [float(r["x"]) for r in rows]
    points = sum(len(c.get_offsets()) for c in param_ax.collections)
    assert points == len(rows)


def test_no_record_is_a_user_error(tmp_path, capsys):
    with pytest.raises(UserError, match="no exported record"):
        figures(tmp_path)
    with pytest.raises(UserError, match="no such directory"):
        figures(tmp_path / "missing")
    assert main(["plot", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert "no exported record" in err and len(err.splitlines()) == 1
    assert main(["plot", str(tmp_path / "missing")]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


def test_cli_writes_png_and_svg(assembly_export, evgrid_export, tmp_path, capsys):
    assert main(["plot", str(assembly_export), "--out", str(tmp_path / "png")]) == 0
    printed = [ln.split(": ", 1)[1] for ln in capsys.readouterr().out.splitlines()]
    assert sorted(Path(p).name for p in printed) == ["energy-per-workcell.png", "schedule-per-workcell.png"]
    for p in printed:
        assert Path(p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["plot", str(evgrid_export), "--out", str(tmp_path / "svg"), "--format", "svg"]) == 0
    names = sorted(p.name for p in (tmp_path / "svg").iterdir())
    assert names == ["bus-voltage.svg", "cars-served.svg", "power-per-charger.svg", "station-power.svg"]
    assert all(b"<svg" in (tmp_path / "svg" / n).read_bytes()[:400] for n in names)
    capsys.readouterr()
    with pytest.raises(SystemExit) as e:  # argparse's choices
        main(["plot", str(evgrid_export), "--format", "pdf"])
    assert e.value.code == 2
    assert main(["plot", str(evgrid_export), "extra"]) == 2


def test_cli_plots_a_run_directory_and_keeps_energy_curve(tmp_path, capsys, one_thread):
    run = train(RunConfig(scenario="platform/platform", agent="pdqn", episodes=2, seed=0),
                tmp_path / "runs", progress=False)
    assert main(["plot", str(run)]) == 0
    out = capsys.readouterr().out
    assert (run / "figures" / "trajectory.png").is_file() and "trajectory.png" in out
    assert (run / "evaluation.json").is_file()  # the greedy episode that was plotted
    png = tmp_path / "ec.png"
    assert main(["plot", "energy-curve", "assembly/elevator-pilot", "--out", str(png), "--points", "4"]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG" and f"figure: {png}" in capsys.readouterr().out
    assert main(["plot", "energy-curve"]) == 2
    assert "SCENARIO" in capsys.readouterr().err
