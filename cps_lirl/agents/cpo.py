"""cpo: Constrained Policy Optimization (Achiam et al. 2017) on HPPO's hybrid policy.

A thin layer over :mod:`cps_lirl.agents.hppo`: the same policy network (trunk, categorical slot head, Gaussian
parameter head of the chosen slot), the same acting, masking and rollout code; what changes is the update.

* A separate critic with two outputs estimates the reward value and the cost value (the cost of a step is the
  checker's violation count, ``ParamTransition.cost``); GAE(lambda) gives reward and cost advantages, and both
  outputs are fitted by regression on their returns after the policy step.
* The policy step solves CPO's linearised problem in the trust region
  ``max g.x  s.t.  c + b.x <= 0,  1/2 x'Hx <= delta``: ``g`` is the gradient of the reward surrogate
  ``mean(rho A)``, ``b`` the gradient of the cost surrogate ``T * mean(rho A_C)`` (``T``: steps per episode, so
  that it is a change of the per-episode cost), ``c = J_C - d`` the rollout's mean episode cost minus
  ``cost_limit``, ``H`` the Fisher matrix of the hybrid policy's KL. ``rho`` is the ratio of the joint
  ``pi(k, x_k | s)`` and the KL is that of the joint as well: the categorical KL plus the old policy's expectation
  over slots of each slot's Gaussian KL (the chain rule). ``H^-1 g`` and ``H^-1 b`` by conjugate gradient on
  Fisher-vector products; the dual's closed-form cases (:func:`cpo_direction`) as in the paper's appendix (and
  omnisafe's ``cpo.py``): 4 no cost gradient and feasible, 3 the whole trust region feasible (a TRPO step),
  2 and 1 the constraint's boundary cuts the trust region (the step with multipliers ``lambda``, ``nu``), 0 no
  feasible point in the trust region (the recovery step that only decreases the cost).
* A backtracking line search (:func:`line_search`) takes the largest ``decay**i`` fraction of the step whose
  reward surrogate does not get worse (cases 2-4; not asked of a recovery), whose cost surrogate rises by at
  most the slack ``max(-c, 0)`` (so in recovery it must not rise) and whose KL is at most ``target_kl``; none
  found: no step.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Callable, NamedTuple

import numpy as np
import torch
from torch import nn
from torch.nn.utils import parameters_to_vector, vector_to_parameters

from cps_lirl.agents.base import adam, mlp
from cps_lirl.agents.hppo import HPPOAgent, HybridDist, Rollout, _key
from cps_lirl.agents.param import ParamTransition
from cps_lirl.options import option


@dataclass
class CPOConfig:
    hidden: tuple[int, ...] = option((64, 64), low=1)
    """Hidden widths of the policy trunk and of the critic (tanh activations)."""
    gamma: float = option(0.99, low=0, high=1)
    """Discount factor (reward and cost)."""
    gae_lambda: float = option(0.95, low=0, high=1)
    """GAE lambda (reward and cost)."""
    rollout_steps: int = option(2048, low=1)
    """Transitions (over all streams) per update."""
    cost_limit: float = option(0.0, low=0)
    """Per-episode cost limit ``d`` (violations per episode); 0: the plant must not violate."""
    target_kl: float = option(0.01, low=0, low_open=True)
    """Trust region: the largest mean KL between the old and the new policy a step may reach."""
    cg_iters: int = option(10, low=1)
    """Conjugate gradient iterations for ``H^-1 g`` and ``H^-1 b``."""
    cg_damping: float = option(0.1, low=0)
    """Damping added to the Fisher-vector product (``(H + damping I) v``)."""
    line_search_steps: int = option(15, low=1)
    """Backtracking steps of the line search."""
    line_search_decay: float = option(0.8, low=0, high=1, low_open=True, high_open=True)
    """Factor by which the step shrinks at each backtracking step."""
    critic_lr: float = option(1e-3, low=0, low_open=True)
    """Adam learning rate of the reward and cost critic."""
    critic_epochs: int = option(10, low=1)
    """Epochs of critic regression per rollout."""
    minibatch_size: int = option(64, low=1)
    """Minibatch size of the critic regression."""
    init_log_std: float = option(-0.5, low=-20, high=2)
    """Initial log standard deviation of every slot's parameters (units of the ``[-1, 1]`` box)."""
    reward_scale: float = option(1.0, low=0, low_open=True)
    """Rewards are multiplied by this before learning (costs are not)."""
    mask: bool = option(False)
    """Use the env's slot mask: masked slots get ``-inf`` logits in acting, in the ratio and in greedy evaluation."""


