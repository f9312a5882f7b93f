"""HPPO and CPO on the parameterised view: the loss of each rule, masks, CPO's dual step and line search,
seeded reproducibility, checkpoints, and a short run on the assembly view."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from scipy.optimize import LinearConstraint, NonlinearConstraint, minimize

from cps_lirl.agents.cpo import CPOAgent, Trial, conjugate_gradient, cpo_direction, hybrid_kl, line_search
from cps_lirl.agents.base import gae
from cps_lirl.agents.hppo import HPPOAgent, Rollout, clipped_surrogate
from cps_lirl.agents.param import ParamTransition
from cps_lirl.registry import AGENTS

pytestmark = pytest.mark.usefixtures("one_thread")  # tiny networks: one torch thread (tests/conftest.py)


def play(agent, steps: int, seed: int = 0, episode: int = 7):
    """A toy stream: 4-d observations, random masks (slot 0 always feasible), reward for slot 1 and parameters near
    0.5, cost 1 for a masked slot. Returns the actions and the losses after each update."""
    rng = np.random.default_rng(seed)
    K = agent.n_slots
    obs, mask = rng.normal(size=4).astype(np.float32), rng.random(K) < 0.5
    mask[0] = True
    acts, losses = [], []
    for i in range(steps):
        a = agent.act(obs, True, mask)
        k = a["slot"]
        acts.append((k, a["params"].copy()))
        cost = float(not mask[k])
        r = (k == 1) - float(np.sum((np.clip(a["params"][k], -1, 1) - 0.5) ** 2)) - cost
        o2, m2 = rng.normal(size=4).astype(np.float32), rng.random(K) < 0.5
        m2[0] = True
        agent.observe(ParamTransition(obs, k, a["params"], r, o2, (i + 1) % episode == 0, False, cost, mask, m2))
        if agent._n == 0:  # the rollout was just learned from
            losses.append(dict(agent.last_losses))
        obs, mask = o2, m2
    return acts, losses


# -- HPPO ----------------------------------------------------------------------------------------------
def test_clipped_surrogate_hand_worked():
    ratio = torch.tensor([1.5, 0.5, 1.1])
    adv = torch.tensor([1.0, -2.0, 3.0])
    # min(1.5, 1.2) * 1 = 1.2; min(0.5 * -2, 0.8 * -2) = -1.6; 1.1 * 3 = 3.3 (inside the clip range)
    got = clipped_surrogate(torch.log(ratio), torch.zeros(3), adv, 0.2)
    assert float(got) == pytest.approx(-(1.2 - 1.6 + 3.3) / 3, abs=1e-6)


def test_gae_hand_worked():
    r = np.array([[1.0], [2.0], [3.0]], np.float32)
    v = np.array([[0.5], [1.0], [1.5]], np.float32)
    v2 = np.array([[1.0], [1.5], [9.0]], np.float32)
    term = np.array([[0.0], [0.0], [1.0]], np.float32)
    g, lam = 0.9, 0.5
    d = [1 + g * 1.0 - 0.5, 2 + g * 1.5 - 1.0, 3 - 1.5]  # the last step is terminal: no bootstrap from 9
    want = [d[0] + g * lam * (d[1] + g * lam * d[2]), d[1] + g * lam * d[2], d[2]]
    np.testing.assert_allclose(gae(r, v, v2, term, g, lam)[:, 0], want, rtol=1e-6)


def _batch(agent: HPPOAgent, n: int, seed: int) -> Rollout:
    rng = np.random.default_rng(seed)
    K, P = agent.n_slots, agent.n_params
    allowed = rng.random((n, K)) < 0.6
    allowed[np.arange(n), rng.integers(0, K, n)] = True
    slot = np.array([rng.choice(np.flatnonzero(a)) for a in allowed])
    return Rollout(torch.as_tensor(rng.normal(size=(n, agent.obs_dim)), dtype=torch.float32), torch.as_tensor(slot),
                   torch.as_tensor(rng.normal(size=(n, K, P)), dtype=torch.float32), torch.as_tensor(allowed),
                   torch.zeros(n, 1), torch.as_tensor(rng.normal(size=(n, 1)), dtype=torch.float32))


def test_hppo_losses_equal_the_formula_and_the_continuous_ratio_reads_the_chosen_row_only():
    agent = HPPOAgent(obs_dim=4, n_slots=3, n_params=2, seed=1, device="cpu", mask=True)
    with torch.no_grad():
        agent.policy.log_std.copy_(torch.tensor([[-0.3, 0.2], [0.1, -0.6], [0.0, 0.4]]))
    b = _batch(agent, 6, seed=2)
    old_d = torch.tensor([-1.2, -0.4, -2.0, -0.9, -1.5, -0.7])
    old_c = torch.tensor([-2.5, -1.0, -3.0, -1.8, -2.2, -0.5])
    adv = torch.tensor([1.0, -0.5, 2.0, -1.5, 0.3, 0.8])
    with torch.no_grad():
        terms = agent.losses(b, old_d, old_c, adv)
        feat = agent.policy.trunk(b.obs)
        logits = agent.policy.logits(feat).numpy().astype(np.float64)
        mean = agent.policy.mean(feat).numpy().reshape(6, 3, 2).astype(np.float64)
    ls = agent.policy.log_std.detach().numpy().astype(np.float64)
    allowed, slot, x = b.allowed.numpy(), b.slot.numpy(), b.params.numpy().astype(np.float64)
    # by hand: softmax over the allowed slots, the Gaussian density of the chosen slot's row
    z = np.where(allowed, logits, -np.inf)
    logp_all = z - np.log(np.exp(z - z.max(1, keepdims=True)).sum(1, keepdims=True)) - z.max(1, keepdims=True)
    rows = np.arange(6)
    lp_d = logp_all[rows, slot]
    sd = np.exp(ls[slot])
    lp_c = np.sum(-0.5 * ((x[rows, slot] - mean[rows, slot]) / sd) ** 2 - np.log(sd) - 0.5 * np.log(2 * np.pi), 1)
    a = adv.numpy().astype(np.float64)

    def surrogate(lp, old):
        rho = np.exp(lp - old.numpy())
        return -np.mean(np.minimum(rho * a, np.clip(rho, 0.8, 1.2) * a))

    assert float(terms["slot"]) == pytest.approx(surrogate(lp_d, old_d), abs=1e-5)
    assert float(terms["params"]) == pytest.approx(surrogate(lp_c, old_c), abs=1e-5)
    p = np.exp(np.where(allowed, logp_all, -np.inf))
    assert float(terms["entropy_slot"]) == pytest.approx(np.mean(-np.sum(p * np.where(allowed, logp_all, 0.0), 1)),
                                                         abs=1e-5)
    ent_c = np.mean(np.sum(ls[slot] + 0.5 * np.log(2 * np.pi * np.e), 1))
    assert float(terms["entropy_params"]) == pytest.approx(ent_c, abs=1e-5)
    # the rows of the slots not chosen do not enter the continuous ratio; the chosen row does
    other = b.params.clone()
    keep = torch.zeros_like(other, dtype=torch.bool)
    keep[torch.arange(6), b.slot] = True
    other[~keep] += 5.0
    with torch.no_grad():
        assert float(agent.losses(b._replace(params=other), old_d, old_c, adv)["params"]) == float(terms["params"])
        moved = b.params.clone()
        moved[keep] += 0.5
        assert float(agent.losses(b._replace(params=moved), old_d, old_c, adv)["params"]) != float(terms["params"])


def test_masked_slots_are_never_selected_and_unmasked_agents_do_select_them():
    K = 6
    masked = HPPOAgent(obs_dim=3, n_slots=K, n_params=2, seed=0, device="cpu", mask=True)
    free = HPPOAgent(obs_dim=3, n_slots=K, n_params=2, seed=0, device="cpu", mask=False)
    for agent in (masked, free):  # the policy prefers slot 0, which the masks below often forbid
        with torch.no_grad():
            agent.policy.logits.bias.copy_(torch.tensor([4.0, 0, 0, 0, 0, 0]))
    rng = np.random.default_rng(3)
    hits = 0
    for _ in range(300):
        obs, mask = rng.normal(size=3).astype(np.float32), rng.random(K) < 0.4
        if not mask.any():
            mask[rng.integers(K)] = True
        for explore in (True, False):
            assert mask[masked.act(obs, explore, mask)["slot"]]
            hits += not mask[free.act(obs, explore, mask)["slot"]]
    assert hits > 100
    assert masked.act(np.zeros(3, np.float32), False, np.zeros(K, bool))["slot"] == 0  # none feasible: all allowed


# -- CPO's step ------------------------------------------------------------------------------------------
def _problem(seed: int, n: int = 5):
    rng = np.random.default_rng(seed)
    M = rng.normal(size=(n, n))
    H = M @ M.T + 0.5 * np.eye(n)
    g = rng.normal(size=n)
    b = g * rng.uniform(-1, 1) + 0.5 * rng.normal(size=n)
    return H, g, b


def test_conjugate_gradient_solves_an_spd_system():
    H, g, _ = _problem(0, n=8)
    Ht = torch.as_tensor(H)
    x = conjugate_gradient(lambda v: Ht @ v, torch.as_tensor(g), iters=8)
    np.testing.assert_allclose(H @ x.numpy(), g, atol=1e-8)
    np.testing.assert_allclose(x.numpy(), np.linalg.solve(H, g), rtol=1e-6)


def test_cpo_direction_solves_the_linearised_problem():
    """max g.x s.t. c + b.x <= 0, x'Hx / 2 <= delta: the dual's closed form equals a numerical solver's optimum
    (and is feasible) wherever the problem is feasible; otherwise it is the recovery step."""
    delta, cases = 0.01, set()
    for seed in range(12):
        H, g, b = _problem(seed)
        Ht = torch.as_tensor(H)
        s = b @ np.linalg.solve(H, b)
        edge = np.sqrt(2 * delta * s)  # |c| where the cost boundary touches the trust region
        for c in (-2 * edge, -0.5 * edge, 0.0, 0.6 * edge, 3 * edge):
            st = cpo_direction(lambda v: Ht @ v, torch.as_tensor(g), torch.as_tensor(b), c, delta, cg_iters=20)
            d = st.direction.numpy()
            cases.add(st.case)
            assert 0.5 * d @ H @ d <= delta * (1 + 1e-6)
            if c > edge:  # no feasible point in the trust region: recovery, the cost falls as far as it can
                assert st.case == 0 and b @ d == pytest.approx(-edge, rel=1e-6)
                continue
            start = -0.999 * np.sqrt(2 * delta / s) * np.linalg.solve(H, b)  # a feasible point
            ref = minimize(lambda x: -g @ x, start, method="SLSQP", options={"ftol": 1e-14, "maxiter": 500},
                           constraints=[{"type": "ineq", "fun": lambda x: -(c + b @ x)},
                                        {"type": "ineq", "fun": lambda x: delta - 0.5 * x @ H @ x}])
            if not ref.success:  # SLSQP's line search can stall here (status 8, e.g. under a single-threaded
                # BLAS): that says nothing about cpo_direction, so ask the same question another solver
                ref = minimize(lambda x: -g @ x, start, jac=lambda x: -g, hess=lambda x: np.zeros((len(x), len(x))),
                               method="trust-constr", options={"gtol": 1e-12, "xtol": 1e-14, "maxiter": 5000},
                               constraints=[LinearConstraint(b[None, :], -np.inf, -c),
                                            NonlinearConstraint(lambda x: 0.5 * x @ H @ x, -np.inf, delta,
                                                                jac=lambda x: (H @ x)[None, :],
                                                                hess=lambda x, v: v[0] * H)])
            assert ref.success
            assert c + b @ d <= 1e-7
            assert g @ d == pytest.approx(g @ ref.x, abs=1e-6)
    assert cases == {0, 1, 2, 3}
    H, g, _ = _problem(0)
    st = cpo_direction(lambda v: torch.as_tensor(H) @ v, torch.as_tensor(g), torch.zeros(5, dtype=torch.float64), -1.0,
                       delta, cg_iters=20)
    assert st.case == 4 and 0.5 * st.direction.numpy() @ H @ st.direction.numpy() == pytest.approx(delta, rel=1e-6)


def test_hybrid_kl_is_the_kl_of_slot_and_its_parameters():
    """Categorical KL plus the old policy's expectation of each slot's Gaussian KL, masked slots left out."""
    agent = HPPOAgent(obs_dim=4, n_slots=3, n_params=2, seed=0, device="cpu", mask=True)
    b = _batch(agent, 5, seed=4)
    with torch.no_grad():
        old = agent.policy(b.obs, b.allowed)
        old = old._replace(log_std=old.log_std.detach().clone())  # the live parameter moves below
        for p in agent.policy.parameters():
            p.add_(0.1 * torch.randn_like(p))
        new = agent.policy(b.obs, b.allowed)
        new = new._replace(log_std=new.log_std.detach())
    D = torch.distributions
    want = []
    for i in range(5):
        a = b.allowed[i]
        p_old, p_new = D.Categorical(logits=old.logits[i][a]), D.Categorical(logits=new.logits[i][a])
        gauss = [D.kl_divergence(D.Normal(old.mean[i, k], old.log_std[k].exp()),
                                 D.Normal(new.mean[i, k], new.log_std[k].exp())).sum() for k in np.flatnonzero(a)]
        want.append(D.kl_divergence(p_old, p_new) + (p_old.probs * torch.stack(gauss)).sum())
    np.testing.assert_allclose(hybrid_kl(old, new).numpy(), torch.stack(want).numpy(), rtol=1e-5)
    assert torch.all(hybrid_kl(old, old).abs() < 1e-6)


def _quadratic_search(H, g, b, c, d, delta):
    def evaluate(frac):
        x = frac * d
        return Trial(float(g @ x), float(b @ x), float(0.5 * x @ H @ x))
    return evaluate


def test_line_search_accepts_only_steps_within_kl_and_cost_slack():
    delta = 0.01
    for seed in range(6):
        H, g, b = _problem(seed)
        Ht = torch.as_tensor(H)
        edge = np.sqrt(2 * delta * (b @ np.linalg.solve(H, b)))
        for c in (-2 * edge, -0.5 * edge, 0.3 * edge, 3 * edge):
            st = cpo_direction(lambda v: Ht @ v, torch.as_tensor(g), torch.as_tensor(b), c, delta, cg_iters=20)
            for scale in (1.0, 3.0):  # an overlong step is shortened until it fits
                d = scale * st.direction.numpy()
                frac, n = line_search(_quadratic_search(H, g, b, c, d, delta), st.case, c, delta, 15, 0.8)
                x = frac * d
                assert n > 0 and 0.5 * x @ H @ x <= delta
                if st.case <= 1:  # infeasible now: the accepted step lowers the cost
                    assert b @ x < 0
                else:  # feasible now: it stays within the limit and does not lower the reward surrogate
                    assert c + b @ x <= 1e-9 and g @ x >= 0
                if scale == 3.0:
                    assert n > 1
    # a step that lowers the reward surrogate is refused outside recovery
    H, g, b = _problem(0)
    frac, n = line_search(_quadratic_search(H, g, b, -1.0, -1e-3 * g, delta), 3, -1.0, delta, 15, 0.8)
    assert (frac, n) == (0.0, 0)


# -- both agents --------------------------------------------------------------------------------------------
SMALL = {"rollout_steps": 24, "hidden": (16, 16)}
OPTS = {HPPOAgent: {**SMALL, "epochs": 2, "minibatch_size": 8},
        CPOAgent: {**SMALL, "critic_epochs": 2, "minibatch_size": 8, "cost_limit": 1.0}}


@pytest.mark.parametrize("cls", [HPPOAgent, CPOAgent])
@pytest.mark.parametrize("mask", [False, True])
def test_seeded_runs_are_reproducible(cls, mask):
    runs = [play(cls(obs_dim=4, n_slots=5, n_params=2, seed=s, device="cpu", mask=mask, **OPTS[cls]), 80)
            for s in (7, 7, 8)]
    (acts_a, loss_a), (acts_b, loss_b), (acts_c, _) = runs
    assert len(loss_a) == 3 and all(np.isfinite(v) for d in loss_a for v in d.values())
    assert [k for k, _ in acts_a] == [k for k, _ in acts_b]
    assert all(np.array_equal(p, q) for (_, p), (_, q) in zip(acts_a, acts_b))
    assert loss_a == loss_b
    assert not all(np.array_equal(p, q) for (_, p), (_, q) in zip(acts_a, acts_c))


def test_cpo_takes_steps_and_reports_its_case():
    agent = CPOAgent(obs_dim=4, n_slots=5, n_params=2, seed=0, device="cpu", **OPTS[CPOAgent])
    _, losses = play(agent, 96)
    assert len(losses) == 4
    for d in losses:
        assert d["losses/kl"] <= agent.cfg.target_kl
        assert d["charts/cpo_case"] in (0.0, 1.0, 2.0, 3.0, 4.0)
        assert d["losses/cost_rise"] <= max(-d["cost/violation"], 0.0) + 1e-6
    assert any(d["charts/line_search_step"] > 0 for d in losses)


@pytest.mark.parametrize("cls", [HPPOAgent, CPOAgent])
def test_checkpoint_round_trip(cls, tmp_path):
    a = cls(obs_dim=4, n_slots=5, n_params=2, seed=3, device="cpu", mask=True, **OPTS[cls])
    play(a, 40, seed=1)  # one update and 16 pending transitions, one open episode
    a.save(tmp_path / "a.pt")
    b = cls(obs_dim=4, n_slots=5, n_params=2, seed=99, device="cpu", mask=True, **OPTS[cls])
    b.load(tmp_path / "a.pt")
    rng = np.random.default_rng(0)
    for _ in range(10):
        obs, mask = rng.normal(size=4).astype(np.float32), rng.random(5) < 0.5
        ga, gb = a.act(obs, False, mask), b.act(obs, False, mask)
        assert ga["slot"] == gb["slot"] and np.array_equal(ga["params"], gb["params"])
    # the generator, the pending trajectories and the optimiser came along: training goes on identically
    acts_a, loss_a = play(a, 30, seed=2)
    acts_b, loss_b = play(b, 30, seed=2)
    assert [k for k, _ in acts_a] == [k for k, _ in acts_b] and loss_a == loss_b and len(loss_a) == 1


def test_registry_builds_both():
    for name, cls in (("hppo", HPPOAgent), ("cpo", CPOAgent)):
        agent = AGENTS.build(name, obs_dim=4, n_slots=3, n_params=2, seed=0, device="cpu")
        assert isinstance(agent, cls) and agent.name == name
        assert AGENTS.options_class(name) is type(agent.cfg)


@pytest.mark.slow
@pytest.mark.parametrize("mask", [True, False])
@pytest.mark.parametrize("name", ["hppo", "cpo"])
def test_short_run_on_the_assembly_view(name, mask):
    """Three episodes of assembly/J10R3 through the parameterised view, updating every 32 steps (the first episode
    in a fresh checkout compiles the env's kernels: tens of seconds)."""
    from gymnasium import spaces

    import cps_lirl
    from cps_lirl.domains.base import ParameterisedEnv

    env = ParameterisedEnv(cps_lirl.make("assembly/J10R3", projection="raw"))
    space = spaces.Dict({k: v for k, v in env.observation_space.spaces.items() if k != "slot_mask"})
    flat = lambda o: spaces.flatten(space, {k: o[k] for k in space.spaces}).astype(np.float32)  # noqa: E731
    agent = AGENTS.build(name, obs_dim=spaces.flatdim(space), n_slots=env.n_slots, n_params=env.n_params, seed=0,
                         device="cpu", rollout_steps=32, mask=mask)
    updates, steps, cost, infeasible = 0, 0, 0.0, 0
    for ep in range(3):
        obs, _ = env.reset(seed=ep)
        done = False
        while not done:
            mask_ok = env.action_masks()
            a = agent.act(flat(obs), True, mask_ok)
            assert mask_ok[a["slot"]] or not mask
            obs2, r, term, trunc, info = env.step(a)
            agent.observe(ParamTransition(flat(obs), a["slot"], a["params"], r, flat(obs2), term, trunc,
                                          float(info.get("cost", 0)), mask_ok, obs2["slot_mask"] > 0.5))
            updates += agent._n == 0
            cost += float(info.get("cost", 0))
            infeasible += not info["slot_feasible"]
            obs, done, steps = obs2, term or trunc, steps + 1
    assert updates >= 2 and all(np.isfinite(v) for v in agent.last_losses.values())
    assert cost > 0  # the raw parameters are checked and their violations counted
    assert (infeasible == 0) if mask else (infeasible > 0)  # the env's own record of the chosen slots
