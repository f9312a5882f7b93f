"""Traffic inputs and outputs a traffic engineer brings: a .sumocfg (relative paths, several route files, begin and
end), ``begin``, SUMO options passed through (and SUMO's rejection as one line), teleports, tripinfo and emissions
kept in the export, fixed-time on an actuated net, actuated without an .actuated.add.xml."""

from __future__ import annotations

import re
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("libsumo")

import cps_lirl  # noqa: E402
from cps_lirl.cli import main  # noqa: E402
from cps_lirl.domains.traffic.env import SumoRunError, make_traffic  # noqa: E402
from cps_lirl.domains.traffic.network import SumoInputError  # noqa: E402
from cps_lirl.errors import ConfigError  # noqa: E402
from cps_lirl.domains.traffic.sumocfg import (  # noqa: E402
    Program, actuated_programs_xml, longest_common_green, parse_time, read_sumocfg,
)
from cps_lirl.registry import SCENARIOS  # noqa: E402
from tests.test_traffic_resco import _run  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
GRID = ROOT / "scenarios" / "sumo" / "grid3x5"


def _split_routes(src: Path, a: Path, b: Path) -> None:
    """The grid's vehicles, alternately into two route files (ids prefixed ``a_`` / ``b_``)."""
    root = ET.parse(src).getroot()
    outs = [ET.Element("routes"), ET.Element("routes")]
    for k, veh in enumerate(root.iter("vehicle")):
        veh.set("id", ("a_", "b_")[k % 2] + veh.get("id"))
        outs[k % 2].append(veh)
    for el, path in zip(outs, (a, b)):
        ET.ElementTree(el).write(path, encoding="unicode")


@pytest.fixture(scope="module")
def cfg_dir(tmp_path_factory) -> Path:
    """``cfg/run.sumocfg`` naming ``../net/g.net.xml``, two route files and a vehicle-type additional file,
    begin 0:01:40 (100 s), end 400."""
    d = tmp_path_factory.mktemp("cfg_case")
    (d / "net").mkdir()
    (d / "cfg").mkdir()
    shutil.copy(GRID / "grid3x5.net.xml", d / "net" / "g.net.xml")
    _split_routes(GRID / "grid3x5.rou.xml", d / "cfg" / "a.rou.xml", d / "cfg" / "b.rou.xml")
    (d / "cfg" / "types.add.xml").write_text('<additional><vType id="slowcar" maxSpeed="10"/></additional>\n')
    (d / "cfg" / "run.sumocfg").write_text(
        '<configuration>\n  <input>\n    <net-file value="../net/g.net.xml"/>\n'
        '    <route-files value="a.rou.xml, b.rou.xml"/>\n    <additional-files value="types.add.xml"/>\n'
        '  </input>\n  <time>\n    <begin value="0:01:40"/>\n    <end value="400"/>\n  </time>\n</configuration>\n')
    return d


# -- reading a .sumocfg ------------------------------------------------------------------------------------------
def test_sumocfg_paths_relative_to_the_file_several_routes_begin_end(cfg_dir):
    cfg = read_sumocfg(cfg_dir / "cfg" / "run.sumocfg")
    assert cfg.net == (cfg_dir / "net" / "g.net.xml").resolve()
    assert cfg.routes == ((cfg_dir / "cfg" / "a.rou.xml").resolve(), (cfg_dir / "cfg" / "b.rou.xml").resolve())
    assert cfg.additional == ((cfg_dir / "cfg" / "types.add.xml").resolve(),)
    assert (cfg.begin, cfg.end) == (100.0, 400.0)
    assert parse_time("1:07:00:00", "x") == 86400 + 25200 and parse_time("25200.5", "x") == 25200.5


def test_sumocfg_naming_a_missing_file_is_one_line(tmp_path):
    (tmp_path / "bad.sumocfg").write_text('<configuration><input><net-file value="nope.net.xml"/></input>'
                                          '</configuration>')
    with pytest.raises(SumoInputError, match=r"net-file 'nope.net.xml' not found") as e:
        read_sumocfg(tmp_path / "bad.sumocfg")
    assert "\n" not in str(e.value)
    (tmp_path / "notcfg.sumocfg").write_text("<routes/>")
    with pytest.raises(SumoInputError, match="expected <configuration>"):
        read_sumocfg(tmp_path / "notcfg.sumocfg")


