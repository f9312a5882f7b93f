"""hppo: hybrid PPO on the parameterised view (Fan et al. 2019, "Hybrid actor-critic reinforcement learning in
parameterized action space").

One shared trunk feeds three heads: a categorical head over the ``K`` slots, a Gaussian head with one mean per slot
and parameter (``(K, P)``) and a state-independent log-std of the same shape, and a value head. The policy is

    pi(k, x | s) = Cat(k | s) * N(x_k | mu_k(s), sigma_k),

where only the *chosen* slot's row ``x_k`` of the ``(K, P)`` parameters is part of the action (the view executes
row ``k`` only). The loss is the sum of two PPO clipped surrogates that share the advantage ``A`` (GAE(lambda) with
the value head as baseline, normalised per rollout):

* discrete: ``-mean(min(rho_d A, clip(rho_d, 1 - eps, 1 + eps) A))``, ``rho_d = Cat_new(k | s) / Cat_old(k | s)``;
* continuous: the same with ``rho_c = N_new(x_k) / N_old(x_k)``, the Gaussian ratio of the chosen slot's
  parameters only (the other rows were never executed and carry no credit);

plus ``vf_coef`` times the value regression and minus the entropy bonuses (the categorical entropy, and the
Gaussian entropy of the chosen slot's row). With ``mask=True`` the logits of the slots the env's ``slot_mask``
forbids are set to ``-inf`` when acting, in the ratio (the mask is stored with each transition) and in greedy
evaluation, so a masked slot is never chosen; with ``mask=False`` the agent may choose an infeasible slot, which
the env rejects and counts.

Parameters are sampled unbounded from the Gaussian and returned as they are (their log-probability is the score
term); the view clips them to ``[-1, 1]`` when it executes them. Greedy actions are the categorical argmax and
the mean parameters clipped to ``[-1, 1]``. Transitions are grouped by ``stream`` as in lirl-ppo.
"""

from __future__ import annotations

import json
from collections import defaultdict
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import torch
from torch import nn

from cps_lirl.agents.base import adam, config_from_options, gae, mlp
from cps_lirl.agents.checkpoint import as_numpy
from cps_lirl.agents.param import ParamAgent, ParamTransition, param_action
from cps_lirl.options import option

LOG_2PI = float(np.log(2.0 * np.pi))


@dataclass
class HPPOConfig:
    hidden: tuple[int, ...] = option((64, 64), low=1)
    """Hidden widths of the shared trunk (tanh activations)."""
    lr: float = option(3e-4, low=0, low_open=True)
    """Adam learning rate (trunk, both policy heads, log-std and the value head)."""
    gamma: float = option(0.99, low=0, high=1)
    """Discount factor."""
    gae_lambda: float = option(0.95, low=0, high=1)
    """GAE lambda."""
    clip: float = option(0.2, low=0, low_open=True)
    """PPO clip range of both surrogates."""
    epochs: int = option(10, low=1)
    """Optimisation epochs per rollout."""
    minibatch_size: int = option(64, low=1)
    """Minibatch size."""
    rollout_steps: int = option(2048, low=1)
    """Transitions (over all streams) per update."""
    ent_coef_slot: float = option(0.01, low=0)
    """Weight of the categorical entropy bonus."""
    ent_coef_params: float = option(0.001, low=0)
    """Weight of the Gaussian entropy bonus (of the chosen slot's parameters)."""
    vf_coef: float = option(0.5, low=0)
    """Weight of the value regression in the loss."""
    init_log_std: float = option(-0.5, low=-20, high=2)
    """Initial log standard deviation of every slot's parameters (units of the ``[-1, 1]`` box)."""
    max_grad_norm: float = option(0.5, low=0, low_open=True)
    """Gradient clipping (global norm)."""
    reward_scale: float = option(1.0, low=0, low_open=True)
    """Rewards are multiplied by this before learning."""
    mask: bool = option(False)
    """Use the env's slot mask: masked slots get ``-inf`` logits in acting, in the ratio and in greedy evaluation."""


