"""The traffic projection is never left without a feasible phase: the fallback's order, random and hostile states
on every shipped and RESCO network (both candidate sets), and a projected SUMO run that used to stop at t=105."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sumolib")

from cps_lirl.domains.traffic.network import read_network  # noqa: E402
from cps_lirl.domains.traffic.spec import PhaseTable, SignalRules, SignalState, TrafficSpec  # noqa: E402
from cps_lirl.logic.spec import Checker, DiscreteConstraint  # noqa: E402
from cps_lirl.projection.projector import Projector  # noqa: E402
from tests.test_traffic_rules import RESCO_MAPS, SHIPPED, random_latent_episode, resco_net  # noqa: E402



def make_state(tab: PhaseTable, now: float, current: int, elapsed: float, age: np.ndarray, rng) -> SignalState:
    green = tab.green[current] if current >= 0 else np.zeros(tab.n, bool)
    red_since = np.where(green, now, now - age)
    k_in, k_out = len(tab.in_lanes), len(tab.out_lanes)
    return SignalState(tab, now, current, elapsed, red_since, green.copy(), rng.integers(0, 20, k_in).astype(float),
                       rng.integers(0, 30, k_in).astype(float), rng.integers(0, 30, k_out).astype(float))


def strict_mask(spec: TrafficSpec, s: SignalState, cands) -> np.ndarray:
    ok = np.ones(len(cands), dtype=bool)
    for c in spec.discrete:
        ok &= np.asarray(c.mask(s, cands.tasks, cands.resources), dtype=bool)
    return ok


NETS = [pytest.param(p, id=p.stem.split(".")[0]) for p in SHIPPED] + [pytest.param(m, id=m) for m in RESCO_MAPS]


@pytest.mark.parametrize("net", NETS)
def test_feasible_set_never_empty_and_projection_checked(net):
    path = net if isinstance(net, Path) else resco_net(net)
    inters = read_network(path).intersections
    rules = SignalRules()
    spec = TrafficSpec(rules)
    proj, checker = Projector(spec), Checker(spec)
    rng = np.random.default_rng(0)
    n_fallback = n_strict = 0
    for phases in ("all", "program"):
        for it in inters:
            tab = PhaseTable(it, rules, phases)
            r = tab.rules
            for trial in range(6):
                hostile = trial >= 3  # waits up to twice max red: starved movements the rules cannot all serve
                cur = int(rng.integers(-1, tab.k))
                elapsed = float(rng.uniform(0, 1.2 * r.max_green)) if cur >= 0 else 0.0
                age = rng.uniform(0, (2.0 if hostile else 0.6) * r.max_red, tab.n)
                s = make_state(tab, 500.0, cur, elapsed, age, rng)
                cands = spec.candidates(s)
                ok = spec.feasible_mask(s, cands)
                assert ok.any(), (it.tls_id, phases, trial)
                strict = strict_mask(spec, s, cands)
                z = rng.uniform(-3, 3, spec.latent_dim) if trial % 2 else np.full(spec.latent_dim, np.nan)
                res = proj.project(s, z)
                assert res.status == "ok"
                p = int(res.action.pairs[0, 0])
                assert ok[p]
                v = checker.violations(s, res.action)
                assert v["conflict"] == 0
                if strict.any():
                    n_strict += 1
                    assert sum(v.values()) == 0, (it.tls_id, phases, v)
                else:  # only the fallback was left: the checker still counts what it breaks
                    n_fallback += 1
                    assert p == spec.fallback(s)
                    assert sum(v.values()) >= 1, (it.tls_id, phases, v)
    assert n_strict > 0 and n_fallback > 0


def test_fallback_order():
    it = read_network(SHIPPED[0]).intersections[0]
    rules = SignalRules()
    tab = PhaseTable(it, rules, "all")
    spec = TrafficSpec(rules)
    rng = np.random.default_rng(1)
    g = tab.prog_order  # program greens, program order
    # keep the current green while another minimum green fits under the maximum
    s = make_state(tab, 300.0, g[0], 20.0, np.full(tab.n, 10.0), rng)
    assert spec.fallback(s) == g[0]
    # at 58 s of green it cannot be kept: the program's next green
    s = make_state(tab, 300.0, g[0], 58.0, np.full(tab.n, 10.0), rng)
    assert spec.fallback(s) == g[1]
    s = make_state(tab, 300.0, g[-1], 58.0, np.full(tab.n, 10.0), rng)
    assert spec.fallback(s) == g[0]  # the program's cycle wraps
    # a conflicting union is never kept; then the program green serving the link that waited longest
    union = int(np.flatnonzero(tab.conflicts > 0)[0])
    age = np.full(tab.n, 10.0)
    starving = int(np.flatnonzero(tab.green[g[2]] & ~tab.green[union])[0])
    age[starving] = 200.0
    s = make_state(tab, 300.0, union, 10.0, age, rng)
    p = spec.fallback(s)
    assert tab.program[p] and tab.green[p, starving]
    # before the first decision: the program green serving the longest wait
    s = make_state(tab, 300.0, -1, 0.0, age, rng)
    assert tab.green[spec.fallback(s), starving]


def test_fallback_is_all_red_where_no_phase_is_conflict_free():
    it = read_network(SHIPPED[0]).intersections[0]
    # a light whose every candidate conflicts (foes everywhere, no yields): the table adds all-red
    n = it.n_links
    from dataclasses import replace  # lazy: only this test builds a hostile intersection

    bad = replace(it, foes=~np.eye(n, dtype=bool), yields=np.zeros((n, n), bool), merge_yields=np.zeros((n, n), bool))
    tab = PhaseTable(bad, SignalRules(), "program")
    assert tab.phases[-1] == "r" * n and "conflict" in tab.notes
    spec = TrafficSpec(SignalRules())
    s = make_state(tab, 100.0, -1, 0.0, np.full(n, 5.0), np.random.default_rng(0))
    assert spec.fallback(s) == tab.k - 1
    assert spec.feasible_mask(s, spec.candidates(s)).any()


def test_mask_is_the_rules_where_they_leave_a_phase():
    assert issubclass(type(TrafficSpec().discrete[0]), DiscreteConstraint)
    it = read_network(SHIPPED[0]).intersections[0]
    tab = PhaseTable(it, SignalRules())
    spec = TrafficSpec()
    s = make_state(tab, 300.0, tab.prog_order[0], 10.0, np.full(tab.n, 20.0), np.random.default_rng(2))
    cands = spec.candidates(s)
    assert np.array_equal(spec.feasible_mask(s, cands), strict_mask(spec, s, cands))
    assert spec.feasible_mask(s, cands).sum() > 1


def test_projected_run_on_grid4x4_completes():
    pytest.importorskip("libsumo")
    from cps_lirl.domains.traffic.env import make_traffic  # lazy: libsumo is optional

    net = resco_net("grid4x4")
    env = make_traffic(net, net.parent / "grid4x4_1.rou.xml", horizon=300)
    try:
        m = random_latent_episode(env)
        assert m["horizon_s"] == 300 and m["decisions"] > 0
        assert m["violations"] == 0, {k: v for k, v in m.items() if k.startswith("violations/") and v}
    finally:
        env.close()


@pytest.mark.slow
def test_projected_random_on_arterial4x4_keeps_max_red():
    """The max-red schedule's choice of program green: serving the most waiting links let a later deadline crowd out
    an earlier one (17 max-red breaches in 1,200 s of this run, the first at 340 s); by urgency, none."""
    pytest.importorskip("libsumo")
    from cps_lirl.domains.traffic.env import make_traffic  # lazy: libsumo is optional

    net = resco_net("arterial4x4")
    env = make_traffic(net, net.parent / "arterial4x4_1.rou.xml", horizon=1200)
    spec = env.spec_logic
    fallbacks = 0

    def count_fallbacks() -> None:
        nonlocal fallbacks
        for a in env.agents:
            if env.at_decision(a):
                s = env.decision_state(a)
                fallbacks += int(not strict_mask(spec, s, spec.candidates(s)).any())

    try:
        m = random_latent_episode(env, before_step=count_fallbacks)
        assert fallbacks == 0 and m["violations"] == 0, (fallbacks, {k: v for k, v in m.items()
                                                                     if k.startswith("violations/") and v})
    finally:
        env.close()
