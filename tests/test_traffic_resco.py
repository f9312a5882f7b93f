"""The RESCO maps as scenarios: found in the installed sumo-rl without importing it, listed with their benchmark
hour, run from their .sumocfg's begin; a one-line error naming the extra when sumo-rl is absent."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import xml.etree.ElementTree as ET
from types import SimpleNamespace

import pytest

import cps_lirl
from cps_lirl.cli import main
from cps_lirl.domains.traffic import resco
from cps_lirl.domains.traffic.sumocfg import read_sumocfg
from cps_lirl.errors import UserError
from cps_lirl.registry import SCENARIOS

HAVE_RESCO = importlib.util.find_spec("sumo_rl") is not None
needs_resco = pytest.mark.skipif(not HAVE_RESCO, reason="sumo-rl (extra [resco]) is not installed")


def test_every_map_is_a_scenario_listed_with_its_hour(capsys):
    assert main(["scenarios"]) == 0
    lines = [ln for ln in capsys.readouterr().out.splitlines() if ln.startswith("traffic/resco-")]
    assert len(lines) == len(resco.MAPS) == 8
    line = next(ln for ln in lines if ln.startswith("traffic/resco-cologne8 "))
    assert "8 signals" in line and "25200-28800 s" in line and "[resco]" in line
    assert SCENARIOS.entry("traffic/resco-ingolstadt7").kwargs["sumocfg"] == "resco:ingolstadt7"


@needs_resco
def test_the_table_matches_the_installed_maps():
    for name, m in resco.MAPS.items():
        cfg = read_sumocfg(resco.resco_sumocfg(name))
        assert (cfg.begin, cfg.end) == (m.begin, m.end), name
        assert len(ET.parse(cfg.net).getroot().findall("tlLogic")) == m.signals, name
    # finding a map imports nothing of sumo-rl (it would set up its own libsumo/traci)
    code = ("import sys, cps_lirl.domains.traffic.resco as r; r.resco_sumocfg('cologne8'); "
            "print('sumo_rl' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


@needs_resco
def test_cologne8_from_its_begin_with_fixed_time():
    pytest.importorskip("libsumo")
    env = cps_lirl.make("traffic/resco-cologne8", signals="fixed-time", horizon=300)
    assert (env.begin, env.horizon, len(env.possible_agents)) == (25200, 300, 8)
    m = _run(env)
    assert m["begin_s"] == 25200 and m["arrived"] > 20 and m["throughput"] > 0 and "teleports" in m
    # the control: the same map from 0 s has no traffic yet (its demand starts at 7 am)
    early = _run(cps_lirl.make("traffic/resco-cologne8", signals="fixed-time", horizon=300, begin=0))
    assert early["arrived"] == 0


def _run(env, seed: int = 0) -> dict[str, float]:
    """The episode metrics of one episode of ``env`` with nobody acting (its programs run), the env closed after."""
    try:
        env.reset(seed=seed)
        info = {}
        while env.agents:
            _, _, _, _, info = env.step({})
        return info[env.possible_agents[0]]["episode_metrics"]
    finally:
        env.close()


def test_without_sumo_rl_the_error_names_the_extra(monkeypatch):
    monkeypatch.setattr(resco, "importlib", SimpleNamespace(util=SimpleNamespace(find_spec=lambda name: None)))
    with pytest.raises(UserError, match=r"pip install 'cps-lirl\[resco\]'") as e:
        cps_lirl.make("traffic/resco-grid4x4", signals="fixed-time")
    assert "\n" not in str(e.value)
    with pytest.raises(UserError, match="unknown RESCO map 'paris'; allowed: grid4x4"):
        resco.resco_sumocfg("paris")
