"""pdqn and mp-dqn: Q-learning over a discrete slot with continuous parameters, on the parameterised view.

P-DQN (Xiong et al. 2018) learns two networks:

* ``Q(s, x) -> (K,)``: one value per slot ``k``, given the parameters ``x`` of *all* slots (``K * P`` inputs);
* ``x(s) -> (K * P,)``: every slot's parameters, in ``[-1, 1]`` (the view maps them onto each slot's box).

The Q-network is fitted to ``r + gamma * max_k Q'(s', x'(s'))[k]`` (target networks ``Q'``, ``x'``, MSE, gradient
norm clipped). The parameter network ascends ``sum_k Q(s, x(s))[k]``, as the authors' code does; its gradient
with respect to ``x`` is *inverted* (Hausknecht and Stone 2016, :func:`invert_gradients`) instead of squashing
``x``: scaled by the room left to the bound it moves towards, and reversed once it has passed the bound, so
the outputs stay in ``[-1, 1]`` without a tanh. Exploration: epsilon-greedy over slots, epsilon annealed
linearly from ``epsilon_start`` to ``epsilon_final`` over ``epsilon_episodes`` episodes (counted from the
transitions that end one), and Ornstein-Uhlenbeck noise added to the chosen slot's parameters.

MP-DQN (Bester, James and Konidaris 2019) is P-DQN with a multi-pass Q-network (:class:`MultiPassQNet`): the
state is evaluated in ``K`` copies, copy ``k`` with only slot ``k``'s parameters (the others zeroed), and
``Q_k`` is read from copy ``k``'s output, so one slot's parameters cannot change another slot's value.

With ``mask=True`` the slot mask of the view excludes the infeasible slots in acting (the epsilon draw and the
greedy choice), in the target's max and in greedy evaluation.

Update rules and defaults follow cycraig/MP-DQN (``agents/pdqn.py``, ``agents/pdqn_multipass.py``,
``run_platform_pdqn.py``): hidden layers 128, learning rates 1e-3 (Q) and 1e-4 (parameters), batch 128,
gamma 0.9, Polyak factors 0.1 (Q) and 0.001 (parameters), replay 10,000, updates from 500 transitions,
epsilon 1.0 -> 0.01 over 1,000 episodes, OU noise theta 0.15, sigma 1e-4, gradient norm clip 10; Kaiming
initialisation, the parameter network's output layer drawn from N(0, 1e-4) and a fixed offset (the authors'
frozen pass-through layer, ``init_params``) where the parameters start.

Checked line by line against those files on 2026-12-18 (Platform sanity check, docs/experiments.md): the
Q-network (Kaiming hidden layers, PyTorch's default output weights, zero biases; multi-pass as
``MultiPassQActor``), the parameter network (output N(0, 1e-4), the frozen offset), the MSE TD loss on
``(s, k, x)`` with the target networks' max, the un-indexed sum-over-slots parameter objective with inverted
gradients (``indexed``, ``weighted``, ``zero_index_gradients`` all off in ``run_platform_pdqn.py``), the update
order (Q step, parameter step, then both Polyak steps), updates from ``max(batch, 500)`` transitions, replay
sampled with replacement, epsilon stepped per finished episode, and ``use_ornstein_noise=True`` (so a random
slot keeps the network's parameters, plus OU noise on the chosen slot only) match. :meth:`PDQNAgent.act`
returns the parameters unclipped, as the authors' ``act`` does (``agents/pdqn.py``: the noise added, no clip):
the replay stores them so, and the view clips them into ``[-1, 1]`` on execution (``slot_params``) as
gym-platform clips them (``np.clip(param, PARAMETERS_MIN, PARAMETERS_MAX)``); before 2026-12-18 they were
clipped before they were stored. The other deviation found was on the env side: the authors' agents see
Platform's state in [-1, 1] (``ScaledStateWrapper``), now the Platform env's default. The numbers are in
docs/experiments.md.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from torch import nn

from cps_lirl.agents.base import adam, config_from_options, mlp, soft_update
from cps_lirl.agents.checkpoint import as_numpy
from cps_lirl.agents.param import ParamAgent, ParamBatch, ParamReplayBuffer, ParamTransition, masked_argmax, param_action
from cps_lirl.errors import ConfigError
from cps_lirl.options import option


@dataclass
class PDQNConfig:
    q_hidden: tuple[int, ...] = option((128,), low=1)
    """Hidden layer widths of the Q-network."""
    param_hidden: tuple[int, ...] = option((128,), low=1)
    """Hidden layer widths of the parameter network."""
    lr_q: float = option(1e-3, low=0, low_open=True)
    """Learning rate of the Q-network."""
    lr_params: float = option(1e-4, low=0, low_open=True)
    """Learning rate of the parameter network."""
    gamma: float = option(0.9, low=0, high=1)
    """Discount factor."""
    tau_q: float = option(0.1, low=0, high=1, low_open=True)
    """Polyak factor of the target Q-network."""
    tau_params: float = option(0.001, low=0, high=1, low_open=True)
    """Polyak factor of the target parameter network."""
    batch_size: int = option(128, low=1)
    """Minibatch size."""
    buffer_size: int = option(10_000, low=1)
    """Replay buffer capacity (transitions)."""
    learning_starts: int = option(500, low=0)
    """Transitions collected before the first update (and at least one batch)."""
    epsilon_start: float = option(1.0, low=0, high=1)
    """Probability of a uniformly random slot in the first episode."""
    epsilon_final: float = option(0.01, low=0, high=1)
    """Probability of a random slot once annealed."""
    epsilon_episodes: int = option(1000, low=0)
    """Episodes over which epsilon falls linearly from ``epsilon_start`` to ``epsilon_final``."""
    ou_theta: float = option(0.15, low=0, high=1)
    """Mean reversion of the Ornstein-Uhlenbeck parameter noise per step."""
    ou_sigma: float = option(1e-4, low=0)
    """Scale of the OU noise's increments (parameter units of [-1, 1]); 0 turns the noise off."""
    inverting_gradients: bool = option(True)
    """Invert the parameter gradient at the bounds (Hausknecht and Stone 2016); off: the raw gradient."""
    clip_grad: float = option(10.0, low=0)
    """Gradient norm clip of both networks (0: none)."""
    param_out_std: float = option(1e-4, low=0)
    """Std of the parameter network's output weights at the start (0: zeros): it starts near ``init_params``."""
    init_params: tuple[float, ...] = option((), low=-1, high=1)
    """Where the parameters start: ``K * P`` values in [-1, 1] (slot by slot), the fixed offset of the parameter
    network's output (the authors' frozen pass-through bias); empty: 0 (every slot's box centre)."""
    mask: bool = option(False)
    """Use the slot mask: never choose a masked slot in acting, in the target's max or in evaluation."""


