"""Random start windows and a warm-up: the begin drawn from the reset's seed (the same seed the same begin, other
seeds other begins, none drawn by default), SUMO running from it, the warm-up running the network's program, its
arrivals left out of the metrics, the demand check's warnings, and a seeded episode that repeats itself."""

from __future__ import annotations

import json
import logging
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("libsumo")

import libsumo  # noqa: E402

from cps_lirl.domains.traffic.env import make_traffic  # noqa: E402
from cps_lirl.domains.traffic.start import check_demand, demand_span  # noqa: E402

NET = "sumo/grid3x5/grid3x5.net.xml"
ROU = "sumo/grid3x5/grid3x5.rou.xml"
ROOT = Path(__file__).resolve().parents[1]


def test_start_window_draws_the_begin_from_the_seed():
    env = make_traffic(NET, ROU, horizon=30, begin=100, start_window=900)
    try:
        begins = {}
        for seed in range(6):
            _, infos = env.reset(seed=seed)
            b = infos[env.possible_agents[0]]["begin_s"]
            assert b == env.episode_begin == 100 + env.start_offset and 100 <= b <= 1000
            assert libsumo.simulation.getTime() == b  # SUMO itself starts there
            begins[seed] = b
        assert len(set(begins.values())) >= 5  # different seeds, different parts of the demand
        for seed in (0, 3):
            _, infos = env.reset(seed=seed)
            assert infos[env.possible_agents[0]]["begin_s"] == begins[seed]
    finally:
        env.close()


def test_no_window_begins_at_begin_and_the_metrics_say_where():
    env = make_traffic(NET, ROU, horizon=20, begin=50, signals="fixed-time", central=True)
    try:
        _, info = env.reset(seed=4)
        assert info["begin_s"] == 50
        done = False
        while not done:
            *_, term, trunc, info = env.step(env.action_space.sample())
            done = term or trunc
        m = info["episode_metrics"]
        assert (m["begin_s"], m["start_offset_s"], m["warmup_s"], m["warmup_arrived"]) == (50, 0, 0, 0)
    finally:
        env.close()


def _run(env, seed: int, tmp: Path | None = None) -> tuple[dict, list]:
    rng = np.random.default_rng(seed)
    obs, infos = env.reset(seed=seed)
    first = obs
    while env.agents:
        acts = {a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents}
        _, _, _, _, infos = env.step(acts)
    if tmp is not None:
        env.export_record(tmp)
    return infos[env.possible_agents[0]]["episode_metrics"], first


def test_a_seeded_episode_with_window_and_warmup_repeats(tmp_path):
    env = make_traffic(NET, ROU, horizon=120, start_window=1200, warmup=150, tripinfo=True)
    try:
        m1, o1 = _run(env, 11)
        m2, o2 = _run(env, 11, tmp_path)
        m3, _ = _run(env, 12)
    finally:
        env.close()
    drop = {"per_light"}
    assert {k: v for k, v in m1.items() if k not in drop} == {k: v for k, v in m2.items() if k not in drop}
    assert all(np.array_equal(o1[a][k], o2[a][k]) for a in o1 for k in o1[a])
    assert m3["begin_s"] != m1["begin_s"] and m1["violations"] == 0
    # the warm-up's arrivals are tripinfo's first vehicles, left out of the episode's trips
    trips = ET.parse(tmp_path / "tripinfo.xml").getroot().findall("tripinfo")
    t0 = m2["begin_s"]
    n = int(m2["warmup_arrived"])
    assert m2["arrived"] == len(trips) - n and m2["arrived"] > 0 and n > 0
    # (SUMO stamps a vehicle that arrives in its step from t with arrival t)
    assert all(float(t.get("arrival")) < t0 for t in trips[:n]) and all(float(t.get("arrival")) >= t0 for t in trips[n:])
    assert np.mean([float(t.get("timeLoss")) + float(t.get("departDelay")) for t in trips[n:]]) == pytest.approx(
        m2["delay"])
    meta = json.loads((tmp_path / "metrics.json").read_text())
    assert meta["begin_s"] == t0 and meta["warmup_s"] == 150 and meta["sumo"]["begin"] == t0 - 150


