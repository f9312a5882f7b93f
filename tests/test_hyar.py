"""hyar: the representation (VAE reconstruction, nearest-slot decoding, the latent range, relabelling), masks in
acting and in the critic target, same seed same numbers, checkpoints round-trip, and the train / evaluate path."""

from __future__ import annotations

import csv

import numpy as np
import pytest
import torch

from cps_lirl.agents.hyar import HyARAgent, LatentBatch, latent_range, nearest_slot, vae_loss
from cps_lirl.experiments.run import RunConfig, evaluate, train
from cps_lirl.registry import AGENTS
from tests.test_pdqn import _run  # Platform episodes of a parameterised agent

pytestmark = pytest.mark.usefixtures("one_thread")  # tiny networks: one torch thread (tests/conftest.py)

PLATFORM = dict(obs_dim=9, n_slots=3, n_params=1)
#: a small, quick HyAR: short random phase and pre-training, small networks and batches
QUICK = dict(random_steps=40, vae_pretrain_steps=30, learning_starts=16, batch_size=16, vae_batch_size=16,
             latent_range_samples=200, vae_hidden=32, hidden=(32, 32), vae_after=5, vae_every=5,
             expl_noise_episodes=20)


def _set_table(agent: HyARAgent, table: np.ndarray) -> None:
    """Make the agent's slot embeddings (``tanh`` of the raw table) equal ``table``."""
    with torch.no_grad():
        agent.vae.embeddings.copy_(torch.atanh(torch.as_tensor(table, dtype=torch.float32)))


def test_registered_with_the_authors_defaults() -> None:
    agent = AGENTS.build("hyar", **PLATFORM, seed=0, device="cpu")
    assert isinstance(agent, HyARAgent) and agent.action_kind == "parameterised"
    c = agent.cfg
    assert (c.vae_lr, c.vae_batch_size, c.vae_pretrain_steps, c.recon_weight, c.kl_weight, c.dynamics_weight,
            c.lr_actor, c.lr_critic, c.gamma, c.tau, c.policy_noise, c.noise_clip, c.policy_freq, c.batch_size,
            c.buffer_size, c.learning_starts, c.latent_range_percentile, c.relabel_threshold) == (
        1e-4, 64, 5000, 2.0, 0.5, 1.0, 3e-4, 3e-4, 0.99, 0.005, 0.1, 0.5, 2, 128, 100_000, 128, 2.0, 5.0)
    assert (agent.emb_dim, agent.latent_dim) == (6, 6)  # 2 K and 2 K P on Platform, as the authors'
    big = AGENTS.build("hyar", obs_dim=4, n_slots=101, n_params=10, seed=0, device="cpu", buffer_size=10,
                       embedding_buffer_size=10)
    assert (big.emb_dim, big.latent_dim) == (32, 32)  # capped


def test_vae_reconstruction_improves_on_a_fixed_dataset() -> None:
    """256 fixed rows where the parameters and the state residual are functions of (s, k, x): 300 VAE updates
    cut the reconstruction error of the parameters and of the residual (decoded from the mean) to under a half."""
    agent = HyARAgent(obs_dim=4, n_slots=3, n_params=2, seed=0, device="cpu", vae_hidden=64, vae_lr=1e-3,
                      vae_batch_size=64, latent_range_samples=256, random_steps=10**6)
    rng = np.random.default_rng(0)
    s = rng.uniform(-1, 1, (256, 4)).astype(np.float32)
    k = rng.integers(0, 3, 256)
    x = rng.uniform(-1, 1, (256, 2)).astype(np.float32)
    ds = (0.5 * np.tanh(x[:, :1] + s[:, :1]) * (k[:, None] - 1) + 0.1 * s).astype(np.float32)
    for row in zip(s, k, x, ds):
        agent.embed_buffer.add(*row)
    data = [torch.as_tensor(v) for v in (s, k, x, ds)]

    def errors() -> tuple[float, float]:
        with torch.no_grad():
            loss = vae_loss(agent.vae, *data, torch.zeros(256, agent.latent_dim), agent.cfg)
        return loss.recon.item(), loss.dynamics.item()

    recon0, dyn0 = errors()
    agent.train_vae(300)
    recon1, dyn1 = errors()
    assert recon1 < 0.5 * recon0 and dyn1 < 0.5 * dyn0, (recon0, recon1, dyn0, dyn1)
    assert agent.n_vae_updates == 300