@dataclass
class MPDQNConfig(PDQNConfig):
    """MP-DQN's options: P-DQN's, the Q-network evaluated in one pass per slot (:class:`MultiPassQNet`)."""


def invert_gradients(grad: torch.Tensor, x: torch.Tensor, lo: float = -1.0, hi: float = 1.0) -> torch.Tensor:
    """Hausknecht and Stone's inverting gradients for parameters bounded in ``[lo, hi]``.

    ``grad`` is the ascent direction ``dQ/dx``. Where it would increase ``x`` it is scaled by
    ``(hi - x) / (hi - lo)``, where it would decrease ``x`` by ``(x - lo) / (hi - lo)``: it vanishes at the bound
    it moves towards and changes sign beyond it, pushing ``x`` back inside.
    """
    span = hi - lo
    return torch.where(grad > 0, grad * (hi - x) / span, grad * (x - lo) / span)


def _kaiming(net: nn.Sequential, out_std: float | None) -> nn.Sequential:
    """The authors' initialisation: hidden layers Kaiming normal (ReLU), zero biases; the output layer's weights
    from N(0, out_std) (0: zeros; None: PyTorch's default), its bias zero."""
    linears = [m for m in net.modules() if isinstance(m, nn.Linear)]
    with torch.no_grad():
        for lin in linears[:-1]:
            nn.init.kaiming_normal_(lin.weight, nonlinearity="relu")
            nn.init.zeros_(lin.bias)
        if out_std is not None:
            if out_std > 0:
                nn.init.normal_(linears[-1].weight, std=out_std)
            else:
                nn.init.zeros_(linears[-1].weight)
        nn.init.zeros_(linears[-1].bias)
    return net


class QNet(nn.Module):
    """``Q(s, x) -> (B, K)``: the state and every slot's parameters in one input."""

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, hidden: tuple[int, ...]) -> None:
        super().__init__()
        self.obs_dim, self.n_slots, self.n_params = obs_dim, n_slots, n_params
        self.net = _kaiming(mlp([obs_dim + n_slots * n_params, *hidden, n_slots]), None)

    def forward(self, obs: torch.Tensor, params: torch.Tensor) -> torch.Tensor:
        return self.net(torch.cat([obs, params], dim=-1))


