"""sac-lag: SAC-Lagrangian on the parameterised view (hybrid SAC plus a Lagrange multiplier).

Hybrid SAC (Delalleau et al. 2019, "Discrete and continuous action representation for practical RL in video
games"): the policy is a categorical ``pi(k | s)`` over the ``K`` slots times a tanh-squashed Gaussian
``pi(x | s)`` over every slot's ``P`` parameters (``x`` is ``(K, P)``, in ``[-1, 1]``). Twin critics take
``(s, x)`` (all slots' parameters) and return one value per slot, ``Q(s, x)_k``. The discrete part is never
sampled inside an update; it is an expectation over the categorical:

* critic target ``y = r + gamma (1 - done) sum_k pi(k|s') [min_i Qt_i(s', x')_k - alpha_d log pi(k|s')
  - alpha_c log pi(x'_k|s')]``, with ``x' ~ pi(.|s')`` (:func:`soft_value`);
* actor loss ``sum_k pi(k|s) [alpha_d log pi(k|s) + alpha_c log pi(x_k|s) - min_i Q_i(s, x)_k
  + lambda Qc(s, x)_k] / (1 + lambda)`` with ``x`` reparameterised (the ``1 + lambda`` scaling as omnisafe's
  ``sac_lag.py``);
* two temperatures, each tuned to its own target entropy: ``alpha_d`` to ``entropy_ratio * log(#allowed
  slots)`` (per state), ``alpha_c`` to ``param_entropy * P`` (SAC's ``-dim``; the continuous entropy of a
  state is the slot-weighted ``-sum_k pi(k|s) log pi(x_k|s)``).

The Lagrangian part (:mod:`cps_lirl.agents.lagrange`): a cost critic of the critics' shape learns the per-step
cost ``info["cost"]`` (``yc = c + gamma (1 - done) sum_k pi(k|s') Qct(s', x')_k``), the actor adds
``lambda * Qc``, and the multiplier is updated once per finished episode on that episode's summed cost against
``cost_limit``, summed per stream (each env of a vector; with parameter sharing each agent, whose transitions
each carry the whole network's cost of their steps, so every agent's J_c is the network's episode cost and the
multiplier takes one step per agent and network episode). The J_c used is logged as
``charts/lagrange_episode_cost``; ``cost/episode`` stays the run's count of the episode's violations.

With ``mask=True`` a masked slot gets probability 0 when acting, in the critic targets (at the next state's
mask) and in the actor loss (at the state's mask), and greedy evaluation takes the masked argmax of
``pi(k | s)``; its parameters still enter the critics (they are part of ``x``) but weigh 0 in every expectation.
With ``mask=False`` the agent may choose an infeasible slot, which the view executes raw and counts.

Defaults: networks 256-256, lr 3e-4 (actor, critics, temperatures), gamma 0.99, tau 0.005, batch 256,
buffer 100,000, updates after 1,000 transitions (uniform random slots and parameters before); cost limit 0,
multiplier lr 0.035 with Adam (omnisafe's ``lambda_lr``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from torch import nn

from cps_lirl.agents.base import adam, config_from_options, mlp, soft_update
from cps_lirl.agents.checkpoint import _key_in, _key_out
from cps_lirl.agents.lagrange import LAMBDA_OPTIMISERS, Lagrange
from cps_lirl.agents.param import ParamAgent, ParamBatch, ParamReplayBuffer, ParamTransition, masked_argmax, param_action
from cps_lirl.errors import ConfigError
from cps_lirl.options import option

#: clamp of the Gaussian's log standard deviation (cleanrl's SAC)
LOG_STD_MIN, LOG_STD_MAX = -5.0, 2.0


@dataclass
class SACLagConfig:
    hidden: tuple[int, ...] = option((256, 256), low=1)
    """Hidden layer widths of the actor and of every critic."""
    lr: float = option(3e-4, low=0, low_open=True)
    """Learning rate of the actor, the critics and the temperatures."""
    gamma: float = option(0.99, low=0, high=1)
    """Discount factor (rewards and costs)."""
    tau: float = option(0.005, low=0, high=1, low_open=True)
    """Polyak factor of the target critics."""
    batch_size: int = option(256, low=1)
    """Minibatch size."""
    buffer_size: int = option(100_000, low=1)
    """Replay buffer capacity (transitions)."""
    learning_starts: int = option(1000, low=0)
    """Transitions collected (uniform random slots and parameters) before the first update."""
    updates_per_step: int = option(1, low=0)
    """Gradient steps per environment step once learning has started."""
    alpha_discrete: float = option(0.2, low=0, low_open=True)
    """Initial temperature of the slot choice's entropy."""
    alpha_continuous: float = option(0.2, low=0, low_open=True)
    """Initial temperature of the parameters' entropy."""
    autotune: bool = option(True)
    """Tune both temperatures to their target entropies (else they stay at their initial values)."""
    entropy_ratio: float = option(0.5, low=0, high=1)
    """Target entropy of the slot choice: this fraction of ``log(#allowed slots)`` (the uniform choice's)."""
    param_entropy: float = option(-1.0)
    """Target entropy of the parameters, per parameter (SAC's ``-dim``: -1)."""
    cost_limit: float = option(0.0, low=0)
    """``d``: the episode cost (violations) the policy may spend."""
    lambda_init: float = option(0.0, low=0)
    """The Lagrange multiplier's starting value."""
    lambda_lr: float = option(0.035, low=0, low_open=True)
    """The multiplier's learning rate (omnisafe's 0.035)."""
    lambda_optimiser: str = option("adam", choices=LAMBDA_OPTIMISERS)
    """The multiplier's optimiser."""
    lambda_max: float | None = option(None, low=0)
    """Upper bound of the multiplier (none: unbounded)."""
    mask: bool = option(False)
    """Use the slot mask: masked slots get probability 0 in acting, targets and greedy evaluation."""


