"""The Platform domain as a Gymnasium env in the parameterised-view contract.

A re-implementation of C. J. Bester's gym-platform (``gym_platform/envs/platform_env.py``, itself a port of
W. Masson's aaai-platformer): the same constants, the same sub-step dynamics and the same random draws in
the same order, from ``self.np_random`` only.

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

``Dict({"state": Box(0, 1, (9,)), "slot_mask": Box(0, 1, (3,))})``: gym-platform's scaled state (player x,
player dx, enemy x, enemy dx; current platform width, next platform width, gap, platform start, height
difference; each shifted and divided as gym-platform does) and the slot mask, all ones (every action is
always allowed).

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


@dataclass
class Platform:
    """A fixed platform: left-bottom corner ``position`` and ``size`` (width, height)."""

    position: np.ndarray
    size: np.ndarray

    @classmethod
    def at(cls, x: float, y: float, width: float) -> Platform:
        return cls(np.array((x, y)), np.array((width, PLATFORM_HEIGHT)))


class Enemy:
    """Patrols its platform at up to ``ENEMY_SPEED``, turning at the ends, its speed jittered every sub-step."""

    size = ENTITY_SIZE

    def __init__(self, platform: Platform) -> None:
        self.platform = platform
        self.reset()

    def reset(self) -> None:
        self.dx = -ENEMY_SPEED
        self.position = self.platform.position + self.platform.size
        self.position[0] -= self.size[0]

    def update(self, dt: float, rng: np.random.Generator) -> None:
        left = self.platform.position[0]
        right = left + self.platform.size[0] - self.size[0]
        if not left < self.position[0] < right:
            self.dx *= -1
        self.dx += rng.normal(0.0, ENEMY_NOISE * dt)
        self.dx = min(max(self.dx, -ENEMY_SPEED), ENEMY_SPEED)
        self.position[0] = min(max(self.position[0] + self.dx * dt, left), right)


class Player:
    """The player: position (left-bottom corner), velocity, gym-platform's run / jump / fall / collision rules."""

    size = ENTITY_SIZE

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self.position = np.array((0.0, PLATFORM_HEIGHT))
        self.velocity = np.array((0.0, 0.0))

    def update(self, dt: float) -> None:
        self.position += self.velocity * dt
        self.position[0] = min(max(self.position[0], 0.0), TOTAL_WIDTH)
        self.velocity[0] *= VELOCITY_DECAY

    def accelerate(self, accel: np.ndarray, rng: np.random.Generator, dt: float = DT) -> None:
        accel = np.clip(accel, (-MAX_DDX, -MAX_DDY), (MAX_DDX, MAX_DDY))
        self.velocity += accel * dt
        self.velocity[0] -= abs(rng.normal(0.0, PLAYER_NOISE * dt))
        self.velocity = np.clip(self.velocity, (-MAX_DX, -MAX_DY), (MAX_DX, MAX_DY))
        self.velocity[0] = max(self.velocity[0], 0.0)

    def ground_bound(self) -> None:
        self.velocity[0] = min(max(self.velocity[0], 0.0), MAX_DX_ON)

    def run(self, power: float, dt: float, rng: np.random.Generator) -> None:
        if dt > 0:
            self.accelerate(np.array((power / dt, 0.0)), rng, dt)

    def jump_to(self, diffx: float, dy0: float, dev: float, rng: np.random.Generator) -> None:
        """Jump with vertical speed ``dy0``, the horizontal speed aimed to cover ``diffx`` in the jump's time."""
        time = 2.0 * dy0 / GRAVITY + 1.0
        dx0 = np.clip(diffx / time - self.velocity[0], -MAX_DDX, MAX_DY - dy0)
        noise = -np.abs(rng.normal(0.0, dev, 2)) if dev > 0 else np.zeros(2)
        self.accelerate((np.array((dx0, dy0)) + noise) / DT, rng)

    def fall(self, rng: np.random.Generator) -> None:
        self.accelerate(np.array((0.0, -GRAVITY)), rng)

    def decollide(self, other: Platform) -> None:
        """Shift the player out of ``other`` along the axis of least overlap, stopping that axis' motion."""
        pre = other.position - self.size
        post = other.position + other.size
        newx, newy = self.position[0], self.position[1]
        if self.position[0] < other.position[0]:
            newx = pre[0]
        elif self.position[0] > post[0] - self.size[0]:
            newx = post[0]
        if self.position[1] < other.position[1]:
            newy = pre[1]
        elif self.position[1] > post[1] - self.size[1]:
            newy = post[1]
        if newx == self.position[0]:
            self.velocity[1] = 0.0
            self.position[1] = newy
        elif newy == self.position[1]:
            self.velocity[0] = 0.0
            self.position[0] = newx
        elif abs(self.position[0] - newx) < abs(self.position[1] - newy):
            self.velocity[0] = 0.0
            self.position[0] = newx
        else:
            self.velocity[1] = 0.0
            self.position[1] = newy

    def on_platform(self, p: Platform) -> bool:
        above = -self.size[0] <= self.position[0] - p.position[0] <= p.size[0]
        return bool(above and self.position[1] - p.position[1] == p.size[1])

    def colliding(self, other: Any) -> bool:
        """Overlap of the open boxes (gym-platform's test, written per axis)."""
        (x, y), (ox, oy), (ow, oh), (w, h) = self.position, other.position, other.size, self.size
        return bool(ox - w < x < ox + ow and oy - h < y < oy + oh)


