"""The DDPG update's optimiser and Polyak shortcuts compute what the plain PyTorch calls did (issue 22):
``adam_step`` (gradients from ``torch.autograd.grad`` straight into one ``torch._fused_adam_`` call) against
``zero_grad(); backward(); step()``, and the cached :class:`Polyak` lists against :func:`soft_update`. Bit for bit,
over whole updates of DDPG, TD3 and the n-step and projected-critic variants, and across a checkpoint's reload. No
timings here (``scripts/bench_training.py`` measures them; its per-episode seconds and medians are checked last)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from torch import nn

from cps_lirl.agents.base import Polyak, Transition, adam, adam_step, soft_update
from cps_lirl.agents.ddpg import DDPGAgent, TD3Agent


def _plain_update(ag: DDPGAgent) -> dict[str, float]:
    """The update as it was written before the shortcuts: ``zero_grad``, ``backward``, ``Optimizer.step`` and
    :func:`soft_update` walking the modules' parameters on every call."""
    c = ag.cfg
    b = ag.buffer.sample(c.batch_size, ag.rng, ag.device)
    act_in = b.executed if c.critic_input == "projected" else b.latent
    target = ag.critic_target(b)
    q = ag.critic(b.obs, act_in)
    loss_c = nn.functional.mse_loss(q, target)
    if ag.critic2 is not None:
        loss_c = loss_c + nn.functional.mse_loss(ag.critic2(b.obs, act_in), target)
    ag.opt_c.zero_grad()
    loss_c.backward()
    ag.opt_c.step()
    ag.n_updates += 1
    ag.last_losses = {"losses/critic": loss_c.item(), "losses/q": q.mean().item(),
                      "losses/actor": ag.last_losses.get("losses/actor", float("nan"))}
    if ag.n_updates % int(c.policy_delay):
        return ag.last_losses
    z_actor, pre = ag.actor.forward_pre(b.obs)
    loss_a = -ag.critic(b.obs, z_actor).mean()
    if c.preact_penalty > 0:
        loss_a = loss_a + c.preact_penalty * pre.pow(2).mean()
    if c.anchor_penalty > 0:
        loss_a = loss_a + c.anchor_penalty * (z_actor - ag._anchor).pow(2).sum(-1).mean()
    ag.opt_a.zero_grad()
    loss_a.backward(inputs=ag._actor_params)
    ag.opt_a.step()
    ag.policy_version += 1
    soft_update(ag._pairs, c.tau)
    ag.last_losses["losses/actor"] = loss_a.item()
    return ag.last_losses


def _feed(agents: list[DDPGAgent], n: int, obs_dim: int, act_dim: int, seed: int) -> None:
    """The same ``n`` random transitions (episodes of 25 steps) observed by every agent."""
    rng = np.random.default_rng(seed)
    for i in range(n):
        t = Transition(rng.random(obs_dim, dtype=np.float32), rng.uniform(-1, 1, act_dim).astype(np.float32),
                       float(rng.normal()), rng.random(obs_dim, dtype=np.float32), i % 25 == 24, False, 0.0,
                       rng.uniform(-1, 1, act_dim).astype(np.float32))
        for ag in agents:
            ag.observe(t)


def _nets_equal(a: DDPGAgent, b: DDPGAgent) -> None:
    for name in a._nets():
        sa, sb = getattr(a, name).state_dict(), getattr(b, name).state_dict()
        if name.startswith("opt"):
            sa, sb = ({k: v for p in s["state"].values() for k, v in p.items()} for s in (sa, sb))
        for k in sa:
            assert torch.equal(sa[k], sb[k]), (name, k)


@pytest.mark.parametrize("cls, opts", [
    (DDPGAgent, {"anchor_penalty": 1.0, "preact_penalty": 0.01, "mc_mix": 0.5}),
    (DDPGAgent, {"n_step": 3, "critic_input": "projected"}),
    (TD3Agent, {}),
])
def test_update_equals_the_plain_optimiser_calls_bit_for_bit(cls, opts):
    """Learning from the 40th transition on, one update per step (the first creates Adam's state through
    ``Optimizer.step``, the rest take the fused shortcut): every loss, weight and optimiser moment equal."""
    kw = {"batch_size": 16, "learning_starts": 40, **opts}
    fast, plain = cls(9, 3, seed=2, **kw), cls(9, 3, seed=2, **kw)
    plain.update = lambda: _plain_update(plain)
    _feed([fast, plain], 150, 9, 3, seed=3)
    assert fast.n_updates == plain.n_updates == 111
    np.testing.assert_equal(fast.last_losses, plain.last_losses)
    _nets_equal(fast, plain)
    assert all(p.grad is None for p in fast.actor.parameters())  # the shortcut leaves no gradients behind