def test_nearest_neighbour_decoding_on_a_hand_made_table() -> None:
    table = torch.tensor([[0.9, 0.0], [0.0, 0.9], [-0.9, -0.9], [0.5, 0.5]])
    e = torch.tensor([[1.0, 0.1], [0.1, 0.7], [-0.5, -0.6], [0.45, 0.55], [0.6, 0.4]])
    assert nearest_slot(e, table).tolist() == [0, 1, 2, 3, 3]
    allowed = torch.tensor([[False, True, True, True]] * 3 + [[True, True, False, False]] + [[False] * 4])
    # masked: the nearest allowed slot; a row that allows none falls back to every slot
    assert nearest_slot(e, table, allowed).tolist() == [3, 1, 2, 1, 3]


def test_acting_decodes_the_nearest_slot_and_never_a_masked_one() -> None:
    K = 5
    table = np.array([[0.8, 0, 0], [0, 0.8, 0], [0, 0, 0.8], [-0.8, 0, 0], [0, -0.8, -0.8]], np.float32)
    opts = dict(obs_dim=4, n_slots=K, n_params=2, seed=0, device="cpu", discrete_emb_dim=3, random_steps=1,
                hidden=(32, 32), vae_hidden=32, embedding_buffer_size=10)
    agent, blind = HyARAgent(**opts, mask=True), HyARAgent(**opts)
    for a in (agent, blind):
        _set_table(a, table)
        a.pretrained = True  # act with the actor, not the random phase
    rng = np.random.default_rng(1)
    blind_chose_masked = 0
    for _ in range(120):
        mask = rng.random(K) < 0.4
        mask[rng.integers(K)] = True
        obs = rng.normal(size=4).astype(np.float32)
        for explore in (True, False):
            a = agent.act(obs, explore=explore, mask=mask)
            assert mask[a["slot"]] and a["params"].shape == (K, 2) and np.abs(a["params"]).max() <= 1.0
            assert not np.any(np.delete(a["params"], a["slot"], axis=0))  # only the chosen slot's row is set
            blind_chose_masked += not mask[blind.act(obs, explore=explore, mask=mask)["slot"]]
        latent = np.zeros(agent.emb_dim + agent.latent_dim, np.float32)
        j = int(rng.integers(K))
        latent[:3] = table[j] + rng.uniform(-0.05, 0.05, 3)
        assert blind.decode(obs, latent, mask)[0] == j  # the nearest embedding's slot
        k = agent.decode(obs, latent, mask)[0]
        d = np.linalg.norm(table - latent[:3], axis=1)
        assert k == int(np.argmin(np.where(mask, d, np.inf)))  # the nearest *allowed* one
    assert blind_chose_masked > 25  # without mask=True the same draws do pick masked slots


def test_the_critic_target_decodes_to_allowed_slots_only() -> None:
    K, B = 3, 64
    agent = HyARAgent(obs_dim=4, n_slots=K, n_params=1, seed=0, device="cpu", mask=True, discrete_emb_dim=2,
                      buffer_size=10, embedding_buffer_size=10)
    table = np.array([[0.9, 0.0], [0.0, 0.9], [-0.9, -0.9]], np.float32)
    _set_table(agent, table)
    gen = torch.Generator().manual_seed(0)
    next_mask = torch.rand(B, K, generator=gen) < 0.5
    next_mask[:8] = False  # none allowed: every slot
    b = LatentBatch(obs=torch.rand(B, 4, generator=gen), slot=torch.zeros(B, dtype=torch.long),
                    params=torch.rand(B, K, generator=gen), reward=torch.ones(B), next_obs=torch.rand(B, 4, generator=gen),
                    done=torch.zeros(B), mask=torch.ones(B, K, dtype=torch.bool), next_mask=next_mask,
                    emb=torch.zeros(B, 2), latent=torch.zeros(B, agent.latent_dim))
    with torch.no_grad():
        agent.actor_t[-2].bias.copy_(torch.cat([torch.tensor([5.0, 0.0]), torch.zeros(agent.latent_dim)]))
    a = agent.target_action(b)  # the target actor points at slot 0 everywhere
    k = nearest_slot(a[:, :2], torch.as_tensor(table))
    ok = next_mask | ~next_mask.any(dim=1, keepdim=True)
    assert bool(ok[torch.arange(B), k].all())
    assert (k != 0).sum() >= 20  # where slot 0 is masked the target moved to an allowed slot
    agent.cfg.mask = False
    assert (nearest_slot(agent.target_action(b)[:, :2], torch.as_tensor(table)) == 0).all()


