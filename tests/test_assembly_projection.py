"""Property tests: every projected assembly action passes the independent checker, at every scale."""

from __future__ import annotations

import functools

import numpy as np
import quadprog
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cps_lirl.domains.assembly import modes
from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.projection.projector import decode_block, sanitize_latent

SCALES = ["assembly/J10R3", "assembly/J20R3", "assembly/J50R5", "assembly/J100R5"]
HOSTILE = [np.nan, np.inf, -np.inf, 1e30, -1e30, 0.0, 1.0, -1.0, 1e-300]


@functools.lru_cache(maxsize=None)
def env_for(name: str) -> AssemblyEnv:
    return AssemblyEnv(name, physical_check=True)


def state_after(env: AssemblyEnv, seed: int, steps: int) -> None:
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    for _ in range(steps):
        _, _, term, trunc, _ = env.step(rng.uniform(-1, 1, env.action_space.shape))
        if term or trunc:
            env.reset(seed=seed + 1)


latent_entries = st.one_of(st.sampled_from(HOSTILE), st.floats(-2, 2, allow_nan=False))


def reference_projection(blk, v: np.ndarray) -> np.ndarray:
    """Exact reference: Goldfarb-Idnani dual active-set QP (quadprog), independent of OSQP and our finish."""
    n = blk.n
    # quadprog solves min 1/2 x'Gx - a'x s.t. C'x >= b
    C = np.vstack([-blk.A, np.eye(n), -np.eye(n)]).T
    b = np.concatenate([-blk.b, blk.lb, -blk.ub])
    return quadprog.solve_qp(np.eye(n), v, C, b, 0)[0]


@pytest.mark.parametrize("scenario", SCALES)
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10_000), steps=st.integers(0, 60), z=st.lists(latent_entries, min_size=17, max_size=17))
def test_projected_actions_pass_checker(scenario, seed, steps, z):
    env = env_for(scenario)
    state_after(env, seed, steps)
    s = env.decision_state()
    res = env.projector.project(s, np.array(z))
    assert res.status == "ok" and len(res.action.pairs) >= 1
    v = env.checker.violations(s, res.action)
    assert sum(v.values()) == 0, v
    zc = sanitize_latent(np.array(z), env.spec_logic.latent_dim)[env.spec_logic.n_features:]
    for blk, q in zip(res.action.blocks, res.qp):
        assert blk.residual(q.x) <= 1e-9
        # idempotent: projecting the projection returns it
        again = env.projector.qp.project(blk, q.x)
        assert np.max(np.abs(again.x - q.x)) <= 1e-7
        # matches a high-accuracy reference solve of the same QP
        vv = decode_block(blk, zc)
        ref = reference_projection(blk, vv)
        assert np.max(np.abs(ref - q.x)) <= 1e-6, (q.status, ref, q.x)


def test_projection_keeps_every_step_feasible_over_whole_episodes():
    env = AssemblyEnv("assembly/J10R3", physical_check=True)
    rng = np.random.default_rng(0)
    for ep in range(3):
        env.reset(seed=ep)
        done = False
        while not done:
            _, _, term, trunc, info = env.step(rng.uniform(-1, 1, env.action_space.shape) * 5)
            assert info["cost"] == 0, info["violations"]
            done = term or trunc
        assert info["episode_metrics"]["completed"] == 1.0


def test_raw_random_shows_violations():
    env = AssemblyEnv("assembly/J10R3", projection="raw", physical_check=True)
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    total = {}
    for _ in range(200):
        _, _, term, trunc, info = env.step(rng.uniform(-1, 1, env.action_space.shape))
        for k, c in info["violations"].items():
            total[k] = total.get(k, 0) + c
        if term or trunc:
            break
    assert total["precedence"] + total["capacity"] > 0
    assert total["kinematics"] > 0  # trajectories over their box break velocity/acceleration limits


@pytest.mark.parametrize("decode", ["pareto", "tradeoff"])
def test_pareto_decoding_ends_are_the_time_and_energy_optima(decode):
    """z_c = -1 executes every segment time-optimally, +1 energy-optimally (both feasible: no projection
    move), and the executed energies order as the physics says (time-optimal costs at least as much)."""
    env = AssemblyEnv("assembly/J10R3", trajectory_decode=decode)
    spec = env.spec_logic
    for end in (-1.0, 1.0):
        env.reset(seed=0)
        z = np.r_[np.zeros(spec.n_features), np.full(spec.n_continuous, end)]
        _, _, _, _, info = env.step(z)
        res = env.last_projection
        assert info["cost"] == 0 and len(res.action.pairs)
        for (task, r), x, blk in zip(res.action.pairs, res.action.x, res.action.blocks):
            path = spec.path(int(r), int(blk.label[1]), int(blk.label[2]))
            # +1: the energy mode the env's tables hold (shipped or cached; modes.segment_modes), which is an energy
            # optimum: within 1e-5 of this process's own (tests/test_shipped_modes.py says why not to the bit)
            want = np.concatenate([s.time_optimal() if end < 0 else modes.segment_modes(s, "energy")[0]
                                   for s in path.segments])
            assert np.max(np.abs(x - want)) <= 1e-6, (end, x, want)
            if end > 0:
                for s in path.segments:
                    assert s.energy(modes.segment_modes(s, "energy")[0]) <= s.energy(s.energy_optimal()) * (1 + 1e-5)
            assert path.energy(path.time_optimal()) >= path.energy(path.energy_optimal()) - 1e-9