def conjugate_gradient(avp: Callable[[torch.Tensor], torch.Tensor], b: torch.Tensor, iters: int,
                       tol: float = 1e-10) -> torch.Tensor:
    """``x`` with ``A x = b`` for a symmetric positive definite ``A`` given by its products ``avp(v) = A v``."""
    x = torch.zeros_like(b)
    r, p = b.clone(), b.clone()
    rr = r.dot(r)
    for _ in range(iters):
        if rr <= tol:
            break
        ap = avp(p)
        alpha = rr / p.dot(ap)
        x = x + alpha * p
        r = r - alpha * ap
        rr_new = r.dot(r)
        p = r + (rr_new / rr) * p
        rr = rr_new
    return x


class CPOStep(NamedTuple):
    """The solution of CPO's linearised problem: the full step and how it was found."""

    direction: torch.Tensor
    case: int  #: 0 infeasible recovery, 1-2 constraint cuts the trust region, 3 all feasible, 4 no cost gradient
    lam: float  #: multiplier of the trust region
    nu: float  #: multiplier of the cost constraint


def cpo_direction(hvp: Callable[[torch.Tensor], torch.Tensor], g: torch.Tensor, b: torch.Tensor, c: float,
                  target_kl: float, cg_iters: int) -> CPOStep:
    """The step of ``max g.x s.t. c + b.x <= 0, 1/2 x'Hx <= target_kl`` (``H`` through ``hvp``), by its dual.

    With ``x = H^-1 g``, ``p = H^-1 b``, ``q = g'H^-1 g``, ``r = g'H^-1 b``, ``s = b'H^-1 b``,
    ``A = q - r^2/s``, ``B = 2 delta - c^2/s``: the cases of the CPO paper's appendix (see the module docstring);
    in cases 1-2 ``lambda`` is the better of the two projected stationary points of the dual
    ``-(q - 2 r nu + s nu^2) / (2 lambda) + nu c - lambda delta`` and ``nu = max(lambda c + r, 0) / s``, the step
    ``(x - nu p) / lambda`` (where ``nu > 0`` the step ends on the cost boundary, ``c + b.step = 0``); in case 0
    ``-sqrt(2 delta / s) p``. Written for the *reward* gradient ``g``: the paper and the authors' code write ``r``
    of the *loss* gradient, hence ``+r`` where they have ``-r``.
    """
    eps, delta = 1e-8, float(target_kl)
    x = conjugate_gradient(hvp, g, cg_iters)
    q = float(x.dot(hvp(x)).clamp_min(0.0))
    if float(b.dot(b)) <= 1e-6 and c <= 0:  # no cost gradient, feasible: all of the trust region is feasible
        return CPOStep(float(np.sqrt(2 * delta / (q + eps))) * x, 4, float(np.sqrt(q / (2 * delta))), 0.0)
    p = conjugate_gradient(hvp, b, cg_iters)
    r, s = float(g.dot(p)), float(b.dot(p))
    A, B = q - r * r / (s + eps), 2 * delta - c * c / (s + eps)
    if c < 0 and B < 0:  # the half-space contains the trust region
        case = 3
    elif c < 0 <= B:
        case = 2
    elif c >= 0 and B >= 0:
        case = 1
    else:
        case = 0
    if case == 3:
        return CPOStep(float(np.sqrt(2 * delta / (q + eps))) * x, 3, float(np.sqrt(q / (2 * delta))), 0.0)
    if case == 0:
        nu = float(np.sqrt(2 * delta / (s + eps)))
        return CPOStep(-nu * p, 0, 0.0, nu)
    # nu > 0 exactly where lambda c + r > 0: lambda below (c < 0) or above (c >= 0) the split -r / c
    split = -r / (c + eps) if c >= 0 else -r / c
    lam_a, lam_b = float(np.sqrt(max(A, 0.0) / B)) if B > 0 else np.inf, float(np.sqrt(q / (2 * delta)))
    if c < 0:
        lam_a, lam_b = float(np.clip(lam_a, 0.0, max(split, 0.0))), max(lam_b, split)
    else:
        lam_a, lam_b = max(lam_a, split), float(np.clip(lam_b, 0.0, max(split, 0.0)))
    f_a = -0.5 * (A / (lam_a + eps) + B * lam_a) + r * c / (s + eps)
    f_b = -0.5 * (q / (lam_b + eps) + 2 * delta * lam_b)
    lam = lam_a if f_a >= f_b else lam_b
    nu = max(lam * c + r, 0.0) / (s + eps)
    return CPOStep((x - nu * p) / (lam + eps), case, float(lam), float(nu))