def test_the_latent_range_is_the_2nd_and_98th_percentile() -> None:
    rng = np.random.default_rng(0)
    base = np.arange(101, dtype=np.float64)
    z = np.stack([rng.permutation(base), 10 * rng.permutation(base) - 500, -rng.permutation(base)], axis=1)
    lo, hi = latent_range(z, 2.0)
    np.testing.assert_allclose(lo, [2, -480, -98])
    np.testing.assert_allclose(hi, [98, 480, -2])
    lo5, hi5 = latent_range(z, 5.0)
    np.testing.assert_allclose(lo5, [5, -450, -95])
    np.testing.assert_allclose(hi5, [95, 450, -5])
    # the actor's [-1, 1] maps onto that range and back
    agent = HyARAgent(obs_dim=4, n_slots=3, n_params=1, seed=0, device="cpu", parameter_emb_dim=3, buffer_size=10,
                      embedding_buffer_size=10)
    agent.z_lo, agent.z_hi = lo, hi
    ends = agent.to_latent_range(torch.tensor([[-1.0] * 3, [1.0] * 3, [0.0] * 3]))
    np.testing.assert_allclose(ends.numpy(), [lo, hi, (lo + hi) / 2], rtol=1e-6)
    p = torch.rand(20, 3) * 2 - 1
    torch.testing.assert_close(agent.from_latent_range(agent.to_latent_range(p)), p, atol=1e-5, rtol=0)


def test_relabelling_rewrites_the_latents_after_the_vae_moves() -> None:
    agent = AGENTS.build("hyar", **PLATFORM, seed=0, device="cpu", **{**QUICK, "learning_starts": 10**6,
                                                                       "vae_lr": 1e-3})
    _run(agent, 60, seed=0)  # random phase, pre-training, then actor transitions (no TD3 update)
    assert agent.pretrained and len(agent.buffer) >= 64
    b = agent.buffer.sample(64, agent.rng, agent.device)
    emb, lat = agent.relabel(b)
    torch.testing.assert_close(emb, b.emb, rtol=0, atol=0)  # the table has not moved: every e still decodes right
    assert (lat == b.latent).all(dim=1).float().mean().item() > 0.8  # most residuals within 5x the dynamics loss
    # the representation moves: slots 0 and 1 swap embeddings, then 150 more VAE updates (range and loss anew)
    with torch.no_grad():
        agent.vae.embeddings.copy_(agent.vae.embeddings[[1, 0, 2]])
    agent.train_vae(150)
    # the threshold at 1x the dynamics loss (default 5x): the residual of a z is then missed often enough to see
    # both sides of the rule in one batch (at 5x this small VAE's head rarely misses by that much)
    agent.cfg.relabel_threshold = 1.0
    gen = agent.gen.get_state()
    emb2, lat2 = agent.relabel(b)
    table = agent.vae.table()
    moved_e = nearest_slot(b.emb, table) != b.slot
    assert moved_e.float().mean().item() > 0.2 and torch.equal(emb2[~moved_e], b.emb[~moved_e])
    assert (emb2[moved_e] - table[b.slot[moved_e]]).abs().max().item() <= 0.5 + 1e-6  # the slot's + clipped noise
    assert (nearest_slot(emb2, table) == b.slot).float().mean().item() > 0.9
    # a z is re-encoded exactly where its decoded residual misses by more than 5x the dynamics loss
    with torch.no_grad():
        e_tab = table[b.slot]
        _, ds_hat = agent.vae.decode(b.obs, e_tab, agent.to_latent_range(b.latent))
        moved_z = (ds_hat - (b.next_obs - b.obs)).pow(2).mean(dim=1) >= agent.dyn_loss
        agent.gen.set_state(gen)
        agent._randn(*e_tab.shape)  # the relabelled embeddings' noise comes first
        mu, std = agent.vae.encode(b.obs, e_tab, b.params.clamp(-1, 1)[torch.arange(64), b.slot].unsqueeze(1))
        fresh = agent.from_latent_range(mu + std * agent._randn(*mu.shape))
    assert 0.1 < moved_z.float().mean().item() < 0.9, moved_z.float().mean().item()
    torch.testing.assert_close(lat2[moved_z], fresh[moved_z])
    torch.testing.assert_close(lat2[~moved_z], b.latent[~moved_z], rtol=0, atol=0)
    assert (lat2[moved_z] != b.latent[moved_z]).any(dim=1).all() and lat2.abs().max().item() <= 1.0


