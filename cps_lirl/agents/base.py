"""What every learning agent shares: the agent contract, batches, replay buffer, small networks."""

from __future__ import annotations

import abc
import io
import json
from dataclasses import asdict
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import torch
from torch import nn

from cps_lirl.agents.checkpoint import FORMAT, as_numpy, check_optimisers, decode_rng, encode_rng, read_checkpoint
from cps_lirl.agents.transition import Transition
from cps_lirl.errors import ConfigError, UserError
from cps_lirl.io import atomic_write_bytes
from cps_lirl.options import validate

__all__ = ["START_LIMIT", "Agent", "Polyak", "ReplayBatch", "ReplayBuffer", "Transition", "adam", "adam_step",
           "config_from_options", "gae", "init_output_layer", "mlp", "soft_update", "start_output_layer"]


class ReplayBatch(NamedTuple):
    obs: torch.Tensor
    latent: torch.Tensor
    reward: torch.Tensor
    next_obs: torch.Tensor
    done: torch.Tensor
    executed: torch.Tensor
    index: np.ndarray
    mc_return: torch.Tensor  # the discounted return to the episode's end (0 where not known yet)
    has_return: torch.Tensor  # 1.0 where ``mc_return`` is known (its episode has terminated), else 0.0


def mlp(sizes: list[int], act: type[nn.Module] = nn.ReLU, out_act: type[nn.Module] | None = None) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2:
            layers.append(act())
        elif out_act is not None:
            layers.append(out_act())
    return nn.Sequential(*layers)


def adam(params: Any, lr: float) -> torch.optim.Adam:
    """Adam with the fused implementation where every parameter allows it (floating point, on CPU or CUDA).

    One kernel updates all parameters; the per-tensor loop it replaces was a third of a DDPG update at the
    paper's network sizes (``scripts/bench_agents.py``). The two agree to float32 rounding.
    """
    params = list(params)
    fused = all(p.is_floating_point() and p.device.type in ("cpu", "cuda") for p in params)
    return torch.optim.Adam(params, lr=lr, fused=fused or None)


def adam_step(opt: torch.optim.Adam, grads: list[torch.Tensor] | tuple[torch.Tensor, ...]) -> None:
    """One step of ``opt`` (built by :func:`adam`) with ``grads``, its parameters' gradients in their order (what
    ``torch.autograd.grad`` returns), without going through ``p.grad``: no ``zero_grad``, no gradient accumulation.

    A fused Adam with one parameter group, plain settings (no amsgrad, maximize, weight decay or gradient scaler) and
    its state in place runs what ``Optimizer.step`` would, ``step += 1`` then one ``torch._fused_adam_`` call with the
    group's hyper-parameters, without that method's per-call Python (parameter loop, grouping by device, hooks,
    profiler records): about half of a step's cost at DDPG's sizes. Anything else (the first step, which creates the
    state, or other settings) goes through ``opt.step()`` with the gradients in ``p.grad`` (cleared afterwards). The
    same kernel on the same arguments: bit-identical to ``zero_grad(); backward(); step()``
    (``tests/test_ddpg_speed_equivalence.py``).
    """
    group = opt.param_groups[0]
    params = group["params"]
    state = [opt.state.get(p) for p in params]
    if _plain_fused(opt) and all(state):
        beta1, beta2 = group["betas"]
        steps = [s["step"] for s in state]
        with torch.no_grad():
            torch._foreach_add_(steps, 1)
            torch._fused_adam_(params, list(grads), [s["exp_avg"] for s in state], [s["exp_avg_sq"] for s in state],
                               [], steps, amsgrad=False, lr=group["lr"], beta1=beta1, beta2=beta2, weight_decay=0.0,
                               eps=group["eps"], maximize=False, grad_scale=None, found_inf=None)
        return
    for p, g in zip(params, grads, strict=True):
        p.grad = g
    opt.step()
    for p in params:
        p.grad = None