class Trial(NamedTuple):
    """A candidate step evaluated by the line search."""

    reward_gain: float  #: reward surrogate after minus before (must be >= 0 outside recovery)
    cost_rise: float  #: cost surrogate after minus before (must be <= max(-c, 0))
    kl: float  #: mean KL(old || new)


def line_search(evaluate: Callable[[float], Trial], case: int, c: float, target_kl: float, steps: int,
                decay: float) -> tuple[float, int]:
    """The largest fraction ``decay**i`` (``i < steps``) of the step that passes CPO's tests, and ``i + 1``;
    ``(0.0, 0)`` where none does. ``evaluate(frac)`` scores the policy moved by ``frac`` times the step."""
    frac = 1.0
    for i in range(steps):
        t = evaluate(frac)
        ok = (np.isfinite(t.kl) and np.isfinite(t.reward_gain) and np.isfinite(t.cost_rise)
              and (case <= 1 or t.reward_gain >= 0.0) and t.cost_rise <= max(-c, 0.0) and t.kl <= target_kl)
        if ok:
            return frac, i + 1
        frac *= decay
    return 0.0, 0


def hybrid_kl(old: HybridDist, new: HybridDist) -> torch.Tensor:
    """KL(old || new) of the joint ``pi(k, x_k | s)`` per state (the chain rule): the categorical KL plus
    ``sum_k pi_old(k) KL(N_old,k || N_new,k)``."""
    lp_old, lp_new = torch.log_softmax(old.logits, -1), torch.log_softmax(new.logits, -1)
    p_old = lp_old.exp()
    kl_cat = (p_old * torch.where(old.allowed, lp_old - lp_new, torch.zeros_like(lp_old))).sum(-1)
    ls_o, ls_n = old.log_std.unsqueeze(0), new.log_std.unsqueeze(0)
    kl_gauss = (ls_n - ls_o + ((2 * ls_o).exp() + (old.mean - new.mean).pow(2)) / (2 * (2 * ls_n).exp()) - 0.5).sum(-1)
    return kl_cat + (p_old * kl_gauss).sum(-1)


