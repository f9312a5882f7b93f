"""One environment step as an agent sees it: the record every agent, buffer and checkpoint shares."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class Transition(NamedTuple):
    """One environment step seen by an agent (all arrays are float32 numpy)."""

    obs: np.ndarray
    latent: np.ndarray
    reward: float
    next_obs: np.ndarray
    terminated: bool
    truncated: bool
    cost: float
    executed: np.ndarray | None = None  # executed action in latent coordinates (when the env reports it)