def _plain_fused(opt: torch.optim.Adam) -> bool:
    """Whether ``opt.step()`` is exactly one ``torch._fused_adam_`` call with its group's lr, betas and eps."""
    if len(opt.param_groups) != 1 or opt._optimizer_step_pre_hooks or opt._optimizer_step_post_hooks:
        return False
    g = opt.param_groups[0]
    off = ("amsgrad", "maximize", "weight_decay", "decoupled_weight_decay", "capturable", "differentiable")
    return (bool(g["fused"]) and not any(g.get(k) for k in off) and not torch.is_tensor(g["lr"])
            and getattr(opt, "grad_scale", None) is None and getattr(opt, "found_inf", None) is None)


@torch.no_grad()
def soft_update(pairs: list[tuple[nn.Module, nn.Module]], tau: float) -> None:
    """Polyak averaging ``target <- (1 - tau) target + tau net`` of every ``(net, target)`` pair, in one call."""
    Polyak(pairs)(tau)


class Polyak:
    """:func:`soft_update` over fixed ``(net, target)`` pairs with the two parameter lists gathered once (walking the
    modules' parameters was most of the call's cost at DDPG's sizes). The lists hold the parameter tensors, which
    ``load_state_dict`` and in-place edits keep: build it after the networks are on their device."""

    def __init__(self, pairs: list[tuple[nn.Module, nn.Module]]) -> None:
        self.targets = [p for _, target in pairs for p in target.parameters()]
        self.sources = [p for net, _ in pairs for p in net.parameters()]

    @torch.no_grad()
    def __call__(self, tau: float) -> None:
        torch._foreach_lerp_(self.targets, self.sources, float(tau))


#: largest |latent| a tanh output layer is set to start at (atanh(0.995) ~ 3: still off the flat end)
START_LIMIT = 0.995


def start_output_layer(net: nn.Sequential, bias: np.ndarray, shrink: float = 1e-3) -> None:
    """Final linear layer's bias set to ``bias`` and its weights scaled by ``shrink`` (no random draw): the
    network then outputs about ``bias`` in every state and keeps a gradient in every weight."""
    last = [m for m in net.modules() if isinstance(m, nn.Linear)][-1]
    with torch.no_grad():
        last.weight.mul_(float(shrink))
        last.bias.copy_(torch.as_tensor(np.asarray(bias, dtype=np.float32), device=last.bias.device))


def init_output_layer(net: nn.Sequential, scale: float) -> None:
    """Final linear layer drawn from ``U(-scale, scale)`` (weights and bias), as in the DDPG paper (3e-3):
    the policy starts near a zero latent, i.e. near the domain's default action. ``scale <= 0``: untouched."""
    if scale <= 0:
        return
    last = [m for m in net.modules() if isinstance(m, nn.Linear)][-1]
    with torch.no_grad():
        last.weight.uniform_(-scale, scale)
        last.bias.uniform_(-scale, scale)


