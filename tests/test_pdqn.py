"""pdqn and mp-dqn: a property of each update rule (inverting gradients, multi-pass, masks), same seed same
numbers, checkpoints round-trip, and a short Platform run that learns."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from torch import nn

from cps_lirl.agents.param import ParamTransition
from cps_lirl.agents.param import ParamBatch
from cps_lirl.agents.pdqn import MPDQNAgent, MultiPassQNet, PDQNAgent, QNet, invert_gradients
from cps_lirl.domains.platform.env import PlatformEnv
from cps_lirl.registry import AGENTS

pytestmark = pytest.mark.usefixtures("one_thread")  # tiny networks: one torch thread (tests/conftest.py)

PLATFORM = dict(obs_dim=9, n_slots=3, n_params=1)


def _run(agent, episodes: int, seed: int, explore: bool = True, learn: bool = True) -> tuple[list, list, list]:
    """Episodes of Platform; the actions taken, the losses after each step and the returns (also tests/test_hyar)."""
    env = PlatformEnv()
    obs, _ = env.reset(seed=seed)
    actions, losses, returns = [], [], []
    for _ in range(episodes):
        done, ret = False, 0.0
        while not done:
            m = obs["slot_mask"] > 0.5
            a = agent.act(obs["state"], explore=explore, mask=m)
            nxt, r, term, trunc, info = env.step(a)
            if learn:
                agent.observe(ParamTransition(obs["state"], a["slot"], a["params"], r, nxt["state"], term, trunc,
                                              0.0, m, nxt["slot_mask"] > 0.5))
            actions.append((a["slot"], a["params"].tobytes()))
            losses.append(dict(agent.last_losses))
            obs, done, ret = nxt, term or trunc, ret + r
        returns.append(ret)
        obs, _ = env.reset()
    return actions, losses, returns


@pytest.mark.parametrize("name", ["pdqn", "mp-dqn"])
def test_registered_and_built_by_the_registry(name: str) -> None:
    agent = AGENTS.build(name, **PLATFORM, seed=0, device="cpu")
    assert isinstance(agent, PDQNAgent) and agent.name == name and agent.action_kind == "parameterised"
    assert isinstance(agent.q, MultiPassQNet) == (name == "mp-dqn")
    c = agent.cfg
    assert (c.lr_q, c.lr_params, c.batch_size, c.gamma, c.tau_q, c.tau_params, c.buffer_size, c.learning_starts,
            c.epsilon_start, c.epsilon_final, c.epsilon_episodes, c.clip_grad) == (
        1e-3, 1e-4, 128, 0.9, 0.1, 0.001, 10_000, 500, 1.0, 0.01, 1000, 10.0)


def test_inverted_gradient_on_a_hand_worked_case() -> None:
    grad = torch.tensor([2.0, -2.0, 2.0, -4.0, 3.0])
    x = torch.tensor([0.5, 0.5, 1.5, -1.5, -1.0])
    # up: * (1 - x) / 2; down: * (x + 1) / 2; past a bound the sign flips, at the far bound the whole room is left
    want = torch.tensor([2 * 0.5 / 2, -2 * 1.5 / 2, 2 * -0.5 / 2, -4 * -0.5 / 2, 3 * 2.0 / 2])
    torch.testing.assert_close(invert_gradients(grad, x), want)
    assert invert_gradients(torch.tensor([1.0]), torch.tensor([4.0]), lo=0.0, hi=10.0).item() == pytest.approx(0.6)


class PushOut(nn.Module):
    """A fixed Q whose gradient pushes slot 0's parameter up and slot 1's down, forever."""

    def forward(self, obs: torch.Tensor, params: torch.Tensor) -> torch.Tensor:
        q = 5.0 * params[:, 0] - 5.0 * params[:, 1]
        return torch.stack([q, q, q], dim=1)


@pytest.mark.parametrize("inverting", [True, False])
def test_inverting_gradients_keep_the_parameters_in_bounds(inverting: bool) -> None:
    """500 steps of the parameter network against a Q that always pushes outwards. With inverted gradients, from
    step 250 on, every output on 512 fresh states stays in [-1, 1] within 0.1 (the bound is soft: a linear output
    layer overshoots on some states by the last few Adam steps; measured about 0.05 here) and sits at the bounds;
    with the raw gradient the outputs leave by orders of magnitude."""
    agent = PDQNAgent(**PLATFORM, seed=0, device="cpu", lr_params=1e-2, inverting_gradients=inverting)
    agent.q = PushOut()
    gen = torch.Generator().manual_seed(0)
    for i in range(500):
        agent.update_params(torch.rand(32, 9, generator=gen))
        if i % 50 == 49 and i >= 250:
            with torch.no_grad():
                x = agent.param(torch.rand(512, 9, generator=gen))
            if inverting:
                assert x.abs().max().item() <= 1.1, (i, x.abs().max().item())
    if inverting:
        assert x[:, 0].min().item() > 0.9 and x[:, 1].max().item() < -0.9  # pushed to the bounds, not stuck inside
    else:
        assert x[:, 0].max().item() > 10 and x[:, 1].min().item() < -10


def test_multi_pass_equals_one_pass_per_slot() -> None:
    torch.manual_seed(0)
    K, P, B = 4, 2, 7
    net = MultiPassQNet(5, K, P, (16, 16))
    obs, params = torch.randn(B, 5), torch.randn(B, K * P)
    q = net(obs, params)
    for k in range(K):
        own = torch.zeros_like(params)
        own[:, k * P:(k + 1) * P] = params[:, k * P:(k + 1) * P]
        single = QNet.forward(net, obs, own)  # one pass of the same weights, other slots zeroed
        torch.testing.assert_close(q[:, k], single[:, k], rtol=0, atol=1e-6)
    other = params.clone()
    other[:, P:] += 10.0  # every slot but 0 changes: Q_0 does not
    torch.testing.assert_close(net(obs, other)[:, 0], q[:, 0], rtol=0, atol=1e-6)
    assert not torch.allclose(QNet.forward(net, obs, other)[:, 0], QNet.forward(net, obs, params)[:, 0])


@pytest.mark.parametrize("cls", [PDQNAgent, MPDQNAgent])
def test_a_masked_slot_is_never_chosen(cls: type) -> None:
    K = 5
    agent = cls(obs_dim=4, n_slots=K, n_params=2, seed=0, device="cpu", mask=True)
    blind = cls(obs_dim=4, n_slots=K, n_params=2, seed=0, device="cpu")
    rng = np.random.default_rng(1)
    blind_chose_masked = 0
    for i in range(400):
        mask = rng.random(K) < 0.4
        mask[rng.integers(K)] = True
        obs = rng.normal(size=4).astype(np.float32)
        agent.episodes = blind.episodes = i % 2 * 10_000  # epsilon 1 (random) and annealed (greedy)
        for explore in (True, False):
            a = agent.act(obs, explore=explore, mask=mask)
            assert mask[a["slot"]] and a["params"].shape == (K, 2) and np.abs(a["params"]).max() <= 1.0
            blind_chose_masked += not mask[blind.act(obs, explore=explore, mask=mask)["slot"]]
    assert blind_chose_masked > 50  # without mask=True the same draws do pick masked slots


@pytest.mark.parametrize("cls", [PDQNAgent, MPDQNAgent])
def test_parameters_are_stored_unclipped_and_executed_clipped(cls: type) -> None:
    """As the authors' act: the parameters leave the agent (and enter the replay) as the network gives them, out
    of [-1, 1] too; the env clips the executed one onto its bound (gym-platform's ``np.clip(param, ...)``)."""
    agent = cls(**PLATFORM, seed=0, device="cpu")
    agent.param.offset.copy_(torch.tensor([1.5, -1.25, 0.0]))  # a network that has overshot its bounds
    env = PlatformEnv()
    obs, _ = env.reset(seed=0)
    a = agent.act(obs["state"], explore=False)
    assert a["params"][0, 0] == pytest.approx(1.5, abs=1e-2) and a["params"][1, 0] == pytest.approx(-1.25, abs=1e-2)
    nxt, r, term, trunc, info = env.step({"slot": 0, "params": a["params"]})
    assert info["param"] == 30.0  # run's upper bound
    agent.observe(ParamTransition(obs["state"], 0, a["params"], r, nxt["state"], term, trunc, 0.0))
    assert agent.buffer.params[0, 0] == pytest.approx(1.5, abs=1e-2)


@pytest.mark.parametrize("cls", [PDQNAgent, MPDQNAgent])
def test_the_target_maximises_over_the_unmasked_slots_only(cls: type) -> None:
    K, B = 3, 6
    agent = cls(obs_dim=4, n_slots=K, n_params=1, seed=0, device="cpu", mask=True, gamma=0.5)
    with torch.no_grad():
        agent.q_t.net[-1].bias.copy_(torch.tensor([100.0, 0.0, 0.0]))  # slot 0 looks best everywhere
    gen = torch.Generator().manual_seed(0)
    next_mask = torch.tensor([[False, True, True]] * 3 + [[True, True, False]] * 2 + [[False, False, False]])
    b = ParamBatch(obs=torch.rand(B, 4, generator=gen), slot=torch.zeros(B, dtype=torch.long),
                   params=torch.rand(B, K, generator=gen), reward=torch.ones(B), cost=torch.zeros(B),
                   next_obs=torch.rand(B, 4, generator=gen), done=torch.tensor([0.0, 1, 0, 0, 0, 0]),
                   mask=torch.ones(B, K, dtype=torch.bool), next_mask=next_mask)
    with torch.no_grad():
        q_next = agent.q_t(b.next_obs, agent.param_t(b.next_obs))
    allowed = next_mask.clone()
    allowed[5] = True  # no slot allowed: every slot
    want = b.reward + 0.5 * (1 - b.done) * torch.where(allowed, q_next, -torch.inf).max(dim=1).values
    got = agent.target(b)
    torch.testing.assert_close(got, want)
    assert got[0].item() < 50 and got[3].item() > 50 and got[1].item() == 1.0  # slot 0 only where allowed
    agent.cfg.mask = False
    assert agent.target(b)[0].item() > 50  # without the mask the max takes slot 0


@pytest.mark.parametrize("name", ["pdqn", "mp-dqn"])
def test_same_seed_same_actions_and_losses(name: str) -> None:
    opts = dict(learning_starts=32, batch_size=32, epsilon_episodes=20)
    runs = [_run(AGENTS.build(name, **PLATFORM, seed=5, device="cpu", **opts), 25, seed=2) for _ in range(2)]
    assert sum(1 for loss in runs[0][1] if loss) > 10  # it learned along the way
    assert runs[0][0] == runs[1][0] and runs[0][1] == runs[1][1]
    other = _run(AGENTS.build(name, **PLATFORM, seed=6, device="cpu", **opts), 25, seed=2)
    assert other[0] != runs[0][0]


@pytest.mark.parametrize("name", ["pdqn", "mp-dqn"])
def test_checkpoint_round_trip(name: str, tmp_path) -> None:
    opts = dict(learning_starts=32, batch_size=32, epsilon_episodes=20)
    agent = AGENTS.build(name, **PLATFORM, seed=1, device="cpu", **opts)
    _run(agent, 20, seed=0)
    agent.save(tmp_path / "a.pt")
    fresh = AGENTS.build(name, **PLATFORM, seed=99, device="cpu", **opts)
    fresh.load(tmp_path / "a.pt")
    assert (fresh.steps, fresh.episodes, fresh.n_updates, len(fresh.buffer)) == (
        agent.steps, agent.episodes, agent.n_updates, len(agent.buffer))
    obs = np.random.default_rng(0).uniform(0, 1, (50, 9)).astype(np.float32)
    for o in obs:
        a, b = agent.act(o, explore=False), fresh.act(o, explore=False)
        assert a["slot"] == b["slot"] and np.array_equal(a["params"], b["params"])
    assert fresh.epsilon == agent.epsilon
    # and they go on identically (replay, optimisers, noise and generator restored)
    assert _run(agent, 3, seed=4)[:2] == _run(fresh, 3, seed=4)[:2]


@pytest.mark.parametrize("name,lr_params", [("pdqn", 1e-3), ("mp-dqn", 1e-4)])
def test_learns_on_platform(name: str, lr_params: float) -> None:
    """150 training episodes (about 400 steps; epsilon annealed over 100, batch 64, updates from 128 steps), greedy
    evaluations of 30 episodes after 100 and 150: the better one beats the uniformly random policy's mean return
    (about 0.16) by at least 0.05; the untrained greedy policy gets about 0 (it creeps at run 3 until an enemy
    arrives). Greedy returns swing from one evaluation to the next this early, hence the better of two; the run is
    seeded, so its numbers are the same every time (measured with the state in [-1, 1], the env's default since
    2026-12-18, the parameters stored unclipped: pdqn 0.08 / 0.26, mp-dqn 0.25 / 0.32; clipped, mp-dqn
    had 0.15 / 0.30; in [0, 1] they were 0.29 / 0.26 and 0.14 / 0.25). P-DQN's
    parameter network learns at 1e-3 here (the authors' 1e-4 needs more episodes than a test affords)."""
    env = PlatformEnv()
    rng = np.random.default_rng(0)
    random_returns = []
    for ep in range(50):
        env.reset(seed=1000 + ep)
        ret, done = 0.0, False
        while not done:
            _, r, term, trunc, _ = env.step({"slot": int(rng.integers(3)),
                                             "params": rng.uniform(-1, 1, (3, 1)).astype(np.float32)})
            ret, done = ret + r, term or trunc
        random_returns.append(ret)
    start = (2 * 3 / 30 - 1, 2 * 10 / 720 - 1, 2 * 400 / 430 - 1)  # the authors' start: run 3, hop 10, leap 400
    agent = AGENTS.build(name, **PLATFORM, seed=0, device="cpu", init_params=start, learning_starts=128,
                         batch_size=64, epsilon_episodes=100, lr_params=lr_params)
    untrained = np.mean(_run(agent, 30, seed=1000, explore=False, learn=False)[2])
    greedy = []
    for chunk in range(3):
        _run(agent, 50, seed=chunk)
        if chunk >= 1:
            greedy.append(float(np.mean(_run(agent, 30, seed=1000, explore=False, learn=False)[2])))
    assert untrained < 0.05
    assert max(greedy) >= np.mean(random_returns) + 0.05, (greedy, np.mean(random_returns))