def test_sumocfg_env_runs_both_route_files_from_begin(cfg_dir, tmp_path):
    cfg = str(cfg_dir / "cfg" / "run.sumocfg")
    env = make_traffic(sumocfg=cfg, signals="fixed-time", tripinfo=True)
    assert (env.begin, env.horizon) == (100, 300)  # the cfg's begin; horizon = end - begin
    assert [p.name for p in env.routes_paths] == ["a.rou.xml", "b.rou.xml"]
    assert [p.name for p in env.additional_files] == ["types.add.xml"]
    both = _run(env)
    files = env.export_record(tmp_path)
    assert "tripinfo.xml" in [p.name for p in files]
    trips = ET.parse(tmp_path / "tripinfo.xml").getroot().findall("tripinfo")
    assert {t.get("id")[:2] for t in trips} == {"a_", "b_"}
    assert min(float(t.get("depart")) for t in trips) >= 100  # SUMO began at 100 s
    assert both["begin_s"] == 100 and both["horizon_s"] == 300 and both["arrived"] == len(trips)
    one = _run(make_traffic(sumocfg=cfg, routes=str(cfg_dir / "cfg" / "a.rou.xml"), signals="fixed-time"))
    assert 0 < one["arrived"] < both["arrived"]  # explicit routes override the cfg's two files


def test_explicit_options_override_the_cfg(cfg_dir):
    env = make_traffic(sumocfg=str(cfg_dir / "cfg" / "run.sumocfg"), begin=200, horizon=60, signals="fixed-time")
    assert (env.begin, env.horizon) == (200, 60)
    env.close()
    env = make_traffic(sumocfg=str(cfg_dir / "cfg" / "run.sumocfg"), begin=150, signals="fixed-time")
    assert (env.begin, env.horizon) == (150, 250)  # the cfg's end stays the end
    env.close()


def test_begin_as_env_option_and_several_routes_through_the_registry(cfg_dir):
    opts = SCENARIOS.parse("traffic", {"net": str(cfg_dir / "net" / "g.net.xml"), "begin": "100",
                                       "routes": f"{cfg_dir / 'cfg' / 'a.rou.xml'},{cfg_dir / 'cfg' / 'b.rou.xml'}",
                                       "horizon": "120", "signals": "fixed-time"})
    m = _run(cps_lirl.make("traffic", **opts))
    assert m["begin_s"] == 100 and m["horizon_s"] == 120 and m["arrived"] > 0


# -- SUMO options, teleports ------------------------------------------------------------------------------------
def test_teleports_counted_and_sumo_args_passed_through(tmp_path):
    stats = tmp_path / "stats.xml"
    env = make_traffic("sumo/grid3x5/grid3x5.net.xml", "sumo/grid3x5/grid3x5-heavy.rou.xml", horizon=400,
                       signals="fixed-time", sumo_args=f"--time-to-teleport 20 --statistic-output {stats}")
    m = _run(env)
    sumo_says = ET.parse(stats).getroot().find("teleports")  # SUMO's own file, written at close
    assert m["teleports"] == float(sumo_says.get("total")) > 0
    assert m["teleports"] == m["teleports/jam"] + m["teleports/yield"] + m["teleports/wrong_lane"]
    default = _run(make_traffic("sumo/grid3x5/grid3x5.net.xml", "sumo/grid3x5/grid3x5.rou.xml", horizon=120,
                                signals="fixed-time"))
    assert default["teleports"] == 0.0  # present (the 300 s default teleport time is not reached)