class ReplayBuffer:
    """Fixed-size FIFO replay buffer over flat observations and latents (saved with checkpoints).

    Each row can also hold the discounted Monte-Carlo return from it to its episode's end
    (:meth:`set_returns`, once the episode has terminated): ``G_t = r_t + gamma G_{t+1}``, ``G`` of the last
    step its reward. A row overwritten by :meth:`add` loses its return. The returns are saved only when some
    row has one, so a checkpoint written without them still loads.
    """

    def __init__(self, obs_dim: int, act_dim: int, size: int) -> None:
        self.size = int(size)
        o, a = int(obs_dim), int(act_dim)
        # one row per transition, the fields side by side, so that a minibatch is one gather (see :meth:`sample`);
        # the fields are views of their columns
        cols = {"obs": o, "next_obs": o, "latent": a, "executed": a, "reward": 0, "done": 0, "ret": 0, "has_ret": 0}
        self._rows = np.zeros((self.size, sum(max(w, 1) for w in cols.values())), np.float32)
        self._cols: dict[str, slice | int] = {}
        lo = 0
        for k, w in cols.items():
            self._cols[k] = slice(lo, lo + w) if w else lo  # width 0: a scalar column
            setattr(self, k, self._rows[:, self._cols[k]])
            lo += max(w, 1)
        self.ptr = 0
        self.full = False

    def __len__(self) -> int:
        return self.size if self.full else self.ptr

    def add(self, t: Transition) -> int:
        """Store ``t``; returns its row."""
        i = self.ptr
        self.obs[i], self.next_obs[i], self.latent[i] = t.obs, t.next_obs, t.latent
        self.executed[i] = t.latent if t.executed is None else t.executed
        self.reward[i] = t.reward
        self.done[i] = float(t.terminated)  # truncation bootstraps
        self.ret[i], self.has_ret[i] = 0.0, 0.0
        self.ptr = (i + 1) % self.size
        self.full = self.full or self.ptr == 0
        return i

    def set_returns(self, rows: list[int], gamma: float) -> None:
        """Rows of one terminated episode, in order: each gets its discounted return to the episode's end."""
        g = 0.0
        for i in reversed(rows):
            g = float(self.reward[i]) + gamma * g
            self.ret[i], self.has_ret[i] = g, 1.0

    def sample(self, n: int, rng: np.random.Generator, device: torch.device) -> ReplayBatch:
        """``n`` rows drawn uniformly with replacement: one gather of whole rows, one transfer to ``device``; the
        batch's fields are views of that copy's columns (the same values as gathering field by field)."""
        idx = rng.integers(0, len(self), size=n)
        rows = torch.from_numpy(np.take(self._rows, idx, axis=0)).to(device)
        f = lambda k: rows[:, self._cols[k]]  # noqa: E731
        return ReplayBatch(f("obs"), f("latent"), f("reward"), f("next_obs"), f("done"), f("executed"), idx,
                           f("ret"), f("has_ret"))

    ROWS = ("obs", "next_obs", "latent", "executed", "reward", "done")

    def state(self) -> dict[str, Any]:
        """The filled rows as tensors (copies), plus the write pointer: data a checkpoint can hold."""
        n = len(self)
        keys = self.ROWS + (("ret", "has_ret") if self.has_ret[:n].any() else ())
        rows = {k: torch.from_numpy(getattr(self, k)[:n].copy()) for k in keys}
        return {**rows, "ptr": self.ptr, "full": self.full}

    def load(self, st: dict[str, Any]) -> None:
        n = len(st["reward"])
        ptr, full = int(st["ptr"]), bool(st["full"])
        if n > self.size or not 0 <= ptr < self.size or n != (self.size if full else ptr):
            raise ValueError(f"replay buffer of {n} rows, ptr {ptr}, full {full} does not fit a buffer of {self.size}")
        for k in self.ROWS:
            getattr(self, k)[:n] = as_numpy(st[k])
        self.ret[:], self.has_ret[:] = 0.0, 0.0
        if "ret" in st:
            self.ret[:n], self.has_ret[:n] = as_numpy(st["ret"]), as_numpy(st["has_ret"])
        self.ptr, self.full = ptr, full


def config_from_options(cls: type, options: dict[str, Any], where: str) -> Any:
    """Build a config dataclass from CLI/JSON options, each checked against its field (:mod:`cps_lirl.options`):
    a bad type, a value out of range, NaN or an unknown key is a one-line ConfigError."""
    return validate(cls, options, where)


