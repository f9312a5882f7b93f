"""Platform (gym-platform re-implemented): the Gymnasium contract, a run worked by hand from gym-platform's
equations, the return's bound, seeded episodes bit-identical."""

from __future__ import annotations

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from cps_lirl.domains.platform.env import DT, ENEMY_NOISE, PARAM_MAX, PLAYER_NOISE, TOTAL_WIDTH, PlatformEnv
from cps_lirl.errors import ConfigError
from cps_lirl.registry import SCENARIOS, make


def _act(slot: int, params: tuple[float, float, float]) -> dict:
    return {"slot": slot, "params": np.asarray(params, np.float32).reshape(3, 1)}


def test_registered_and_passes_the_env_checker() -> None:
    assert SCENARIOS.entry("platform/platform").domain == "platform"
    env = make("platform/platform")
    assert isinstance(env, PlatformEnv)
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    assert set(obs) == {"state", "slot_mask"} and obs["state"].shape == (9,)
    assert env.action_masks().tolist() == [True, True, True] and obs["slot_mask"].tolist() == [1.0, 1.0, 1.0]
    assert env.action_space["params"].shape == (3, 1)


def test_initial_state_is_gym_platforms_scaled_state_in_minus_one_one() -> None:
    # player x 0 (+20)/(1035+20), dx 0, enemy at 250-20 over 1035, enemy dx -30 (+30)/60, widths 250/275, 275/275,
    # gap 225/235, platform start 0, height difference 0: gym-platform's state in [0, 1]
    want = np.array([20 / 1055, 0.0, 230 / 1035, 0.0, 250 / 275, 1.0, 225 / 235, 0.0, 0.0])
    obs, _ = PlatformEnv(state_range="unit").reset(seed=0)
    np.testing.assert_allclose(obs["state"], want, rtol=1e-6)
    # by default 2 s - 1, MP-DQN's ScaledStateWrapper over gym-platform's Box(0, 1)
    env = PlatformEnv()
    obs, _ = env.reset(seed=0)
    np.testing.assert_allclose(obs["state"], 2 * want - 1, rtol=1e-6, atol=1e-7)
    assert env.observation_space["state"].low.min() == -1.0 and env.observation_space.contains(obs)
    assert make("platform/platform", state_range="unit").observation_space["state"].low.min() == 0.0
    with pytest.raises(ConfigError, match="state_range"):
        make("platform/platform", state_range="half")


def test_a_full_run_from_the_start_worked_by_hand() -> None:
    """run(30) from the start: 20 sub-steps of dt 0.05; each adds 30 to dx, less |N(0, 0.5 dt)|, bounds dx to
    [0, 70] on the ground, moves x by dx dt and decays dx by 0.99. The enemy's draw follows the player's."""
    seed = 3
    env = PlatformEnv()
    env.reset(seed=seed)
    _, reward, term, trunc, info = env.step(_act(0, (1.0, -1.0, -1.0)))  # 1.0 -> 30, the run's maximum
    assert info["param"] == 30.0 and info["substeps"] == 20 and not term and not trunc
    rng = np.random.default_rng(seed)  # gymnasium's np_random for this seed
    x, dx = 0.0, 0.0
    for _ in range(20):
        dx = max(min(dx + 30.0 - abs(rng.normal(0.0, PLAYER_NOISE * DT)), 100.0), 0.0)
        dx = min(dx, 70.0)
        x += dx * DT
        dx *= 0.99
        rng.normal(0.0, ENEMY_NOISE * DT)  # the enemy's jitter
    assert env.player.position[0] == x and env.player.velocity[0] == dx
    assert reward == x / TOTAL_WIDTH
    # without the noise: 30 * 0.05 + 59.7 * 0.05 + 18 sub-steps at the cap of 70, and dx ends at 70 * 0.99
    assert abs(x - (1.5 + 2.985 + 18 * 3.5)) < 0.02 and dx == 70.0 * 0.99


