"""The traffic spec's compiled kernel (``kernels.phase_numbers``) equals its numpy/Python references bit for bit: the
max-red admissibility, the green-time bounds and the features of every candidate phase, on random and hostile
states of every shipped and RESCO network (both candidate sets), and on the states of a seeded SUMO episode."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sumolib")

from cps_lirl.domains.traffic.network import read_network  # noqa: E402
from cps_lirl.domains.traffic.spec import PhaseTable, SignalRules, SignalState, TrafficSpec  # noqa: E402
from tests.test_traffic_fallback import NETS, make_state  # noqa: E402
from tests.test_traffic_rules import resco_net  # noqa: E402


def assert_same(spec: TrafficSpec, s: SignalState) -> None:
    ok, lb, ub = spec.limits(s)
    ok_r, lb_r, ub_r = spec.limits_reference(s)
    assert np.array_equal(ok, ok_r)
    assert np.array_equal(lb, lb_r) and np.array_equal(ub, ub_r)  # bit for bit (no tolerance)
    f, f_r = spec.phase_features(s), spec.phase_features_reference(s)
    assert f.shape == f_r.shape and np.array_equal(f, f_r)


@pytest.mark.parametrize("net", NETS)
def test_kernel_equals_reference_on_random_states(net):
    path = net if isinstance(net, Path) else resco_net(net)
    inters = read_network(path).intersections
    rng = np.random.default_rng(7)
    spec = TrafficSpec(SignalRules())
    n_ok = n_blocked = 0
    for rules in (SignalRules(), SignalRules(decision_s=1, max_red=90.0), SignalRules(derive=False, max_red=400.0)):
        for phases in ("all", "program"):
            for it in inters:
                try:
                    tab = PhaseTable(it, rules, phases)
                except Exception:  # a declared rule this light cannot keep (derive=False): not a state to test
                    continue
                r = tab.rules
                for trial in range(8):
                    cur = int(rng.integers(-1, tab.k))
                    elapsed = float(rng.uniform(0, 1.2 * r.max_green)) if cur >= 0 else 0.0
                    scale = (2.0 if trial >= 4 else 0.6) * r.max_red  # hostile: waits past the deadline
                    age = rng.uniform(0, scale, tab.n)
                    if trial == 7:  # ties in the deadlines: the urgency order is the stable one
                        age = np.round(age / 10.0) * 10.0
                    s = make_state(tab, float(rng.uniform(100, 4000)), cur, elapsed, age, rng)
                    assert_same(spec, s)
                    ok = spec.limits(s)[0]
                    n_ok += int(ok.any())
                    n_blocked += int(not ok.all())
    assert n_ok > 0 and n_blocked > 0  # both admissible and blocked phases were compared


def test_kernel_equals_reference_over_a_sumo_episode():
    pytest.importorskip("libsumo")
    from cps_lirl.registry import make  # lazy: libsumo is optional

    env = make("traffic/grid3x5", horizon=600)
    spec = env.spec_logic
    rng = np.random.default_rng(3)
    n = 0
    try:
        env.reset(seed=5)
        while env.agents:
            for a in env.agents:
                if env.at_decision(a):
                    assert_same(spec, env.decision_state(a))
                    n += 1
            env.step({a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents})
    finally:
        env.close()
    assert n > 100
