"""lirl-ddpg: DDPG on the latent action, the projection inside the environment loop.

The actor proposes ``z = tanh(mu(s))`` in the latent box; Gaussian exploration noise (``noise_std``
in latent units, decayed linearly to ``noise_final`` over ``noise_decay_steps``) is added and the
result clipped to the box before the env projects it. The critic learns ``Q(s, z)`` on the latent
(``critic_input="latent"``, the paper's setting) or ``Q(s, a)`` on the executed action written in
latent coordinates (``critic_input="projected"``); in the second case the actor's gradient passes
through the differentiable projection of the continuous part
(:func:`cps_lirl.projection.torch_layer.project_torch`) when the env reports the blocks, and
straight through for the discrete weights.

Defaults from the LIRL paper: actor 128-64, critic 64 (state) + 64 (action) -> 32, learning rates
5e-4 / 1e-3, gamma 0.98, batch 128, tau 0.005, updates start after 500 transitions.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from torch import nn

from cps_lirl.agents.base import Agent, ReplayBuffer, Transition, config_from_options, init_output_layer, mlp


@dataclass
class DDPGConfig:
    actor_hidden: tuple[int, ...] = (128, 64)
    """Actor hidden layer widths."""
    critic_state: int = 64
    """Width of the critic's state branch."""
    critic_action: int = 64
    """Width of the critic's action branch."""
    critic_merge: int = 32
    """Width of the critic's merged layer."""
    actor_lr: float = 5e-4
    """Actor learning rate."""
    critic_lr: float = 1e-3
    """Critic learning rate."""
    gamma: float = 0.98
    """Discount factor."""
    tau: float = 0.005
    """Polyak factor of the target networks."""
    batch_size: int = 128
    """Minibatch size."""
    buffer_size: int = 100_000
    """Replay buffer capacity (transitions)."""
    learning_starts: int = 500
    """Transitions collected before the first update."""
    updates_per_step: int = 1
    """Gradient steps (actor and critic) per environment step once learning has started."""
    noise_std: float = 0.3
    """Initial std of the Gaussian exploration noise on the latent."""
    noise_final: float = 0.05
    """Final noise std."""
    noise_decay_steps: int = 5000
    """Steps over which the noise decays linearly."""
    critic_input: str = "latent"
    """``latent`` (Q(s, z)) or ``projected`` (Q(s, executed action in latent coordinates))."""
    reward_scale: float = 1.0
    """Rewards are multiplied by this before learning."""
    actor_out_init: float = 0.0
    """If > 0, the actor's final layer starts in ``U(-actor_out_init, actor_out_init)`` (the DDPG paper: 3e-3),
    so the first policy proposes latents near 0 (the domain's default); 0 keeps PyTorch's default."""


class Actor(nn.Module):
    def __init__(self, obs_dim: int, act_dim: int, hidden: tuple[int, ...]) -> None:
        super().__init__()
        self.net = mlp([obs_dim, *hidden, act_dim], out_act=nn.Tanh)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(obs)


