"""Learning to a metric (slow): LIRL-DDPG on J10R3 at alpha 0.5 beats the random feasible policy clearly.

Measured on 2026-12-14 (2 busy cores, about 2-4 min): with the trajectory latent decoded between each
segment's time- and energy-optimal parameters (the env default), Ornstein-Uhlenbeck exploration and a
pre-tanh penalty (``ASSEMBLY_DDPG`` below) and the best of the greedy policies scored every 10
episodes, 200 episodes give makespan 35.97 s, energy 1732 J, objective +10.21; the random feasible
policy (uniform latents through the same decoding and projection) gives 38.79 s, 1879 J, +8.76 on
10 evaluation episodes (objective unit: one random-rollout standard deviation of the *box* decoding,
see ``scripts/make_assembly_scenarios.py``). For context, energy-opt / time-opt / cpsat-ref score
+10.58 / +9.15 / +10.55 (60 s CP-SAT). The bound below asks for +0.8 over random, a little over half
the measured gain, so that seed and platform noise do not fail it while a learner that does not
learn (which stays at the random policy's level) does.

Measured again on 2026-12-17, after the projection's scores became a compiled loop (the same numbers
up to the last bit of some sums, which 200 episodes of DDPG amplify like any float change): seed 0
gives 41.16 s, 1680 J, +9.95 and seed 1 36.45 s, 1763 J, +9.92; the code before that change gives
37.33 s, 1736 J, +10.01 for seed 0 on the same day (the library versions of a fresh set-up moved it
from Dec 14's numbers too). Seed 0 now trades makespan for energy
(worse makespan than random, 10.6% less energy) at a better weighted objective, which is what the
learner optimises; so the test asks for the objective and for no violations, not for both raw
measures to beat random's.
"""

from __future__ import annotations

import pytest

from cps_lirl.experiments.run import RunConfig, evaluate, train

ASSEMBLY_DDPG = {"noise_type": "ou", "noise_std": 0.5, "noise_decay_steps": 8000, "preact_penalty": 0.01}


@pytest.mark.slow
def test_ddpg_200_episodes_beats_random_on_j10r3(tmp_path):
    run = train(RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=200, seed=0, alpha=0.5,
                          agent_options=ASSEMBLY_DDPG, select_every=10), tmp_path, progress=False)
    learned = evaluate(str(run), episodes=1).summary()["mean"]
    random = evaluate("assembly/J10R3", policy="random", episodes=10, alpha=0.5).summary()["mean"]
    assert learned["violations"] == 0 and random["violations"] == 0
    assert learned["objective"] >= random["objective"] + 0.8, (learned, random)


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
