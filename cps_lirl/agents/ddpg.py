"""lirl-ddpg: DDPG on the latent action, the projection inside the environment loop.

The actor proposes ``z = tanh(mu(s))`` in the latent box; Gaussian exploration noise (``noise_std``
in latent units, decayed linearly to ``noise_final`` over ``noise_decay_steps``) is added and the
result clipped to the box before the env projects it. The critic learns ``Q(s, z)`` on the latent
(``critic_input="latent"``, the paper's setting) or ``Q(s, a)`` on the executed action written in
latent coordinates (``critic_input="projected"``); in the second case the actor's gradient passes
through the differentiable projection of the continuous part
(:func:`cps_lirl.projection.torch_layer.project_torch`) when the env reports the blocks, and
straight through for the discrete weights. The critic's target is the one-step
``y = r + gamma (1 - d) Q'(s', mu'(s'))``, or, with ``mc_mix = beta > 0``, ``(1 - beta) y + beta G`` where the
transition's episode has terminated (``G``: its discounted return to the episode's end, kept in the replay buffer),
or, with ``n_step = n > 1``, ``y = sum_{k<m} gamma^k r_{t+k} + gamma^m (1 - d) Q'(s_{t+m}, mu'(s_{t+m}))``,
``m = min(n, steps left in the episode)`` (the buffer's rows are rewritten to their windows).

Defaults from the LIRL paper: actor 128-64, critic 64 (state) + 64 (action) -> 32, learning rates
5e-4 / 1e-3, gamma 0.98, batch 128, tau 0.005, updates start after 500 transitions.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from cps_lirl.agents.base import (START_LIMIT, Agent, Polyak, ReplayBatch, ReplayBuffer, Transition, adam, adam_step,
                                  config_from_options, init_output_layer, mlp, start_output_layer)
from cps_lirl.agents.checkpoint import _key_in, _key_out, as_numpy
from cps_lirl.errors import ConfigError
from cps_lirl.options import option


@dataclass
class DDPGConfig:
    actor_hidden: tuple[int, ...] = option((128, 64), low=1)
    """Actor hidden layer widths."""
    critic_state: int = option(64, low=1)
    """Width of the critic's state branch."""
    critic_action: int = option(64, low=1)
    """Width of the critic's action branch."""
    critic_merge: int = option(32, low=1)
    """Width of the critic's merged layer."""
    actor_lr: float = option(5e-4, low=0, low_open=True)
    """Actor learning rate."""
    critic_lr: float = option(1e-3, low=0, low_open=True)
    """Critic learning rate."""
    gamma: float = option(0.98, low=0, high=1)
    """Discount factor."""
    tau: float = option(0.005, low=0, high=1, low_open=True)
    """Polyak factor of the target networks."""
    batch_size: int = option(128, low=1)
    """Minibatch size."""
    buffer_size: int = option(100_000, low=1)
    """Replay buffer capacity (transitions)."""
    learning_starts: int = option(500, low=0)
    """Transitions collected before the first update."""
    warmup: str = option("step", choices=("step", "episode"))
    """The latents of the random phase (the first ``learning_starts`` transitions): ``step`` draws a uniform latent
    at every decision, ``episode`` draws one per episode and holds it (a constant-latent policy per episode), so
    that the phase's returns depend on its latents: at J10R3 one decision's latent moves the objective by about
    0.02 (std), a held latent by about 1 (issue 21). With ``num_envs > 1`` (or several agents sharing the learner)
    the envs share the held latent, redrawn when one of their episodes ends."""
    updates_per_step: int = option(1, low=0)
    """Gradient steps (actor and critic) per environment step once learning has started."""
    noise_std: float = option(0.3, low=0)
    """Initial std of the Gaussian exploration noise on the latent."""
    noise_final: float = option(0.05, low=0)
    """Final noise std."""
    noise_decay_steps: int = option(5000, low=0)
    """Steps over which the noise decays linearly."""
    noise_type: str = option("gaussian", choices=("gaussian", "ou", "episode"))
    """Exploration noise: ``gaussian`` (independent each step), ``ou`` (Ornstein-Uhlenbeck,
    ``theta = ou_theta``, stationary std ``noise_std``; the original DDPG paper's) or ``episode``
    (one draw held for a whole episode, then redrawn: temporally consistent exploration, as
    parameter-space noise)."""
    ou_theta: float = option(0.15, low=0, high=1)
    """Mean reversion of the OU noise per step."""
    critic_input: str = option("latent", choices=("latent", "projected"))
    """``latent`` (Q(s, z)) or ``projected`` (Q(s, executed action in latent coordinates))."""
    reward_scale: float = option(1.0, low=0, low_open=True)
    """Rewards are multiplied by this before learning."""
    preact_penalty: float = option(0.0, low=0)
    """Weight of the mean squared pre-tanh actor output in the actor loss: keeps the actor off the
    flat ends of tanh, where it saturates at the latent box's faces and stops learning."""
    anchor_penalty: float = option(0.0, low=0)
    """Weight of the mean squared distance of the actor's latent from its start (``start_at``; the zero
    latent without one) in the actor loss: a trust region that keeps the policy near a searched start
    unless the critic's gain outweighs the penalty."""
    twin_critic: bool = option(False)
    """TD3's clipped double Q: two critics, the target uses the smaller."""
    policy_delay: int = option(1, low=1)
    """Actor and target updates once every ``policy_delay`` critic updates (TD3: 2)."""
    target_noise: float = option(0.0, low=0)
    """TD3's target policy smoothing: std of the Gaussian noise on the target action (latent units)."""
    target_noise_clip: float = option(0.5, low=0)
    """Clip of the target policy smoothing noise."""

    mc_mix: float = option(0.0, low=0, high=1)
    """Weight ``beta`` of the Monte-Carlo return in the critic's target: ``y = (1 - beta) y_TD + beta G`` with
    ``G`` the discounted return from the transition to its episode's end, known once the episode has terminated
    (until then, and for a truncated episode, ``y = y_TD``). ``G`` carries a late reward (the assembly
    objective's terms on an episode's last step) back to every decision of the episode at once, where the
    one-step target needs about one target-network time constant (``1 / tau`` updates) per decision."""

    n_step: int = option(1, low=1)
    """Decisions ``n`` in the critic's target: ``y = sum_{k<m} gamma^k r_{t+k} + gamma^m (1 - d) Q'(s_{t+m},
    mu'(s_{t+m}))`` with ``m = min(n, steps to the episode's end)`` (1: the one-step target). Each transition
    enters the buffer at once as a one-step row and is rewritten to its ``n``-step window when the window has
    been seen (or the episode ended), so a later reward reaches a decision ``n`` times faster than through the
    one-step target; the window's rewards come from the behaviour policy (no off-policy correction). Not with
    ``mc_mix``, whose return is summed over the one-step rewards."""

    actor_out_init: float = option(0.0, low=0)
    """If > 0, the actor's final layer starts in ``U(-actor_out_init, actor_out_init)`` (the DDPG paper: 3e-3),
    so the first policy proposes latents near 0 (the domain's default); 0 keeps PyTorch's default."""