class PlatformEnv(gym.Env):
    """Platform (see the module docstring: it is this env's spec)."""

    metadata = {"render_modes": []}
    #: this env is natively in the parameterised-view contract (cps_lirl.domains.base)
    action_view = "parameterised"

    def __init__(self, max_steps: int = 250) -> None:
        self.max_steps = int(max_steps)
        x2 = WIDTHS[0] + GAPS[0]
        x3 = x2 + WIDTHS[1] + GAPS[1]
        self.platforms = (Platform.at(0.0, HEIGHTS[0], WIDTHS[0]), Platform.at(x2, HEIGHTS[1], WIDTHS[1]),
                          Platform.at(x3, HEIGHTS[2], WIDTHS[2]))
        self.enemies = (Enemy(self.platforms[0]), Enemy(self.platforms[1]))
        self.player = Player()
        self.right_bound = float(x3 + WIDTHS[2])
        self.n_slots, self.n_params = len(ACTIONS), 1
        self.observation_space = spaces.Dict({"state": spaces.Box(0.0, 1.0, (9,), np.float32),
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
        self._xpos = float(self.player.position[0])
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
        self.log.append((self.steps, ACTIONS[k], param, float(reward), float(self.player.position[0]),
                         float(self.player.position[1])))
        truncated = not terminated and self.steps >= self.max_steps
        info = {"cost": 0, "violations": {}, "substeps": substeps, "action": ACTIONS[k], "param": param}
        if terminated or truncated:
            info["episode_metrics"] = self.episode_metrics()
        return self._obs(), float(reward), bool(terminated), bool(truncated), info

    def episode_metrics(self) -> dict[str, float]:
        """The episode's return (1.0: the goal reached), the distance covered and its decisions."""
        return {"return": self._return, "distance": float(self.player.position[0]) / self.right_bound,
                "decisions": float(self.steps), "violations": 0.0}

    def export_record(self, directory: str | Path) -> list[Path]:
        """``episode.csv``: per decision the action, its parameter (in its own units), the reward and where the
        player stood after it."""
        path = Path(directory) / "episode.csv"
        atomic_write_csv(path, ["step", "action", "param", "reward", "x", "y"], self.log)
        return [path]

    # -- dynamics --------------------------------------------------------------------------------------
    def _on_platforms(self) -> bool:
        return any(self.player.on_platform(p) for p in self.platforms)

    def _enemy(self) -> Enemy:
        """The enemy of the player's platform (the second once the player is past the second's left end)."""
        return self.enemies[1] if self.player.position[0] > self.platforms[1].position[0] else self.enemies[0]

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
            if pl.colliding(p):
                pl.decollide(p)
                pl.velocity[0] = 0.0
        reward = (pl.position[0] - self._xpos) / self.right_bound
        ended = pl.position[1] < min(p.position[1] for p in self.platforms) + PLATFORM_HEIGHT
        ended = ended or any(pl.colliding(e) for e in self.enemies)
        if pl.position[0] >= self.right_bound:
            reward, ended = (self.right_bound - self._xpos) / self.right_bound, True
        return float(reward), bool(ended)

    def _obs(self) -> dict[str, np.ndarray]:
        pl, enemy = self.player, self._enemy()
        x = pl.position[0]
        if x < WIDTHS[0] + GAPS[0]:
            plat = (WIDTHS[0], WIDTHS[1], GAPS[0], 0.0, HEIGHTS[1] - HEIGHTS[0])
        elif x < WIDTHS[0] + GAPS[0] + WIDTHS[1] + GAPS[1]:
            plat = (WIDTHS[1], WIDTHS[2], GAPS[1], WIDTHS[0] + GAPS[0], HEIGHTS[2] - HEIGHTS[1])
        else:
            plat = (WIDTHS[2], 0.0, 0.0, WIDTHS[0] + GAPS[0] + WIDTHS[1] + GAPS[1], 0.0)
        raw = np.array([x, pl.velocity[0], enemy.position[0], enemy.dx, *plat])
        state = np.clip((raw + SHIFT) / SCALE, 0.0, 1.0).astype(np.float32)
        return {"state": state, "slot_mask": self._slots.mask.astype(np.float32)}