class Agent(abc.ABC):
    """The agent contract: ``act(obs) -> z``, ``observe(transition)``, ``update()``, ``save``/``load``.

    Agents see flat observations and latents in the env's box; they never special-case a domain.
    """

    name: str = "agent"

    def __init__(self, obs_dim: int, act_dim: int, seed: int = 0, device: str = "auto") -> None:
        self.obs_dim, self.act_dim = int(obs_dim), int(act_dim)
        self.device = torch.device("cuda" if device == "auto" and torch.cuda.is_available() else
                                   ("cpu" if device == "auto" else device))
        self.rng = np.random.default_rng(seed)
        self.steps = 0
        self.last_losses: dict[str, float] = {}

    @abc.abstractmethod
    def act(self, obs: np.ndarray, explore: bool = True) -> np.ndarray:
        """Latent for a flat observation (exploration noise applied when ``explore``)."""

    @abc.abstractmethod
    def observe(self, t: Transition, stream: Any = 0) -> None:
        """Take one transition (``stream`` separates agents sharing parameters)."""

    @abc.abstractmethod
    def state_dict(self) -> dict[str, Any]:
        ...

    @abc.abstractmethod
    def load_state_dict(self, st: dict[str, Any]) -> None:
        ...

    def config_dict(self) -> dict[str, Any]:
        return asdict(self.cfg)  # type: ignore[attr-defined]

    def start_at(self, latent: np.ndarray) -> None:
        """Make the untrained policy propose (about) the constant ``latent`` in every state
        (``RunConfig.init_search``); agents that cannot say so."""
        raise ConfigError("train", "init_search", f"is set for agent {self.name!r}, which cannot start from a latent",
                          "0 for this agent, or an agent with a start: lirl-ddpg, lirl-td3, lirl-ppo")

    def prefill(self, transitions: list[Transition]) -> None:
        """Experience gathered before training (the search's episodes). Off-policy agents keep it in their
        replay buffer; on-policy agents learn only from their own policy's episodes and ignore it."""

    def checkpoint_bytes(self) -> bytes:
        """The checkpoint of the agent as it is now, serialised (what :meth:`save` writes)."""
        buf = io.BytesIO()
        torch.save({"format": FORMAT, "agent": self.name, "config": json.dumps(self.config_dict(), default=str),
                    "rng": encode_rng(self.rng), "steps": int(self.steps), "state": self.state_dict()}, buf)
        return buf.getvalue()

    def save(self, path: str | Path) -> None:
        """A checkpoint of data only (see :mod:`cps_lirl.agents.checkpoint` for its fields), written atomically."""
        atomic_write_bytes(path, self.checkpoint_bytes())

    def load(self, path: str | Path) -> None:
        """Read a checkpoint without running code; a file that is not this agent's is a one-line ``UserError``."""
        path = Path(path)
        ck = read_checkpoint(path, self)  # refuses code, other agents, other shapes
        try:
            self.load_state_dict(ck["state"])
            self.steps = int(ck["steps"])
        except (KeyError, TypeError, ValueError, RuntimeError, IndexError) as e:
            first = (str(e).strip().splitlines() or [type(e).__name__])[0]
            raise UserError(f"{path}: field 'state' does not fit the agent of this run ({type(e).__name__}: "
                            f"{first})") from None
        check_optimisers(path, self)
        decode_rng(path, self.rng, ck["rng"])


def gae(signal: np.ndarray, v: np.ndarray, v_next: np.ndarray, terminated: np.ndarray, gamma: float,
        lam: float) -> np.ndarray:
    """GAE(lambda) advantages of one trajectory, column by column (``signal``, ``v``, ``v_next``: ``(T, C)``).

    A terminal step does not bootstrap; the last step of a cut (truncated or open) trajectory bootstraps from
    ``v_next``; the recursion does not cross the trajectory's end.
    """
    adv = np.zeros_like(signal)
    last = np.zeros(signal.shape[1], dtype=signal.dtype)
    for i in reversed(range(len(signal))):
        delta = signal[i] + gamma * v_next[i] * (1.0 - terminated[i]) - v[i]
        last = delta + gamma * lam * (0.0 if i == len(signal) - 1 else 1.0) * last
        adv[i] = last
    return adv
