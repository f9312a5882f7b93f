"""The projected critic (``critic_input="projected"``): actor latents re-projected differentiably in the update.

:func:`projection_hook` attaches a :class:`ProjectedHook` to an agent whose config asks for it; the
training loop tells the hook the executed block of every step (``capture``, ``remember``) and the agent
calls it on a batch of latents.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from cps_lirl.agents.base import Agent, Transition
from cps_lirl.errors import ConfigError
from cps_lirl.projection.qp import QPProjector
from cps_lirl.projection.torch_layer import project_torch


class ProjectedHook:
    """For ``critic_input="projected"``: re-projects actor latents differentiably in the update.

    Remembers, per replay slot, the first continuous block of the executed action; the actor's
    continuous latent is decoded, projected with :func:`project_torch` and encoded back; the
    discrete weights pass straight through.
    """

    def __init__(self, n_features: int, size: int) -> None:
        self.n_features = n_features
        self.blocks: list[Any] = [None] * size
        self.qp = QPProjector()
        self.pending: Any = None

    def capture(self, env: Any) -> None:
        """The executed block of the env's last projection (``last_projection``, the env contract)."""
        res = getattr(getattr(env, "unwrapped", env), "last_projection", None)
        blocks = res.action.blocks if res is not None else []
        self.pending = blocks[0] if blocks else None

    def remember(self, agent: Any, t: Transition) -> None:
        self.blocks[agent.buffer.ptr] = self.pending
        self.pending = None

    def __call__(self, z: Any, index: np.ndarray) -> Any:
        rows = []
        nf = self.n_features
        for i, k in enumerate(index):
            blk = self.blocks[int(k)]
            if blk is None:
                rows.append(z[i])
                continue
            n = blk.n
            lo = torch.as_tensor(blk.decode_lo, dtype=z.dtype)
            hi = torch.as_tensor(blk.decode_hi, dtype=z.dtype)
            zc = z[i, nf:nf + n].clamp(-1, 1)
            v = lo + 0.5 * (zc + 1) * (hi - lo)
            x = project_torch(v.double(), blk, self.qp).to(z.dtype)
            span = torch.where((hi - lo).abs() > 1e-12, hi - lo, torch.ones_like(hi))
            rows.append(torch.cat([z[i, :nf], 2 * (x - lo) / span - 1, z[i, nf + n:]]))
        return torch.stack(rows)


def projection_hook(agent: Agent, env: Any) -> ProjectedHook | None:
    if getattr(getattr(agent, "cfg", None), "critic_input", "latent") != "projected":
        return None
    spec = getattr(getattr(env, "unwrapped", env), "spec_logic", None)
    if spec is None:
        raise ConfigError("agent", "critic_input", "is 'projected' but the env exposes no spec_logic", ("latent",))
    hook = ProjectedHook(spec.n_features, agent.buffer.size)  # type: ignore[attr-defined]
    agent.projection_hook = hook  # type: ignore[attr-defined]
    return hook