class Critic(nn.Module):
    def __init__(self, obs_dim: int, act_dim: int, cfg: DDPGConfig) -> None:
        super().__init__()
        self.s = nn.Sequential(nn.Linear(obs_dim, cfg.critic_state), nn.ReLU())
        self.a = nn.Sequential(nn.Linear(act_dim, cfg.critic_action), nn.ReLU())
        self.q = nn.Sequential(nn.Linear(cfg.critic_state + cfg.critic_action, cfg.critic_merge), nn.ReLU(),
                               nn.Linear(cfg.critic_merge, 1))

    def forward(self, obs: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
        return self.q(torch.cat([self.s(obs), self.a(act)], dim=-1)).squeeze(-1)


class DDPGAgent(Agent):
    name = "lirl-ddpg"

    def __init__(self, obs_dim: int, act_dim: int, seed: int = 0, device: str = "auto", **options: Any) -> None:
        super().__init__(obs_dim, act_dim, seed, device)
        self.cfg = config_from_options(DDPGConfig, options, "agent lirl-ddpg")
        if self.cfg.critic_input not in ("latent", "projected"):
            from cps_lirl.errors import ConfigError

            raise ConfigError("agent lirl-ddpg", "critic_input", f"is {self.cfg.critic_input!r}", ("latent", "projected"))
        torch.manual_seed(seed)
        c = self.cfg
        self.actor = Actor(obs_dim, act_dim, c.actor_hidden).to(self.device)
        init_output_layer(self.actor.net, c.actor_out_init)
        self.actor_t = Actor(obs_dim, act_dim, c.actor_hidden).to(self.device)
        self.critic = Critic(obs_dim, act_dim, c).to(self.device)
        self.critic_t = Critic(obs_dim, act_dim, c).to(self.device)
        self.actor_t.load_state_dict(self.actor.state_dict())
        self.critic_t.load_state_dict(self.critic.state_dict())
        self.opt_a = torch.optim.Adam(self.actor.parameters(), lr=c.actor_lr)
        self.opt_c = torch.optim.Adam(self.critic.parameters(), lr=c.critic_lr)
        self.buffer = ReplayBuffer(obs_dim, act_dim, c.buffer_size)
        self.projection_hook = None  # set by the trainer for critic_input="projected" (see module doc)

    def noise_std(self) -> float:
        c = self.cfg
        frac = min(self.steps / max(c.noise_decay_steps, 1), 1.0)
        return c.noise_std + frac * (c.noise_final - c.noise_std)

    @torch.no_grad()
    def act(self, obs: np.ndarray, explore: bool = True) -> np.ndarray:
        o = torch.as_tensor(np.asarray(obs, np.float32), device=self.device).unsqueeze(0)
        z = self.actor(o)[0].cpu().numpy()
        if explore:
            if self.steps < self.cfg.learning_starts:
                return self.rng.uniform(-1.0, 1.0, self.act_dim).astype(np.float32)
            z = z + self.rng.normal(0.0, self.noise_std(), self.act_dim)
        return np.clip(z, -1.0, 1.0).astype(np.float32)

    def observe(self, t: Transition, stream: Any = 0) -> None:
        self.buffer.add(t._replace(reward=t.reward * self.cfg.reward_scale))
        self.steps += 1
        if len(self.buffer) >= self.cfg.learning_starts:
            for _ in range(self.cfg.updates_per_step):
                self.update()

    def update(self) -> dict[str, float]:
        c = self.cfg
        b = self.buffer.sample(c.batch_size, self.rng, self.device)
        act_in = b.executed if c.critic_input == "projected" else b.latent
        with torch.no_grad():
            z_next = self.actor_t(b.next_obs)
            target = b.reward + c.gamma * (1.0 - b.done) * self.critic_t(b.next_obs, z_next)
        q = self.critic(b.obs, act_in)
        loss_c = nn.functional.mse_loss(q, target)
        self.opt_c.zero_grad()
        loss_c.backward()
        self.opt_c.step()
        z = self.actor(b.obs)
        if c.critic_input == "projected" and self.projection_hook is not None:
            z = self.projection_hook(z, b.index)
        loss_a = -self.critic(b.obs, z).mean()
        self.opt_a.zero_grad()
        loss_a.backward()
        self.opt_a.step()
        with torch.no_grad():
            for net, tgt in ((self.actor, self.actor_t), (self.critic, self.critic_t)):
                for p, pt in zip(net.parameters(), tgt.parameters()):
                    pt.mul_(1 - c.tau).add_(c.tau * p)
        self.last_losses = {"losses/critic": loss_c.item(), "losses/actor": loss_a.item(),
                            "losses/q": q.mean().item()}
        return self.last_losses

    def state_dict(self) -> dict[str, Any]:
        return {"actor": self.actor.state_dict(), "actor_t": self.actor_t.state_dict(),
                "critic": self.critic.state_dict(), "critic_t": self.critic_t.state_dict(),
                "opt_a": self.opt_a.state_dict(), "opt_c": self.opt_c.state_dict(), "buffer": self.buffer.state()}

    def load_state_dict(self, st: dict[str, Any]) -> None:
        for k in ("actor", "actor_t", "critic", "critic_t", "opt_a", "opt_c"):
            getattr(self, k).load_state_dict(st[k])
        self.buffer.load(st["buffer"])
