"""sac-lag (hybrid SAC-Lagrangian), its Lagrange multiplier, and ddpg-raw on the parameterised view."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from cps_lirl.agents.lagrange import Lagrange
from cps_lirl.agents.param import ParamTransition, masked_argmax
from cps_lirl.agents.param import ParamBatch
from cps_lirl.agents.sac_lag import Actor, soft_value
from cps_lirl.registry import AGENTS

pytestmark = pytest.mark.usefixtures("one_thread")  # tiny networks: one torch thread (tests/conftest.py)

OBS, K, P = 6, 4, 2


SMALL_SAC = dict(hidden=(16, 16), batch_size=8, learning_starts=16, buffer_size=64)
SMALL_DDPG = dict(actor_hidden=(16,), critic_state=8, critic_action=8, critic_merge=8, batch_size=8,
                  learning_starts=16, buffer_size=64)


def sac(**options):
    return AGENTS.build("sac-lag", obs_dim=OBS, n_slots=K, n_params=P, seed=3, device="cpu", **{**SMALL_SAC, **options})


def raw(**options):
    return AGENTS.build("ddpg-raw", obs_dim=OBS, n_slots=K, n_params=P, seed=3, device="cpu",
                        **{**SMALL_DDPG, **options})


def random_mask(rng: np.random.Generator) -> np.ndarray:
    m = rng.random(K) < 0.4
    m[rng.integers(K)] = True
    return m


def run_stream(agent, n: int, seed: int = 0, episode: int = 10) -> list[dict]:
    """``n`` synthetic steps (random observations, masks, rewards, costs), episodes of ``episode`` steps."""
    rng = np.random.default_rng(seed)
    obs, mask, actions = rng.normal(size=OBS).astype(np.float32), random_mask(rng), []
    for i in range(n):
        a = agent.act(obs, explore=True, mask=mask)
        actions.append(a)
        nxt, nmask = rng.normal(size=OBS).astype(np.float32), random_mask(rng)
        end = (i + 1) % episode == 0
        agent.observe(ParamTransition(obs, a["slot"], a["params"], float(rng.normal()), nxt, end, False,
                                      float(not mask[a["slot"]]), mask, nmask))
        obs, mask = nxt, nmask
    return actions


# -- the Lagrange multiplier ---------------------------------------------------------------------------------
def test_lagrange_sgd_follows_its_rule_by_hand():
    """SGD on -lambda (J_c - d): lambda <- clamp(lambda + lr (J_c - d), 0, upper)."""
    lag = Lagrange(cost_limit=1.0, init=0.5, lr=0.1, optimiser="sgd")
    assert lag.update(3.0) == pytest.approx(0.5 + 0.1 * 2.0)  # grows when J_c > d: 0.7
    assert lag.update(1.0) == pytest.approx(0.7)  # J_c = d: unchanged
    assert lag.update(0.0) == pytest.approx(0.6)  # shrinks when J_c < d
    for _ in range(7):
        lag.update(0.0)
    assert lag.value == 0.0 and lag.multiplier.item() == 0.0  # 0.6 - 0.7 < 0: clamped at 0, never negative
    capped = Lagrange(cost_limit=0.0, init=0.0, lr=0.1, upper_bound=1.0, optimiser="sgd")
    assert capped.update(4.0) == pytest.approx(0.4) and capped.update(100.0) == 1.0  # the upper bound


def test_lagrange_adam_follows_its_rule_by_hand():
    d, lr, b1, b2, eps = 2.0, 0.1, 0.9, 0.999, 1e-8
    lag = Lagrange(cost_limit=d, init=0.0, lr=lr)  # Adam, omnisafe's default
    assert lag.update(5.0) == pytest.approx(0.1, abs=1e-6)  # Adam's first step: lr in the sign of J_c - d
    costs = [5.0, 7.0, 3.0] + [0.0] * 14
    lag = Lagrange(cost_limit=d, init=0.0, lr=lr)
    lam, m, v, seen = 0.0, 0.0, 0.0, []
    for t, jc in enumerate(costs, 1):
        g = -(jc - d)  # d/dlambda of -lambda (J_c - d)
        m, v = b1 * m + (1 - b1) * g, b2 * v + (1 - b2) * g * g
        lam = max(lam - lr * (m / (1 - b1 ** t)) / (math.sqrt(v / (1 - b2 ** t)) + eps), 0.0)
        seen.append(lag.update(jc))
        assert seen[-1] == pytest.approx(lam, abs=1e-6)
    assert seen[0] < seen[1] < seen[2]  # grows while J_c > d
    peak = int(np.argmax(seen))  # (Adam's momentum carries it a few steps past the last J_c > d)
    assert 2 <= peak < 8 and all(a > b for a, b in zip(seen[peak:-3], seen[peak + 1:-2]))  # then shrinks
    assert seen[-3:] == [0.0, 0.0, 0.0] and min(seen) >= 0.0  # and clamps at 0, staying there


# -- the discrete expectation --------------------------------------------------------------------------------
def test_soft_value_on_a_hand_worked_batch():
    probs = torch.tensor([[1 / 3, 2 / 3, 0.0], [0.25, 0.25, 0.5]])
    logp = torch.tensor([[math.log(1 / 3), math.log(2 / 3), 0.0], [math.log(0.25), math.log(0.25), math.log(0.5)]])
    logp_c = torch.tensor([[1.0, -2.0, 50.0], [0.0, 0.0, 4.0]])
    q = torch.tensor([[1.0, 4.0, 1000.0], [2.0, 2.0, -2.0]])
    v = soft_value(probs, logp, logp_c, q, 0.5, 0.1)
    row0 = 1 / 3 * (1 - 0.5 * math.log(1 / 3) - 0.1) + 2 / 3 * (4 - 0.5 * math.log(2 / 3) + 0.2)  # slot 2 weighs 0
    row1 = 0.5 * (2 - 0.5 * math.log(0.25)) + 0.5 * (-2 - 0.5 * math.log(0.5) - 0.4)
    assert v.tolist() == pytest.approx([row0, row1], abs=1e-6)


def constant_head(layer: torch.nn.Linear, bias: list[float]) -> None:
    with torch.no_grad():
        layer.weight.zero_()
        layer.bias.copy_(torch.tensor(bias))


@pytest.mark.parametrize("use_mask", [True, False])
def test_critic_targets_are_the_discrete_expectation(use_mask):
    """Constant target critics and slot logits: the agent's targets equal the formula written out by hand."""
    k, p = 3, 2
    agent = AGENTS.build("sac-lag", obs_dim=OBS, n_slots=k, n_params=p, seed=0, device="cpu", hidden=(8,),
                         gamma=0.9, mask=use_mask)
    constant_head(agent.q1_t[-1], [1.0, 4.0, 1000.0])
    constant_head(agent.q2_t[-1], [2.0, 3.0, 1000.0])  # min: [1, 3, 1000]
    constant_head(agent.qc_t[-1], [0.5, 2.0, 1000.0])
    constant_head(agent.actor.logits, [0.0, math.log(2.0), 5.0])
    constant_head(agent.actor.mean, [0.3] * (k * p))
    constant_head(agent.actor.log_std, [0.0] * (k * p))  # log_std = -5 + 3.5 (tanh(0) + 1) = -1.5
    with torch.no_grad():
        agent.log_alpha.copy_(torch.tensor([math.log(0.5), math.log(0.1)]))
    next_mask = torch.tensor([[True, True, False], [True, False, False], [False, False, False]])
    b = ParamBatch(obs=torch.zeros(3, OBS), slot=torch.zeros(3, dtype=torch.int64), params=torch.zeros(3, k * p),
                   reward=torch.tensor([1.0, -1.0, 0.5]), cost=torch.tensor([0.0, 1.0, 2.0]),
                   next_obs=torch.randn(3, OBS), done=torch.tensor([0.0, 0.0, 1.0]), mask=next_mask,
                   next_mask=next_mask)
    before = agent.gen.get_state()
    y, yc = agent.targets(b)
    eps = torch.randn((3, k * p), generator=torch.Generator().set_state(before)).double()  # the same draw
    x = torch.tanh(0.3 + math.exp(-1.5) * eps)
    logp_c = (-0.5 * eps ** 2 + 1.5 - 0.5 * math.log(2 * math.pi) - torch.log(1 - x ** 2 + 1e-6)).view(3, k, p).sum(-1)
    soft = torch.softmax(torch.tensor([0.0, math.log(2.0), 5.0], dtype=torch.float64), 0).tolist()
    probs = ([[1 / 3, 2 / 3, 0.0], [1.0, 0.0, 0.0], soft] if use_mask else [soft] * 3)
    q, qc = [1.0, 3.0, 1000.0], [0.5, 2.0, 1000.0]
    for i in range(3):
        v = sum(pk * (q[j] - 0.5 * math.log(pk) - 0.1 * float(logp_c[i, j])) for j, pk in enumerate(probs[i]) if pk)
        vc = sum(pk * qc[j] for j, pk in enumerate(probs[i]))
        assert float(y[i]) == pytest.approx(float(b.reward[i]) + 0.9 * (1 - float(b.done[i])) * v, rel=1e-5)
        assert float(yc[i]) == pytest.approx(float(b.cost[i]) + 0.9 * (1 - float(b.done[i])) * vc, rel=1e-5)
    if use_mask:  # the masked slot's Q of 1000 is not in the targets
        assert float(y[0]) < 10 and float(y[1]) < 10 and float(yc[0]) < 10


