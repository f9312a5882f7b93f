"""A Lagrange multiplier for constrained RL: the small module SAC-Lagrangian (and any ``-Lag`` variant) composes.

The constrained problem ``max J_r(pi) s.t. J_c(pi) <= d`` becomes ``min_{lambda >= 0} max_pi J_r - lambda (J_c - d)``.
The policy's loss adds ``lambda * cost`` (its owner decides how); the multiplier descends

    loss(lambda) = -lambda * (J_c - d)

with its own optimiser, on the episode cost ``J_c`` against the cost limit ``d``, and is then clamped onto
``[0, upper_bound]``: it grows while episodes cost more than the limit, shrinks towards 0 (and stays there)
while they cost less. As omnisafe's ``omnisafe/common/lagrange.py``: the multiplier is a learnable scalar
with Adam (default) or plain SGD, so one SGD step moves it by exactly ``lr * (J_c - d)`` and one Adam step
by about ``lr`` in the sign of ``J_c - d``.
"""

from __future__ import annotations

import math
from typing import Any

import torch

#: the optimisers the multiplier can descend with
LAMBDA_OPTIMISERS = ("adam", "sgd")


class Lagrange:
    """The multiplier ``lambda >= 0`` of one cost constraint ``J_c <= cost_limit``.

    Args:
        cost_limit: ``d``, the episode cost the policy may spend.
        init: the multiplier's starting value (``>= 0``).
        lr: its learning rate.
        upper_bound: clamp from above too (``None``: no upper bound).
        optimiser: ``"adam"`` (omnisafe's default) or ``"sgd"``.
    """

    def __init__(self, cost_limit: float, init: float = 0.0, lr: float = 0.035, upper_bound: float | None = None,
                 optimiser: str = "adam", device: str | torch.device = "cpu") -> None:
        if optimiser not in LAMBDA_OPTIMISERS:
            raise ValueError(f"optimiser {optimiser!r}; allowed: {', '.join(LAMBDA_OPTIMISERS)}")
        if not (math.isfinite(init) and init >= 0):
            raise ValueError(f"init {init!r}: the multiplier starts at a finite number >= 0")
        if upper_bound is not None and not upper_bound >= init:
            raise ValueError(f"upper_bound {upper_bound!r} is below init {init!r}")
        self.cost_limit = float(cost_limit)
        self.upper_bound = None if upper_bound is None else float(upper_bound)
        self.multiplier = torch.nn.Parameter(torch.tensor(float(init), dtype=torch.float32, device=device))
        opt = torch.optim.Adam if optimiser == "adam" else torch.optim.SGD
        self.optimiser = opt([self.multiplier], lr=float(lr))

    @property
    def value(self) -> float:
        """The multiplier as a number (``>= 0`` after every update)."""
        return float(self.multiplier.detach().clamp(min=0.0).item())

    def loss(self, episode_cost: float) -> torch.Tensor:
        """``-lambda * (J_c - d)``: descending it raises lambda while the constraint is violated."""
        return -self.multiplier * (float(episode_cost) - self.cost_limit)

    def update(self, episode_cost: float) -> float:
        """One optimiser step on ``episode_cost`` (``J_c``), then the clamp onto ``[0, upper_bound]``; the new value."""
        self.optimiser.zero_grad()
        self.loss(episode_cost).backward()
        self.optimiser.step()
        with torch.no_grad():
            self.multiplier.clamp_(min=0.0, max=self.upper_bound)
        return self.value

    def state_dict(self) -> dict[str, Any]:
        return {"multiplier": self.multiplier.detach().cpu().clone(), "optimiser": self.optimiser.state_dict()}

    def load_state_dict(self, st: dict[str, Any]) -> None:
        with torch.no_grad():
            self.multiplier.copy_(torch.as_tensor(st["multiplier"], dtype=torch.float32))
        self.optimiser.load_state_dict(st["optimiser"])