def test_update_after_a_checkpoint_reload_equals_the_plain_one(tmp_path):
    """A reload replaces the optimiser's state tensors: the shortcut reads them afresh and stays bit-identical."""
    kw = {"batch_size": 16, "learning_starts": 30}
    first = DDPGAgent(8, 2, seed=5, **kw)
    _feed([first], 80, 8, 2, seed=6)
    first.save(tmp_path / "a.pt")
    fast, plain = DDPGAgent(8, 2, seed=0, **kw), DDPGAgent(8, 2, seed=0, **kw)
    for ag in (fast, plain):
        ag.load(tmp_path / "a.pt")
    plain.update = lambda: _plain_update(plain)
    _feed([fast, plain], 60, 8, 2, seed=7)
    _nets_equal(fast, plain)
    np.testing.assert_equal(fast.last_losses, plain.last_losses)


def _twin_params(seed: int) -> tuple[list[torch.Tensor], list[torch.Tensor]]:
    g = torch.Generator().manual_seed(seed)
    shapes = [(13, 7), (13,), (5, 13), (5,), (1,)]
    a = [torch.randn(s, generator=g).requires_grad_() for s in shapes]
    return a, [p.detach().clone().requires_grad_() for p in a]


@pytest.mark.parametrize("kwargs", [{}, {"weight_decay": 0.01}, {"amsgrad": True}])
def test_adam_step_equals_zero_grad_backward_step(kwargs):
    """The fused shortcut, and the fallback through ``Optimizer.step`` for settings it does not cover."""
    fast, plain = _twin_params(0)
    if kwargs:
        o_fast, o_plain = (torch.optim.Adam(p, lr=3e-3, fused=True, **kwargs) for p in (fast, plain))
    else:
        o_fast, o_plain = adam(fast, 3e-3), adam(plain, 3e-3)
    x = torch.randn(64, 7, generator=torch.Generator().manual_seed(1))

    def loss(p: list[torch.Tensor]) -> torch.Tensor:
        h = torch.relu(x @ p[0].T + p[1])
        return ((h @ p[2].T + p[3]).pow(2).sum(-1) * p[4]).mean()

    for k in range(25):
        if k == 12:  # a learning-rate change reaches the shortcut
            for o in (o_fast, o_plain):
                o.param_groups[0]["lr"] = 1e-3
        adam_step(o_fast, torch.autograd.grad(loss(fast), fast))
        o_plain.zero_grad()
        loss(plain).backward()
        o_plain.step()
        for a, b in zip(fast, plain):
            assert torch.equal(a, b)
    assert all(p.grad is None for p in fast)


def test_polyak_lists_equal_soft_update():
    nets = [nn.Sequential(nn.Linear(6, 4), nn.ReLU(), nn.Linear(4, 2)) for _ in range(4)]
    copies = [nn.Sequential(nn.Linear(6, 4), nn.ReLU(), nn.Linear(4, 2)) for _ in range(4)]
    for c, n in zip(copies, nets):
        c.load_state_dict(n.state_dict())
    polyak = Polyak([(nets[0], nets[1]), (nets[2], nets[3])])
    for _ in range(5):
        polyak(0.1)
        soft_update([(copies[0], copies[1]), (copies[2], copies[3])], 0.1)
        with torch.no_grad():
            for n in (nets[0], nets[2]):
                for p in n.parameters():
                    p.add_(0.01)
            for n in (copies[0], copies[2]):
                for p in n.parameters():
                    p.add_(0.01)
    for a, b in zip(nets, copies):
        for pa, pb in zip(a.parameters(), b.parameters()):
            assert torch.equal(pa, pb)


def test_training_benchmark_reports_seconds_per_episode_and_their_medians():
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
    from bench_training import _medians, bench  # lazy: a script, importable once scripts/ is on the path

    out = bench("lirl-ddpg", "assembly/J10R3", episodes=2, seed=0, threads=1, env_options={},
                agent_options={"learning_starts": 16})
    per = out["s_per_episode"]
    assert per["cpu"] == pytest.approx((out["cpu_s"] - out["split_cpu_s"]["setup"]) / 2, abs=2e-3)
    assert per["wall"] == pytest.approx((out["wall_s"] - out["split_wall_s"]["setup"]) / 2, abs=2e-3)
    slower = {**out, "s_per_episode": {k: 3 * v for k, v in per.items()}, "update_cpu_ms_p50": 99.0}
    med = _medians([out, slower, out])  # the median of three runs is the middle one, key by key
    assert med["s_per_episode_cpu"] == per["cpu"] and med["s_per_episode_wall"] == per["wall"]
    assert med["update_cpu_ms_p50"] == out["update_cpu_ms_p50"]
    assert med["split_cpu_s"] == out["split_cpu_s"]