def test_masked_slots_weigh_nothing_and_keep_gradients_finite():
    logits = torch.randn(5, K, requires_grad=True)
    allowed = torch.tensor([[True, False, True, False]] * 5)
    probs, logp = Actor.slot_distribution(logits, allowed)
    assert torch.all(probs[:, [1, 3]] == 0) and torch.allclose(probs.sum(-1), torch.ones(5))
    per_slot = torch.randn(5, K) * 100  # anything a masked slot says must not reach the expectation
    (probs * (logp + per_slot)).sum().backward()
    assert torch.isfinite(logits.grad).all() and torch.all(logits.grad[:, [1, 3]] == 0)


# -- masks when acting ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("phase", ["random", "policy"])
def test_sac_never_selects_a_masked_slot(phase):
    agent = sac(mask=True, learning_starts=10_000 if phase == "random" else 0, buffer_size=10_000)
    rng = np.random.default_rng(1)
    for _ in range(200):
        mask = random_mask(rng)
        obs = rng.normal(size=OBS).astype(np.float32)
        for explore in (True, False):
            a = agent.act(obs, explore=explore, mask=mask)
            assert mask[a["slot"]] and a["params"].shape == (K, P) and np.all(np.abs(a["params"]) <= 1)


def test_sac_without_mask_chooses_masked_slots_too():
    agent = sac(mask=False, learning_starts=0)
    rng = np.random.default_rng(1)
    mask = np.array([True, False, False, False])
    assert {agent.act(rng.normal(size=OBS).astype(np.float32), True, mask)["slot"] for _ in range(200)} != {0}


