"""Options of the Platform env (``--env-opt``), field for field its constructor's parameters."""

from __future__ import annotations

from dataclasses import dataclass

from cps_lirl.options import option


@dataclass
class PlatformEnvOptions:
    """:class:`~cps_lirl.domains.platform.env.PlatformEnv`'s keyword arguments."""

    max_steps: int = option(250, low=1)
    """Decisions per episode before it is truncated (gym-platform has no limit; MP-DQN's loop stops at 250)."""
    state_range: str = option("symmetric", choices=("symmetric", "unit"))
    """The state's scale: symmetric, [-1, 1] (what MP-DQN's agents see, through its ScaledStateWrapper); unit,
    gym-platform's own [0, 1]."""
