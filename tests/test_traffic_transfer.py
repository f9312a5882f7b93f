"""A signal policy trained on one network evaluated on another (issue 23): ``observation=portable`` has the same
``Dict`` space on every network; a run trained on grid3x5 with it evaluates on spider (``evaluate(..., scenario=)``,
``cps-lirl evaluate RUN --scenario``); the default observation's run is refused in one line naming the part and the
option, never a torch size mismatch."""

from __future__ import annotations

import importlib.util
import json

import numpy as np
import pytest

pytest.importorskip("libsumo")

from cps_lirl.cli import main  # noqa: E402
from cps_lirl.domains.traffic.observe import PORTABLE_PARTS  # noqa: E402
from cps_lirl.domains.traffic.spec import FEATURES  # noqa: E402
from cps_lirl.errors import UserError  # noqa: E402
from cps_lirl.experiments.run import RunConfig, evaluate, train  # noqa: E402
from cps_lirl.experiments.transfer import transfer_options  # noqa: E402
from cps_lirl.paths import scenarios_dir  # noqa: E402
from cps_lirl.registry import SCENARIOS, make_env  # noqa: E402

HAVE_RESCO = importlib.util.find_spec("sumo_rl") is not None
#: every per-light traffic scenario (the RESCO maps where sumo-rl is installed)
NETWORKS = [s for s in SCENARIOS.names("traffic") if s != "traffic" and not s.endswith("-central")
            and (HAVE_RESCO or "resco-" not in s)]


def test_the_portable_space_is_the_same_on_every_network():
    spaces_seen, sizes = {}, set()
    for name in NETWORKS:
        env = make_env(name, None, observation="portable")
        sp = [env.observation_space(a) for a in env.possible_agents]
        assert all(s == sp[0] for s in sp)  # one space for every light (parameter sharing)
        spaces_seen[name] = sp[0]
        sizes.add((len(env.possible_agents), env.L, env.K))
        env.close()
    ref = spaces_seen["traffic/grid3x5"]
    assert {k: s.shape[0] for k, s in ref.spaces.items()} == PORTABLE_PARTS
    assert sum(PORTABLE_PARTS.values()) == 7 + 3 * len(FEATURES)
    assert all(sp == ref for sp in spaces_seen.values()), spaces_seen
    assert len(sizes) > 1  # the networks do differ in lights, approach lanes and candidate phases
    padded = []
    for name in ("traffic/grid3x5", "traffic/spider"):
        env = make_env(name, None)
        padded.append(env.observation_space(env.possible_agents[0]))
        env.close()
    assert padded[0] != padded[1]  # the default observation is padded to each network's largest light


def test_portable_parts_are_their_formulas_on_spider():
    env = make_env("traffic/spider", None, observation="portable", horizon=90)
    obs, _ = env.reset(seed=3)
    rng = np.random.default_rng(0)
    while env.agents:
        obs, *_ = env.step({a: rng.uniform(-1, 1, 7).astype(np.float32) for a in env.agents})
        for i, a in enumerate(env.possible_agents):
            o, sig, lay = obs[a], env.traffic_signals[i], env.layout
            assert env.observation_space(a).contains(o)
            q = np.clip(env._lanes.halt / lay.cap, 0, 1)[lay.app_ix[i]]
            assert np.allclose(o["queue"], [q.mean(), q.max()], atol=1e-6)
            f = env.spec_logic.phase_features(env.decision_state(a))
            assert np.allclose(o["phase_max"], f.max(axis=0), atol=1e-6)
            assert np.allclose(o["current"], f[sig.current] if sig.current >= 0 else 0, atol=1e-6)
    env.close()


def test_network_inputs_are_replaced_and_the_rest_kept():
    run = {"observation": "portable", "horizon": 900, "sumocfg": "resco:cologne8", "begin": 25200, "max_red": 90}
    target, kept, moved = transfer_options("traffic", "traffic/spider", run, {})
    assert (target, kept, moved) == ("traffic/spider", {"observation": "portable", "horizon": 900, "max_red": 90}, True)
    assert transfer_options("traffic/grid3x5", None, {"horizon": 900}, {"routes": "x.rou.xml"})[2] is False
    assert transfer_options("traffic", None, run, {"net": "/n.net.xml"})[1] == {"observation": "portable",
                                                                               "horizon": 900, "max_red": 90}
    with pytest.raises(UserError, match=r"\(domain traffic\); allowed: .*traffic/spider"):
        transfer_options("traffic/grid3x5", "assembly/J10R3", {}, {})


