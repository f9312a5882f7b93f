"""Rewards and observations by name: each reward equals its formula recomputed from SUMO's vehicles (not the lane
getters the env reads), the default is the queue every earlier run used, the observations' spaces contain them
(PettingZoo's and Gymnasium's checkers) and their new parts are what their docstrings say."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("libsumo")

import libsumo  # noqa: E402

import cps_lirl  # noqa: E402
from cps_lirl.domains.traffic.env import make_traffic  # noqa: E402
from cps_lirl.domains.traffic.lanes import LaneData, LaneLayout  # noqa: E402
from cps_lirl.domains.traffic.reward import REWARD_SCALE, REWARDS, SPEED_SCALE, WAIT_S  # noqa: E402
from cps_lirl.errors import ConfigError  # noqa: E402

NET = "sumo/grid3x5/grid3x5.net.xml"
ROU = "sumo/grid3x5/grid3x5.rou.xml"


def vehicles_by_lane() -> dict[str, list[str]]:
    out: dict[str, list[str]] = {}
    for v in libsumo.vehicle.getIDList():
        out.setdefault(libsumo.vehicle.getLaneID(v), []).append(v)
    return out


def expected(env, name: str, dt: int, prev_wait: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """Each intersection's reward ``name`` from SUMO's vehicles now (speeds, waiting times, lanes), and the
    approaches' summed waiting seconds (for the next step's ``delay``)."""
    by_lane = vehicles_by_lane()
    out, waits = [], []
    for it in env.network.intersections:
        app = list(it.approach_lanes)
        vs = [(v, ln) for ln in app for v in by_lane.get(ln, [])]
        halt = sum(libsumo.vehicle.getSpeed(v) < 0.1 for v, _ in vs)
        wait = sum(libsumo.vehicle.getWaitingTime(v) for v, _ in vs)
        waits.append(wait)
        if name == "queue":
            out.append(-halt * dt * REWARD_SCALE)
        elif name == "wait":
            out.append(-wait * dt * REWARD_SCALE / WAIT_S)
        elif name == "pressure":
            n_in = sum(len(by_lane.get(ln, [])) for ln in it.in_lanes)
            n_out = sum(len(by_lane.get(ln, [])) for ln in it.out_lanes)
            out.append(-abs(n_in - n_out) * dt * REWARD_SCALE)
        elif name == "speed":
            moving, n = 0.0, 0
            for ln in app:
                on = by_lane.get(ln, [])
                if on:
                    mean = np.mean([libsumo.vehicle.getSpeed(v) for v in on])
                    moving += len(on) * min(mean / libsumo.lane.getMaxSpeed(ln), 1.0)
                    n += len(on)
            out.append(((moving / n if n else 1.0) - 1.0) * dt * SPEED_SCALE)
        elif name == "delay":
            out.append(np.nan)  # filled below from the previous step's waiting
    waits = np.array(waits, float)
    if name == "delay":
        out = (prev_wait - waits) * REWARD_SCALE
    return np.array(out, float), waits


def test_each_reward_on_a_hand_made_two_light_situation():
    """Two lights: the first's approaches a, b (in: a, out: c), the second's c (in: c, out: d); a 5 s step."""
    ix = np.array
    lay = LaneLayout(["a", "b", "c", "d"], ix([10.0] * 4), [ix([0, 1]), ix([2])], [ix([0]), ix([2])],
                     [ix([2]), ix([3])], ix([0, 1, 2]), ["a", "b", "c"], ix([[0, 1], [2, -1]]),
                     ix([[False, False], [False, True]]))
    speed_limit = ix([10.0] * 4)
    prev = LaneData(ix([0.0] * 4), ix([0.0] * 4), ix([10.0, 0, 20, 0]), ix([0.0] * 4), speed_limit)
    cur = LaneData(ix([2.0, 1, 3, 0]), ix([4.0, 2, 5, 1]), ix([30.0, 10, 60, 0]), ix([2.0, 5, 0, 10]), speed_limit)
    want = {
        "queue": [-(2 + 1) * 5 / 1000, -3 * 5 / 1000],
        "delay": [((10 + 0) - (30 + 10)) / 1000, (20 - 60) / 1000],
        "pressure": [-abs(4 - 5) * 5 / 1000, -abs(5 - 1) * 5 / 1000],
        "wait": [-(30 + 10) * 5 / 30_000, -60 * 5 / 30_000],
        # (4 vehicles at 2/10 + 2 at 5/10) / 6 = 0.3; 5 vehicles standing: 0
        "speed": [(0.3 - 1) * 5 / 100, (0 - 1) * 5 / 100],
    }
    for name, w in want.items():
        np.testing.assert_allclose(REWARDS[name].fn(lay, prev, cur, 5), w, rtol=1e-12, err_msg=name)
    empty = LaneData(*(ix([0.0] * 4) for _ in range(4)), speed_limit)
    np.testing.assert_array_equal(REWARDS["speed"].fn(lay, empty, empty, 5), [0.0, 0.0])  # nobody there: the best


@pytest.mark.parametrize("name", sorted(REWARDS))
def test_each_reward_is_its_formula_from_the_vehicles(name):
    env = make_traffic(NET, ROU, horizon=240, reward=name)
    rng = np.random.default_rng(0)
    try:
        env.reset(seed=1)
        prev = np.zeros(len(env.possible_agents))
        seen = []
        while env.agents:
            t0 = env.now
            acts = {a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents}
            # the step's end is read before the episode's end closes SUMO: step to the horizon's second before
            if env.horizon - t0 <= 60:
                break
            _, rew, *_ = env.step(acts)
            want, prev = expected(env, name, env.now - t0, prev)
            got = np.array([rew[a] for a in env.possible_agents])
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12)
            seen.append(got)
        seen = np.array(seen)
        assert len(seen) >= 5 and np.abs(seen).max() > 0  # traffic was there: the check compared something
        if name != "delay":
            assert (seen <= 0).all()  # 0 is the best: no queue, no pressure, no waiting, every vehicle at the limit
    finally:
        env.close()


def test_queue_is_the_default_and_a_bad_name_is_one_line():
    env = cps_lirl.make("traffic/grid3x5", horizon=60)
    try:
        assert env.reward_name == "queue" and env.observation_name == "default"
    finally:
        env.close()
    with pytest.raises(ConfigError, match="'reward' is 'dealy' .*queue, delay, pressure, wait, speed"):
        cps_lirl.make("traffic/grid3x5", reward="dealy")
    with pytest.raises(ConfigError, match="'observation' is 'x' .*default, pressure, wait"):
        cps_lirl.make("traffic/grid3x5", observation="x")


def test_delay_rewards_add_up_to_the_fall_of_the_waiting_time():
    """``delay`` telescopes: over an episode its rewards sum to (W(0) - W(end)) / 1000 = -W(end) / 1000."""
    env = make_traffic(NET, ROU, horizon=300, reward="delay", signals="fixed-time")
    try:
        env.reset(seed=2)
        total = 0.0
        while env.now < 290:
            _, rew, *_ = env.step({})
            total += np.array([rew[a] for a in env.possible_agents])
        _, w_end = expected(env, "queue", 0, None)
        np.testing.assert_allclose(total, -w_end * REWARD_SCALE, atol=1e-9)
        assert (w_end > 0).any()
    finally:
        env.close()


@pytest.mark.parametrize("name", ["pressure", "wait"])
def test_observations_pass_the_parallel_api_test(name):
    from pettingzoo.test import parallel_api_test

    env = make_traffic(NET, ROU, horizon=60, observation=name)
    try:
        parallel_api_test(env, num_cycles=30)
    finally:
        env.close()


def test_the_central_view_with_an_observation_passes_check_env():
    from gymnasium.utils.env_checker import check_env

    env = make_traffic(NET, ROU, horizon=30, central=True, observation="pressure", reward="speed")
    try:
        check_env(env, skip_render_check=True)
    finally:
        env.close()


def test_pressure_and_wait_parts_are_their_lanes():
    env = make_traffic(NET, ROU, horizon=600, observation="pressure", signals="fixed-time")
    env_w = None
    try:
        env.reset(seed=0)
        while env.now < 300:
            obs, *_ = env.step({})
        cap = {ln: env.network.capacity(ln) for ln in env.lanes}
        dens = {ln: min(libsumo.lane.getLastStepVehicleNumber(ln) / cap[ln], 1.0) for ln in env.lanes}
        nonzero = 0
        for it, a in zip(env.network.intersections, env.possible_agents):
            p = obs[a]["pressure"]
            assert env.observation_space(a).contains(obs[a]) and p.shape == (env.N,)
            for j, (f, t, veh) in enumerate(zip(it.link_from, it.link_to, it.vehicle)):
                want = dens[f] - dens[t] if veh else 0.0
                assert p[j] == pytest.approx(want, abs=1e-6)
                nonzero += want != 0
            assert not p[it.n_links:].any()  # padding
        assert nonzero > 0
    finally:
        env.close()
    env_w = make_traffic(NET, ROU, horizon=600, observation="wait", signals="fixed-time")
    try:
        env_w.reset(seed=0)
        while env_w.now < 300:
            obs, *_ = env_w.step({})
        for it, a in zip(env_w.network.intersections, env_w.possible_agents):
            w = obs[a]["wait"]
            for j, ln in enumerate(it.approach_lanes):
                want = min(libsumo.lane.getWaitingTime(ln) / (env_w.network.capacity(ln) * env_w.rules.max_red), 1)
                assert w[j] == pytest.approx(want, abs=1e-6)
            assert not w[len(it.approach_lanes):].any()
        assert any(obs[a]["wait"].any() for a in env_w.possible_agents)
    finally:
        env_w.close()