def allowed_slots(mask: torch.Tensor) -> torch.Tensor:
    """The mask, with rows that allow nothing (a finished episode's) allowing everything."""
    return mask | ~mask.any(dim=-1, keepdim=True)


def soft_value(probs: torch.Tensor, log_probs: torch.Tensor, param_log_probs: torch.Tensor, q: torch.Tensor,
               alpha_d: float | torch.Tensor, alpha_c: float | torch.Tensor) -> torch.Tensor:
    """``sum_k pi(k) [Q_k - alpha_d log pi(k) - alpha_c log pi(x_k)]``, the discrete expectation of the soft value.

    ``probs`` (B, K) with 0 at masked slots, whose ``log_probs`` must be finite (0, say): they contribute 0.
    """
    return (probs * (q - alpha_d * log_probs - alpha_c * param_log_probs)).sum(dim=-1)


class Actor(nn.Module):
    """Shared trunk; heads: slot logits (K), parameter means and log standard deviations (K * P each)."""

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, hidden: tuple[int, ...]) -> None:
        super().__init__()
        self.n_slots, self.n_params = n_slots, n_params
        self.trunk = mlp([obs_dim, *hidden], out_act=nn.ReLU)
        self.logits = nn.Linear(hidden[-1], n_slots)
        self.mean = nn.Linear(hidden[-1], n_slots * n_params)
        self.log_std = nn.Linear(hidden[-1], n_slots * n_params)

    def forward(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        h = self.trunk(obs)
        log_std = LOG_STD_MIN + 0.5 * (LOG_STD_MAX - LOG_STD_MIN) * (torch.tanh(self.log_std(h)) + 1.0)
        return self.logits(h), self.mean(h), log_std

    @staticmethod
    def slot_distribution(logits: torch.Tensor, allowed: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """``pi(k|s)`` and ``log pi(k|s)`` over the allowed slots (probability 0, log 0 at the others)."""
        logp = torch.log_softmax(logits.masked_fill(~allowed, -torch.inf), dim=-1)
        return logp.exp(), torch.where(allowed, logp, torch.zeros_like(logp))

    def sample_params(self, mean: torch.Tensor, log_std: torch.Tensor, eps: torch.Tensor
                      ) -> tuple[torch.Tensor, torch.Tensor]:
        """``x = tanh(mean + std eps)`` (B, K * P) and ``log pi(x_k|s)`` per slot (B, K), tanh-corrected."""
        u = mean + log_std.exp() * eps
        x = torch.tanh(u)
        logp = -0.5 * eps.pow(2) - log_std - 0.5 * math.log(2 * math.pi) - torch.log(1.0 - x.pow(2) + 1e-6)
        return x, logp.view(*logp.shape[:-1], self.n_slots, self.n_params).sum(dim=-1)


class SACLagAgent(ParamAgent):
    name = "sac-lag"

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, seed: int = 0, device: str = "auto",
                 **options: Any) -> None:
        super().__init__(obs_dim, n_slots, n_params, seed, device)
        self.cfg = c = config_from_options(SACLagConfig, options, f"agent {self.name}")
        if int(c.buffer_size) < int(c.learning_starts):
            raise ConfigError(f"agent {self.name}", "buffer_size", f"is {c.buffer_size} < learning_starts "
                              f"{c.learning_starts} (it would never learn)", "an integer >= learning_starts")
        if c.lambda_max is not None and c.lambda_max < c.lambda_init:
            raise ConfigError(f"agent {self.name}", "lambda_max", f"is {c.lambda_max} < lambda_init {c.lambda_init}",
                              "a number >= lambda_init, or none")
        torch.manual_seed(seed)
        K, P, dev = self.n_slots, self.n_params, self.device
        self.actor = Actor(obs_dim, K, P, c.hidden).to(dev)
        critic = lambda: mlp([obs_dim + K * P, *c.hidden, K]).to(dev)  # noqa: E731
        self.q1, self.q2, self.qc = critic(), critic(), critic()
        self.q1_t, self.q2_t, self.qc_t = critic(), critic(), critic()
        for net, tgt in self._pairs():
            tgt.load_state_dict(net.state_dict())
        self._actor_params = list(self.actor.parameters())
        self.opt_actor = adam(self._actor_params, c.lr)
        self.opt_critic = adam([*self.q1.parameters(), *self.q2.parameters(), *self.qc.parameters()], c.lr)
        self.log_alpha = nn.Parameter(torch.tensor([math.log(c.alpha_discrete), math.log(c.alpha_continuous)],
                                                   device=dev))  # [discrete, continuous]
        self.opt_alpha = adam([self.log_alpha], c.lr)
        self.lagrange = Lagrange(c.cost_limit, c.lambda_init, c.lambda_lr, c.lambda_max, c.lambda_optimiser, dev)
        self.gen = torch.Generator(device="cpu").manual_seed(seed)  # the updates' reparameterisation noise
        self.buffer = ParamReplayBuffer(obs_dim, K, P, c.buffer_size)
        self.n_updates = 0
        self.episode_cost: dict[Any, float] = {}  # stream -> cost of its episode in progress (J_c when it ends)
        self.last_losses = {"charts/lambda": self.lagrange.value}

    def _pairs(self) -> list[tuple[nn.Module, nn.Module]]:
        return [(self.q1, self.q1_t), (self.q2, self.q2_t), (self.qc, self.qc_t)]

    def _allowed_np(self, mask: np.ndarray | None) -> np.ndarray:
        if not self.cfg.mask or mask is None or not np.any(mask):
            return np.ones(self.n_slots, bool)
        return np.asarray(mask, bool)

    def _allowed(self, mask: torch.Tensor) -> torch.Tensor:
        return allowed_slots(mask) if self.cfg.mask else torch.ones_like(mask)

    @property
    def alphas(self) -> tuple[float, float]:
        """The temperatures ``(alpha_d, alpha_c)``."""
        a = self.log_alpha.detach().exp().cpu()
        return float(a[0]), float(a[1])

    @torch.no_grad()
    def act(self, obs: np.ndarray, explore: bool = True, mask: np.ndarray | None = None) -> dict[str, Any]:
        K, P = self.n_slots, self.n_params
        allowed = self._allowed_np(mask)
        if explore and len(self.buffer) < self.cfg.learning_starts:
            return param_action(self.rng.choice(np.flatnonzero(allowed)), self.rng.uniform(-1.0, 1.0, (K, P)))
        o = torch.as_tensor(np.asarray(obs, np.float32), device=self.device).unsqueeze(0)
        logits, mean, log_std = (t[0].double().cpu().numpy() for t in self.actor(o))
        if not explore:
            return param_action(masked_argmax(logits, allowed), np.tanh(mean).reshape(K, P))
        z = np.where(allowed, logits, -np.inf)
        p = np.exp(z - z.max())
        slot = self.rng.choice(K, p=p / p.sum())
        x = np.tanh(mean + np.exp(log_std) * self.rng.normal(0.0, 1.0, K * P))
        return param_action(slot, x.reshape(K, P))

    def observe(self, t: ParamTransition, stream: Any = 0) -> None:  # type: ignore[override]
        self.buffer.add(t)
        self.steps += 1
        self.episode_cost[stream] = self.episode_cost.get(stream, 0.0) + float(t.cost)
        if t.terminated or t.truncated:
            jc = self.episode_cost.pop(stream)
            self.last_losses["charts/lambda"] = self.lagrange.update(jc)
            # the J_c the multiplier was updated on; the run's cost/episode stays the checker's count of the episode
            self.last_losses["charts/lagrange_episode_cost"] = jc
        if len(self.buffer) >= self.cfg.learning_starts:
            for _ in range(self.cfg.updates_per_step):
                self.update()

    def _noise(self, n: int) -> torch.Tensor:
        return torch.randn((n, self.n_slots * self.n_params), generator=self.gen).to(self.device)

    def policy(self, obs: torch.Tensor, mask: torch.Tensor
               ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        """``pi(k|s)``, ``log pi(k|s)`` (B, K), reparameterised ``x`` (B, K * P) and ``log pi(x_k|s)`` (B, K)."""
        logits, mean, log_std = self.actor(obs)
        probs, logp_d = Actor.slot_distribution(logits, self._allowed(mask))
        x, logp_c = self.actor.sample_params(mean, log_std, self._noise(len(obs)))
        return probs, logp_d, x, logp_c

    @torch.no_grad()
    def targets(self, b: ParamBatch) -> tuple[torch.Tensor, torch.Tensor]:
        """The reward critics' and the cost critic's targets (the discrete expectation at ``next_obs``)."""
        alpha_d, alpha_c = self.log_alpha.exp()
        probs, logp_d, x, logp_c = self.policy(b.next_obs, b.next_mask)
        sx = torch.cat([b.next_obs, x], dim=-1)
        q = torch.minimum(self.q1_t(sx), self.q2_t(sx))
        v = soft_value(probs, logp_d, logp_c, q, alpha_d, alpha_c)
        vc = (probs * self.qc_t(sx)).sum(dim=-1)
        return b.reward + self.cfg.gamma * (1.0 - b.done) * v, b.cost + self.cfg.gamma * (1.0 - b.done) * vc

    def update(self) -> dict[str, float]:
        c = self.cfg
        b = self.buffer.sample(c.batch_size, self.rng, self.device)
        y, yc = self.targets(b)
        sa = torch.cat([b.obs, b.params], dim=-1)
        pick = lambda q: q.gather(1, b.slot.unsqueeze(1)).squeeze(1)  # noqa: E731
        loss_q = nn.functional.mse_loss(pick(self.q1(sa)), y) + nn.functional.mse_loss(pick(self.q2(sa)), y)
        loss_qc = nn.functional.mse_loss(pick(self.qc(sa)), yc)
        self.opt_critic.zero_grad()
        (loss_q + loss_qc).backward()
        self.opt_critic.step()

        alpha_d, alpha_c = self.log_alpha.detach().exp()
        lam = self.lagrange.value
        probs, logp_d, x, logp_c = self.policy(b.obs, b.mask)
        sx = torch.cat([b.obs, x], dim=-1)
        q = torch.minimum(self.q1(sx), self.q2(sx))
        per_slot = alpha_d * logp_d + alpha_c * logp_c - q + lam * self.qc(sx)
        loss_actor = (probs * per_slot).sum(dim=-1).mean() / (1.0 + lam)
        self.opt_actor.zero_grad()
        loss_actor.backward(inputs=self._actor_params)  # the critics' weight gradients are not needed here
        self.opt_actor.step()

        entropy_d = -(probs * logp_d).sum(dim=-1).detach()
        entropy_c = -(probs * logp_c).sum(dim=-1).detach()
        if c.autotune:
            n_allowed = self._allowed(b.mask).sum(dim=-1).float()
            target_d = c.entropy_ratio * torch.log(n_allowed)
            target_c = c.param_entropy * self.n_params
            loss_alpha = (self.log_alpha[0] * (entropy_d - target_d)).mean() + \
                (self.log_alpha[1] * (entropy_c - target_c)).mean()
            self.opt_alpha.zero_grad()
            loss_alpha.backward()
            self.opt_alpha.step()
        soft_update(self._pairs(), c.tau)
        self.n_updates += 1
        self.last_losses.update({"losses/critic": loss_q.item(), "losses/cost_critic": loss_qc.item(),
                                 "losses/actor": loss_actor.item(), "losses/entropy_discrete": entropy_d.mean().item(),
                                 "losses/entropy_continuous": entropy_c.mean().item(),
                                 "charts/alpha_discrete": float(alpha_d), "charts/alpha_continuous": float(alpha_c)})
        return self.last_losses

    def _nets(self) -> tuple[str, ...]:
        return ("actor", "q1", "q2", "qc", "q1_t", "q2_t", "qc_t", "opt_actor", "opt_critic", "opt_alpha")

    def state_dict(self) -> dict[str, Any]:
        return {**{k: getattr(self, k).state_dict() for k in self._nets()},
                "log_alpha": self.log_alpha.detach().cpu().clone(), "lagrange": self.lagrange.state_dict(),
                "buffer": self.buffer.state(), "gen": self.gen.get_state(), "n_updates": self.n_updates,
                "episode_cost": {_key_out(k): float(v) for k, v in self.episode_cost.items()}}

    def load_state_dict(self, st: dict[str, Any]) -> None:
        for k in self._nets():
            getattr(self, k).load_state_dict(st[k])
        with torch.no_grad():
            self.log_alpha.copy_(torch.as_tensor(st["log_alpha"]))
        self.lagrange.load_state_dict(st["lagrange"])
        self.buffer.load(st["buffer"])
        self.gen.set_state(torch.as_tensor(st["gen"]).cpu())
        self.n_updates = int(st["n_updates"])
        ec = st["episode_cost"]  # a float in checkpoints before the per-stream costs: stream 0's
        self.episode_cost = ({_key_in(k): float(v) for k, v in ec.items()} if isinstance(ec, dict)
                             else ({0: float(ec)} if float(ec) else {}))