class HybridDist(NamedTuple):
    """The hybrid policy at a batch of states: masked logits ``(N, K)``, means ``(N, K, P)``, log-std ``(K, P)``."""

    logits: torch.Tensor  #: -inf at masked slots
    allowed: torch.Tensor  #: (N, K) bool, the slots the policy may choose
    mean: torch.Tensor
    log_std: torch.Tensor

    def log_prob_slot(self, slot: torch.Tensor) -> torch.Tensor:
        """``log Cat(k | s)`` of the chosen slots ``(N,)``."""
        return torch.log_softmax(self.logits, -1).gather(-1, slot.unsqueeze(-1)).squeeze(-1)

    def log_prob_params(self, slot: torch.Tensor, params: torch.Tensor) -> torch.Tensor:
        """``log N(x_k | mu_k, sigma_k)`` of the chosen slot's row only (``params`` ``(N, K, P)``)."""
        rows = torch.arange(len(slot), device=slot.device)
        x, mu, ls = params[rows, slot], self.mean[rows, slot], self.log_std[slot]
        return (-0.5 * ((x - mu) / ls.exp()).pow(2) - ls - 0.5 * LOG_2PI).sum(-1)

    def entropy_slot(self) -> torch.Tensor:
        logp = torch.log_softmax(self.logits, -1)
        return -(logp.exp() * torch.where(self.allowed, logp, torch.zeros_like(logp))).sum(-1)

    def entropy_params(self, slot: torch.Tensor) -> torch.Tensor:
        """Entropy of the chosen slot's Gaussian (``(N,)``)."""
        return (self.log_std[slot] + 0.5 * (1.0 + LOG_2PI)).sum(-1)


class HybridPolicy(nn.Module):
    """Shared trunk, categorical head over the slots, Gaussian head over every slot's parameters."""

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, hidden: tuple[int, ...], init_log_std: float) -> None:
        super().__init__()
        self.n_slots, self.n_params = n_slots, n_params
        self.trunk = mlp([obs_dim, *hidden], act=nn.Tanh, out_act=nn.Tanh)
        self.logits = nn.Linear(hidden[-1], n_slots)
        self.mean = nn.Linear(hidden[-1], n_slots * n_params)
        self.log_std = nn.Parameter(torch.full((n_slots, n_params), float(init_log_std)))

    def forward(self, obs: torch.Tensor, allowed: torch.Tensor) -> HybridDist:
        return self.dist(self.trunk(obs), allowed)

    def dist(self, feat: torch.Tensor, allowed: torch.Tensor) -> HybridDist:
        logits = self.logits(feat).masked_fill(~allowed, float("-inf"))
        mean = self.mean(feat).view(-1, self.n_slots, self.n_params)
        return HybridDist(logits, allowed, mean, self.log_std)


def clipped_surrogate(logp: torch.Tensor, logp_old: torch.Tensor, adv: torch.Tensor, clip: float) -> torch.Tensor:
    """PPO's clipped surrogate loss ``-mean(min(rho A, clip(rho, 1 - clip, 1 + clip) A))``, ``rho = exp(logp -
    logp_old)``."""
    ratio = (logp - logp_old).exp()
    return -torch.min(ratio * adv, ratio.clamp(1.0 - clip, 1.0 + clip) * adv).mean()


class Rollout(NamedTuple):
    """A rollout ready to learn from (``C`` columns: the reward, and the cost for CPO)."""

    obs: torch.Tensor  #: (N, obs_dim)
    slot: torch.Tensor  #: (N,) int64
    params: torch.Tensor  #: (N, K, P)
    allowed: torch.Tensor  #: (N, K) bool, the slots the policy could choose at obs
    adv: torch.Tensor  #: (N, C) GAE advantages
    ret: torch.Tensor  #: (N, C) value targets (advantage + value)