@pytest.fixture(scope="module")
def portable_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("runs")
    return train(RunConfig(scenario="traffic/grid3x5", agent="lirl-ddpg", episodes=1, seed=0, checkpoint_every=1,
                           env_options={"observation": "portable", "horizon": 30}), out, progress=False)


def test_a_portable_run_from_grid3x5_evaluates_on_spider(portable_run, capsys):
    res = evaluate(str(portable_run), episodes=1, seed=7, scenario="traffic/spider", env_options={"horizon": 120})
    (m,) = res.episodes
    assert res.scenario == "traffic/spider" and "trained on traffic/grid3x5" in res.controller
    assert m["violations"] == 0 and m["horizon_s"] == 120 and m["decisions"] > 0
    assert {"delay", "throughput", "queue", "per_light"} <= set(m) and len(m["per_light"]) == 11  # spider's lights
    saved = json.loads((portable_run / "evaluation.json").read_text())
    assert saved["settings"]["trained_on"] == "traffic/grid3x5" and saved["scenario"] == "traffic/spider"
    assert any("scenario=traffic-spider" in p.name for p in (portable_run / "evaluations").iterdir())
    assert main(["evaluate", str(portable_run), "--scenario", "traffic/spider", "--episodes", "1", "--horizon", "60"]) == 0
    out = capsys.readouterr().out
    assert "on traffic/spider, 1 episodes: delay" in out and "over 0-60 s" in out


def test_the_default_observation_is_refused_in_one_line(tmp_path, capsys):
    run = train(RunConfig(scenario="traffic/grid3x5", agent="lirl-ddpg", episodes=1, seed=0,
                          env_options={"horizon": 20}), tmp_path, progress=False)
    with pytest.raises(UserError) as e:
        evaluate(str(run), episodes=1, scenario="traffic/spider")
    msg = str(e.value)
    assert "\n" not in msg and "the observation part" in msg and "traffic/grid3x5 (trained)" in msg
    assert "traffic/spider" in msg and "observation=portable" in msg
    assert main(["evaluate", str(run), "--scenario", "traffic/spider", "--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert "observation=portable" in err and "Traceback" not in err and "size mismatch" not in err
    # the same by --net / --routes on the run's own scenario
    net, rou = (str(scenarios_dir() / "sumo" / "spider" / f) for f in ("spider.net.xml", "spider.rou.xml"))
    assert main(["evaluate", str(run), "--net", net, "--routes", rou, "--episodes", "1"]) == 2
    assert "observation=portable" in capsys.readouterr().err


def test_an_agent_on_the_phase_slots_is_refused_by_its_action(tmp_path):
    run = train(RunConfig(scenario="traffic/grid3x5", agent="pdqn", episodes=1, seed=0,
                          env_options={"observation": "portable", "horizon": 20}), tmp_path, progress=False)
    with pytest.raises(UserError, match=r"the action part 'params' is Box\(-1.0, 1.0, \(14, 1\).*\(20, 1\)") as e:
        evaluate(str(run), episodes=1, scenario="traffic/spider")
    assert "observation=portable" not in str(e.value)


def test_portable_passes_the_parallel_api_test_and_runs_in_program_modes():
    from pettingzoo.test import parallel_api_test

    env = make_env("traffic/spider", None, observation="portable", horizon=60)
    try:
        parallel_api_test(env, num_cycles=30)
    finally:
        env.close()
    env = make_env("traffic/spider", None, observation="portable", horizon=30, signals="fixed-time")
    obs, _ = env.reset(seed=0)
    while env.agents:
        obs, *_ = env.step({a: np.zeros(7, np.float32) for a in env.agents})
    o = obs[env.possible_agents[0]]
    assert env.observation_space(env.possible_agents[0]).contains(o)
    assert all(not o[k].any() for k in ("red_age", "elapsed", "current", "phase_mean", "phase_max"))  # no timers
    env.close()