def test_same_seed_same_actions_and_losses() -> None:
    runs = [_run(AGENTS.build("hyar", **PLATFORM, seed=5, device="cpu", **QUICK), 40, seed=2) for _ in range(2)]
    assert sum(1 for loss in runs[0][1] if "losses/q" in loss) > 10  # TD3 updates ran along the way
    assert any("losses/vae" in loss for loss in runs[0][1])
    assert runs[0][0] == runs[1][0] and runs[0][1] == runs[1][1]
    other = _run(AGENTS.build("hyar", **PLATFORM, seed=6, device="cpu", **QUICK), 40, seed=2)
    assert other[0] != runs[0][0]


def test_checkpoint_round_trip(tmp_path) -> None:
    agent = AGENTS.build("hyar", **PLATFORM, seed=1, device="cpu", **QUICK)
    _run(agent, 40, seed=0)
    assert agent.pretrained and agent.n_updates > 0
    agent.save(tmp_path / "a.pt")
    fresh = AGENTS.build("hyar", **PLATFORM, seed=99, device="cpu", **QUICK)
    fresh.load(tmp_path / "a.pt")
    assert (fresh.steps, fresh.episodes, fresh.rl_episodes, fresh.n_updates, fresh.n_vae_updates, len(fresh.buffer),
            len(fresh.embed_buffer)) == (agent.steps, agent.episodes, agent.rl_episodes, agent.n_updates,
                                         agent.n_vae_updates, len(agent.buffer), len(agent.embed_buffer))
    assert np.array_equal(fresh.z_lo, agent.z_lo) and np.array_equal(fresh.z_hi, agent.z_hi)
    obs = np.random.default_rng(0).uniform(0, 1, (50, 9)).astype(np.float32)
    for o in obs:
        a, b = agent.act(o, explore=False), fresh.act(o, explore=False)
        assert a["slot"] == b["slot"] and np.array_equal(a["params"], b["params"])
    # and they go on identically (replays, optimisers, the VAE's and TD3's noise, the generator restored)
    assert _run(agent, 8, seed=4)[:2] == _run(fresh, 8, seed=4)[:2]


def _rows(run) -> list[dict[str, str]]:
    with open(run / "episodes.csv", newline="") as f:
        return list(csv.DictReader(f))


def _learning(rows: list[dict[str, str]]) -> list[tuple]:
    return [tuple(v for k, v in r.items() if "time" not in k and "second" not in k) for r in rows]


def test_trains_evaluates_exports_and_resumes_on_assembly(tmp_path) -> None:
    opts = {"mask": True, "random_steps": 30, "vae_pretrain_steps": 20, "learning_starts": 10, "batch_size": 16,
            "vae_batch_size": 16, "latent_range_samples": 100, "vae_hidden": 32, "hidden": [32, 32]}
    cfg = lambda n: RunConfig(scenario="assembly/J10R3", agent="hyar", episodes=n, seed=0,  # noqa: E731
                              checkpoint_every=1, agent_options=opts)
    run = train(cfg(2), tmp_path / "a", progress=False)
    rows = _rows(run)
    assert len(rows) == 2
    res = evaluate(str(run), episodes=1, export=tmp_path / "export")
    assert res.episodes[0]["rejected"] == 0  # masked: never an infeasible slot
    assert (tmp_path / "export" / "schedule.json").is_file()
    first = train(cfg(1), tmp_path / "b", progress=False)
    resumed = train(cfg(2), tmp_path / "b", resume=True, progress=False)
    assert resumed == first and _learning(_rows(resumed)) == _learning(rows)
