"""The Platform domain as a Gymnasium env in the parameterised-view contract.

A re-implementation of C. J. Bester's gym-platform (``gym_platform/envs/platform_env.py``, itself a port of
W. Masson's aaai-platformer): the same constants, the same sub-step dynamics and the same random draws in
the same order, from ``self.np_random`` only. The simulator keeps its coordinates as Python floats (gym-platform
uses NumPy 2-vectors): every sub-step's result is bit-identical to the vector form (checked against it over
episodes reaching every platform and the goal), about 3.5x faster.

## Description

The player starts at the left end of the first of three platforms. Two enemies patrol the first two
platforms (the one on the player's current platform moves). Each decision is one of three parameterised
actions, executed in sub-steps of ``DT = 0.05``:

* ``run(dx)``, ``dx`` in ``[0, 30]``: while on a platform, ``dx`` is added to the horizontal velocity every
  sub-step, for 20 sub-steps (one second);
* ``hop(dx)``, ``dx`` in ``[0, 720]``: a high jump (vertical speed 35) aimed ``dx`` ahead; sub-steps until the
  player is back on a platform (or the episode ends);
* ``leap(dx)``, ``dx`` in ``[0, 430]``: a long, flat jump (vertical speed 25), likewise.

## Observation space

``Dict({"state": Box(-1, 1, (9,)), "slot_mask": Box(0, 1, (3,))})``: gym-platform's scaled state (player x,
player dx, enemy x, enemy dx; current platform width, next platform width, gap, platform start, height
difference; each shifted and divided as gym-platform does, into [0, 1]), then mapped to ``2 s - 1`` in
[-1, 1] as MP-DQN's ``ScaledStateWrapper`` does for every agent it runs on Platform; and the slot mask, all
ones (every action is always allowed). gym-platform's observation also carries the sub-step count of the last
decision; MP-DQN's agents never read it, so it is ``info["substeps"]`` here. ``state_range="unit"`` gives
gym-platform's [0, 1] state unchanged (``Box(0, 1, (9,))``; before 2026-12-18 the only form here; the
two are compared in docs/experiments.md, "Platform sanity check").

## Action space

``Dict({"slot": Discrete(3), "params": Box(-1, 1, (3, 1))})``: the action (0 run, 1 hop, 2 leap) and every
action's parameter; row ``slot`` is mapped affinely onto that action's bound (``-1 -> 0``, ``1 -> max``), the
other rows are ignored (as in gym-platform).

## Reward

The distance travelled in the decision over the course's length (1035); reaching the right end gives
the rest of the course, so an episode's return is at most 1.0.

## Episode end

Terminated when the player touches an enemy, falls into a gap or reaches the right end; truncated after
``max_steps`` decisions. ``info``: ``cost`` 0 and ``violations`` {} (nothing here is infeasible), ``substeps``,
``action`` (its name) and ``param`` (the executed, unscaled parameter).

## Arguments

``max_steps``: decisions before truncation (250, the limit of MP-DQN's training loop).
``state_range``: ``"symmetric"`` (default, [-1, 1]) or ``"unit"`` ([0, 1]), see above.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cps_lirl.domains.base import ParamSlots, slot_params
from cps_lirl.io import atomic_write_csv

# -- gym-platform's constants -------------------------------------------------------------------------
PLATFORM_HEIGHT = 40.0
WIDTHS = (250.0, 275.0, 50.0)
GAPS = (225.0, 235.0)
HEIGHTS = (0.0, 0.0, 0.0)
MAX_HEIGHT = max(1.0, *HEIGHTS)
MAX_PLATFORM_WIDTH = max(WIDTHS)
TOTAL_WIDTH = sum(WIDTHS) + sum(GAPS)  # 1035
MAX_GAP = max(GAPS)

ENEMY_SPEED = 30.0
ENEMY_NOISE = 0.5
ENTITY_SIZE = np.array((20.0, 30.0))  # enemies and the player
PLAYER_NOISE = ENEMY_NOISE

DT = 0.05
MAX_DX = 100.0
MAX_DY = 200.0
MAX_DX_ON = 70.0
MAX_DDX = (MAX_DX - MAX_DX_ON) / DT
MAX_DDY = MAX_DY / DT
LEAP_DEV = 1.0
HOP_DEV = 1.0
VELOCITY_DECAY = 0.99
GRAVITY = 9.8
HOP_DY, LEAP_DY = 35.0, 25.0

SHIFT = np.array([ENTITY_SIZE[0], 0.0, 0.0, ENEMY_SPEED, 0.0, 0.0, 0.0, 0.0, 0.0])
SCALE = np.array([TOTAL_WIDTH + ENTITY_SIZE[0], MAX_DX, TOTAL_WIDTH, 2 * ENEMY_SPEED,
                  MAX_PLATFORM_WIDTH, MAX_PLATFORM_WIDTH, MAX_GAP, TOTAL_WIDTH, MAX_HEIGHT])

#: the actions, their parameter's upper bound (lower bound 0), from gym-platform
ACTIONS = ("run", "hop", "leap")
PARAM_MAX = np.array([30.0, 720.0, 430.0])
RUN, HOP, LEAP = range(3)
#: the observation's ``state_range`` choices: MP-DQN's [-1, 1], gym-platform's own [0, 1]
STATE_RANGES = ("symmetric", "unit")


@dataclass(frozen=True)
class Platform:
    """A fixed platform: left-bottom corner ``(x, y)``, ``width`` and ``height``."""

    x: float
    y: float
    width: float
    height: float = PLATFORM_HEIGHT

    @property
    def position(self) -> np.ndarray:
        return np.array((self.x, self.y))

    @property
    def size(self) -> np.ndarray:
        return np.array((self.width, self.height))


# The entities below keep their coordinates as Python floats, not 2-vectors: one sub-step is a few dozen
# scalar operations, which NumPy's per-call overhead made ~5x slower. Each formula is gym-platform's, written
# per axis in the same order of operations (so the same float results), and the draws are the same, one
# scalar ``normal`` at a time (a Generator gives ``normal(0, s, 2)`` as two scalar draws in turn).
W, H = float(ENTITY_SIZE[0]), float(ENTITY_SIZE[1])  # enemies and the player


class Enemy:
    """Patrols its platform at up to ``ENEMY_SPEED``, turning at the ends, its speed jittered every sub-step."""

    size = ENTITY_SIZE

    def __init__(self, platform: Platform) -> None:
        self.left = platform.x
        self.right = platform.x + platform.width - W
        self.top = platform.y + platform.height
        self.reset()

    @property
    def position(self) -> np.ndarray:
        return np.array((self.x, self.y))

    def reset(self) -> None:
        self.dx = -ENEMY_SPEED
        self.x, self.y = self.right, self.top

    def update(self, dt: float, rng: np.random.Generator) -> None:
        if not self.left < self.x < self.right:
            self.dx *= -1
        self.dx += rng.normal(0.0, ENEMY_NOISE * dt)
        self.dx = min(max(self.dx, -ENEMY_SPEED), ENEMY_SPEED)
        self.x = min(max(self.x + self.dx * dt, self.left), self.right)


class Player:
    """The player: position (left-bottom corner), velocity, gym-platform's run / jump / fall / collision rules."""

    size = ENTITY_SIZE

    def __init__(self) -> None:
        self.reset()

    @property
    def position(self) -> np.ndarray:
        return np.array((self.x, self.y))

    @property
    def velocity(self) -> np.ndarray:
        return np.array((self.vx, self.vy))

    def reset(self) -> None:
        self.x, self.y = 0.0, PLATFORM_HEIGHT
        self.vx, self.vy = 0.0, 0.0

    def update(self, dt: float) -> None:
        self.x += self.vx * dt
        self.y += self.vy * dt
        self.x = min(max(self.x, 0.0), TOTAL_WIDTH)
        self.vx *= VELOCITY_DECAY

    def accelerate(self, ax: float, ay: float, rng: np.random.Generator, dt: float = DT) -> None:
        ax, ay = min(max(ax, -MAX_DDX), MAX_DDX), min(max(ay, -MAX_DDY), MAX_DDY)
        self.vx += ax * dt
        self.vy += ay * dt
        self.vx -= abs(rng.normal(0.0, PLAYER_NOISE * dt))
        self.vx, self.vy = min(max(self.vx, -MAX_DX), MAX_DX), min(max(self.vy, -MAX_DY), MAX_DY)
        self.vx = max(self.vx, 0.0)

    def ground_bound(self) -> None:
        self.vx = min(max(self.vx, 0.0), MAX_DX_ON)

    def run(self, power: float, dt: float, rng: np.random.Generator) -> None:
        if dt > 0:
            self.accelerate(power / dt, 0.0, rng, dt)

    def jump_to(self, diffx: float, dy0: float, dev: float, rng: np.random.Generator) -> None:
        """Jump with vertical speed ``dy0``, the horizontal speed aimed to cover ``diffx`` in the jump's time."""
        time = 2.0 * dy0 / GRAVITY + 1.0
        dx0 = min(max(diffx / time - self.vx, -MAX_DDX), MAX_DY - dy0)
        nx, ny = (-abs(rng.normal(0.0, dev)), -abs(rng.normal(0.0, dev))) if dev > 0 else (0.0, 0.0)
        self.accelerate((dx0 + nx) / DT, (dy0 + ny) / DT, rng)

    def fall(self, rng: np.random.Generator) -> None:
        self.accelerate(0.0, -GRAVITY, rng)

    def decollide(self, other: Platform) -> None:
        """Shift the player out of ``other`` along the axis of least overlap, stopping that axis' motion."""
        ox, oy, ow, oh = other.x, other.y, other.width, other.height
        newx, newy = self.x, self.y
        if self.x < ox:
            newx = ox - W
        elif self.x > ox + ow - W:
            newx = ox + ow
        if self.y < oy:
            newy = oy - H
        elif self.y > oy + oh - H:
            newy = oy + oh
        if newx == self.x:
            self.vy = 0.0
            self.y = newy
        elif newy == self.y:
            self.vx = 0.0
            self.x = newx
        elif abs(self.x - newx) < abs(self.y - newy):
            self.vx = 0.0
            self.x = newx
        else:
            self.vy = 0.0
            self.y = newy

    def on_platform(self, p: Platform) -> bool:
        return -W <= self.x - p.x <= p.width and self.y - p.y == p.height

    def colliding(self, ox: float, oy: float, ow: float, oh: float) -> bool:
        """Overlap with the open box at ``(ox, oy)`` of size ``(ow, oh)`` (gym-platform's test, per axis)."""
        return ox - W < self.x < ox + ow and oy - H < self.y < oy + oh