NOISE_TYPES = ("gaussian", "ou", "episode")


def _linears(*mods: nn.Module) -> list[nn.Linear]:
    return [m for mod in mods for m in mod.modules() if isinstance(m, nn.Linear)]


class Actor(nn.Module):
    """``tanh(mlp(s))`` with ReLU hidden layers. :meth:`forward_pre` runs the layers as ``F.linear`` / ``relu`` /
    ``tanh`` calls on the same weights (the ops ``nn.Sequential`` runs, in its order, so the same numbers) without
    the per-module call overhead, which at these sizes is a fair part of an update."""

    def __init__(self, obs_dim: int, act_dim: int, hidden: tuple[int, ...]) -> None:
        super().__init__()
        self.net = mlp([obs_dim, *hidden, act_dim], out_act=nn.Tanh)
        self._lin = _linears(self.net)  # a plain list: not registered again, the state_dict keys stay net.*

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.forward_pre(obs)[0]

    def forward_pre(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The action and its pre-tanh value."""
        x = obs
        for lin in self._lin[:-1]:
            x = torch.relu(F.linear(x, lin.weight, lin.bias))
        last = self._lin[-1]
        pre = F.linear(x, last.weight, last.bias)
        return torch.tanh(pre), pre


class Critic(nn.Module):
    """``Q(s, z) = W_q2 relu(W_q1 [relu(W_s s), relu(W_a z)])``, run as functional calls (see :class:`Actor`)."""

    def __init__(self, obs_dim: int, act_dim: int, cfg: DDPGConfig) -> None:
        super().__init__()
        self.s = nn.Sequential(nn.Linear(obs_dim, cfg.critic_state), nn.ReLU())
        self.a = nn.Sequential(nn.Linear(act_dim, cfg.critic_action), nn.ReLU())
        self.q = nn.Sequential(nn.Linear(cfg.critic_state + cfg.critic_action, cfg.critic_merge), nn.ReLU(),
                               nn.Linear(cfg.critic_merge, 1))
        self._lin = _linears(self.s, self.a, self.q)

    def forward(self, obs: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
        ls, la, l1, l2 = self._lin
        h = torch.cat([torch.relu(F.linear(obs, ls.weight, ls.bias)), torch.relu(F.linear(act, la.weight, la.bias))],
                      dim=-1)
        return F.linear(torch.relu(F.linear(h, l1.weight, l1.bias)), l2.weight, l2.bias).squeeze(-1)


class DDPGAgent(Agent):
    name = "lirl-ddpg"
    defaults: dict[str, Any] = {}

    def __init__(self, obs_dim: int, act_dim: int, seed: int = 0, device: str = "auto", **options: Any) -> None:
        super().__init__(obs_dim, act_dim, seed, device)
        self.cfg = config_from_options(DDPGConfig, {**self.defaults, **options}, f"agent {self.name}")
        if self.cfg.critic_input not in ("latent", "projected"):
            raise ConfigError(f"agent {self.name}", "critic_input", f"is {self.cfg.critic_input!r}", ("latent", "projected"))
        if self.cfg.noise_type not in NOISE_TYPES:
            raise ConfigError(f"agent {self.name}", "noise_type", f"is {self.cfg.noise_type!r}", NOISE_TYPES)
        if int(self.cfg.policy_delay) < 1:
            raise ConfigError(f"agent {self.name}", "policy_delay", f"is {self.cfg.policy_delay!r}", "an integer >= 1")
        if int(self.cfg.n_step) > 1 and self.cfg.mc_mix > 0:
            raise ConfigError(f"agent {self.name}", "n_step", f"is {self.cfg.n_step} with mc_mix {self.cfg.mc_mix}",
                              "n_step 1 with mc_mix > 0, or mc_mix 0 with n_step > 1")
        if int(self.cfg.n_step) > int(self.cfg.buffer_size):
            raise ConfigError(f"agent {self.name}", "n_step", f"is {self.cfg.n_step} > buffer_size "
                              f"{self.cfg.buffer_size}", "an integer <= buffer_size")
        if int(self.cfg.buffer_size) < int(self.cfg.learning_starts):
            raise ConfigError(f"agent {self.name}", "buffer_size", f"is {self.cfg.buffer_size} < learning_starts "
                              f"{self.cfg.learning_starts} (it would never learn)", "an integer >= learning_starts")
        torch.manual_seed(seed)
        c = self.cfg
        self.actor = Actor(obs_dim, act_dim, c.actor_hidden).to(self.device)
        init_output_layer(self.actor.net, c.actor_out_init)
        self.actor_t = Actor(obs_dim, act_dim, c.actor_hidden).to(self.device)
        self.critic = Critic(obs_dim, act_dim, c).to(self.device)
        self.critic_t = Critic(obs_dim, act_dim, c).to(self.device)
        self.actor_t.load_state_dict(self.actor.state_dict())
        self.critic_t.load_state_dict(self.critic.state_dict())
        self._actor_params = list(self.actor.parameters())
        self.opt_a = adam(self._actor_params, c.actor_lr)
        critic_params = list(self.critic.parameters())
        self.critic2 = self.critic2_t = None
        if c.twin_critic:
            self.critic2 = Critic(obs_dim, act_dim, c).to(self.device)
            self.critic2_t = Critic(obs_dim, act_dim, c).to(self.device)
            self.critic2_t.load_state_dict(self.critic2.state_dict())
            critic_params += list(self.critic2.parameters())
        self.opt_c = adam(critic_params, c.critic_lr)
        self._pairs = [(self.actor, self.actor_t), (self.critic, self.critic_t)]  # Polyak-averaged after each update
        if c.twin_critic:
            self._pairs.append((self.critic2, self.critic2_t))
        self._polyak = Polyak(self._pairs)
        self.n_updates = 0
        #: changes whenever the greedy policy may have changed (an actor step, a start, a load); greedy selection
        #: (:mod:`cps_lirl.experiments.selection`) does not play an unchanged policy again
        self.policy_version = 0
        self._anchor = torch.zeros(act_dim, device=self.device)  # the start (anchor_penalty), saved with checkpoints
        self._noise = np.zeros(act_dim)  # OU state / the episode's draw (unit std), saved with checkpoints
        self._noise_fresh = True
        self._warm: np.ndarray | None = None  # warmup="episode": the running episode's latent (None between episodes)
        self.buffer = ReplayBuffer(obs_dim, act_dim, c.buffer_size)
        self._open: dict[Any, list[int]] = {}  # stream -> rows of its running episode (mc_mix) / open windows (n_step)
        # n_step: each row's discount of its bootstrap, gamma^m for an m-step window (saved with checkpoints)
        self._disc = np.full(c.buffer_size, c.gamma, np.float32) if c.n_step > 1 else None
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
            if len(self.buffer) < self.cfg.learning_starts:  # (a prefilled buffer skips the random phase)
                if self.cfg.warmup == "step":
                    return self.rng.uniform(-1.0, 1.0, self.act_dim).astype(np.float32)
                if self._warm is None:  # the episode's held latent
                    self._warm = self.rng.uniform(-1.0, 1.0, self.act_dim).astype(np.float32)
                return self._warm.copy()
            z = z + self.noise_std() * self._draw_noise()
        return np.clip(z, -1.0, 1.0).astype(np.float32)

    def _draw_noise(self) -> np.ndarray:
        """Unit-std exploration noise of this step (see ``noise_type``)."""
        kind = self.cfg.noise_type
        if kind == "gaussian":
            return self.rng.normal(0.0, 1.0, self.act_dim)
        if kind == "episode":
            if self._noise_fresh:
                self._noise = self.rng.normal(0.0, 1.0, self.act_dim)
                self._noise_fresh = False
            return self._noise
        # OU: x <- (1 - theta) x + sqrt(1 - (1 - theta)^2) eps has unit stationary std
        th = float(self.cfg.ou_theta)
        if self._noise_fresh:
            self._noise = self.rng.normal(0.0, 1.0, self.act_dim)
            self._noise_fresh = False
        else:
            self._noise = (1 - th) * self._noise + np.sqrt(1 - (1 - th) ** 2) * self.rng.normal(0.0, 1.0, self.act_dim)
        return self._noise

    def _store(self, t: Transition, stream: Any) -> None:
        """Into the buffer (reward scaled); with ``mc_mix`` a terminated episode's rows get their returns, with
        ``n_step`` each row is rewritten to its ``n``-step window once the window is complete."""
        row = self.buffer.add(t._replace(reward=t.reward * self.cfg.reward_scale))
        if self._disc is not None:
            self._store_nstep(row, t, stream)
            return
        if self.cfg.mc_mix <= 0:
            return
        rows = self._open.setdefault(stream, [])
        rows.append(row)
        if t.terminated:
            self.buffer.set_returns(self._open.pop(stream), self.cfg.gamma)
        elif t.truncated:  # the return beyond the cut is unknown: these rows keep the one-step target
            del self._open[stream]

    def _store_nstep(self, row: int, t: Transition, stream: Any) -> None:
        """``n_step``: the stream's oldest open row is rewritten once ``n`` rows follow from it; at the episode's
        end every open row is, over the rows left (oldest first: a window reads its later rows' one-step data)."""
        self._disc[row] = self.cfg.gamma
        rows = self._open.setdefault(stream, [])
        rows.append(row)
        n = int(self.cfg.n_step)
        if t.terminated or t.truncated:
            for k in range(len(rows) - 1):
                self._rewrite(rows[k:])
            del self._open[stream]
        elif len(rows) == n:
            self._rewrite(rows)
            rows.pop(0)

    def _rewrite(self, window: list[int]) -> None:
        """Row ``window[0]`` becomes the ``m``-step transition over the rows ``window`` (one-step rows, in order):
        reward ``sum_k gamma^k r_k``, the last row's next observation and end flag, bootstrap discount gamma^m."""
        b, g = self.buffer, float(self.cfg.gamma)
        head, last = window[0], window[-1]
        b.reward[head] = sum(g ** k * float(b.reward[j]) for k, j in enumerate(window))
        b.next_obs[head] = b.next_obs[last]
        b.done[head] = b.done[last]
        self._disc[head] = g ** len(window)

    def observe(self, t: Transition, stream: Any = 0) -> None:
        self._store(t, stream)
        self.steps += 1
        if t.terminated or t.truncated:
            self._noise_fresh = True  # temporally correlated noise restarts with the next episode
            self._warm = None
        if len(self.buffer) >= self.cfg.learning_starts:
            for _ in range(self.cfg.updates_per_step):
                self.update()

    def update(self) -> dict[str, float]:
        c = self.cfg
        b = self.buffer.sample(c.batch_size, self.rng, self.device)
        act_in = b.executed if c.critic_input == "projected" else b.latent
        target = self.critic_target(b)
        q = self.critic(b.obs, act_in)
        loss_c = nn.functional.mse_loss(q, target)
        if self.critic2 is not None:
            loss_c = loss_c + nn.functional.mse_loss(self.critic2(b.obs, act_in), target)
        critic_params = self.opt_c.param_groups[0]["params"]
        adam_step(self.opt_c, torch.autograd.grad(loss_c, critic_params))  # (= zero_grad, backward, step)
        self.n_updates += 1
        self.last_losses = {"losses/critic": loss_c.item(), "losses/q": q.mean().item(),
                            "losses/actor": self.last_losses.get("losses/actor", float("nan"))}
        if self.n_updates % int(c.policy_delay):
            return self.last_losses
        z_actor, pre = self.actor.forward_pre(b.obs)
        z = z_actor
        if c.critic_input == "projected" and self.projection_hook is not None:
            z = self.projection_hook(z, b.index)
        loss_a = -self.critic(b.obs, z).mean()
        if c.preact_penalty > 0:
            loss_a = loss_a + c.preact_penalty * pre.pow(2).mean()
        if c.anchor_penalty > 0:
            loss_a = loss_a + c.anchor_penalty * (z_actor - self._anchor).pow(2).sum(-1).mean()
        # the actor's gradients only (not the critic's weights'), straight into the step
        adam_step(self.opt_a, torch.autograd.grad(loss_a, self._actor_params))
        self.policy_version += 1
        self._polyak(c.tau)
        self.last_losses["losses/actor"] = loss_a.item()
        return self.last_losses

    @torch.no_grad()
    def critic_target(self, b: ReplayBatch) -> torch.Tensor:
        """The critic's regression target of batch ``b`` (see the module doc: one-step, ``mc_mix``, ``n_step``)."""
        c = self.cfg
        z_next = self.actor_t(b.next_obs)
        if c.target_noise > 0:
            eps = torch.as_tensor(self.rng.normal(0.0, c.target_noise, tuple(z_next.shape)), dtype=z_next.dtype,
                                  device=self.device)
            z_next = (z_next + eps.clamp(-c.target_noise_clip, c.target_noise_clip)).clamp(-1.0, 1.0)
        q_next = self.critic_t(b.next_obs, z_next)
        if self.critic2_t is not None:
            q_next = torch.minimum(q_next, self.critic2_t(b.next_obs, z_next))
        disc = c.gamma if self._disc is None else torch.from_numpy(self._disc[b.index]).to(self.device)
        target = b.reward + disc * (1.0 - b.done) * q_next
        if c.mc_mix > 0:
            target = target + c.mc_mix * b.has_return * (b.mc_return - target)
        return target

    def start_at(self, latent: np.ndarray) -> None:
        """The actor (and its target) start at the constant ``latent``: final bias ``atanh(latent)`` (clipped to
        ``START_LIMIT``), final weights scaled down."""
        z = np.clip(np.asarray(latent, dtype=np.float64).reshape(self.act_dim), -START_LIMIT, START_LIMIT)
        start_output_layer(self.actor.net, np.arctanh(z))
        self.actor_t.load_state_dict(self.actor.state_dict())
        self.policy_version += 1
        self._anchor = torch.as_tensor(z, dtype=torch.float32, device=self.device)

    def prefill(self, transitions: list[Transition]) -> None:
        """Into the replay buffer (rewards scaled as in :meth:`observe`); no update, no step counted."""
        for t in transitions:
            self._store(t, "prefill")
        self._open.pop("prefill", None)

    def _nets(self) -> tuple[str, ...]:
        twin = ("critic2", "critic2_t") if self.critic2 is not None else ()
        return ("actor", "actor_t", "critic", "critic_t", *twin, "opt_a", "opt_c")

    def state_dict(self) -> dict[str, Any]:
        return {**{k: getattr(self, k).state_dict() for k in self._nets()}, "buffer": self.buffer.state(),
                "n_updates": self.n_updates, "noise": torch.from_numpy(np.array(self._noise, np.float64)),
                "noise_fresh": self._noise_fresh, "anchor": self._anchor.detach().cpu().clone(),
                **({"mc_open": {"keys": [_key_out(k) for k in self._open],
                                "rows": [torch.tensor(v, dtype=torch.int64) for v in self._open.values()]}}
                   if self._open else {}),  # only while an episode runs (a checkpoint falls between episodes)
                **({"nstep_disc": torch.from_numpy(self._disc[:len(self.buffer)].copy())} if self._disc is not None
                   else {})}

    def load_state_dict(self, st: dict[str, Any]) -> None:
        for k in self._nets():
            getattr(self, k).load_state_dict(st[k])
        self.policy_version += 1
        self.buffer.load(st["buffer"])
        self.n_updates = int(st.get("n_updates", 0))
        self._noise = as_numpy(st.get("noise", np.zeros(self.act_dim)), np.float64)
        self._noise_fresh = bool(st.get("noise_fresh", True))
        self._anchor = torch.as_tensor(as_numpy(st.get("anchor", np.zeros(self.act_dim)), np.float32),
                                       device=self.device)
        mc = st.get("mc_open", {"keys": [], "rows": []})
        self._open = {_key_in(k): [int(i) for i in as_numpy(v).tolist()] for k, v in zip(mc["keys"], mc["rows"])}
        if self._disc is not None:  # a checkpoint without discounts (n_step 1) holds one-step rows
            self._disc[:] = self.cfg.gamma
            if "nstep_disc" in st:
                d = as_numpy(st["nstep_disc"], np.float32)
                self._disc[:len(d)] = d


class TD3Agent(DDPGAgent):
    """lirl-td3: the same latent actor-critic with TD3's three fixes (Fujimoto et al. 2018): clipped
    double Q (twin critics), delayed actor updates and target policy smoothing; plus the pre-tanh
    penalty, so the actor does not saturate at the faces of the latent box."""

    name = "lirl-td3"
    defaults = {"twin_critic": True, "policy_delay": 2, "target_noise": 0.2, "target_noise_clip": 0.5,
                "preact_penalty": 1e-2}