@pytest.mark.parametrize("use_mask", [True, False])
def test_ddpg_raw_executes_the_masked_argmax_of_its_scores(use_mask):
    agent = raw(mask=use_mask, learning_starts=0)
    rng = np.random.default_rng(2)
    chose_masked = False
    for _ in range(100):
        mask, obs = random_mask(rng), rng.normal(size=OBS).astype(np.float32)
        greedy = agent.act(obs, explore=False, mask=mask)
        with torch.no_grad():
            flat = agent.actor(torch.as_tensor(obs).unsqueeze(0))[0].numpy()
        assert greedy["slot"] == masked_argmax(flat[:K], mask if use_mask else None)
        assert np.allclose(greedy["params"], flat[K:].reshape(K, P))
        a = agent.act(obs, explore=True, mask=mask)  # noisy scores: the argmax of those it output
        t = ParamTransition(obs, a["slot"], a["params"], 0.0, obs, False, False, 0.0, mask, mask)
        scores = agent.flat_action(t)[:K]
        assert a["slot"] == int(np.argmax(np.where(mask, scores, -np.inf) if use_mask else scores))
        chose_masked |= not mask[a["slot"]] or not mask[greedy["slot"]]
    assert chose_masked != use_mask  # without the mask it does pick infeasible slots


def test_ddpg_raw_refuses_a_transition_it_did_not_act():
    agent = raw()
    t = ParamTransition(np.zeros(OBS, np.float32), 0, np.zeros((K, P), np.float32), 0.0, np.zeros(OBS, np.float32),
                        False, False, 0.0)
    with pytest.raises(ValueError, match="no exploring act"):
        agent.observe(t)