class MultiPassQNet(QNet):
    """MP-DQN's Q-network: ``K`` passes of the same network, pass ``k`` sees only slot ``k``'s parameters.

    The passes run as one batch of ``K * B`` rows; ``Q[:, k]`` is output ``k`` of pass ``k``.
    """

    def forward(self, obs: torch.Tensor, params: torch.Tensor) -> torch.Tensor:
        B, K, P = obs.shape[0], self.n_slots, self.n_params
        own = torch.eye(K, dtype=params.dtype, device=params.device).repeat_interleave(P, dim=1)  # (K, K*P)
        x = (params.unsqueeze(0) * own.unsqueeze(1)).reshape(K * B, K * P)  # copy k: slot k's parameters only
        q_all = self.net(torch.cat([obs.repeat(K, 1), x], dim=-1)).reshape(K, B, K)
        return torch.diagonal(q_all, dim1=0, dim2=2)  # (B, K): [b, k] = q_all[k, b, k]


class ParamNet(nn.Module):
    """``x(s) -> (B, K * P)``: every slot's parameters, plus a fixed ``offset`` (where they start)."""

    def __init__(self, obs_dim: int, out_dim: int, hidden: tuple[int, ...], out_std: float,
                 offset: np.ndarray) -> None:
        super().__init__()
        self.net = _kaiming(mlp([obs_dim, *hidden, out_dim]), out_std)
        self.register_buffer("offset", torch.as_tensor(np.asarray(offset, np.float32).reshape(out_dim)))

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(obs) + self.offset


