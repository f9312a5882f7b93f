"""What the benchmark scripts share."""

from __future__ import annotations

import numpy as np


def warm_up(env, rng: np.random.Generator, steps: int = 20) -> None:
    """A few untimed steps first: the first call of each compiled kernel loads it from numba's disk cache
    (or compiles it), which is start-up cost, not step cost."""
    env.reset(seed=12345)
    for _ in range(steps):
        _, _, term, trunc, _ = env.step(rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32))
        if term or trunc:
            break