class HPPOAgent(ParamAgent):
    name = "hppo"
    config_class: type = HPPOConfig

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, seed: int = 0, device: str = "auto",
                 **options: Any) -> None:
        super().__init__(obs_dim, n_slots, n_params, seed, device)
        self.cfg = c = config_from_options(self.config_class, options, f"agent {self.name}")
        torch.manual_seed(seed)
        self.policy = HybridPolicy(obs_dim, self.n_slots, self.n_params, tuple(c.hidden), c.init_log_std)
        self.policy.to(self.device)
        self._build_critic()
        self.gen = torch.Generator(device="cpu").manual_seed(seed)
        self._streams: dict[Any, list[ParamTransition]] = defaultdict(list)
        self._ready: list[list[ParamTransition]] = []
        self._n = 0

    # -- networks --------------------------------------------------------------------------------------
    def _build_critic(self) -> None:
        """HPPO: a value head on the shared trunk, one optimiser for everything."""
        self.value = nn.Linear(self.cfg.hidden[-1], 1).to(self.device)
        self._params = [*self.policy.parameters(), *self.value.parameters()]
        self.opt = adam(self._params, self.cfg.lr)

    def _values(self, obs: torch.Tensor) -> torch.Tensor:
        """The value columns ``(N, C)`` at ``obs`` (HPPO: the reward value)."""
        return self.value(self.policy.trunk(obs))

    def _signals(self, traj: list[ParamTransition]) -> np.ndarray:
        """The per-step signals the value columns estimate (``(T, C)``; HPPO: the scaled reward)."""
        return np.array([[t.reward * self.cfg.reward_scale] for t in traj], np.float32)

    def _allowed(self, mask: Any) -> np.ndarray:
        """The slots the policy may choose ``(K,)``: the mask with ``mask=True``; all of them without the option,
        without a mask, or where the mask allows none (:func:`~cps_lirl.agents.param.masked_argmax`'s rule)."""
        if not self.cfg.mask or mask is None or not np.any(mask):
            return np.ones(self.n_slots, bool)
        return np.asarray(mask, bool).reshape(self.n_slots).copy()

    # -- acting ----------------------------------------------------------------------------------------
    @torch.no_grad()
    def act(self, obs: np.ndarray, explore: bool = True, mask: np.ndarray | None = None) -> dict[str, Any]:
        o = torch.as_tensor(np.asarray(obs, np.float32), device=self.device).unsqueeze(0)
        d = self.policy(o, torch.as_tensor(self._allowed(mask), device=self.device).unsqueeze(0))
        logits, mean = d.logits[0], d.mean[0]
        if not explore:
            return param_action(int(torch.argmax(logits)), np.clip(mean.cpu().numpy(), -1.0, 1.0))
        u = torch.rand(self.n_slots, generator=self.gen).clamp_(1e-12, 1.0 - 1e-7).to(self.device)
        slot = int(torch.argmax(logits - torch.log(-torch.log(u))))  # Gumbel-max: -inf logits are never chosen
        eps = torch.randn((self.n_slots, self.n_params), generator=self.gen).to(self.device)
        return param_action(slot, (mean + d.log_std.exp() * eps).cpu().numpy())  # unbounded; the view clips

    # -- rollouts --------------------------------------------------------------------------------------
    def observe(self, t: ParamTransition, stream: Any = 0) -> None:  # type: ignore[override]
        self._streams[stream].append(t)
        self._n += 1
        self.steps += 1
        if t.terminated or t.truncated:
            self._ready.append(self._streams.pop(stream))
        if self._n >= self.cfg.rollout_steps:
            # cut open trajectories: they bootstrap from the value of their last next_obs
            self._ready.extend(self._streams.values())
            self._streams = defaultdict(list)
            self.update()

    def _rollout(self) -> Rollout:
        """The ready trajectories as tensors with their advantages and value targets; the queue is emptied."""
        c, dev = self.cfg, self.device
        obs, slot, params, allowed, adv, ret = [], [], [], [], [], []
        for traj in self._ready:
            o = np.stack([t.obs for t in traj]).astype(np.float32)
            o2 = np.stack([t.next_obs for t in traj]).astype(np.float32)
            with torch.no_grad():
                v = self._values(torch.as_tensor(o, device=dev)).cpu().numpy()
                v2 = self._values(torch.as_tensor(o2, device=dev)).cpu().numpy()
            term = np.array([[float(t.terminated)] for t in traj], np.float32)
            a = gae(self._signals(traj), v, v2, term, c.gamma, c.gae_lambda)
            obs.append(o)
            slot.append(np.array([t.slot for t in traj], np.int64))
            params.append(np.stack([np.asarray(t.params, np.float32).reshape(self.n_slots, self.n_params)
                                    for t in traj]))
            allowed.append(np.stack([self._allowed(t.mask) for t in traj]))
            adv.append(a)
            ret.append(a + v)
        self._ready, self._n = [], 0
        f = lambda xs: torch.as_tensor(np.concatenate(xs), device=dev)  # noqa: E731
        return Rollout(f(obs), f(slot), f(params), f(allowed), f(adv), f(ret))

    # -- learning --------------------------------------------------------------------------------------
    def losses(self, b: Rollout, logp_old_slot: torch.Tensor, logp_old_params: torch.Tensor,
               adv: torch.Tensor) -> dict[str, torch.Tensor]:
        """HPPO's loss terms on a (mini)batch: the two clipped surrogates, the value regression, the entropies."""
        c = self.cfg
        feat = self.policy.trunk(b.obs)
        d = self.policy.dist(feat, b.allowed)
        loss_d = clipped_surrogate(d.log_prob_slot(b.slot), logp_old_slot, adv, c.clip)
        loss_c = clipped_surrogate(d.log_prob_params(b.slot, b.params), logp_old_params, adv, c.clip)
        vloss = (self.value(feat).squeeze(-1) - b.ret[:, 0]).pow(2).mean()
        ent_d, ent_c = d.entropy_slot().mean(), d.entropy_params(b.slot).mean()
        total = loss_d + loss_c + c.vf_coef * vloss - c.ent_coef_slot * ent_d - c.ent_coef_params * ent_c
        return {"total": total, "slot": loss_d, "params": loss_c, "value": vloss, "entropy_slot": ent_d,
                "entropy_params": ent_c}

    def update(self) -> dict[str, float]:
        c = self.cfg
        b = self._rollout()
        with torch.no_grad():
            d = self.policy(b.obs, b.allowed)
            old_d, old_c = d.log_prob_slot(b.slot), d.log_prob_params(b.slot, b.params)
        adv = b.adv[:, 0]
        adv = (adv - adv.mean()) / (adv.std() + 1e-8) if len(adv) > 1 else adv
        n, out = len(adv), {}
        for _ in range(c.epochs):
            perm = torch.as_tensor(self.rng.permutation(n), device=self.device)
            for lo in range(0, n, c.minibatch_size):
                idx = perm[lo:lo + c.minibatch_size]
                mb = Rollout(*(x[idx] for x in b))
                terms = self.losses(mb, old_d[idx], old_c[idx], adv[idx])
                self.opt.zero_grad()
                terms["total"].backward()
                nn.utils.clip_grad_norm_(self._params, c.max_grad_norm)
                self.opt.step()
                out = {f"losses/{k}": v.item() for k, v in terms.items()}
        self.last_losses = out
        return out

    # -- checkpoints -----------------------------------------------------------------------------------
    def state_dict(self) -> dict[str, Any]:
        return {"policy": self.policy.state_dict(), "value": self.value.state_dict(), "opt": self.opt.state_dict(),
                "gen": self.gen.get_state(), "pending": self._encode_pending()}

    def load_state_dict(self, st: dict[str, Any]) -> None:
        self.policy.load_state_dict(st["policy"])
        self.value.load_state_dict(st["value"])
        self.opt.load_state_dict(st["opt"])
        self._load_common(st)

    def _load_common(self, st: dict[str, Any]) -> None:
        self.gen.set_state(torch.as_tensor(st["gen"]).cpu())
        self._decode_pending(st["pending"])

    def _encode_pending(self) -> dict[str, Any]:
        """Trajectories not yet learned from, as tensors (``ready`` ones first, then one per stream)."""
        trajs = [*self._ready, *self._streams.values()]
        flat = [t for traj in trajs for t in traj]
        K, P, D = self.n_slots, self.n_params, self.obs_dim

        def rows(key: str, shape: tuple[int, ...], dtype: Any) -> torch.Tensor:
            vals = [getattr(t, key) for t in flat]
            vals = [np.zeros(shape, dtype) if v is None else np.asarray(v, dtype).reshape(shape) for v in vals]
            return torch.from_numpy(np.stack(vals) if vals else np.zeros((0, *shape), dtype))

        return {"n": int(self._n), "n_ready": len(self._ready), "keys": [json.dumps(k) for k in self._streams],
                "lengths": torch.tensor([len(traj) for traj in trajs], dtype=torch.int64),
                "obs": rows("obs", (D,), np.float32), "next_obs": rows("next_obs", (D,), np.float32),
                "params": rows("params", (K, P), np.float32), "mask": rows("mask", (K,), np.bool_),
                "next_mask": rows("next_mask", (K,), np.bool_),
                "has_mask": torch.tensor([t.mask is not None for t in flat], dtype=torch.bool),
                "has_next_mask": torch.tensor([t.next_mask is not None for t in flat], dtype=torch.bool),
                "slot": torch.tensor([int(t.slot) for t in flat], dtype=torch.int64),
                "reward": torch.tensor([float(t.reward) for t in flat], dtype=torch.float64),
                "cost": torch.tensor([float(t.cost) for t in flat], dtype=torch.float64),
                "terminated": torch.tensor([bool(t.terminated) for t in flat], dtype=torch.bool),
                "truncated": torch.tensor([bool(t.truncated) for t in flat], dtype=torch.bool)}

    def _decode_pending(self, p: dict[str, Any]) -> None:
        col = {k: as_numpy(v) for k, v in p.items() if isinstance(v, torch.Tensor)}
        trajs, i = [], 0
        for length in col["lengths"].tolist():
            trajs.append([ParamTransition(col["obs"][j], int(col["slot"][j]), col["params"][j], float(col["reward"][j]),
                                          col["next_obs"][j], bool(col["terminated"][j]), bool(col["truncated"][j]),
                                          float(col["cost"][j]), col["mask"][j] if col["has_mask"][j] else None,
                                          col["next_mask"][j] if col["has_next_mask"][j] else None)
                          for j in range(i, i + int(length))])
            i += int(length)
        n_ready, keys = int(p["n_ready"]), [_key(json.loads(k)) for k in p["keys"]]
        if len(keys) != len(trajs) - n_ready:
            raise ValueError(f"pending: {len(keys)} stream ids for {len(trajs) - n_ready} open trajectories")
        self._ready, self._n = trajs[:n_ready], int(p["n"])
        self._streams = defaultdict(list, zip(keys, trajs[n_ready:]))


def _key(x: Any) -> Any:
    """A stream id read back from JSON (lists were tuples)."""
    return tuple(_key(v) for v in x) if isinstance(x, list) else x