# -- learning: the multiplier per episode, seeds, checkpoints ------------------------------------------------
def test_sac_updates_and_moves_lambda_once_per_episode():
    agent = sac(mask=False, lambda_optimiser="sgd", lambda_lr=0.01)
    run_stream(agent, 40, episode=10)
    assert agent.n_updates == 40 - 16 + 1
    lam = agent.lagrange.value
    run_stream(agent, 9, seed=5, episode=100)  # no episode ends: lambda stays
    assert agent.lagrange.value == lam
    assert lam > 0  # unmasked random slots violate: episodes cost more than the limit 0
    for k in ("losses/critic", "losses/cost_critic", "losses/actor"):
        assert math.isfinite(agent.last_losses[k])


def test_sac_lambda_is_the_sum_of_its_episode_updates():
    agent = sac(lambda_optimiser="sgd", lambda_lr=0.01, cost_limit=1.0)
    rng = np.random.default_rng(0)
    expect, ep = 0.0, 0.0
    obs, mask = rng.normal(size=OBS).astype(np.float32), random_mask(rng)
    for i in range(30):
        a = agent.act(obs, True, mask)
        cost = float(rng.integers(0, 3))
        ep += cost
        end = (i + 1) % 6 == 0
        agent.observe(ParamTransition(obs, a["slot"], a["params"], 0.0, obs, end, False, cost, mask, mask))
        if end:
            expect, ep = max(expect + 0.01 * (ep - 1.0), 0.0), 0.0
        assert agent.lagrange.value == pytest.approx(expect, abs=1e-6)


def test_sac_interleaved_streams_each_sum_their_own_episode_cost():
    """Two streams (two agents sharing the learner, or two envs) interleaved, ending at different steps: each end
    updates the multiplier on that stream's own summed cost, and a checkpoint keeps the open sums."""
    agent = sac(lambda_optimiser="sgd", lambda_lr=0.01, cost_limit=1.0)
    rng = np.random.default_rng(1)
    obs, mask = rng.normal(size=OBS).astype(np.float32), random_mask(rng)
    costs = {"A": [2.0, 0.0, 1.0, 3.0], "B": [1.0, 1.0, 0.0, 0.0, 0.0, 4.0]}
    order = ["A", "B", "B", "A", "B", "A", "B", "A", "B", "B"]
    seen = {k: 0 for k in costs}
    expect = 0.0
    for i, k in enumerate(order):
        if i == 5:  # mid-episode for both streams: a checkpoint round trip keeps what each has summed
            st = agent.state_dict()
            assert st["episode_cost"] == {'"A"': 2.0, '"B"': 2.0}
            agent.load_state_dict(st)
        c = costs[k][seen[k]]
        seen[k] += 1
        end = seen[k] == len(costs[k])
        a = agent.act(obs, True, mask)
        agent.observe(ParamTransition(obs, a["slot"], a["params"], 0.0, obs, end, False, c, mask, mask), k)
        if end:
            expect = max(expect + 0.01 * (sum(costs[k]) - 1.0), 0.0)
            assert agent.last_losses["charts/lagrange_episode_cost"] == sum(costs[k])
        assert agent.lagrange.value == pytest.approx(expect, abs=1e-6)
    assert "cost/episode" not in agent.last_losses  # the run's own count of the episode is not overwritten


@pytest.mark.parametrize("make", [sac, raw])
def test_same_seed_same_actions_and_losses(make):
    a, b = make(mask=True), make(mask=True)
    acts_a, acts_b = run_stream(a, 40), run_stream(b, 40)
    assert [x["slot"] for x in acts_a] == [x["slot"] for x in acts_b]
    assert all(np.array_equal(x["params"], y["params"]) for x, y in zip(acts_a, acts_b))
    assert a.last_losses == b.last_losses and "losses/actor" in a.last_losses
    other = AGENTS.build(a.name, obs_dim=OBS, n_slots=K, n_params=P, seed=4, device="cpu", mask=True,
                         **(SMALL_SAC if make is sac else SMALL_DDPG))
    assert [x["slot"] for x in run_stream(other, 40)] != [x["slot"] for x in acts_a]


