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
