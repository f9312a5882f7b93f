"""The per-charger PettingZoo view of the EV station: conformance, spaces, equal latents = the central env,
the per-agent meaning re-derived independently, zero violations under the nonlinear flow, bad input."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.parallel import EVGridParallelEnv
from cps_lirl.errors import ConfigError
from cps_lirl.domains.evgrid.spec import EVSpec
from cps_lirl.projection.projector import Preference
from cps_lirl.registry import make


def random_latents(env, rng):
    return {a: rng.uniform(-1.0, 1.0, env.action_space(a).shape).astype(np.float32) for a in env.agents}


# -- conformance -------------------------------------------------------------------------------------
def test_parallel_api():
    from pettingzoo.test import parallel_api_test

    env = make("evgrid/default-parallel", horizon=60)
    assert isinstance(env, EVGridParallelEnv)
    parallel_api_test(env, num_cycles=100)


def test_spaces_contain_what_the_env_returns():
    env = make("evgrid/large-parallel", horizon=100)
    assert env.possible_agents == [f"charger_{c.id}" for c in env.station.chargers]
    rng = np.random.default_rng(0)
    obs, infos = env.reset(seed=0)
    assert set(obs) == set(infos) == set(env.possible_agents)
    steps = 0
    while env.agents:
        for a in env.agents:
            assert env.observation_space(a).contains(obs[a]), a
        acts = random_latents(env, rng)
        assert all(env.action_space(a).contains(z) for a, z in acts.items())
        obs, rew, term, trunc, infos = env.step(acts)
        assert len(set(rew.values())) == 1  # cooperative: the station's revenue for everyone
        i0 = infos[env.possible_agents[0]]
        assert i0["cost"] == 0 and rew[env.possible_agents[0]] == i0["revenue"]
        assert sum(i["charger_power_kw"] for i in infos.values()) == pytest.approx(i0["power_kw"], abs=1e-9)
        steps += 1
    assert all(term.values()) and not any(trunc.values()) and steps > 20
    assert "episode_metrics" in infos[env.possible_agents[0]]
    for a in env.possible_agents:
        assert env.observation_space(a).contains(obs[a]), a


# -- the same latent everywhere is the central env ------------------------------------------------------
def test_identical_latents_reproduce_the_central_env(tmp_path):
    par = make("evgrid/default-parallel")
    cen = make("evgrid/default")
    rng = np.random.default_rng(5)
    par.reset(seed=11)
    cen.reset(seed=11)
    rewards = []
    while par.agents:
        z = rng.uniform(-1.0, 1.0, 12).astype(np.float32)
        _, rew, term, _, infos = par.step({a: z for a in par.agents})
        _, r, t, _, info = cen.step(z)
        i0 = infos[par.possible_agents[0]]
        assert all(v == r for v in rew.values()) and all(v == t for v in term.values())
        assert i0["cost"] == info["cost"] == 0 and i0["step"] == info["step"]
        rewards.append(r)
    assert cen.state.t >= cen.horizon and len(rewards) > 100 and sum(rewards) > 0
    assert i0["episode_metrics"] == info["episode_metrics"]
    for env, d in ((par, tmp_path / "par"), (cen, tmp_path / "cen")):
        env.export_record(d)
    for name in ("charging.csv", "feeder.csv", "metrics.json", "sessions.csv"):
        assert (tmp_path / "par" / name).read_bytes() == (tmp_path / "cen" / name).read_bytes(), name


# -- the per-agent meaning, re-derived from the spec's documented formulas -------------------------------
def by_hand(cen: EVGridEnv, eff: np.ndarray) -> Preference:
    """Scores ``features_k . w_disc(charger of k)``; set-points ``clip(ub + K P phi . w_cont(charger), 0, ub + K P)``."""
    cands, _ = cen.candidates()
    scores = np.array([cands.features[k] @ eff[cands.resources[k], :7] for k in range(len(cands))])
    gain = EVSpec.PRIORITY_GAIN * float(np.max(cen.station.grid.p_limit_kw))

    def continuous(blocks):
        out = []
        for b in blocks:
            phi, cols = b.label["phi"], b.label["chargers"]
            out.append(np.array([min(max(b.ub[i] + gain * (phi[i] @ eff[c, 7:]), 0.0), b.ub[i] + gain)
                                 for i, c in enumerate(cols)]))
        return out

    return Preference(scores=scores, continuous=continuous)


def test_per_agent_latents_mean_their_own_charger(tmp_path):
    par = make("evgrid/default-parallel", horizon=200)
    cen = make("evgrid/default", horizon=200)
    shared = make("evgrid/default", horizon=200)  # every charger with the first agent's latent
    rng = np.random.default_rng(2)
    for e in (par, cen, shared):
        e.reset(seed=4)
    spec = cen.spec_logic
    ret = {"par": 0.0, "cen": 0.0, "shared": 0.0}
    while par.agents:
        acts = random_latents(par, rng)
        eff = np.stack([spec.effective_latent(acts[a]) for a in par.possible_agents])
        _, rew, *_ = par.step(acts)
        _, r, *_ = cen.step(by_hand(cen, eff))
        if shared.state.t < shared.horizon:
            ret["shared"] += shared.step(acts[par.possible_agents[0]])[1]
        assert rew[par.possible_agents[0]] == pytest.approx(r, rel=1e-9, abs=1e-9)
        ret["par"] += rew[par.possible_agents[0]]
        ret["cen"] += r
    par.export_record(tmp_path / "par")
    cen.export_record(tmp_path / "cen")
    rows = [list(csv.DictReader((tmp_path / d / "charging.csv").open())) for d in ("par", "cen")]
    assert [(r["step"], r["charger"], r["vehicle"]) for r in rows[0]] == [(r["step"], r["charger"], r["vehicle"])
                                                                          for r in rows[1]]
    np.testing.assert_allclose([float(r["power_kw"]) for r in rows[0]], [float(r["power_kw"]) for r in rows[1]],
                               atol=1e-5)
    assert ret["par"] != pytest.approx(ret["shared"], rel=1e-6)  # the other agents' latents matter


def test_an_unread_latent_changes_nothing():
    """Over a day, flipping every latent that ``info["decision"]`` marks unread leaves the day unchanged."""
    a_env, b_env = (make("evgrid/default-parallel", horizon=150) for _ in range(2))
    rng = np.random.default_rng(3)
    _, infos = a_env.reset(seed=2)
    b_env.reset(seed=2)
    flipped = 0
    while a_env.agents:
        acts = random_latents(a_env, rng)
        o1, r1, _, _, infos = a_env.step(acts)
        idle = [a for a in acts if not infos[a]["decision"]]  # a step's: the latents it did not read
        flipped += len(idle)
        o2, r2, _, _, _ = b_env.step(dict(acts, **{a: -acts[a] for a in idle}))
        assert r1 == r2 and all(np.array_equal(o1[a][k], o2[a][k]) for a in o1 for k in o1[a])
    assert flipped > 10 and a_env.episode_metrics() == b_env.episode_metrics()


# -- feasibility of the joint action under the nonlinear flow ---------------------------------------------
def hostile(rng, dim):
    z = rng.uniform(-1.0, 1.0, dim)
    k = rng.integers(6)
    if k == 0:
        z *= 1e12
    elif k == 1:
        z[rng.integers(dim)] = np.nan
    elif k == 2:
        z = np.where(rng.uniform(size=dim) < 0.5, np.inf, -np.inf)
    elif k == 3:
        z = np.ones(dim)
    return z


@pytest.mark.parametrize("scenario, horizon", [("evgrid/default-parallel", None), ("evgrid/large-parallel", 200)])
def test_random_per_agent_latents_have_no_violations_under_the_sweep(scenario, horizon, tmp_path):
    env = make(scenario, horizon=horizon)
    rng = np.random.default_rng(9)
    env.reset(seed=9)
    grid, st = env.station.grid, env.station
    while env.agents:
        acts = {a: hostile(rng, 12) for a in env.agents}
        _, _, _, _, infos = env.step(acts)
        assert infos[env.possible_agents[0]]["cost"] == 0, infos[env.possible_agents[0]]["violations"]
    m = infos[env.possible_agents[0]]["episode_metrics"]
    assert m["violations"] == 0 and m["energy_delivered_kwh"] > 0
    assert m["peak_transformer_loading"] > 0.9  # the shared rows bind: the zero is not for want of load
    # independent re-check from the exported record: every step's power per charger through the sweep
    env.export_record(tmp_path)
    col = {c.id: k for k, c in enumerate(st.chargers)}
    power: dict[int, np.ndarray] = {}
    for r in csv.DictReader((tmp_path / "charging.csv").open()):
        power.setdefault(int(r["step"]), np.zeros(len(col)))[col[r["charger"]]] = float(r["power_kw"])
    lim = np.array([c.max_power_kw for c in st.chargers])
    for t, p in power.items():
        assert np.all(p <= lim * (1 + 1e-7) + 1e-6), t
        assert sum(grid.check(t, p).counts.values()) == 0, t


# -- bad input --------------------------------------------------------------------------------------------
def test_bad_agent_names_and_actions_name_the_field():
    env = EVGridParallelEnv("evgrid/default", horizon=30)
    env.reset(seed=0)
    z = np.zeros(12, dtype=np.float32)
    good = {a: z for a in env.agents}
    with pytest.raises(ConfigError, match=r"field 'agent' is 'charger_XX'.*charger_AC1"):
        env.action_space("charger_XX")
    with pytest.raises(ConfigError, match=r"field 'agent'"):
        env.observation_space("AC1")
    with pytest.raises(ConfigError, match=r"field \"actions\['charger_XX'\]\" is 'charger_XX', not an agent"):
        env.step({**good, "charger_XX": z})
    with pytest.raises(ConfigError, match=r"field 'actions' has no latent for charger_DC4"):
        env.step({a: z for a in env.agents if a != "charger_DC4"})
    with pytest.raises(ConfigError, match=r"field \"actions\['charger_AC2'\]\" has shape \(11,\)"):
        env.step({**good, "charger_AC2": np.zeros(11)})
    with pytest.raises(ConfigError, match=r"field \"actions\['charger_AC2'\]\" is 'fast', not numbers"):
        env.step({**good, "charger_AC2": "fast"})
    with pytest.raises(ConfigError, match=r"field 'actions' is a ndarray"):
        env.step(np.zeros(12))
    with pytest.raises(ConfigError, match=r"Preference"):
        env.step(Preference())
    with pytest.raises(ConfigError, match=r"field 'projection' is 'raw'"):
        EVGridParallelEnv("evgrid/default", projection="raw")
    while env.agents:  # nothing was executed by the bad calls; the episode runs on
        env.step(good)
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(good)


@pytest.mark.parametrize("name", ["edf", "llf", "equal-share", "uncontrolled", "offline-plan"])
def test_station_wide_controllers_refuse_the_per_charger_view(name):
    from cps_lirl.errors import UserError
    from cps_lirl.registry import POLICIES

    env = make("evgrid/default-parallel", horizon=20)
    obs, _ = env.reset(seed=0)
    policy = POLICIES.build(name)
    with pytest.raises(UserError, match="station-wide: they need the central env"):
        policy.reset(env, seed=0)
        policy.act(env, obs)