@pytest.mark.parametrize("make", [sac, raw])
def test_checkpoint_round_trip(make, tmp_path):
    agent = make(mask=True)
    run_stream(agent, 40)
    agent.save(tmp_path / "a.pt")
    ck = torch.load(tmp_path / "a.pt", weights_only=True)  # data only
    assert ck["agent"] == agent.name
    fresh = make(mask=True)
    fresh.load(tmp_path / "a.pt")
    rng = np.random.default_rng(9)
    for _ in range(20):
        obs, mask = rng.normal(size=OBS).astype(np.float32), random_mask(rng)
        x, y = agent.act(obs, False, mask), fresh.act(obs, False, mask)
        assert x["slot"] == y["slot"] and np.array_equal(x["params"], y["params"])
    assert fresh.steps == agent.steps and len(fresh.buffer) == len(agent.buffer)
    if make is sac:
        assert fresh.lagrange.value == agent.lagrange.value and fresh.alphas == agent.alphas
    # both continue identically: explore draws, buffer samples and update noise were restored too
    assert [x["slot"] for x in run_stream(agent, 12, seed=7)] == [x["slot"] for x in run_stream(fresh, 12, seed=7)]
    assert agent.last_losses == fresh.last_losses


def test_checkpoint_of_another_shape_is_refused(tmp_path):
    from cps_lirl.errors import UserError

    agent = sac()
    agent.save(tmp_path / "a.pt")
    other = AGENTS.build("sac-lag", obs_dim=OBS, n_slots=K + 1, n_params=P, seed=3, device="cpu", **SMALL_SAC)
    with pytest.raises(UserError, match="shape"):
        other.load(tmp_path / "a.pt")


def test_options_are_checked():
    from cps_lirl.errors import ConfigError

    with pytest.raises(ConfigError, match="lambda_lr"):
        sac(lambda_lr=-1.0)
    with pytest.raises(ConfigError, match="critic_input"):
        raw(critic_input="projected")
    with pytest.raises(ConfigError):
        raw().start_at(np.zeros(3))
    assert sac().cfg.lr == 3e-4 and sac().cfg.gamma == 0.99 and sac().cfg.lambda_lr == 0.035


# -- a smoke run on a domain ---------------------------------------------------------------------------------
def assembly_view():
    import cps_lirl
    from cps_lirl.domains.base import ParameterisedEnv

    return ParameterisedEnv(cps_lirl.make("assembly/J10R3", projection="raw"))


@pytest.mark.parametrize("name,options", [("sac-lag", dict(hidden=(32, 32), mask=True)),
                                          ("ddpg-raw", dict(actor_hidden=(32,), mask=False))])
def test_smoke_on_assembly(name, options):
    from gymnasium import spaces

    env = assembly_view()
    space = spaces.Dict({k: v for k, v in env.observation_space.spaces.items() if k != "slot_mask"})
    flat = lambda o: spaces.flatten(space, {k: v for k, v in o.items() if k != "slot_mask"}).astype(np.float32)  # noqa: E731
    agent = AGENTS.build(name, obs_dim=spaces.flatdim(space), n_slots=env.n_slots, n_params=env.n_params, seed=0,
                         device="cpu", batch_size=32, learning_starts=40, **options)
    costs, total, ep, steps = [], 0.0, 0, 0
    obs, _ = env.reset(seed=ep)
    while steps < 150:  # unmasked, an episode runs to its 1,000-step limit: cut after 150 steps in all
        mask = env.action_masks()
        a = agent.act(flat(obs), explore=True, mask=mask)
        nxt, r, term, trunc, info = env.step(a)
        agent.observe(ParamTransition(flat(obs), a["slot"], a["params"], r, flat(nxt), term, trunc,
                                      float(info["cost"]), mask, nxt["slot_mask"] > 0.5))
        assert not agent.cfg.mask or mask[a["slot"]]
        obs, total, steps = nxt, total + float(info["cost"]), steps + 1
        if term or trunc:
            costs.append(total)
            total, ep = 0.0, ep + 1
            obs, _ = env.reset(seed=ep)
    assert agent.n_updates > 0 and all(math.isfinite(v) for v in agent.last_losses.values())
    if name == "sac-lag":  # masked: episodes end (~50 steps each); those with violations raise lambda above 0
        assert len(costs) >= 2 and (agent.lagrange.value > 0) == (sum(costs) > 0)
