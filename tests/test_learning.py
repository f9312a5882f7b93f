"""Learning to a metric (slow): LIRL-DDPG on J10R3 at alpha 0.5 beats the random feasible policy clearly.

Measured on 2026-12-14 (2 busy cores, ~5 min): after 200 episodes the greedy policy reached
makespan 36.4 s, energy 1892 J, objective +8.96 over 10 evaluation episodes, against the random
feasible policy's 78.8 s, 2247 J, +0.99 on the same seeds (objective unit: one random-rollout
standard deviation). The bound below asks for +4, less than half the measured gain, so that seed
and platform noise do not fail it while a broken learner (which stays near the random policy's
0 to 1) does.
"""

from __future__ import annotations

import pytest

from cps_lirl.experiments.run import RunConfig, evaluate, train


@pytest.mark.slow
def test_ddpg_200_episodes_beats_random_on_j10r3(tmp_path):
    run = train(RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=200, seed=0, alpha=0.5),
                tmp_path, progress=False)
    learned = evaluate(str(run), episodes=10).summary()["mean"]
    random = evaluate("assembly/J10R3", policy="random", episodes=10, alpha=0.5).summary()["mean"]
    assert learned["violations"] == 0 and random["violations"] == 0
    assert learned["objective"] >= random["objective"] + 4.0, (learned, random)
    assert learned["makespan"] < random["makespan"] and learned["energy"] < random["energy"]


@pytest.mark.slow
def test_ddpg_on_grid3x5_beats_max_pressure(tmp_path):
    """Traffic goal: LIRL's average delay at most 0.85x max-pressure's, throughput at least its.

    Measured on 2026-12-14 (2 busy cores): 28 training episodes of 900 s (about 10 minutes), then
    full hours on seeds 20000-20002: delay 24.74 s and 2925 veh/h against max-pressure's 36.84 s and
    2915 veh/h, zero violations. One evaluation hour here; throughput may fall short of
    max-pressure's by 0.5% (a handful of vehicles in an hour) before the test fails.
    """
    run = train(RunConfig(scenario="traffic/grid3x5", agent="lirl-ddpg", episodes=28, seed=0,
                          env_options={"horizon": 900.0}, checkpoint_every=4), tmp_path, progress=False)
    learned = evaluate(str(run), episodes=1, seed=20000, env_options={"horizon": 3600.0}).summary()["mean"]
    mp = evaluate("traffic/grid3x5", policy="max-pressure", episodes=1, seed=20000,
                  env_options={"horizon": 3600.0}).summary()["mean"]
    assert learned["violations"] == 0 and mp["violations"] == 0
    assert learned["delay"] <= 0.85 * mp["delay"], (learned, mp)
    assert learned["throughput"] >= 0.995 * mp["throughput"], (learned, mp)
