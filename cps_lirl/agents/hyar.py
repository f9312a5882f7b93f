"""hyar: TD3 in a learned latent action space (Li et al. 2022, "HyAR: Addressing Discrete-Continuous Action
Reinforcement Learning via Hybrid Action Representation"), on the parameterised view.

The hybrid action (slot ``k`` of ``K``, the slot's parameters ``x_k`` in ``[-1, 1]^P``) is represented by

* an embedding table ``E`` (``K x discrete_emb_dim``, read through ``tanh``): slot ``k`` is ``e_k = tanh(E_k)``;
* a conditional VAE (:class:`ConditionalVAE`) that encodes ``x_k`` given the state ``s`` and ``e_k`` into a latent
  ``z`` (``parameter_emb_dim``), ``q(z | s, e_k, x_k) = N(mu, sigma^2)``, and decodes ``(s, e_k, z)`` into
  ``x_k_hat = tanh(.)`` and the state residual ``ds_hat = tanh(.)``, a prediction of ``s' - s`` (the dynamics
  head). Its loss, on a minibatch of ``(s, k, x_k, s' - s)``::

      L = recon_weight * |x_k_hat - x_k|^2 + kl_weight * KL(N(mu, sigma^2) || N(0, I))
          + dynamics_weight * |ds_hat - (s' - s)|^2          (means over the batch and the dimensions)

TD3 (Fujimoto et al. 2018) learns in the latent space ``(e, z)``: the actor ``pi(s) in [-1, 1]^(De + Dz)`` (tanh),
twin critics ``Q_i(s, e, z)``, target policy smoothing (clipped Gaussian noise on the target actor's output),
the actor and targets updated every ``policy_freq`` critic steps, the actor along the critic's gradient
*inverted* at the bounds (:func:`~cps_lirl.agents.pdqn.invert_gradients`, as the authors do). Exploration: Gaussian
noise in the latent, its std annealed linearly from ``expl_noise_start`` to ``expl_noise_final`` over
``expl_noise_episodes`` episodes.

Acting decodes the latent: ``k = argmin_j |e - e_j|`` (nearest neighbour in the table, among the slots the mask
allows with ``mask=True``), the actor's ``z`` part mapped affinely from ``[-1, 1]`` onto the *latent space
constraint* ``[lo, hi]`` (per dimension the 2nd and 98th percentiles, by order statistic as the authors' ``z_range``,
of ``z ~ q(z | s, e_k, x_k)`` over ``latent_range_samples`` replayed transitions, recomputed whenever the VAE is
trained), and ``x_k = decode(s, e_k, z)``; the other slots' rows are 0 (the view ignores them).

Training runs in three phases: ``random_steps`` env steps of a uniformly random policy (a uniform allowed slot,
uniform parameters) fill the representation buffer; the VAE is then pre-trained for ``vae_pretrain_steps``
minibatches; then TD3 runs, one update per env step once ``learning_starts`` latent transitions are stored, and the
VAE is trained again for ``vae_steps`` minibatches every ``vae_every`` episodes from episode ``vae_after`` of that
phase on (the representation buffer keeps every transition; the TD3 buffer those the actor chose).

Representation-shift relabelling (:meth:`HyARAgent.relabel`), before each critic update: a replayed ``e`` whose
nearest slot under the current table is no longer the executed slot is replaced by that slot's embedding plus
clipped Gaussian noise (std ``relabel_noise``); a replayed ``z`` whose decoded state residual misses the observed
one (mean squared error) by more than ``relabel_threshold`` times the VAE's last dynamics loss is replaced by
a fresh encoding of the executed parameters, mapped back into the actor's ``[-1, 1]``. With ``mask=True`` the nearest
neighbour is also searched among the allowed slots in the critic target: a target ``e'`` whose nearest slot is
masked at ``s'`` is replaced by the nearest allowed slot's embedding.

Defaults are the authors' (TJU-DRL-LAB/self-supervised-rl, ``HyAR/HyAR_RL/main_embedding_platform_td3.py``,
``agents/P_TD3_relable.py``, ``embedding/ActionRepresentation_vae.py``): VAE hidden 256, learning rate 1e-4,
batch 64, 5,000 pre-training updates, loss weights 2.0 (reconstruction) / 0.5 (KL) / 1.0 (dynamics), one VAE update
every 10 episodes from episode 1,000, the range from 5,000 samples at 2 %, relabelling threshold 5x, discrete
relabel noise 0.1; TD3 with hidden (256, 256), learning rates 3e-4, gamma 0.99, tau 0.005, policy noise 0.1
clipped at 0.5, policy delay 2, batch 128, replay 100,000, updates from 128 steps, exploration std 1.0 -> 0.1 over
1,000 episodes, actor gradient norm clip 10; embedding sizes ``2 K`` and ``2 K P`` (the authors' Platform sizes).

Where this differs from the authors' code, on purpose: the random phase is ``random_steps`` env steps *inside* the
run's budget (default 1,000; the authors collect 5,000 random episodes before training, about 11,000 Platform
steps); the embedding sizes are capped at 32 (``2 K P`` is 2,020 on evgrid); one Adam optimiser for the VAE (the
authors' ``train_step`` builds a new one every minibatch, which makes every step a sign-gradient step); the stored
``z`` is mapped onto the latent range before the relabelling check decodes it (the authors decode it unmapped);
every pre-training run is exactly ``vae_pretrain_steps`` updates (the authors stop early on a loss plateau).
"""

