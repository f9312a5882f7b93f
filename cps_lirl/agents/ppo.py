"""lirl-ppo: score-function policy gradient on the latent (the LIRL paper's Theorem 1 setting).

A Gaussian policy ``pi_theta(z | s)`` over the latent; the environment projects the (clipped)
sample, so the projection appears only in the return, never inside the score term:
``grad J = E[sum_t grad log pi(z_t | s_t) A_t]``. Advantages by GAE(lambda) with a learned value
baseline, the PPO clipped surrogate for stable steps (``clip=0`` gives the plain score-function
estimator). Transitions are grouped by ``stream`` so that agents sharing parameters (one per
traffic light, say) keep separate trajectories.

``anchor_penalty`` (as lirl-ddpg's) adds ``c_a E_s ||mu(s) - z_0||^2`` to the loss, ``z_0`` the start
(:meth:`PPOAgent.start_at`; the zero latent, the domain's default, without one): a trust region around the start
that the mean leaves only where the advantages pull it consistently. Without it, a rollout whose advantages carry
no signal still moves the mean by about the learning rate per Adam step (Adam's step does not shrink with the
gradient's signal-to-noise ratio), and at a large exploration std the mean also moves towards the noisy policy's
own optimum; on evgrid/default that movement took the greedy policy 37 / day below its start, and
``anchor_penalty=1`` keeps it there (docs/evgrid.md, "Why the learners do not beat the default latent").
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from torch import nn

from cps_lirl.agents.base import (Agent, Transition, adam, config_from_options, gae, init_output_layer, mlp,
                                  start_output_layer)
from cps_lirl.agents.checkpoint import decode_pending, encode_pending
from cps_lirl.options import option


@dataclass
class PPOConfig:
    hidden: tuple[int, ...] = option((128, 64), low=1)
    """Hidden widths of the policy and value networks."""
    lr: float = option(3e-4, low=0, low_open=True)
    """Adam learning rate (policy and value)."""
    gamma: float = option(0.98, low=0, high=1)
    """Discount factor."""
    gae_lambda: float = option(0.95, low=0, high=1)
    """GAE lambda."""
    rollout_steps: int = option(512, low=1)
    """Transitions (over all streams) per policy update."""
    epochs: int = option(10, low=1)
    """Optimisation epochs per rollout."""
    minibatch_size: int = option(128, low=1)
    """Minibatch size."""
    clip: float = option(0.2, low=0)
    """PPO clip range (0: plain score-function gradient, one step per rollout)."""
    ent_coef: float = option(0.0, low=0)
    """Entropy bonus."""
    vf_coef: float = option(0.5, low=0)
    """Value loss weight."""
    init_log_std: float = option(-0.5, low=-20, high=2)
    """Initial log standard deviation of the latent policy."""
    max_grad_norm: float = option(0.5, low=0, low_open=True)
    """Gradient clipping."""
    reward_scale: float = option(1.0, low=0, low_open=True)
    """Rewards are multiplied by this before learning."""
    mean_out_init: float = option(0.0, low=0)
    """If > 0, the mean network's final layer starts in ``U(-mean_out_init, mean_out_init)`` (a near-zero
    initial mean latent, the domain's default); 0 keeps PyTorch's default."""
    anchor_penalty: float = option(0.0, low=0)
    """Weight of the mean squared distance of the policy's mean latent from its start (``start_at``; the zero
    latent without one) in the loss: a trust region that keeps the policy near its start unless the advantages
    outweigh the penalty (0: off)."""


class PPOAgent(Agent):
    name = "lirl-ppo"

    def __init__(self, obs_dim: int, act_dim: int, seed: int = 0, device: str = "auto", **options: Any) -> None:
        super().__init__(obs_dim, act_dim, seed, device)
        self.cfg = c = config_from_options(PPOConfig, options, "agent lirl-ppo")
        torch.manual_seed(seed)
        self.mu = mlp([obs_dim, *c.hidden, act_dim], act=nn.Tanh).to(self.device)
        init_output_layer(self.mu, c.mean_out_init)
        self.log_std = nn.Parameter(torch.full((act_dim,), c.init_log_std, device=self.device))
        self.v = mlp([obs_dim, *c.hidden, 1], act=nn.Tanh).to(self.device)
        self.opt = adam([*self.mu.parameters(), self.log_std, *self.v.parameters()], c.lr)
        self.gen = torch.Generator(device="cpu").manual_seed(seed)
        # the start (anchor_penalty): the zero latent until start_at sets one, which checkpoints then carry
        self._anchor = torch.zeros(act_dim, device=self.device)
        self._streams: dict[Any, list[Transition]] = defaultdict(list)
        self._ready: list[list[Transition]] = []
        self._n = 0

    def _dist(self, obs: torch.Tensor) -> torch.distributions.Normal:
        return torch.distributions.Normal(self.mu(obs), self.log_std.exp().expand(obs.shape[0], -1))

    @torch.no_grad()
    def act(self, obs: np.ndarray, explore: bool = True) -> np.ndarray:
        o = torch.as_tensor(np.asarray(obs, np.float32), device=self.device).unsqueeze(0)
        mean = self.mu(o)[0]
        if not explore:
            return np.clip(mean.cpu().numpy(), -1.0, 1.0).astype(np.float32)
        eps = torch.randn(self.act_dim, generator=self.gen).to(self.device)
        z = mean + self.log_std.exp() * eps
        # the unclipped sample is stored (its log-probability is the score term); the env clips
        return z.cpu().numpy().astype(np.float32)

    def observe(self, t: Transition, stream: Any = 0) -> None:
        self._streams[stream].append(t._replace(reward=t.reward * self.cfg.reward_scale))
        self._n += 1
        self.steps += 1
        if t.terminated or t.truncated:
            self._ready.append(self._streams.pop(stream))
        if self._n >= self.cfg.rollout_steps:
            # cut open trajectories: they bootstrap from the value of their last next_obs
            self._ready.extend(self._streams.values())
            self._streams = defaultdict(list)
            self.update()

    def _flatten(self) -> dict[str, torch.Tensor]:
        c = self.cfg
        obs, z, adv, ret = [], [], [], []
        for traj in self._ready:
            o = np.stack([t.obs for t in traj])
            o2 = np.stack([t.next_obs for t in traj])
            r = np.array([t.reward for t in traj], np.float32)
            term = np.array([t.terminated for t in traj], np.float32)
            with torch.no_grad():
                v = self.v(torch.as_tensor(o, device=self.device)).squeeze(-1).cpu().numpy()
                v2 = self.v(torch.as_tensor(o2, device=self.device)).squeeze(-1).cpu().numpy()
            a = gae(r[:, None], v[:, None], v2[:, None], term[:, None], c.gamma, c.gae_lambda)[:, 0]
            obs.append(o)
            z.append(np.stack([t.latent for t in traj]))
            adv.append(a)
            ret.append(a + v)
        f = lambda xs: torch.as_tensor(np.concatenate(xs), device=self.device)  # noqa: E731
        return {"obs": f(obs), "z": f(z), "adv": f(adv), "ret": f(ret)}

    def update(self) -> dict[str, float]:
        c = self.cfg
        d = self._flatten()
        self._ready, self._n = [], 0
        with torch.no_grad():
            logp_old = self._dist(d["obs"]).log_prob(d["z"]).sum(-1)
        adv = d["adv"]
        adv = (adv - adv.mean()) / (adv.std() + 1e-8) if len(adv) > 1 else adv
        n = len(adv)
        epochs = c.epochs if c.clip > 0 else 1
        losses = {}
        for _ in range(epochs):
            perm = torch.as_tensor(self.rng.permutation(n), device=self.device)
            for lo in range(0, n, c.minibatch_size):
                idx = perm[lo:lo + c.minibatch_size]
                dist = self._dist(d["obs"][idx])
                logp = dist.log_prob(d["z"][idx]).sum(-1)
                if c.clip > 0:
                    ratio = (logp - logp_old[idx]).exp()
                    pg = -torch.min(ratio * adv[idx], ratio.clamp(1 - c.clip, 1 + c.clip) * adv[idx]).mean()
                else:
                    pg = -(logp * adv[idx]).mean()
                vloss = (self.v(d["obs"][idx]).squeeze(-1) - d["ret"][idx]).pow(2).mean()
                ent = dist.entropy().sum(-1).mean()
                loss = pg + c.vf_coef * vloss - c.ent_coef * ent
                if c.anchor_penalty > 0:
                    loss = loss + c.anchor_penalty * (dist.mean - self._anchor).pow(2).sum(-1).mean()
                self.opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_([*self.mu.parameters(), self.log_std, *self.v.parameters()], c.max_grad_norm)
                self.opt.step()
                losses = {"losses/policy": pg.item(), "losses/value": vloss.item(), "losses/entropy": ent.item()}
        self.last_losses = losses
        return losses

    def start_at(self, latent: np.ndarray) -> None:
        """The mean network starts at the constant ``latent`` (final bias; final weights scaled down)."""
        z = np.clip(np.asarray(latent, dtype=np.float64).reshape(self.act_dim), -1.0, 1.0)
        start_output_layer(self.mu, z)
        self._anchor = torch.as_tensor(z, dtype=torch.float32, device=self.device)

    def state_dict(self) -> dict[str, Any]:
        st = {"mu": self.mu.state_dict(), "v": self.v.state_dict(), "log_std": self.log_std.detach().clone(),
              "opt": self.opt.state_dict(), "gen": self.gen.get_state(),
              "pending": encode_pending(dict(self._streams), self._ready, self._n, self.obs_dim, self.act_dim)}
        if bool(self._anchor.any()):  # a start other than the zero latent (older checkpoints have none: zero)
            st["anchor"] = self._anchor.detach().cpu().clone()
        return st

    def load_state_dict(self, st: dict[str, Any]) -> None:
        self.mu.load_state_dict(st["mu"])
        self.v.load_state_dict(st["v"])
        with torch.no_grad():
            self.log_std.copy_(torch.as_tensor(st["log_std"]))
        self.opt.load_state_dict(st["opt"])
        self.gen.set_state(torch.as_tensor(st["gen"]).cpu())
        anchor = st.get("anchor")  # none: the zero latent
        self._anchor = (torch.zeros(self.act_dim, device=self.device) if anchor is None
                        else torch.as_tensor(np.asarray(anchor, dtype=np.float32), device=self.device))
        streams, self._ready, self._n = decode_pending(st["pending"])
        self._streams = defaultdict(list, streams)
