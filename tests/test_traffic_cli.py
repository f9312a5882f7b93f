"""``cps-lirl evaluate traffic --net --routes --horizon`` on a network given by path."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pytest.importorskip("libsumo")

from cps_lirl.cli import main  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SPIDER = ROOT / "scenarios/sumo/spider"


def test_evaluate_any_network_by_path(tmp_path, capsys):
    rc = main(["evaluate", "traffic", "--policy", "max-pressure", "--episodes", "1", "--net",
               str(SPIDER / "spider.net.xml"), "--routes", str(SPIDER / "spider.rou.xml"), "--horizon", "90",
               "--export", str(tmp_path), "--json"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    assert out["mean"]["violations"] == 0 and out["mean"]["horizon_s"] == 90
    rows = (tmp_path / "signals.csv").read_text().splitlines()
    assert len(rows) == 1 + 90 * 11
    assert (tmp_path / "spider.net.xml").is_file()


def test_bad_traffic_input_is_one_line(tmp_path, capsys):
    rc = main(["evaluate", "traffic", "--policy", "fixed-time", "--net", str(SPIDER / "spider.net.xml"),
               "--routes", str(tmp_path / "none.rou.xml")])
    assert rc == 2
    err = capsys.readouterr().err.strip()
    assert "none.rou.xml" in err and "not found" in err and len(err.splitlines()) == 1
    rc = main(["evaluate", "traffic", "--policy", "fixed-time", "--horizon", "60"])
    assert rc == 2 and "net" in capsys.readouterr().err


def test_rules_prints_the_report_of_the_programs_the_run_uses(capsys):
    from cps_lirl.domains.traffic.spec import REPORT_FIELDS  # lazy: with the cli's import above

    assert main(["rules", "traffic/spider"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split()[:len(REPORT_FIELDS) - 1] == list(REPORT_FIELDS[:-1])
    assert main(["rules", "traffic/spider", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(lines) == 1 + len(rows) and all(list(r) == list(REPORT_FIELDS) for r in rows)
    lights = {r["tls_id"] for r in rows}
    assert len(rows) == 7 * len(lights) and {r["rule"] for r in rows} >= {"conflict", "max_red", "phases"}
    assert all("static program" in r["note"] for r in rows if r["rule"] == "phases")
    # actuated: spider.actuated.add.xml's programs (maxDur 50 s) are what the rules come from
    assert main(["rules", "traffic/spider", "--env-opt", "signals=actuated", "--json"]) == 0
    act = json.loads(capsys.readouterr().out)
    assert all("actuated program 'actuated'" in r["note"] for r in act if r["rule"] == "phases")
    assert [r["value"] for r in act if r["rule"] == "max_red"] != [r["value"] for r in rows if r["rule"] == "max_red"]
    assert main(["rules", "traffic/spider", "--env-opt", "max_red=90", "--json"]) == 0
    assert {r["declared"] for r in json.loads(capsys.readouterr().out) if r["rule"] == "max_red"} == {90}


def test_rules_of_a_scenario_of_another_domain_is_one_line(capsys):
    assert main(["rules", "assembly/J10R3"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "traffic scenario" in err and "traffic/spider" in err
