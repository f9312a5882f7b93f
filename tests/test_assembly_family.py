"""One assembly policy for a family of instances (issue 21): the ``portable`` observation has one space on every
instance and stays in its box; the generator is deterministic and its files play with zero violations;
``assembly/family`` draws instance ``seed mod N`` with the same spaces and metric keys; a run trained on the
family evaluates on a file it never saw, and a run with the default observation is refused in one line."""

from __future__ import annotations

import json

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from cps_lirl.domains.assembly import family, normalise
from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.domains.assembly.generate import ROBOTS, instance, write_family, write_instance
from cps_lirl.domains.assembly.observe import PORTABLE_PARTS, portable_observation, portable_reference
from cps_lirl.errors import ConfigError, UserError
from cps_lirl.registry import make_env

SMALL = (2001, 2020)  #: generated instances of 8 jobs x 4 workcells (fast to play)


@pytest.fixture(autouse=True)
def own_caches(tmp_path, monkeypatch):
    """Generated files and their normalisation statistics in the test's own directory."""
    monkeypatch.setenv("CPS_LIRL_NORMALISATION_CACHE", str(tmp_path / "norm"))
    monkeypatch.setattr(family, "family_dir", lambda: tmp_path / "family")
    normalise.forget()
    yield
    normalise.forget()


def _play(env, seed: int, check_box: bool = True, steps: int | None = None) -> dict:
    rng = np.random.default_rng(seed)
    obs, _ = env.reset(seed=seed)
    assert env.observation_space.contains(obs)
    n, done, info = 0, False, {}
    while not done and (steps is None or n < steps):
        obs, _, term, trunc, info = env.step(rng.uniform(-1, 1, env.action_space.shape).astype(np.float32))
        if check_box:
            assert env.observation_space.contains(obs), obs
        done, n = term or trunc, n + 1
    return {"obs": obs, "info": info, "done": done}


def test_portable_space_is_the_same_on_every_scale(tmp_path):
    (gen,) = write_family(tmp_path / "gen", [SMALL[0]])
    spaces_seen = {}
    for name in ("assembly/J10R3", "assembly/J20R3", "assembly/J50R5", str(gen)):
        env = AssemblyEnv(name, observation="portable")
        spaces_seen[name] = env.observation_space
        _play(env, 3, steps=None if "J50" not in name else 40)  # J50R5: the first 40 decisions
    ref = spaces_seen["assembly/J10R3"]
    assert {k: s.shape for k, s in ref.spaces.items()} == {k: (len(hi),) for k, hi in PORTABLE_PARTS}
    assert sum(len(hi) for _, hi in PORTABLE_PARTS) == 21
    assert all(sp == ref for sp in spaces_seen.values())
    assert AssemblyEnv("assembly/J10R3").observation_space != AssemblyEnv("assembly/J20R3").observation_space


def test_portable_values_at_the_start_and_the_end():
    env = AssemblyEnv("assembly/J20R3", observation="portable")
    obs, _ = env.reset(seed=0)
    assert obs["jobs_per_cell"][0] == np.float32(20 / 30) and obs["clock"][0] == 0.0
    assert obs["cells"][1] == 1.0  # every workcell up
    assert np.isclose(obs["job_stage"].sum(), 1.0)
    run = _play(env, 1)
    o = run["obs"]
    assert run["done"] and run["info"]["episode_metrics"]["violations"] == 0
    assert list(o["progress"]) == [1.0, 1.0] and list(o["job_stage"]) == [0.0, 0.0, 0.0, 1.0]
    assert list(o["job_progress"]) == [1.0, 1.0, 1.0] and o["job_ready"][0] == 0.0
    makespan = run["info"]["episode_metrics"]["makespan"]
    assert np.isclose(o["clock"][0], makespan / (env.spec_logic.t_scale * 100 / 3), rtol=1e-6)


@pytest.mark.parametrize("name,opts", [("assembly/J10R3", {}), ("assembly/J20R3", {"breakdown_p": 0.05, "time_noise": 0.3}),
                                       ("assembly/elevator-pilot", {})])
def test_the_portable_kernel_is_its_numpy_definition_bit_for_bit(name, opts):
    env = AssemblyEnv(name, observation="portable", **opts)
    rng = np.random.default_rng(5)
    env.reset(seed=5)
    done, n, down = False, 0, 0
    while not done:
        got, want = portable_observation(env.state, env.K, env.spec_logic.t_scale), \
            portable_reference(env.state, env.K, env.spec_logic.t_scale)
        assert got.keys() == want.keys()
        for k in want:
            assert got[k].dtype == np.float32 and np.array_equal(got[k].view(np.uint32), want[k].view(np.uint32)), k
        down += int(got["cells"][1] < 1)
        _, _, term, trunc, _ = env.step(rng.uniform(-1, 1, env.action_space.shape).astype(np.float32))
        done, n = term or trunc, n + 1
    assert n > 10 and (down > 0 or not opts)  # the breakdown case did see a workcell down