class PlatformEnv(gym.Env):
    """Platform (see the module docstring: it is this env's spec)."""

    metadata = {"render_modes": []}
    #: this env is natively in the parameterised-view contract (cps_lirl.domains.base)
    action_view = "parameterised"

    def __init__(self, max_steps: int = 250, state_range: str = "symmetric") -> None:
        if state_range not in STATE_RANGES:
            raise ValueError(f"state_range {state_range!r}: one of {', '.join(STATE_RANGES)}")
        self.max_steps = int(max_steps)
        self.state_range = state_range
        x2 = WIDTHS[0] + GAPS[0]
        x3 = x2 + WIDTHS[1] + GAPS[1]
        self.platforms = (Platform(0.0, HEIGHTS[0], WIDTHS[0]), Platform(x2, HEIGHTS[1], WIDTHS[1]),
                          Platform(x3, HEIGHTS[2], WIDTHS[2]))
        self.enemies = (Enemy(self.platforms[0]), Enemy(self.platforms[1]))
        self.player = Player()
        self.right_bound = float(x3 + WIDTHS[2])
        self._floor = min(p.y for p in self.platforms) + PLATFORM_HEIGHT
        self.n_slots, self.n_params = len(ACTIONS), 1
        lo = -1.0 if state_range == "symmetric" else 0.0
        self.observation_space = spaces.Dict({"state": spaces.Box(lo, 1.0, (9,), np.float32),
                                              "slot_mask": spaces.Box(0.0, 1.0, (self.n_slots,), np.float32)})
        self.action_space = spaces.Dict({"slot": spaces.Discrete(self.n_slots),
                                         "params": spaces.Box(-1.0, 1.0, (self.n_slots, self.n_params), np.float32)})
        self._slots = ParamSlots(np.ones(self.n_slots, bool), np.zeros((self.n_slots, 1)), PARAM_MAX.reshape(-1, 1))
        self.steps = 0
        self._xpos = 0.0

    # -- the parameterised-view contract ---------------------------------------------------------------
    def param_shape(self) -> tuple[int, int]:
        return self.n_slots, self.n_params

    def param_slots(self) -> ParamSlots:
        return self._slots

    def action_masks(self) -> np.ndarray:
        """Every action is allowed (sb3-contrib's ``MaskablePPO`` convention)."""
        return self._slots.mask.copy()

    # -- Gymnasium -------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        self.player.reset()
        for e in self.enemies:
            e.reset()
        self.steps = 0
        self._xpos = 0.0
        self._return = 0.0
        self.log: list[tuple[int, str, float, float, float, float]] = []  # step, action, param, reward, x, y
        return self._obs(), {}

    def step(self, action: Any):
        k = int(np.clip(int(action["slot"]), 0, self.n_slots - 1))
        param = float(slot_params(self._slots, k, action["params"])[0])
        self._xpos = self.player.x
        substeps, terminated, reward = 0, False, 0.0
        difft = 1.0
        running = True
        while running:
            reward, terminated = self._substep(k, param)
            if k == RUN:
                difft -= DT
                running = difft > 0
            else:
                running = not self._on_platforms()
            running = running and not terminated
            substeps += 1
        self.steps += 1
        self._return += float(reward)
        self.log.append((self.steps, ACTIONS[k], param, float(reward), self.player.x, self.player.y))
        truncated = not terminated and self.steps >= self.max_steps
        info = {"cost": 0, "violations": {}, "substeps": substeps, "action": ACTIONS[k], "param": param}
        if terminated or truncated:
            info["episode_metrics"] = self.episode_metrics()
        return self._obs(), float(reward), bool(terminated), bool(truncated), info

    def episode_metrics(self) -> dict[str, float]:
        """The episode's return (1.0: the goal reached), the distance covered and its decisions."""
        return {"return": self._return, "distance": self.player.x / self.right_bound,
                "decisions": float(self.steps), "violations": 0.0}

    def export_record(self, directory: str | Path) -> list[Path]:
        """``episode.csv``: per decision the action, its parameter (in its own units), the reward and where the
        player stood after it."""
        path = Path(directory) / "episode.csv"
        atomic_write_csv(path, ["step", "action", "param", "reward", "x", "y"], self.log)
        return [path]

    # -- dynamics --------------------------------------------------------------------------------------
    def _on_platforms(self) -> bool:
        pl = self.player
        return any(pl.on_platform(p) for p in self.platforms)

    def _enemy(self) -> Enemy:
        """The enemy of the player's platform (the second once the player is past the second's left end)."""
        return self.enemies[1] if self.player.x > self.platforms[1].x else self.enemies[0]

    def _substep(self, k: int, param: float) -> tuple[float, bool]:
        """One sub-step of action ``k``; the reward since the decision began and whether the episode ended."""
        rng, pl = self.np_random, self.player
        if self._on_platforms():
            if k == RUN:
                pl.run(param, DT, rng)
            elif k == HOP:
                pl.jump_to(param, HOP_DY, HOP_DEV, rng)
            else:
                pl.jump_to(param, LEAP_DY, LEAP_DEV, rng)
        else:
            pl.fall(rng)
        if self._on_platforms():
            pl.ground_bound()
        enemy = self._enemy()
        pl.update(DT)
        enemy.update(DT, rng)
        for p in self.platforms:
            if pl.colliding(p.x, p.y, p.width, p.height):
                pl.decollide(p)
                pl.vx = 0.0
        reward = (pl.x - self._xpos) / self.right_bound
        ended = pl.y < self._floor or any(pl.colliding(e.x, e.y, W, H) for e in self.enemies)
        if pl.x >= self.right_bound:
            reward, ended = (self.right_bound - self._xpos) / self.right_bound, True
        return reward, ended

    def _obs(self) -> dict[str, np.ndarray]:
        pl, enemy = self.player, self._enemy()
        x = pl.x
        if x < WIDTHS[0] + GAPS[0]:
            plat = (WIDTHS[0], WIDTHS[1], GAPS[0], 0.0, HEIGHTS[1] - HEIGHTS[0])
        elif x < WIDTHS[0] + GAPS[0] + WIDTHS[1] + GAPS[1]:
            plat = (WIDTHS[1], WIDTHS[2], GAPS[1], WIDTHS[0] + GAPS[0], HEIGHTS[2] - HEIGHTS[1])
        else:
            plat = (WIDTHS[2], 0.0, 0.0, WIDTHS[0] + GAPS[0] + WIDTHS[1] + GAPS[1], 0.0)
        raw = np.array([x, pl.vx, enemy.x, enemy.dx, *plat])
        state = np.clip((raw + SHIFT) / SCALE, 0.0, 1.0)  # gym-platform's scaled state, in [0, 1]
        if self.state_range == "symmetric":
            state = 2.0 * state - 1.0  # MP-DQN's ScaledStateWrapper: 2 (s - low) / (high - low) - 1
        return {"state": state.astype(np.float32), "slot_mask": self._slots.mask.astype(np.float32)}
