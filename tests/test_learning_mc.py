"""The critic's Monte-Carlo target (``mc_mix``, issue 21): returns in the replay buffer, per stream, in checkpoints,
and what they are for: a reward at an episode's end reaches its first decision at once."""

from __future__ import annotations

import numpy as np
import torch

from cps_lirl.agents.base import ReplayBuffer, Transition
from cps_lirl.agents.ddpg import DDPGAgent


def _t(obs: np.ndarray, reward: float, terminated: bool = False, truncated: bool = False) -> Transition:
    return Transition(np.asarray(obs, np.float32), np.zeros(2, np.float32), float(reward), np.asarray(obs, np.float32),
                      terminated, truncated, 0.0, None)


def test_replay_returns_are_discounted_and_lost_on_overwrite():
    buf = ReplayBuffer(3, 2, 4)
    rows = [buf.add(_t(np.zeros(3), r)) for r in (1.0, 2.0, 3.0)]
    buf.set_returns(rows, 0.5)
    np.testing.assert_allclose(buf.ret[:3], [1 + 0.5 * (2 + 0.5 * 3), 2 + 0.5 * 3, 3])
    assert buf.has_ret[:3].tolist() == [1, 1, 1]
    buf.add(_t(np.zeros(3), 0.0))
    buf.add(_t(np.zeros(3), 0.0))  # wraps onto row 0
    assert buf.has_ret[0] == 0 and buf.ret[0] == 0 and buf.has_ret[1] == 1


def test_ddpg_returns_per_stream_terminated_only_and_in_checkpoints(tmp_path):
    ag = DDPGAgent(3, 2, seed=0, mc_mix=0.5, gamma=0.9, learning_starts=1000, buffer_size=1000)
    for i in range(3):  # streams a and b interleaved; a terminates, b is cut, c stays open
        ag.observe(_t(np.full(3, i), 1.0, terminated=i == 2), "a")
        ag.observe(_t(np.full(3, i), 2.0, truncated=i == 2), "b")
        ag.observe(_t(np.full(3, i), 3.0), ("c", 1))
    ret, has = ag.buffer.ret[:9].reshape(3, 3), ag.buffer.has_ret[:9].reshape(3, 3)
    np.testing.assert_allclose(ret[:, 0], [1 + 0.9 + 0.81, 1.9, 1.0], rtol=1e-6)
    assert has[:, 0].tolist() == [1, 1, 1] and not has[:, 1:].any()
    ag.save(tmp_path / "a.pt")
    back = DDPGAgent(3, 2, seed=0, mc_mix=0.5, gamma=0.9, learning_starts=1000, buffer_size=1000)
    back.load(tmp_path / "a.pt")
    assert back._open == {("c", 1): [2, 5, 8]}
    np.testing.assert_array_equal(back.buffer.ret, ag.buffer.ret)
    back.observe(_t(np.zeros(3), 3.0, terminated=True), ("c", 1))  # the open episode ends after the resume
    np.testing.assert_allclose(back.buffer.ret[[2, 5, 8, 9]], [3 * (1 + 0.9 + 0.81 + 0.729), 3 * 2.71, 3 * 1.9, 3.0],
                               rtol=1e-6)


def test_checkpoint_without_returns_loads_into_an_mc_agent(tmp_path):
    old = DDPGAgent(3, 2, seed=0, learning_starts=1000, buffer_size=1000)  # mc_mix 0: the buffer saves no returns
    for i in range(4):
        old.observe(_t(np.full(3, i), 1.0, terminated=i == 3))
    old.save(tmp_path / "old.pt")
    assert "ret" not in old.state_dict()["buffer"]
    new = DDPGAgent(3, 2, seed=0, mc_mix=0.5, learning_starts=1000, buffer_size=1000)
    new.load(tmp_path / "old.pt")
    assert len(new.buffer) == 4 and not new.buffer.has_ret.any()


def _chain_q0(mc_mix: float, updates: int = 300) -> float:
    """Q at the first of 20 decisions whose only reward is +10 on the last one (gamma 1), after ``updates``."""
    torch.manual_seed(0)
    T = 20
    ag = DDPGAgent(T, 2, seed=0, gamma=1.0, mc_mix=mc_mix, learning_starts=1000, buffer_size=1000, batch_size=64)
    eye = np.eye(T, dtype=np.float32)
    rng = np.random.default_rng(0)
    for _ in range(20):
        for t in range(T):
            z = rng.uniform(-1, 1, 2).astype(np.float32)
            nxt = eye[t + 1] if t + 1 < T else np.zeros(T, np.float32)
            ag.observe(Transition(eye[t], z, 10.0 if t == T - 1 else 0.0, nxt, t == T - 1, False, 0.0, None))
    for _ in range(updates):
        ag.update()
    with torch.no_grad():
        return float(ag.critic(torch.as_tensor(eye[:1]), torch.zeros(1, 2)).item())


def test_mc_target_carries_a_late_reward_to_the_first_decision():
    q_mc, q_td = _chain_q0(1.0), _chain_q0(0.0)
    assert abs(q_mc - 10.0) < 2.0, q_mc  # the return's regression: about right after 300 updates
    assert q_td < 5.0, q_td  # the one-step target: the reward has not come back 19 decisions yet