def test_warmup_runs_the_network_program_then_clears_it():
    """Agents taking over after a 60 s warm-up find the lanes and lights as the net's fixed-time program leaves them
    at 60 s; the lights then show yellow where the program showed green or yellow, then red, before any decision."""
    fixed = make_traffic(NET, ROU, horizon=120, begin=600, signals="fixed-time")
    try:
        fixed.reset(seed=5)  # the same reset seed as below: the same SUMO seed
        while fixed.now < 60:
            fixed.step({})
        lanes_f = (fixed._lanes.halt.copy(), fixed._lanes.count.copy())
        program = [libsumo.trafficlight.getRedYellowGreenState(t) for t in fixed.possible_agents]
        assert [libsumo.trafficlight.getProgram(t) for t in fixed.possible_agents] == \
            [it.program_id for it in fixed.network.intersections]
    finally:
        fixed.close()
    warm = make_traffic(NET, ROU, horizon=60, begin=600, warmup=60)
    try:
        _, infos = warm.reset(seed=5)
        assert infos[warm.possible_agents[0]]["begin_s"] == 660 and libsumo.simulation.getTime() == 660
        assert np.array_equal(warm._lanes.halt, lanes_f[0]) and np.array_equal(warm._lanes.count, lanes_f[1])
        assert lanes_f[1].sum() > 10  # the warm-up filled the network
        assert not any(infos[a]["decision"] for a in warm.possible_agents)  # every light is clearing first
        rng = np.random.default_rng(0)
        m = None
        while warm.agents:
            acts = {a: rng.uniform(-1, 1, warm.action_space(a).shape).astype(np.float32) for a in warm.agents}
            *_, infos = warm.step(acts)
        m = infos[warm.possible_agents[0]]["episode_metrics"]
        shown = dict(warm.signal_log)
        for i, (tid, st) in enumerate(zip(warm.possible_agents, program)):
            tab = warm.tables[i]
            assert shown[0][i] == "".join("y" if c in "GgsoOyY" else "r" for c in st), tid
            assert shown[tab.yellow_s][i] == "r" * len(st), tid
        assert m["violations"] == 0 and m["warmup_s"] == 60
    finally:
        warm.close()
    # the control: agents from a cold start at 660 s see an empty network
    cold = make_traffic(NET, ROU, horizon=30, begin=660)
    try:
        cold.reset(seed=5)
        assert cold._lanes.count.sum() == 0
    finally:
        cold.close()


def test_demand_span_and_the_warnings(tmp_path, caplog):
    rou = tmp_path / "d.rou.xml"
    rou.write_text('<routes><vType id="t"/><route id="r" edges="a"/>'
                   '<vehicle id="v0" route="r" depart="120"/><trip id="t0" from="a" to="b" depart="0:01:00"/>'
                   '<vehicle id="v1" route="r" depart="triggered"/>'
                   '<flow id="f" route="r" begin="300" end="900" period="10"/></routes>')
    assert demand_span([rou]) == (60, 900)
    with caplog.at_level(logging.WARNING):
        assert check_demand([rou], 0, 300, 160, 500) is None  # ends at 960: within the minute's slack
        assert check_demand([rou], 0, 0, 0, 2000) is None  # no window nor warm-up: the period is the user's
        msg = check_demand([rou], 0, 300, 161, 500)
        assert msg and "= 961 s is past the route files' last departure at 900 s" in msg
        early = check_demand([rou], 0, 0, 0, 60)
        assert early and "before the route files' first departure at 60 s" in early
    assert [r.getMessage() for r in caplog.records] == [msg, early]
    caplog.clear()
    with caplog.at_level(logging.WARNING):  # the env checks at construction (grid3x5's demand: 0-3600 s)
        make_traffic(NET, ROU, horizon=3000, start_window=600, warmup=61).close()
    assert any("3661 s is past the route files' last departure at 3600 s" in r.getMessage() for r in caplog.records)


def test_parallel_api_with_a_window_and_a_warmup():
    from pettingzoo.test import parallel_api_test

    env = make_traffic(NET, ROU, horizon=60, start_window=600, warmup=30, observation="wait", reward="speed")
    try:
        parallel_api_test(env, num_cycles=30)
    finally:
        env.close()