def test_bad_sumo_args_are_one_line_errors(capsys):
    env = make_traffic("sumo/grid3x5/grid3x5.net.xml", "sumo/grid3x5/grid3x5.rou.xml", horizon=30,
                       sumo_args="--no-such-option 1")
    with pytest.raises(SumoRunError, match="no-such-option") as e:
        env.reset(seed=0)
    assert "\n" not in str(e.value) and "--sumo-args" in str(e.value)
    env.close()
    with pytest.raises(SumoInputError, match="-b is set by the env; use --begin"):
        make_traffic("sumo/grid3x5/grid3x5.net.xml", "sumo/grid3x5/grid3x5.rou.xml", sumo_args="-b 5")
    rc = main(["evaluate", "traffic/grid3x5", "--policy", "fixed-time", "--episodes", "1", "--horizon", "30",
               "--sumo-args=--step-length abc"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and err[-1].startswith("cps-lirl: error: ") and "step-length" in err[-1]


def test_evaluate_prints_the_simulated_period(capsys):
    rc = main(["evaluate", "traffic/grid3x5", "--policy", "fixed-time", "--episodes", "1", "--horizon", "60",
               "--begin", "30"])
    out = capsys.readouterr().out
    assert rc == 0 and re.search(r"delay [0-9.]+ s over 30-90 s, throughput [0-9.]+ veh/h, teleports 0", out), out


def test_tripinfo_and_emissions_kept_in_the_export(tmp_path):
    env = make_traffic("sumo/grid3x5/grid3x5.net.xml", "sumo/grid3x5/grid3x5.rou.xml", horizon=120,
                       signals="fixed-time", tripinfo=True, emissions=True)
    m = _run(env)
    names = sorted(p.name for p in env.export_record(tmp_path))
    assert names == ["emissions.xml", "grid3x5.net.xml", "lanedata.xml", "metrics.json", "signals.csv", "timeseries.csv",
                     "tripinfo.xml"]
    trips = ET.parse(tmp_path / "tripinfo.xml").getroot().findall("tripinfo")
    co2 = sum(float(t.find("emissions").get("CO2_abs")) for t in trips) / 1e6
    assert m["co2_kg"] == pytest.approx(co2) and co2 > 0
    assert ET.parse(tmp_path / "emissions.xml").getroot().find("timestep") is not None


# -- programs ---------------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def actuated_net(tmp_path_factory) -> Path:
    """The grid with every program turned actuated (greens minDur 5, maxDur 50), no .actuated.add.xml beside it."""
    d = tmp_path_factory.mktemp("actuated_net")
    text = (GRID / "grid3x5.net.xml").read_text()
    text = re.sub(r"<tlLogic[^>]*>", lambda m: m.group(0).replace('type="static"', 'type="actuated"'), text)
    text = re.sub(r'(<phase duration="[0-9.]+" state="([^"]*)")',
                  lambda m: m.group(1) + (' minDur="5" maxDur="50"' if "y" not in m.group(2) and "G" in m.group(2)
                                          else ""), text)
    assert 'type="actuated"' in text and "minDur" in text
    (d / "act.net.xml").write_text(text)
    shutil.copy(GRID / "grid3x5.rou.xml", d / "act.rou.xml")
    return d


def _states(env, seed: int = 3) -> list[list[str]]:
    _run(env, seed)
    return [s for _, s in env.signal_log]


def test_fixed_time_on_an_actuated_net_runs_its_durations_static(actuated_net, caplog):
    import libsumo  # lazy: the control run, SUMO on the actuated net as written

    static = _states(make_traffic("sumo/grid3x5/grid3x5.net.xml", "sumo/grid3x5/grid3x5.rou.xml", horizon=300,
                                  signals="fixed-time"))
    with caplog.at_level("INFO"):
        env = make_traffic(str(actuated_net / "act.net.xml"), str(actuated_net / "act.rou.xml"), horizon=300,
                           signals="fixed-time")
    assert any("run as static with their phase durations" in r.getMessage() for r in caplog.records)
    assert env.generated is not None and env.generated.name == "static.generated.add.xml"
    assert _states(env) == static
    # the control: SUMO left alone runs the net's actuated programs, which do not keep those durations
    libsumo.start(["sumo", "-n", str(actuated_net / "act.net.xml"), "-r", str(actuated_net / "act.rou.xml"),
                   "--seed", "3", "--no-step-log", "true", "--no-warnings", "true"])
    try:
        own = []
        for _ in range(300):
            own.append([libsumo.trafficlight.getRedYellowGreenState(t) for t in env.possible_agents])
            libsumo.simulationStep()
    finally:
        libsumo.close()
    assert own != static


def test_actuated_without_an_add_file_builds_programs_from_the_net(tmp_path):
    net, rou = tmp_path / "g.net.xml", tmp_path / "g.rou.xml"
    shutil.copy(GRID / "grid3x5.net.xml", net)  # the static grid, no g.actuated.add.xml beside it
    shutil.copy(GRID / "grid3x5.rou.xml", rou)
    env = make_traffic(str(net), str(rou), horizon=300, signals="actuated")
    assert env.generated is not None and env.additional == env.generated
    logic = ET.parse(env.generated).getroot().findall("tlLogic")
    assert len(logic) == 15 and {t.get("type") for t in logic} == {"actuated"}
    greens = [p for t in logic for p in t.findall("phase") if p.get("minDur")]
    # maxDur kept within max_red 120 s: a link waits through 3 other greens and 4 yellows of 3 s: (120 - 12) / 3
    assert greens and all((p.get("minDur"), p.get("maxDur")) == ("5", "36") for p in greens)
    assert max(env.tables[0].inter.phase_max) == 36 and env.tables[0].rules.max_red <= 120  # rules from this program
    states = _states(env)
    out = tmp_path / "export"
    assert "actuated.generated.add.xml" in [p.name for p in env.export_record(out)]
    static = _states(make_traffic(str(net), str(rou), horizon=300, signals="fixed-time"))
    assert states != static  # the detectors change the timing
    with pytest.raises(SumoInputError, match="actuated programs file .* not found"):
        make_traffic(str(net), str(rou), signals="actuated", additional=str(tmp_path / "missing.add.xml"))


def test_generated_actuated_greens_keep_max_red():
    """maxDur = min(max_green, g): with every green at g a link waits at most max_red (hand-made programs)."""
    two = ["Gr", "yr", "rG", "ry"]  # link 0 waits through "yr", "rG", "ry": 3 + g + 3 <= max_red
    assert longest_common_green(two, [30, 3, 30, 3], 40) == 34
    four = ["Grrr", "yrrr", "rGrr", "ryrr", "rrGr", "rryr", "rrrG", "rrry"]  # 3 other greens, 4 yellows of 3 s
    assert longest_common_green(four, [30, 3] * 4, 120) == 36
    assert longest_common_green(["GG", "yy"], [30, 3], 120) == np.inf  # nobody waits through a green
    phases = tuple({"duration": str(d), "state": st} for d, st in zip([50, 3] * 4, four))
    prog = {"A": Program("A", "0", "static", "0", phases)}
    greens = [ph for ph in ET.fromstring(actuated_programs_xml(prog, 5, 60, 120).split("?>", 1)[1]).iter("phase")
              if ph.get("minDur")]
    assert [(g.get("duration"), g.get("minDur"), g.get("maxDur")) for g in greens] == [("36", "5", "36")] * 4
    assert all(g.get("maxDur") == "60" for g in ET.fromstring(
        actuated_programs_xml(prog, 5, 60).split("?>", 1)[1]).iter("phase") if g.get("minDur"))  # no max_red given
    tight = ET.fromstring(actuated_programs_xml(prog, 5, 60, 14).split("?>", 1)[1])  # yellows alone: 12 s
    assert {g.get("maxDur") for g in tight.iter("phase") if g.get("minDur")} == {"5"}


def test_phases_option_reaches_the_phase_table():
    tables = {}
    for phases in ("all", "program"):
        env = make_traffic("sumo/grid3x5/grid3x5.net.xml", "sumo/grid3x5/grid3x5.rou.xml", horizon=30, phases=phases)
        tables[phases] = env.tables
        env.close()
    for full, prog in zip(tables["all"], tables["program"]):
        assert prog.k < full.k
        assert set(prog.phases) <= set(prog.inter.greens) | {"r" * prog.n}
    with pytest.raises(ConfigError, match="'phases' is 'some'"):
        cps_lirl.make("traffic/grid3x5", phases="some")