from __future__ import annotations

import copy
from collections import OrderedDict
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from cps_lirl.agents.base import adam, config_from_options, mlp, soft_update
from cps_lirl.agents.checkpoint import as_numpy
from cps_lirl.agents.param import ParamAgent, ParamReplayBuffer, ParamTransition, param_action
from cps_lirl.agents.pdqn import invert_gradients
from cps_lirl.errors import ConfigError
from cps_lirl.options import option

#: exploring actions whose latents are kept until their transition is observed (one per open stream suffices)
LATENTS_KEPT = 4096
#: largest size of an embedding chosen by the default rule (``2 K``, ``2 K P``)
EMB_CAP = 32


@dataclass
class HyARConfig:
    discrete_emb_dim: int = option(0, low=0)
    """Size of a slot's embedding; 0: ``2 K`` capped at 32 (the authors' ``discrete_action_dim * 2``)."""
    parameter_emb_dim: int = option(0, low=0)
    """Size of the latent ``z`` of the parameters; 0: ``2 K P`` capped at 32 (the authors' ``parameter_action_dim * 2``)."""
    vae_hidden: int = option(256, low=1)
    """Width of the VAE's hidden layers."""
    vae_lr: float = option(1e-4, low=0, low_open=True)
    """Learning rate of the VAE and the embedding table."""
    vae_batch_size: int = option(64, low=1)
    """Minibatch size of a VAE update."""
    recon_weight: float = option(2.0, low=0)
    """Weight of the parameters' reconstruction error in the VAE loss."""
    kl_weight: float = option(0.5, low=0)
    """Weight (beta) of the KL divergence to N(0, I) in the VAE loss."""
    dynamics_weight: float = option(1.0, low=0)
    """Weight of the state-residual prediction error (the dynamics head) in the VAE loss."""
    random_steps: int = option(1000, low=1)
    """Env steps of the uniformly random policy that fill the representation buffer before pre-training."""
    vae_pretrain_steps: int = option(5000, low=0)
    """VAE updates on the random policy's data before TD3 starts."""
    vae_every: int = option(10, low=1)
    """Episodes between VAE trainings during TD3."""
    vae_steps: int = option(1, low=0)
    """VAE updates per training during TD3 (0: the representation is fixed after pre-training)."""
    vae_after: int = option(1000, low=0)
    """TD3 episodes before the first VAE training during TD3."""
    embedding_buffer_size: int = option(1_000_000, low=1)
    """Capacity of the representation buffer (every transition: state, slot, its parameters, state residual)."""
    latent_range_samples: int = option(5000, low=1)
    """Replayed transitions whose encodings set the latent range."""
    latent_range_percentile: float = option(2.0, low=0, high=50, high_open=True)
    """The latent range per dimension: this percentile and 100 minus it of the encoded ``z``."""
    relabel: bool = option(True)
    """Relabel replayed latents with the current representation before each critic update."""
    relabel_threshold: float = option(5.0, low=0)
    """A replayed ``z`` is re-encoded when its state-residual error exceeds this times the VAE's dynamics loss."""
    relabel_noise: float = option(0.1, low=0)
    """Std of the noise on a relabelled slot embedding (clipped at ``noise_clip``)."""
    hidden: tuple[int, ...] = option((256, 256), low=1)
    """Hidden layer widths of the actor and each critic."""
    lr_actor: float = option(3e-4, low=0, low_open=True)
    """Learning rate of the actor."""
    lr_critic: float = option(3e-4, low=0, low_open=True)
    """Learning rate of the twin critics."""
    gamma: float = option(0.99, low=0, high=1)
    """Discount factor."""
    tau: float = option(0.005, low=0, high=1, low_open=True)
    """Polyak factor of the target actor and critics."""
    policy_noise: float = option(0.1, low=0)
    """Std of the target policy smoothing noise (latent units)."""
    noise_clip: float = option(0.5, low=0)
    """Clip of the target policy smoothing noise and of the relabelling noise."""
    policy_freq: int = option(2, low=1)
    """Critic updates per actor (and target) update."""
    batch_size: int = option(128, low=1)
    """Minibatch size of a TD3 update."""
    buffer_size: int = option(100_000, low=1)
    """Capacity of the TD3 replay buffer (transitions with the actor's latent)."""
    learning_starts: int = option(128, low=0)
    """TD3 transitions stored before the first TD3 update (and at least one batch)."""
    expl_noise_start: float = option(1.0, low=0)
    """Std of the Gaussian exploration noise on the latent when TD3 starts."""
    expl_noise_final: float = option(0.1, low=0)
    """Std of the exploration noise once annealed."""
    expl_noise_episodes: int = option(1000, low=0)
    """TD3 episodes over which the exploration std falls linearly to ``expl_noise_final``."""
    inverting_gradients: bool = option(True)
    """Invert the actor's gradient at the latent's bounds (the authors'); off: the plain TD3 actor loss."""
    clip_grad: float = option(10.0, low=0)
    """Gradient norm clip of the actor (0: none)."""
    mask: bool = option(False)
    """Use the slot mask: the nearest slot among the allowed ones in acting, in the critic target and in evaluation."""