def test_check_env_passes_with_the_portable_observation():
    check_env(AssemblyEnv("assembly/J10R3", observation="portable"), skip_render_check=True)
    check_env(make_env("assembly/family", None, family_size=2), skip_render_check=True)


def test_unknown_observation_is_a_config_error():
    with pytest.raises(ConfigError, match="observation"):
        AssemblyEnv("assembly/J10R3", observation="pooled")
    with pytest.raises(ConfigError, match="observation"):
        make_env("assembly/family", None, observation="default")


def test_the_generator_is_deterministic_and_in_its_ranges(tmp_path):
    a = write_instance(tmp_path / "a", 7).read_bytes()
    b = write_instance(tmp_path / "b", 7).read_bytes()
    assert a == b and instance(7) == instance(7) and instance(7) != instance(8)
    for seed in range(40):
        d = instance(seed)
        assert 8 <= d["jobs"] <= 30 and 2 <= len(d["workcells"]) <= 6 and "normalisation" not in d
        assert all((c["robot"], c["velocity_scale"]) in ROBOTS and c["eligible_ops"] for c in d["workcells"])
        assert set().union(*(c["eligible_ops"] for c in d["workcells"])) == set(range(len(d["operations"])))
    sizes = {(instance(s)["jobs"], len(instance(s)["workcells"])) for s in range(40)}
    assert len(sizes) > 20  # the family does vary


@pytest.mark.parametrize("seed", SMALL)
def test_a_generated_file_plays_a_random_episode_without_violations(tmp_path, seed):
    path = write_instance(tmp_path, seed)
    assert "normalisation" not in json.loads(path.read_text())
    env = AssemblyEnv(str(path))
    assert env.objective_normalisation.startswith("computed")  # the env computed (and cached) the statistics
    m = _play(env, 0, check_box=False)["info"]["episode_metrics"]
    assert m["violations"] == 0 and m["completed"] == 1.0 and np.isfinite(m["objective"])


def test_the_family_plays_instance_seed_mod_n():
    env = make_env("assembly/family", None, family_size=3, family_seed=SMALL[0] - 1)
    assert env.observation_space == AssemblyEnv("assembly/J10R3", observation="portable").observation_space
    keys, sizes = set(), set()
    for seed in (4, 7, 3):  # instances 1, 1, 0 of seeds 2000, 2001, 2002
        m = _play(env, seed, check_box=False)["info"]["episode_metrics"]
        assert m["instance"] == SMALL[0] - 1 + seed % 3 and m["violations"] == 0
        assert env.scenario_name == f"assembly/generated-{SMALL[0] - 1 + seed % 3}"
        keys.add(tuple(sorted(m)))
        sizes.add((m["jobs"], m["workcells"]))
    assert len(keys) == 1 and not any(k.startswith("utilisation_") and k[-1].isdigit() for k in next(iter(keys)))
    assert len(sizes) == 2


def test_the_family_refuses_a_planner_in_one_line():
    from cps_lirl.experiments.run import evaluate  # lazy: torch, for this test only

    with pytest.raises(UserError, match="plan one instance") as e:
        evaluate("assembly/family", policy="dispatch", episodes=1, env_options={"family_size": 2,
                                                                                "family_seed": SMALL[0]})
    assert "\n" not in str(e.value)
    res = evaluate("assembly/family", policy="random", episodes=2, env_options={"family_size": 2,
                                                                                "family_seed": SMALL[0]})
    assert [m["instance"] for m in res.episodes] == [SMALL[0] + 10_000 % 2, SMALL[0] + 10_001 % 2]


@pytest.mark.slow
def test_a_family_run_evaluates_on_a_file_it_never_saw(tmp_path):
    from cps_lirl.experiments.run import RunConfig, evaluate, train  # lazy: torch, for this test only

    out = tmp_path / "runs"
    opts = {"observation": "portable", "family_size": 2, "family_seed": SMALL[0]}
    run = train(RunConfig(scenario="assembly/family", agent="lirl-ddpg", episodes=2, seed=0, checkpoint_every=1,
                          env_options=opts), out, progress=False)
    held = write_instance(tmp_path / "held", 2030)
    res = evaluate(str(run), episodes=1, seed=3, scenario=str(held))
    (m,) = res.episodes
    assert res.scenario == str(held) and "trained on assembly/family" in res.controller and m["violations"] == 0
    res = evaluate(str(run), episodes=1, seed=3, scenario="assembly/J10R3")
    assert res.episodes[0]["completed"] == 1.0
    # trained without naming the observation: the family's own default (portable) goes with the run
    quiet = train(RunConfig(scenario="assembly/family", agent="lirl-ddpg", episodes=1, seed=1, checkpoint_every=1,
                            env_options={"family_size": 2, "family_seed": SMALL[0]}), out, progress=False)
    assert evaluate(str(quiet), episodes=1, seed=3, scenario=str(held)).episodes[0]["violations"] == 0
    plain = train(RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=1, seed=0, checkpoint_every=1),
                  out, progress=False)
    with pytest.raises(UserError, match="observation=portable") as e:
        evaluate(str(plain), episodes=1, scenario=str(held))
    assert "\n" not in str(e.value)