class CPOAgent(HPPOAgent):
    name = "cpo"
    config_class = CPOConfig

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, seed: int = 0, device: str = "auto",
                 **options: Any) -> None:
        super().__init__(obs_dim, n_slots, n_params, seed, device, **options)
        self._ep_cost: dict[Any, float] = {}  # per stream: cost and length of the episode so far
        self._ep_len: dict[Any, int] = {}
        self._done_costs: list[float] = []  # finished episodes of this rollout
        self._done_lens: list[int] = []
        self._horizon = 0.0  # mean episode length last seen (0: none finished yet)
        self._rollout_cost = 0.0  # total cost of the rollout being learned from

    def _build_critic(self) -> None:
        """A separate critic: reward value and cost value, fitted by regression."""
        self.critic = mlp([self.obs_dim, *self.cfg.hidden, 2], act=nn.Tanh).to(self.device)
        self.opt = adam(self.critic.parameters(), self.cfg.critic_lr)

    def _values(self, obs: torch.Tensor) -> torch.Tensor:
        return self.critic(obs)

    def _signals(self, traj: list[ParamTransition]) -> np.ndarray:
        return np.array([[t.reward * self.cfg.reward_scale, t.cost] for t in traj], np.float32)

    def observe(self, t: ParamTransition, stream: Any = 0) -> None:  # type: ignore[override]
        self._ep_cost[stream] = self._ep_cost.get(stream, 0.0) + float(t.cost)
        self._ep_len[stream] = self._ep_len.get(stream, 0) + 1
        if t.terminated or t.truncated:
            self._done_costs.append(self._ep_cost.pop(stream))
            self._done_lens.append(self._ep_len.pop(stream))
        super().observe(t, stream)

    def _episode_cost(self, b: Rollout) -> tuple[float, float]:
        """``(J_C, T)``: the rollout's mean episode cost and steps per episode (finished episodes; without one,
        the rollout's cost per step times the last known episode length, or the rollout's length)."""
        n = max(len(b.obs), 1)
        if self._done_lens:
            self._horizon = float(np.mean(self._done_lens))
        T = self._horizon if self._horizon > 0 else float(n)
        jc = float(np.mean(self._done_costs)) if self._done_costs else self._rollout_cost / n * T
        self._done_costs, self._done_lens = [], []
        return jc, T

    def _rollout(self) -> Rollout:
        self._rollout_cost = sum(float(t.cost) for traj in self._ready for t in traj)
        return super()._rollout()

    def update(self) -> dict[str, float]:
        c = self.cfg
        b = self._rollout()
        jc, T = self._episode_cost(b)
        viol = jc - c.cost_limit
        params = list(self.policy.parameters())
        with torch.no_grad():
            old = self.policy(b.obs, b.allowed)
            old = HybridDist(old.logits.clone(), old.allowed, old.mean.clone(), old.log_std.detach().clone())
            logp_old = old.log_prob_slot(b.slot) + old.log_prob_params(b.slot, b.params)
        adv_r, adv_c = b.adv[:, 0], b.adv[:, 1]
        adv_r = (adv_r - adv_r.mean()) / (adv_r.std() + 1e-8) if len(adv_r) > 1 else adv_r
        adv_c = adv_c - adv_c.mean()

        def surrogates() -> tuple[torch.Tensor, torch.Tensor, HybridDist]:
            d = self.policy(b.obs, b.allowed)
            ratio = (d.log_prob_slot(b.slot) + d.log_prob_params(b.slot, b.params) - logp_old).exp()
            return (ratio * adv_r).mean(), T * (ratio * adv_c).mean(), d

        def hvp(v: torch.Tensor) -> torch.Tensor:
            kl = hybrid_kl(old, self.policy(b.obs, b.allowed)).mean()
            grads = parameters_to_vector(torch.autograd.grad(kl, params, create_graph=True))
            return parameters_to_vector(torch.autograd.grad(grads.dot(v), params)) + c.cg_damping * v

        sur_r, sur_c, _ = surrogates()
        g = parameters_to_vector(torch.autograd.grad(sur_r, params, retain_graph=True))
        bg = parameters_to_vector(torch.autograd.grad(sur_c, params))
        r0, c0 = float(sur_r.detach()), float(sur_c.detach())
        step = cpo_direction(hvp, g, bg, viol, c.target_kl, c.cg_iters)
        theta_old = parameters_to_vector(params).detach().clone()

        def evaluate(frac: float) -> Trial:
            vector_to_parameters(theta_old + frac * step.direction, params)
            with torch.no_grad():
                r2, c2, d = surrogates()
                kl = hybrid_kl(old, d).mean()
            return Trial(float(r2) - r0, float(c2) - c0, float(kl))

        frac, accepted = line_search(evaluate, step.case, viol, c.target_kl, c.line_search_steps, c.line_search_decay)
        final = evaluate(frac)  # leaves the policy at the accepted step
        vloss = self._fit_critic(b)
        self.last_losses = {"losses/reward_gain": final.reward_gain, "losses/cost_rise": final.cost_rise,
                            "losses/value": vloss, "losses/kl": final.kl, "cost/episode_estimate": jc,
                            "cost/violation": viol, "charts/cpo_case": float(step.case),
                            "charts/cpo_lambda": step.lam, "charts/cpo_nu": step.nu,
                            "charts/line_search_step": float(accepted)}
        return self.last_losses

    def _fit_critic(self, b: Rollout) -> float:
        c, n, loss = self.cfg, len(b.obs), torch.zeros(())
        for _ in range(c.critic_epochs):
            perm = torch.as_tensor(self.rng.permutation(n), device=self.device)
            for lo in range(0, n, c.minibatch_size):
                idx = perm[lo:lo + c.minibatch_size]
                loss = (self.critic(b.obs[idx]) - b.ret[idx]).pow(2).mean()
                self.opt.zero_grad()
                loss.backward()
                self.opt.step()
        return float(loss.detach())

    # -- checkpoints -----------------------------------------------------------------------------------
    def state_dict(self) -> dict[str, Any]:
        keys = list(self._ep_cost)
        return {"policy": self.policy.state_dict(), "critic": self.critic.state_dict(), "opt": self.opt.state_dict(),
                "gen": self.gen.get_state(), "pending": self._encode_pending(),
                "episodes": {"keys": [json.dumps(k) for k in keys], "cost": [float(self._ep_cost[k]) for k in keys],
                             "length": [int(self._ep_len[k]) for k in keys], "done_costs": list(self._done_costs),
                             "done_lens": list(self._done_lens), "horizon": float(self._horizon)}}

    def load_state_dict(self, st: dict[str, Any]) -> None:
        self.policy.load_state_dict(st["policy"])
        self.critic.load_state_dict(st["critic"])
        self.opt.load_state_dict(st["opt"])
        self._load_common(st)
        e = st["episodes"]
        keys = [_key(json.loads(k)) for k in e["keys"]]
        self._ep_cost = {k: float(v) for k, v in zip(keys, e["cost"])}
        self._ep_len = {k: int(v) for k, v in zip(keys, e["length"])}
        self._done_costs = [float(v) for v in e["done_costs"]]
        self._done_lens = [int(v) for v in e["done_lens"]]
        self._horizon = float(e["horizon"])