# -- the representation ------------------------------------------------------------------------------------------
class ConditionalVAE(nn.Module):
    """The embedding table and the conditional VAE of HyAR (layers as the authors' ``VAE``).

    Encoder: ``h = relu(W [s, e]) * relu(W' x)``, two more ReLU layers, ``mu`` and ``log sigma`` (clamped to
    ``[-4, 15]``). Decoder: ``g = relu(V [s, e]) * relu(V' z)``, two ReLU layers, ``x_hat = tanh(.)``; one more ReLU
    layer, ``ds_hat = tanh(.)``.
    """

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, emb_dim: int, latent_dim: int, hidden: int) -> None:
        super().__init__()
        self.embeddings = nn.Parameter(torch.rand(n_slots, emb_dim) * 2 - 1)  # U(-1, 1), read through tanh
        self.enc_se, self.enc_x = nn.Linear(obs_dim + emb_dim, hidden), nn.Linear(n_params, hidden)
        self.enc = nn.Sequential(nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU())
        self.mean, self.log_std = nn.Linear(hidden, latent_dim), nn.Linear(hidden, latent_dim)
        self.dec_se, self.dec_z = nn.Linear(obs_dim + emb_dim, hidden), nn.Linear(latent_dim, hidden)
        self.dec = nn.Sequential(nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU())
        self.param_out = nn.Linear(hidden, n_params)
        self.dyn = nn.Sequential(nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, obs_dim))

    def table(self) -> torch.Tensor:
        """``(K, De)``: every slot's embedding."""
        return torch.tanh(self.embeddings)

    def encode(self, s: torch.Tensor, e: torch.Tensor, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        h = self.enc(F.relu(self.enc_se(torch.cat([s, e], 1))) * F.relu(self.enc_x(x)))
        return self.mean(h), self.log_std(h).clamp(-4, 15).exp()

    def decode(self, s: torch.Tensor, e: torch.Tensor, z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """``(x_hat, ds_hat)``: the slot's parameters and the predicted state residual ``s' - s``."""
        g = self.dec(F.relu(self.dec_se(torch.cat([s, e], 1))) * F.relu(self.dec_z(z)))
        return torch.tanh(self.param_out(g)), torch.tanh(self.dyn(g))


class VAELoss(NamedTuple):
    total: torch.Tensor
    recon: torch.Tensor  #: mean squared error of the parameters
    kl: torch.Tensor
    dynamics: torch.Tensor  #: mean squared error of the state residual


def vae_loss(vae: ConditionalVAE, s: torch.Tensor, slot: torch.Tensor, x: torch.Tensor, ds: torch.Tensor,
             eps: torch.Tensor, cfg: HyARConfig) -> VAELoss:
    """The loss of the module docstring on ``(s, k, x_k, s' - s)``; ``eps`` the reparameterisation noise."""
    e = vae.table()[slot]
    mu, std = vae.encode(s, e, x)
    x_hat, ds_hat = vae.decode(s, e, mu + std * eps)
    recon, dyn = F.mse_loss(x_hat, x), F.mse_loss(ds_hat, ds)
    kl = -0.5 * (1 + torch.log(std.pow(2)) - mu.pow(2) - std.pow(2)).mean()
    return VAELoss(cfg.recon_weight * recon + cfg.kl_weight * kl + cfg.dynamics_weight * dyn, recon, kl, dyn)


def nearest_slot(e: torch.Tensor, table: torch.Tensor, allowed: torch.Tensor | None = None) -> torch.Tensor:
    """``(B,)`` the slot whose embedding is nearest (Euclidean) each row of ``e`` ``(B, De)``; with ``allowed``
    ``(B, K)`` among the allowed slots only (a row that allows none: every slot)."""
    d = torch.cdist(e, table)
    if allowed is not None:
        allowed = allowed | ~allowed.any(dim=1, keepdim=True)
        d = d.masked_fill(~allowed, torch.inf)
    return d.argmin(dim=1)


def latent_range(z: np.ndarray, percentile: float) -> tuple[np.ndarray, np.ndarray]:
    """Per column of ``z`` ``(N, Dz)`` the ``percentile`` and ``100 - percentile`` order statistics, as the authors'
    ``z_range``: sorted, the entries ``b`` and ``N - 1 - b`` with ``b = floor(percentile N / 100)``."""
    z = np.sort(np.asarray(z, np.float64), axis=0)
    b = min(int(percentile * len(z) / 100), (len(z) - 1) // 2)
    return z[b].astype(np.float32), z[len(z) - 1 - b].astype(np.float32)


class LatentBatch(NamedTuple):
    obs: torch.Tensor
    slot: torch.Tensor  #: (B,) int64
    params: torch.Tensor  #: (B, K * P)
    reward: torch.Tensor
    next_obs: torch.Tensor
    done: torch.Tensor
    mask: torch.Tensor  #: (B, K) bool
    next_mask: torch.Tensor  #: (B, K) bool
    emb: torch.Tensor  #: (B, De) the actor's slot embedding as it explored
    latent: torch.Tensor  #: (B, Dz) the actor's parameter latent, in the actor's [-1, 1]


class LatentReplayBuffer(ParamReplayBuffer):
    """The TD3 replay: parameterised transitions plus the latent ``(e, z)`` the actor output for them."""

    FIELDS = ParamReplayBuffer.FIELDS + ("emb", "latent")

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, emb_dim: int, latent_dim: int, size: int) -> None:
        super().__init__(obs_dim, n_slots, n_params, size)
        self.emb = np.zeros((self.size, emb_dim), np.float32)
        self.latent = np.zeros((self.size, latent_dim), np.float32)

    def add_latent(self, t: ParamTransition, emb: np.ndarray, latent: np.ndarray) -> None:
        i = self.ptr
        self.emb[i], self.latent[i] = emb, latent
        self.add(t)

    def sample(self, n: int, rng: np.random.Generator, device: torch.device) -> LatentBatch:  # type: ignore[override]
        idx = rng.integers(0, len(self), size=n)
        return LatentBatch(*(torch.as_tensor(getattr(self, k)[idx], device=device) for k in LatentBatch._fields))


class EmbeddingBuffer:
    """The representation buffer: ``(s, k, x_k, s' - s)`` of every transition (FIFO, saved with checkpoints)."""

    FIELDS = ("obs", "slot", "x", "delta")

    def __init__(self, obs_dim: int, n_params: int, size: int) -> None:
        self.size = int(size)
        self.obs = np.zeros((self.size, obs_dim), np.float32)
        self.slot = np.zeros(self.size, np.int64)
        self.x = np.zeros((self.size, n_params), np.float32)
        self.delta = np.zeros((self.size, obs_dim), np.float32)
        self.ptr, self.full = 0, False

    def __len__(self) -> int:
        return self.size if self.full else self.ptr

    def add(self, obs: np.ndarray, slot: int, x: np.ndarray, delta: np.ndarray) -> None:
        i = self.ptr
        self.obs[i], self.slot[i], self.x[i], self.delta[i] = obs, slot, x, delta
        self.ptr = (i + 1) % self.size
        self.full = self.full or self.ptr == 0

    def sample(self, n: int, rng: np.random.Generator, device: torch.device) -> tuple[torch.Tensor, ...]:
        idx = rng.integers(0, len(self), size=n)
        return tuple(torch.as_tensor(getattr(self, k)[idx], device=device) for k in self.FIELDS)

    def state(self) -> dict[str, Any]:
        n = len(self)
        return {**{k: torch.from_numpy(getattr(self, k)[:n].copy()) for k in self.FIELDS}, "ptr": self.ptr,
                "full": self.full}

    def load(self, st: dict[str, Any]) -> None:
        n = len(st["slot"])
        ptr, full = int(st["ptr"]), bool(st["full"])
        if n > self.size or not 0 <= ptr < self.size or n != (self.size if full else ptr):
            raise ValueError(f"embedding buffer of {n} rows, ptr {ptr}, full {full} does not fit a buffer of {self.size}")
        for k in self.FIELDS:
            getattr(self, k)[:n] = as_numpy(st[k])
        self.ptr, self.full = ptr, full


class TwinCritic(nn.Module):
    """``(Q_1, Q_2)(s, a)`` for a latent action ``a = [e, z]``."""

    def __init__(self, obs_dim: int, act_dim: int, hidden: tuple[int, ...]) -> None:
        super().__init__()
        self.q1, self.q2 = mlp([obs_dim + act_dim, *hidden, 1]), mlp([obs_dim + act_dim, *hidden, 1])

    def forward(self, obs: torch.Tensor, act: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        sa = torch.cat([obs, act], dim=-1)
        return self.q1(sa).squeeze(-1), self.q2(sa).squeeze(-1)


# -- the agent ---------------------------------------------------------------------------------------------------
class HyARAgent(ParamAgent):
    name = "hyar"
    config_class: type = HyARConfig

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, seed: int = 0, device: str = "auto",
                 **options: Any) -> None:
        super().__init__(obs_dim, n_slots, n_params, seed, device)
        self.cfg = c = config_from_options(self.config_class, options, f"agent {self.name}")
        if c.expl_noise_final > c.expl_noise_start:
            raise ConfigError(f"agent {self.name}", "expl_noise_final", f"is {c.expl_noise_final} > expl_noise_start "
                              f"{c.expl_noise_start}", "a number <= expl_noise_start")
        K, P = self.n_slots, self.n_params
        self.emb_dim = c.discrete_emb_dim or min(2 * K, EMB_CAP)
        self.latent_dim = c.parameter_emb_dim or min(2 * K * P, EMB_CAP)
        torch.manual_seed(seed)
        self.gen = torch.Generator().manual_seed(seed)  # the VAE's and TD3's noise (CPU, then moved)
        self.vae = ConditionalVAE(obs_dim, K, P, self.emb_dim, self.latent_dim, c.vae_hidden).to(self.device)
        act_dim = self.emb_dim + self.latent_dim
        self.actor = mlp([obs_dim, *c.hidden, act_dim], out_act=nn.Tanh).to(self.device)
        self.critic = TwinCritic(obs_dim, act_dim, c.hidden).to(self.device)
        self.actor_t, self.critic_t = copy.deepcopy(self.actor), copy.deepcopy(self.critic)
        self.opt_vae = adam(self.vae.parameters(), c.vae_lr)
        self.opt_actor = adam(self.actor.parameters(), c.lr_actor)
        self.opt_critic = adam(self.critic.parameters(), c.lr_critic)
        self.buffer = LatentReplayBuffer(obs_dim, K, P, self.emb_dim, self.latent_dim, c.buffer_size)
        self.embed_buffer = EmbeddingBuffer(obs_dim, P, c.embedding_buffer_size)
        self.z_lo = -np.ones(self.latent_dim, np.float32)  # the latent range (set by the first VAE training)
        self.z_hi = np.ones(self.latent_dim, np.float32)
        self.dyn_loss = float("inf")  # the VAE's dynamics loss on the range's sample (relabelling threshold)
        self.pretrained = False
        self.episodes = self.rl_episodes = self.n_updates = self.n_vae_updates = 0
        self._latents: OrderedDict[bytes, np.ndarray] = OrderedDict()  # (obs, params) of an exploring act -> latent

    # -- helpers ---------------------------------------------------------------------------------------------
    def _randn(self, *shape: int) -> torch.Tensor:
        return torch.randn(shape, generator=self.gen).to(self.device)

    def _tensor(self, a: Any) -> torch.Tensor:
        return torch.as_tensor(np.asarray(a, np.float32), device=self.device)

    def _allowed(self, mask: np.ndarray | None) -> np.ndarray | None:
        """The mask acting uses (None with ``mask=False``, without one, or when it allows no slot)."""
        if not self.cfg.mask or mask is None:
            return None
        m = np.asarray(mask, bool).reshape(self.n_slots)
        return m if m.any() else None

    def to_latent_range(self, p: torch.Tensor) -> torch.Tensor:
        """The actor's ``z`` in ``[-1, 1]`` mapped affinely onto ``[lo, hi]``."""
        lo, hi = self._tensor(self.z_lo), self._tensor(self.z_hi)
        return (p + 1.0) * 0.5 * (hi - lo) + lo

    def from_latent_range(self, z: torch.Tensor) -> torch.Tensor:
        """The inverse of :meth:`to_latent_range`, clipped to ``[-1, 1]``."""
        lo, hi = self._tensor(self.z_lo), self._tensor(self.z_hi)
        return (2.0 * (z - lo) / (hi - lo).clamp_min(1e-6) - 1.0).clamp(-1.0, 1.0)

    @property
    def expl_noise(self) -> float:
        c = self.cfg
        frac = min(self.rl_episodes / c.expl_noise_episodes, 1.0) if c.expl_noise_episodes > 0 else 1.0
        return c.expl_noise_start + frac * (c.expl_noise_final - c.expl_noise_start)

    @staticmethod
    def _key(obs: np.ndarray, params: np.ndarray) -> bytes:
        return np.asarray(obs, np.float32).tobytes() + np.asarray(params, np.float32).tobytes()

    # -- acting ----------------------------------------------------------------------------------------------
    @torch.no_grad()
    def decode(self, obs: np.ndarray, latent: np.ndarray, mask: np.ndarray | None) -> tuple[int, np.ndarray]:
        """The slot and the ``(K, P)`` parameters of a latent ``[e, z]`` (actor scale) at one observation."""
        o, lat = self._tensor(obs).unsqueeze(0), self._tensor(latent).unsqueeze(0)
        table = self.vae.table()
        m = self._allowed(mask)
        allowed = None if m is None else torch.as_tensor(m, device=self.device).unsqueeze(0)
        k = int(nearest_slot(lat[:, :self.emb_dim], table, allowed)[0])
        x, _ = self.vae.decode(o, table[k:k + 1], self.to_latent_range(lat[:, self.emb_dim:]))
        params = np.zeros((self.n_slots, self.n_params), np.float32)
        params[k] = x[0].cpu().numpy()
        return k, params

    def act(self, obs: np.ndarray, explore: bool = True, mask: np.ndarray | None = None) -> dict[str, Any]:
        if explore and not self.pretrained:  # the random phase: a uniform (allowed) slot, uniform parameters
            m = self._allowed(mask)
            k = int(self.rng.choice(np.flatnonzero(m) if m is not None else np.arange(self.n_slots)))
            params = np.zeros((self.n_slots, self.n_params), np.float32)
            params[k] = self.rng.uniform(-1.0, 1.0, self.n_params)
            return param_action(k, params)
        with torch.no_grad():
            lat = self.actor(self._tensor(obs).unsqueeze(0))[0].cpu().numpy()
        if explore:
            lat = np.clip(lat + self.rng.normal(0.0, self.expl_noise, lat.shape), -1.0, 1.0).astype(np.float32)
        k, params = self.decode(obs, lat, mask)
        if explore:  # the latent, for observe(): a transition carries the slot and the parameters only
            self._latents[self._key(obs, params)] = lat
            while len(self._latents) > LATENTS_KEPT:
                self._latents.popitem(last=False)
        return param_action(k, params)

    # -- learning --------------------------------------------------------------------------------------------
    def observe(self, t: ParamTransition, stream: Any = 0) -> None:  # type: ignore[override]
        c = self.cfg
        self.steps += 1
        x = np.clip(np.asarray(t.params, np.float32).reshape(self.n_slots, self.n_params)[t.slot], -1.0, 1.0)
        self.embed_buffer.add(t.obs, t.slot, x, np.asarray(t.next_obs, np.float32) - np.asarray(t.obs, np.float32))
        lat = self._latents.pop(self._key(t.obs, t.params), None)
        if lat is not None:  # an action of the actor (not of the random phase)
            self.buffer.add_latent(t, lat[:self.emb_dim], lat[self.emb_dim:])
        done = t.terminated or t.truncated
        self.episodes += done
        if not self.pretrained:
            if self.steps >= c.random_steps:
                self.train_vae(c.vae_pretrain_steps)
                self.pretrained = True
            return
        self.rl_episodes += done
        if len(self.buffer) >= max(c.learning_starts, c.batch_size, 1):
            self.update()
        if done and c.vae_steps > 0 and self.rl_episodes >= c.vae_after and self.rl_episodes % c.vae_every == 0:
            self.train_vae(c.vae_steps)

    def train_vae(self, n: int) -> dict[str, float]:
        """``n`` VAE minibatches on the representation buffer, then the latent range and the dynamics loss anew."""
        c, out = self.cfg, {}
        for _ in range(n):
            s, k, x, ds = self.embed_buffer.sample(c.vae_batch_size, self.rng, self.device)
            loss = vae_loss(self.vae, s, k, x, ds, self._randn(len(s), self.latent_dim), c)
            self.opt_vae.zero_grad()
            loss.total.backward()
            self.opt_vae.step()
            self.n_vae_updates += 1
            out = {"losses/vae": loss.total.item(), "losses/vae_recon": loss.recon.item(),
                   "losses/vae_kl": loss.kl.item(), "losses/vae_dynamics": loss.dynamics.item()}
        self.refresh_range()
        self.last_losses = {**self.last_losses, **out}
        return out

    @torch.no_grad()
    def refresh_range(self) -> None:
        """The latent range and the dynamics loss from ``latent_range_samples`` replayed transitions."""
        s, k, x, ds = self.embed_buffer.sample(self.cfg.latent_range_samples, self.rng, self.device)
        e = self.vae.table()[k]
        mu, std = self.vae.encode(s, e, x)
        z = mu + std * self._randn(*mu.shape)
        _, ds_hat = self.vae.decode(s, e, z)
        self.z_lo, self.z_hi = latent_range(z.cpu().numpy(), self.cfg.latent_range_percentile)
        self.dyn_loss = F.mse_loss(ds_hat, ds).item()

    @torch.no_grad()
    def relabel(self, b: LatentBatch) -> tuple[torch.Tensor, torch.Tensor]:
        """The replayed ``(e, z)`` relabelled with the current representation (module docstring)."""
        c, table = self.cfg, self.vae.table()
        e_tab = table[b.slot]
        allowed = b.mask if c.mask else None
        keep_e = (nearest_slot(b.emb, table, allowed) == b.slot).unsqueeze(1)
        noise = (self._randn(*e_tab.shape) * c.relabel_noise).clamp(-c.noise_clip, c.noise_clip)
        emb = torch.where(keep_e, b.emb, (e_tab + noise).clamp(-1.0, 1.0))
        x = b.params.reshape(-1, self.n_slots, self.n_params)[torch.arange(len(b.slot)), b.slot].clamp(-1.0, 1.0)
        _, ds_hat = self.vae.decode(b.obs, e_tab, self.to_latent_range(b.latent))
        err = (ds_hat - (b.next_obs - b.obs)).pow(2).mean(dim=1)
        keep_z = (err < c.relabel_threshold * self.dyn_loss).unsqueeze(1)
        mu, std = self.vae.encode(b.obs, e_tab, x)
        fresh = self.from_latent_range(mu + std * self._randn(*mu.shape))
        return emb, torch.where(keep_z, b.latent, fresh)

    @torch.no_grad()
    def target_action(self, b: LatentBatch) -> torch.Tensor:
        """``pi'(s') + clipped noise`` in ``[-1, 1]``; with ``mask=True`` a target ``e'`` whose nearest slot is masked
        at ``s'`` is replaced by the nearest allowed slot's embedding."""
        c = self.cfg
        nxt = self.actor_t(b.next_obs)
        noise = (self._randn(*nxt.shape) * c.policy_noise).clamp(-c.noise_clip, c.noise_clip)
        nxt = (nxt + noise).clamp(-1.0, 1.0)
        if c.mask:
            table, e = self.vae.table(), nxt[:, :self.emb_dim]
            k = nearest_slot(e, table, b.next_mask)
            moved = (k != nearest_slot(e, table)).unsqueeze(1)
            nxt = torch.cat([torch.where(moved, table[k], e), nxt[:, self.emb_dim:]], dim=1)
        return nxt

    @torch.no_grad()
    def target(self, b: LatentBatch) -> torch.Tensor:
        """``r + gamma (1 - done) min_i Q_i'(s', a')``, ``a'`` the :meth:`target_action`."""
        q1, q2 = self.critic_t(b.next_obs, self.target_action(b))
        return b.reward + self.cfg.gamma * (1.0 - b.done) * torch.min(q1, q2)

    def update(self) -> dict[str, float]:
        """One TD3 step: relabel, the twin critics' TD step, every ``policy_freq`` steps the actor and the targets."""
        c = self.cfg
        b = self.buffer.sample(c.batch_size, self.rng, self.device)
        emb, lat = self.relabel(b) if c.relabel else (b.emb, b.latent)
        y = self.target(b)
        q1, q2 = self.critic(b.obs, torch.cat([emb, lat], dim=1))
        loss_q = F.mse_loss(q1, y) + F.mse_loss(q2, y)
        self.opt_critic.zero_grad()
        loss_q.backward()
        self.opt_critic.step()
        self.n_updates += 1
        out = {"losses/q": loss_q.item(), "losses/q_mean": q1.mean().item(),
               "charts/relabelled_e": (emb != b.emb).any(dim=1).float().mean().item(),
               "charts/relabelled_z": (lat != b.latent).any(dim=1).float().mean().item()}
        if self.n_updates % c.policy_freq == 0:
            out["losses/actor"] = self.update_actor(b.obs)
            soft_update([(self.critic, self.critic_t), (self.actor, self.actor_t)], c.tau)
        self.last_losses = out  # this step's losses (a VAE training in the same step adds its own)
        return out

    def update_actor(self, obs: torch.Tensor) -> float:
        """Ascend ``mean Q_1(s, pi(s))``, along the gradient inverted at the bounds ``[-1, 1]`` (the authors')."""
        a = self.actor(obs)
        if self.cfg.inverting_gradients:
            a_in = a.detach().requires_grad_(True)
            q = self.critic.q1(torch.cat([obs, a_in], dim=1)).mean()
            (dq,) = torch.autograd.grad(q, a_in)
            loss = -(invert_gradients(dq, a.detach()) * a).sum()
        else:
            q = self.critic.q1(torch.cat([obs, a], dim=1)).mean()
            loss = -q
        self.opt_actor.zero_grad()
        loss.backward()
        if self.cfg.clip_grad > 0:
            nn.utils.clip_grad_norm_(self.actor.parameters(), self.cfg.clip_grad)
        self.opt_actor.step()
        return -q.item()

    # -- checkpoints -----------------------------------------------------------------------------------------
    _NETS = ("vae", "actor", "actor_t", "critic", "critic_t", "opt_vae", "opt_actor", "opt_critic")

    def state_dict(self) -> dict[str, Any]:
        return {**{k: getattr(self, k).state_dict() for k in self._NETS}, "buffer": self.buffer.state(),
                "embed_buffer": self.embed_buffer.state(), "gen": self.gen.get_state(),
                "z_lo": torch.from_numpy(self.z_lo.copy()), "z_hi": torch.from_numpy(self.z_hi.copy()),
                "dyn_loss": torch.tensor(self.dyn_loss, dtype=torch.float64), "pretrained": self.pretrained,
                "episodes": self.episodes, "rl_episodes": self.rl_episodes, "n_updates": self.n_updates,
                "n_vae_updates": self.n_vae_updates}

    def load_state_dict(self, st: dict[str, Any]) -> None:
        for k in self._NETS:
            getattr(self, k).load_state_dict(st[k])
        self.buffer.load(st["buffer"])
        self.embed_buffer.load(st["embed_buffer"])
        self.gen.set_state(st["gen"])
        self.z_lo = as_numpy(st["z_lo"], np.float32).reshape(self.latent_dim)
        self.z_hi = as_numpy(st["z_hi"], np.float32).reshape(self.latent_dim)
        self.dyn_loss = float(st["dyn_loss"])
        self.pretrained = bool(st["pretrained"])
        self.episodes, self.rl_episodes = int(st["episodes"]), int(st["rl_episodes"])
        self.n_updates, self.n_vae_updates = int(st["n_updates"]), int(st["n_vae_updates"])