class PDQNAgent(ParamAgent):
    name = "pdqn"
    config_class: type = PDQNConfig
    q_class: type[QNet] = QNet

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, seed: int = 0, device: str = "auto",
                 **options: Any) -> None:
        super().__init__(obs_dim, n_slots, n_params, seed, device)
        self.cfg = c = config_from_options(self.config_class, options, f"agent {self.name}")
        KP = self.n_slots * self.n_params
        if c.init_params and len(c.init_params) != KP:
            raise ConfigError(f"agent {self.name}", "init_params", f"has {len(c.init_params)} values",
                              f"{KP} values in [-1, 1] ({self.n_slots} slots x {self.n_params} parameters), or none")
        if c.epsilon_final > c.epsilon_start:
            raise ConfigError(f"agent {self.name}", "epsilon_final", f"is {c.epsilon_final} > epsilon_start "
                              f"{c.epsilon_start}", "a number <= epsilon_start")
        offset = np.asarray(c.init_params, np.float32) if c.init_params else np.zeros(KP, np.float32)
        torch.manual_seed(seed)
        self.q = self.q_class(obs_dim, self.n_slots, self.n_params, c.q_hidden).to(self.device)
        self.q_t = self.q_class(obs_dim, self.n_slots, self.n_params, c.q_hidden).to(self.device)
        self.param = ParamNet(obs_dim, KP, c.param_hidden, c.param_out_std, offset).to(self.device)
        self.param_t = ParamNet(obs_dim, KP, c.param_hidden, c.param_out_std, offset).to(self.device)
        self.q_t.load_state_dict(self.q.state_dict())
        self.param_t.load_state_dict(self.param.state_dict())
        self.opt_q = adam(self.q.parameters(), c.lr_q)
        self.opt_p = adam(self.param.parameters(), c.lr_params)
        self.buffer = ParamReplayBuffer(obs_dim, self.n_slots, self.n_params, c.buffer_size)
        self.episodes = 0
        self.n_updates = 0
        self._ou = np.zeros(KP)  # the OU process of every slot's parameters (never reset, as the authors')

    # -- acting ----------------------------------------------------------------------------------------
    @property
    def epsilon(self) -> float:
        c = self.cfg
        frac = min(self.episodes / c.epsilon_episodes, 1.0) if c.epsilon_episodes > 0 else 1.0
        return c.epsilon_start + frac * (c.epsilon_final - c.epsilon_start)

    def _mask(self, mask: np.ndarray | None) -> np.ndarray | None:
        """The mask the agent uses (None with ``mask=False``, without one, or when it allows no slot)."""
        if not self.cfg.mask or mask is None:
            return None
        m = np.asarray(mask, bool).reshape(self.n_slots)
        return m if m.any() else None

    @torch.no_grad()
    def q_values(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(Q(s, x(s)) (K,), x(s) (K * P,))`` of one flat observation."""
        o = torch.as_tensor(np.asarray(obs, np.float32), device=self.device).unsqueeze(0)
        x = self.param(o)
        return self.q(o, x)[0].cpu().numpy(), x[0].cpu().numpy()

    def act(self, obs: np.ndarray, explore: bool = True, mask: np.ndarray | None = None) -> dict[str, Any]:
        m = self._mask(mask)
        q, x = self.q_values(obs)
        if explore and self.rng.uniform() < self.epsilon:
            allowed = np.flatnonzero(m) if m is not None else np.arange(self.n_slots)
            k = int(self.rng.choice(allowed))
        else:
            k = masked_argmax(q, m)
        x = x.astype(np.float64)
        if explore and self.cfg.ou_sigma > 0:
            th, sd = self.cfg.ou_theta, self.cfg.ou_sigma
            self._ou = self._ou - th * self._ou + sd * self.rng.standard_normal(self._ou.shape)
            own = slice(k * self.n_params, (k + 1) * self.n_params)
            x[own] += self._ou[own]  # noise on the chosen slot's parameters only
        # unclipped, as the authors' act returns and stores them: the view clips on execution (slot_params)
        return param_action(k, x.reshape(self.n_slots, self.n_params))

    # -- learning --------------------------------------------------------------------------------------
    def observe(self, t: ParamTransition, stream: Any = 0) -> None:
        self.buffer.add(t)
        self.steps += 1
        if t.terminated or t.truncated:
            self.episodes += 1
        if len(self.buffer) >= max(self.cfg.learning_starts, self.cfg.batch_size):
            self.update()

    def target(self, b: ParamBatch) -> torch.Tensor:
        """``r + gamma (1 - done) max_k Q'(s', x'(s'))``, the max over the unmasked slots with ``mask=True``."""
        with torch.no_grad():
            q_next = self.q_t(b.next_obs, self.param_t(b.next_obs))
            if self.cfg.mask:
                allowed = b.next_mask | ~b.next_mask.any(dim=1, keepdim=True)  # none allowed: every slot
                q_next = q_next.masked_fill(~allowed, -torch.inf)
            return b.reward + self.cfg.gamma * (1.0 - b.done) * q_next.max(dim=1).values

    def update(self) -> dict[str, float]:
        """One minibatch: the Q-network's TD step, then the parameter network's step, then the targets."""
        b = self.buffer.sample(self.cfg.batch_size, self.rng, self.device)
        loss_q, q_mean = self.update_q(b)
        q_sum = self.update_params(b.obs)
        soft_update([(self.q, self.q_t)], self.cfg.tau_q)
        soft_update([(self.param, self.param_t)], self.cfg.tau_params)
        self.n_updates += 1
        self.last_losses = {"losses/q": loss_q, "losses/q_mean": q_mean, "losses/params": -q_sum}
        return self.last_losses

    def update_q(self, b: ParamBatch) -> tuple[float, float]:
        """MSE of ``Q(s, x)[k]`` (the stored slot and parameters) to :meth:`target`; the loss and the mean Q."""
        q = self.q(b.obs, b.params).gather(1, b.slot.unsqueeze(1)).squeeze(1)
        loss = nn.functional.mse_loss(q, self.target(b))
        self.opt_q.zero_grad()
        loss.backward()
        if self.cfg.clip_grad > 0:
            nn.utils.clip_grad_norm_(self.q.parameters(), self.cfg.clip_grad)
        self.opt_q.step()
        return loss.item(), q.mean().item()

    def update_params(self, obs: torch.Tensor) -> float:
        """Ascend ``mean_b sum_k Q(s_b, x(s_b))[k]`` along the (inverted) gradient in ``x``; returns that objective."""
        x = self.param(obs)
        x_in = x.detach().requires_grad_(True)
        q_sum = self.q(obs, x_in).sum(dim=1).mean()  # the authors' objective: the sum over every slot's Q
        (dq,) = torch.autograd.grad(q_sum, x_in)
        if self.cfg.inverting_gradients:
            dq = invert_gradients(dq, x.detach())
        loss = -(dq * x).sum()  # d loss / d theta = -(dq . dx / d theta): ascent along the (inverted) gradient
        self.opt_p.zero_grad()
        loss.backward()
        if self.cfg.clip_grad > 0:
            nn.utils.clip_grad_norm_(self.param.parameters(), self.cfg.clip_grad)
        self.opt_p.step()
        return q_sum.item()

    # -- checkpoints -----------------------------------------------------------------------------------
    _NETS = ("q", "q_t", "param", "param_t", "opt_q", "opt_p")

    def state_dict(self) -> dict[str, Any]:
        return {**{k: getattr(self, k).state_dict() for k in self._NETS}, "buffer": self.buffer.state(),
                "episodes": self.episodes, "n_updates": self.n_updates,
                "ou": torch.from_numpy(np.array(self._ou, np.float64))}

    def load_state_dict(self, st: dict[str, Any]) -> None:
        for k in self._NETS:
            getattr(self, k).load_state_dict(st[k])
        self.buffer.load(st["buffer"])
        self.episodes, self.n_updates = int(st["episodes"]), int(st["n_updates"])
        self._ou = as_numpy(st["ou"], np.float64).reshape(self.n_slots * self.n_params)


class MPDQNAgent(PDQNAgent):
    """mp-dqn: P-DQN with the multi-pass Q-network (see the module docstring)."""

    name = "mp-dqn"
    config_class = MPDQNConfig
    q_class = MultiPassQNet
