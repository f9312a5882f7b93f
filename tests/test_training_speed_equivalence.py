"""The faster DDPG update computes what the plain one did (issue 22): the replay buffer's one-gather minibatch, the
networks' functional forward passes and the cached Polyak pairs change the cost, not the numbers. No timings here
(``scripts/bench_training.py`` and ``scripts/bench_agents.py`` measure them); equality only."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from cps_lirl.agents.base import ReplayBatch, ReplayBuffer, Transition
from cps_lirl.agents.ddpg import DDPGAgent, TD3Agent
from cps_lirl.experiments.run import RunConfig, train


def _fill(buffers: list[ReplayBuffer], n: int, obs_dim: int, act_dim: int, seed: int = 0) -> None:
    rng = np.random.default_rng(seed)
    for _ in range(n):
        t = Transition(rng.random(obs_dim, dtype=np.float32), rng.uniform(-1, 1, act_dim).astype(np.float32),
                       float(rng.normal()), rng.random(obs_dim, dtype=np.float32), bool(rng.random() < 0.1), False,
                       0.0, rng.uniform(-1, 1, act_dim).astype(np.float32))
        for b in buffers:
            b.add(t)


def _fieldwise(buf: ReplayBuffer, n: int, rng: np.random.Generator) -> ReplayBatch:
    """The minibatch gathered field by field from separate arrays (the buffer before it stored whole rows)."""
    idx = rng.integers(0, len(buf), size=n)
    f = lambda a: torch.as_tensor(np.ascontiguousarray(a)[idx])  # noqa: E731
    return ReplayBatch(f(buf.obs), f(buf.latent), f(buf.reward), f(buf.next_obs), f(buf.done), f(buf.executed), idx,
                       f(buf.ret), f(buf.has_ret))


def test_one_gather_sample_equals_the_fieldwise_gather_after_wraparound_and_returns():
    buf = ReplayBuffer(5, 3, 40)
    _fill([buf], 57, 5, 3)  # wraps: rows 0..16 overwritten
    buf.set_returns([20, 21, 22], 0.9)
    a, b = buf.sample(64, np.random.default_rng(3), torch.device("cpu")), _fieldwise(buf, 64, np.random.default_rng(3))
    for k in ReplayBatch._fields:
        x, y = getattr(a, k), getattr(b, k)
        assert tuple(x.shape) == tuple(y.shape), k
        assert (np.array_equal(x, y) if k == "index" else torch.equal(x, y)), k
    assert a.has_return.sum() > 0 or not np.isin(a.index, [20, 21, 22]).any()


def test_functional_forward_equals_the_modules_forward():
    ag = TD3Agent(7, 4, seed=1)
    obs, z = torch.rand(33, 7), torch.rand(33, 4) * 2 - 1
    assert torch.equal(ag.actor(obs), ag.actor.net(obs))
    pre = ag.actor.net[:-1](obs)
    assert torch.equal(ag.actor.forward_pre(obs)[1], pre)
    for cr in (ag.critic, ag.critic2_t):
        ref = cr.q(torch.cat([cr.s(obs), cr.a(z)], dim=-1)).squeeze(-1)
        assert torch.equal(cr(obs, z), ref)
    assert set(ag.actor.state_dict()) == {"net.0.weight", "net.0.bias", "net.2.weight", "net.2.bias", "net.4.weight",
                                          "net.4.bias"}  # checkpoints keep their keys


def _plain(ag: DDPGAgent) -> DDPGAgent:
    """``ag`` with the plain paths: the modules' own forward passes and the fieldwise minibatch."""
    for net in (ag.actor, ag.actor_t):
        net.forward = net.net.__call__
        net.forward_pre = lambda o, n=net: (lambda pre: (torch.tanh(pre), pre))(n.net[:-1](o))
    for cr in (ag.critic, ag.critic_t, ag.critic2, ag.critic2_t):
        if cr is not None:
            cr.forward = lambda o, a, c=cr: c.q(torch.cat([c.s(o), c.a(a)], dim=-1)).squeeze(-1)
    ag.buffer.sample = lambda n, rng, device: _fieldwise(ag.buffer, n, rng)
    return ag


def test_update_equals_the_plain_update_bit_for_bit():
    for cls, opts in ((DDPGAgent, {"anchor_penalty": 1.0, "preact_penalty": 0.01, "mc_mix": 0.5}), (TD3Agent, {})):
        fast, plain = cls(11, 3, seed=4, batch_size=32, **opts), _plain(cls(11, 3, seed=4, batch_size=32, **opts))
        _fill([fast.buffer, plain.buffer], 300, 11, 3, seed=5)
        for _ in range(60):
            np.testing.assert_equal(fast.update(), plain.update())  # (NaN: no actor loss yet under policy_delay)
        for k, v in fast.state_dict().items():
            if k.startswith(("actor", "critic")):
                for name, p in v.items():
                    assert torch.equal(p, plain.state_dict()[k][name]), (cls.name, k, name)


def _params(run_dir: Path) -> dict[str, torch.Tensor]:
    st = torch.load(run_dir / "final.pt", weights_only=True)["state"]
    return {f"{k}.{n}": p for k in ("actor", "actor_t", "critic", "critic_t") for n, p in st[k].items()}


def test_two_seeded_trainings_give_identical_parameters(tmp_path):
    cfg = lambda: RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=1, seed=7,  # noqa: E731
                            agent_options={"learning_starts": 16, "batch_size": 16}, checkpoint_every=1)
    a, b = _params(train(cfg(), out=tmp_path / "a", progress=False)), _params(train(cfg(), out=tmp_path / "b",
                                                                                      progress=False))
    assert a.keys() == b.keys()
    for k in a:
        assert torch.equal(a[k], b[k]), k
    # and the runs updated (the equality is not of two untrained networks)
    assert torch.load(tmp_path.glob("a/*/final.pt").__next__(), weights_only=True)["state"]["n_updates"] > 0


def test_training_benchmark_clocks_every_step_and_update():
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
    from bench_training import bench  # lazy: a script, importable once scripts/ is on the path

    out = bench("lirl-ddpg", "assembly/J10R3", episodes=2, seed=0, threads=1, env_options={},
                agent_options={"learning_starts": 16})
    assert out["env_steps"] == out["transitions"] > 16  # one agent: a transition per step
    assert out["updates"] == out["transitions"] - 16 + 1  # one update per transition from the 16th on
    assert min(out["split_cpu_s"][k] for k in ("env", "act", "update", "setup")) > 0
