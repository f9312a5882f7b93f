"""The parameterised view the baselines act on (cps_lirl.domains.base.ParameterisedEnv / ParameterisedParallelEnv)."""

from __future__ import annotations

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import cps_lirl
from cps_lirl.domains.base import VIOLATION_PENALTY, ParameterisedEnv, ParameterisedParallelEnv, ParamSlots, slot_params
from cps_lirl.errors import ConfigError
from cps_lirl.logic.spec import HybridAction

SINGLE = (("assembly/J10R3", {}), ("evgrid/default", {"horizon": 96}))


def test_slot_params_map_the_row_onto_the_box():
    slots = ParamSlots(np.ones(2, bool), np.array([[0.0, 10.0], [1.0, 2.0]]), np.array([[4.0, 30.0], [3.0, 2.0]]))
    params = np.array([[-1.0, 1.0], [0.0, np.nan]])
    assert slot_params(slots, 0, params).tolist() == [0.0, 30.0]
    assert slot_params(slots, 1, params).tolist() == [2.0, 2.0]  # NaN -> the middle; a degenerate box stays put
    assert slot_params(slots, 0, np.full((2, 2), 7.0)).tolist() == [4.0, 30.0]  # clipped into [-1, 1]


def test_the_view_needs_the_raw_mode():
    with pytest.raises(ConfigError, match="projection"):
        ParameterisedEnv(cps_lirl.make("assembly/J10R3"))


@pytest.mark.parametrize("scenario,opts", SINGLE)
def test_check_env(scenario, opts):
    check_env(ParameterisedEnv(cps_lirl.make(scenario, projection="raw", **opts)), skip_render_check=True)


def _episode(env, rng, masked: bool) -> tuple[dict, list[dict], list[float]]:
    obs, _ = env.reset(seed=1)
    infos, rewards = [], []
    while True:
        m = env.action_masks()
        assert np.array_equal(m, obs["slot_mask"] > 0)
        k = int(rng.choice(np.flatnonzero(m))) if masked else int(rng.integers(env.n_slots))
        a = {"slot": k, "params": rng.uniform(-1, 1, (env.n_slots, env.n_params)).astype(np.float32)}
        obs, r, term, trunc, info = env.step(a)
        infos.append(info)
        rewards.append(r)
        if term or trunc:
            return info["episode_metrics"], infos, rewards


@pytest.mark.parametrize("scenario,opts", SINGLE)
def test_masked_slots_are_never_rejected_unmasked_ones_are(scenario, opts):
    env = ParameterisedEnv(cps_lirl.make(scenario, projection="raw", **opts))
    rng = np.random.default_rng(0)
    m, infos, rewards = _episode(env, rng, masked=True)
    assert m["rejected"] == 0 and all(i["slot_feasible"] for i in infos)
    # the penalty: the view's reward is the env's minus VIOLATION_PENALTY per counted violation
    assert all(r == pytest.approx(i["env_reward"] - VIOLATION_PENALTY * i["cost"]) for r, i in zip(rewards, infos))
    if scenario.startswith("assembly"):
        m, infos, _ = _episode(env, rng, masked=False)
        assert m["rejected"] > 0 and m["violations"] > 0  # random slots include infeasible ones, counted


def test_assembly_slot_is_the_job_on_the_workcell_with_its_trajectory_box():
    env = ParameterisedEnv(cps_lirl.make("assembly/J10R3", projection="raw"))
    env.reset(seed=0)
    base = env.unwrapped
    slots = base.param_slots()
    k = int(np.flatnonzero(slots.mask)[0])
    job, r = divmod(k, base.R)
    act = base.param_action(k, slot_params(slots, k, np.zeros((env.n_slots, env.n_params))))
    assert isinstance(act, HybridAction) and act.pairs.tolist() == [[job * base.K + int(base.state.job_next[job]), r]]
    lb, ub = base.spec_logic.path(r, int(base.state.pose[r]), int(base.state.job_next[job])).bounds()
    assert np.allclose(act.x[0], 0.5 * (lb + ub)) and np.allclose(slots.lo[k, : len(lb)], lb)


def test_traffic_view_passes_the_parallel_api_and_counts_what_it_runs():
    pytest.importorskip("libsumo")
    from pettingzoo.test import parallel_api_test

    env = ParameterisedParallelEnv(cps_lirl.make("traffic/grid3x5", projection="raw", horizon=300))
    parallel_api_test(env, num_cycles=30)
    rng = np.random.default_rng(0)
    obs, infos = env.reset(seed=0)
    decided = 0
    while env.agents:
        acts = {}
        for a in env.agents:
            m = obs[a]["slot_mask"] > 0
            k = int(rng.choice(np.flatnonzero(m))) if m.any() else 0
            acts[a] = {"slot": k, "params": rng.uniform(-1, 1, (env.n_slots, env.n_params)).astype(np.float32)}
        obs, rew, term, trunc, infos = env.step(acts)
        for a, i in infos.items():
            if "decision_violations" in i:
                decided += 1
                assert i["decision_violations"]["conflict"] == 0  # a masked phase shows no conflicting greens
            assert rew[a] == pytest.approx(i["env_reward"] - VIOLATION_PENALTY * i["cost"])
    assert decided > 0
    env.close()