def test_parameters_map_onto_the_bounds_and_returns_are_at_most_one() -> None:
    env = PlatformEnv()
    rng = np.random.default_rng(0)
    env.reset(seed=1)
    _, _, _, _, info = env.step(_act(2, (0.0, 0.0, 0.0)))
    assert info["action"] == "leap" and info["param"] == PARAM_MAX[2] / 2
    for ep in range(20):
        env.reset(seed=ep)
        ret, done = 0.0, False
        while not done:
            a = {"slot": int(rng.integers(3)), "params": rng.uniform(-1, 1, (3, 1)).astype(np.float32)}
            obs, r, term, trunc, info = env.step(a)
            assert info["cost"] == 0 and r >= -1e-12
            ret, done = ret + r, term or trunc
        assert ret <= 1.0 + 1e-9
        assert abs(ret - env.player.position[0] / TOTAL_WIDTH) < 1e-9  # rewards telescope to the distance covered


def test_seeded_episodes_are_identical() -> None:
    def episode(seed: int) -> list:
        env = PlatformEnv()
        obs, _ = env.reset(seed=seed)
        out = [obs["state"].tobytes()]
        for k, p in [(0, 0.5), (1, 0.2), (2, 0.9), (0, -0.5), (2, 1.0), (1, 1.0)]:
            obs, r, term, trunc, _ = env.step(_act(k, (p, p, p)))
            out.append((obs["state"].tobytes(), r, term))
            if term or trunc:
                break
        return out

    assert episode(7) == episode(7)
    assert episode(7) != episode(8)


class _VectorPlayer:
    """gym-platform's player as it is written there, NumPy 2-vectors (the reference of the float form)."""

    def __init__(self) -> None:
        self.position, self.velocity = np.array((0.0, 40.0)), np.array((0.0, 0.0))

    def accelerate(self, accel: np.ndarray, rng: np.random.Generator, dt: float = DT) -> None:
        accel = np.clip(accel, (-600.0, -4000.0), (600.0, 4000.0))  # MAX_DDX, MAX_DDY
        self.velocity += accel * dt
        self.velocity[0] -= abs(rng.normal(0.0, PLAYER_NOISE * dt))
        self.velocity = np.clip(self.velocity, (-100.0, -200.0), (100.0, 200.0))
        self.velocity[0] = max(self.velocity[0], 0.0)

    def jump_to(self, diffx: float, dy0: float, rng: np.random.Generator) -> None:
        time = 2.0 * dy0 / 9.8 + 1.0
        dx0 = np.clip(diffx / time - self.velocity[0], -600.0, 200.0 - dy0)
        self.accelerate((np.array((dx0, dy0)) - np.abs(rng.normal(0.0, 1.0, 2))) / DT, rng)


def test_the_float_simulator_is_gym_platforms_vector_form_bit_for_bit() -> None:
    """Sub-steps of run, hop, leap and falling, the player's float form against the 2-vector form above."""
    rng_a, rng_b, pick = np.random.default_rng(4), np.random.default_rng(4), np.random.default_rng(0)
    env = PlatformEnv()
    ref = _VectorPlayer()
    for _ in range(400):
        k, p = int(pick.integers(4)), float(pick.uniform(0, 700))
        if k == 0:
            env.player.run(p / 24, DT, rng_a)
            ref.accelerate(np.array((p / 24 / DT, 0.0)), rng_b, DT)
        elif k in (1, 2):
            dy0 = 35.0 if k == 1 else 25.0
            env.player.jump_to(p, dy0, 1.0, rng_a)
            ref.jump_to(p, dy0, rng_b)
        else:
            env.player.fall(rng_a)
            ref.accelerate(np.array((0.0, -9.8)), rng_b)
        env.player.update(DT)
        ref.position += ref.velocity * DT
        ref.position[0] = np.clip(ref.position[0], 0.0, TOTAL_WIDTH)
        ref.velocity[0] *= 0.99
        if ref.position[1] < -100:  # fallen far: back on the ground, both
            env.player.y, env.player.vy, ref.position[1], ref.velocity[1] = 40.0, 0.0, 40.0, 0.0
        assert (env.player.x, env.player.y) == tuple(ref.position)
        assert (env.player.vx, env.player.vy) == tuple(ref.velocity)
