"""Platform (gym-platform re-implemented): the Gymnasium contract, a run worked by hand from gym-platform's
equations, the return's bound, seeded episodes bit-identical."""

from __future__ import annotations

import numpy as np
from gymnasium.utils.env_checker import check_env

from cps_lirl.domains.platform.env import DT, ENEMY_NOISE, PARAM_MAX, PLAYER_NOISE, TOTAL_WIDTH, PlatformEnv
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


def test_initial_state_is_gym_platforms_scaled_state() -> None:
    obs, _ = PlatformEnv().reset(seed=0)
    # player x 0 (+20)/(1035+20), dx 0, enemy at 250-20 over 1035, enemy dx -30 (+30)/60, widths 250/275, 275/275,
    # gap 225/235, platform start 0, height difference 0
    want = [20 / 1055, 0.0, 230 / 1035, 0.0, 250 / 275, 1.0, 225 / 235, 0.0, 0.0]
    np.testing.assert_allclose(obs["state"], want, rtol=1e-6)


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
