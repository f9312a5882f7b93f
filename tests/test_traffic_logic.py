"""Traffic logic: the per-second monitor on hand-made signal sequences, the state-dependent feasible set."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sumolib")

from cps_lirl.logic.spec import Checker  # noqa: E402
from cps_lirl.domains.traffic.spec import PhaseTable, SignalMonitor, SignalRules, SignalState, TrafficSpec  # noqa: E402
from cps_lirl.domains.traffic.network import SumoInputError, read_network  # noqa: E402
from cps_lirl.projection.projector import Projector  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
RULES = SignalRules()


@pytest.fixture(scope="module")
def table():
    net = read_network(ROOT / "scenarios/sumo/grid3x5/grid3x5.net.xml")
    return PhaseTable(net.intersections[0], RULES)


@pytest.fixture(scope="module")
def spider_table():
    net = read_network(ROOT / "scenarios/sumo/spider/spider.net.xml")
    return PhaseTable(net.intersections[1], RULES)


def play(table, segments, rules=RULES):
    """Feed ``[(state, seconds), ...]`` to a monitor second by second; returns the counts."""
    mon = SignalMonitor([table], rules)
    t = 0
    for st, secs in segments:
        for _ in range(secs):
            mon.observe(t, [st])
            t += 1
    mon.check_running(t)
    return mon.counts


def test_sumo_programs_show_no_violation(table, spider_table):
    for tab in (table, spider_table):
        prog = [(st, int(d)) for d, st in tab.inter.program]
        counts = play(tab, prog * 4)
        assert sum(counts.values()) == 0, counts


def test_monitor_counts_each_rule(table):
    from cps_lirl.domains.traffic.network import transition

    g0, g1, g2, g3 = table.inter.greens
    ((y02, _),) = transition(g0, g2, 3, 0)
    n_lost = int(np.count_nonzero(table.green[0] & ~table.green[table.index(g2)]))
    # green straight to another green: every link that lost green missed its yellow
    c = play(table, [(g0, 10), (g2, 10)])
    assert c["yellow"] == n_lost and sum(c.values()) == n_lost
    # a 2 s yellow is too short (one count per link whose yellow ended early)
    c = play(table, [(g0, 10), (y02, 2), (g2, 10)])
    assert c["yellow"] == int(np.count_nonzero(np.frombuffer(y02.encode(), np.uint8) == ord("y")))
    assert c["conflict"] == 0
    # a conflicting union shown for 4 s: conflicting pairs x seconds
    union = "GGGGrrrrGGGGrrrr"
    c = play(table, [(g0, 10), (union, 4)])
    assert c["conflict"] == 4 * table.inter.conflicts(union) > 0
    # a green shorter than min green (3 s) then a proper yellow (after an all-red: a run already showing at the
    # first recorded second is not held to min_green, its start is unknown)
    c = play(table, [("r" * len(g0), 5), (g0, 3), (y02, 3), (g2, 10)])
    assert c["min_green"] == n_lost and c["yellow"] == 0
    # the same green shown 61 s
    c = play(table, [(g0, 61), (y02, 3), (g2, 10)])
    assert c["max_green"] == 1
    c = play(table, [(g0, 60), (y02, 3), (g2, 10)])
    assert c["max_green"] == 0
    # a movement red for more than 120 s (the other axis under g0 for 125 s, max green raised)
    loose = SignalRules(max_green=500)
    c = play(table, [(g0, 125)], loose)
    other = table.served & ~table.green[0]
    assert c["max_red"] == int(np.count_nonzero(other)) and c["max_green"] == 0
    c = play(table, [(g0, 100)], loose)
    assert c["max_red"] == 0


def test_monitor_all_red_on_spider(spider_table):
    tab = spider_table
    a, b = tab.inter.greens[0], tab.inter.greens[-1]
    from cps_lirl.domains.traffic.network import transition

    good = transition(a, b, tab.yellow_s, tab.allred_s)
    assert [d for _, d in good] == [3, 2]
    assert sum(play(tab, [(a, 10), *good, (b, 10)]).values()) == 0
    # yellow without the all-red: the links gaining green right after a foe's yellow are counted
    c = play(tab, [(a, 10), good[0], (b, 10)])
    assert c["all_red"] > 0 and c["yellow"] == 0


def state(table, now=30.0, current=0, elapsed=10.0, red_since=None):
    n = table.n
    green = table.green[current] if current >= 0 else np.zeros(n, bool)
    rs = np.where(green, now, 0.0) if red_since is None else red_since
    k_in, k_out = len(table.in_lanes), len(table.out_lanes)
    return SignalState(table, now, current, elapsed, rs, green.copy(), np.arange(k_in, dtype=float),
                       np.arange(k_in, dtype=float) + 1, np.zeros(k_out))


def test_mask_removes_conflicts_and_keeps_within_max_green(table):
    spec = TrafficSpec()
    s = state(table)
    cands = spec.candidates(s)
    assert cands.features.shape == (table.k, spec.n_features)
    assert np.all(np.abs(cands.features) <= 1)
    ok = spec.feasible_mask(s, cands)
    assert not ok[table.conflicts > 0].any()
    assert ok[table.conflicts == 0].any()
    # keep the current phase: allowed at 10 s, not at 57 s (57 + 5 > 60)
    assert ok[0]
    s2 = state(table, elapsed=57.0)
    assert not spec.feasible_mask(s2, spec.candidates(s2))[0]


def test_max_red_makes_feasible_set_state_dependent(table):
    spec = TrafficSpec()
    now = 200.0
    g0 = table.green[0]
    # the protected left of the other axis (program green 3) has waited 116 s, everything else 20 s:
    # it must get green within 4 s, so only phases serving it right after the yellow survive
    left_other = table.green[table.index(table.inter.greens[3])] & ~g0
    rs = np.where(g0, now, now - 20.0)
    rs[left_other] = now - 116.0
    s = state(table, now=now, elapsed=20.0, red_since=rs)
    ok = spec.feasible_mask(s, spec.candidates(s))
    # only phases that give those links green (now, after the yellow) survive
    for p in np.flatnonzero(ok):
        assert np.all(table.green[p][left_other]), table.phases[p]
    assert ok.any()
    # at 110 s of waiting, keeping the current phase is still possible but only briefly:
    # the green time is bounded by the waiting movements' deadline, not by max green
    # (decision grid of 1 s so that every whole second is a possible green time)
    rules1 = SignalRules(decision_s=1)
    spec1, table1 = TrafficSpec(rules1), PhaseTable(table.inter, rules1)
    rs[left_other] = now - 110.0
    s_keep = state(table1, now=now, elapsed=20.0, red_since=rs)
    feasible, dmax = spec1.green_limit(s_keep, 0)
    assert feasible and dmax == 120 - 110 - 3  # the left must be green by now + 10, after a 3 s yellow
    # on the default 5 s grid only the minimum keep (5 s) fits before that deadline
    s_keep5 = state(table, now=now, elapsed=20.0, red_since=rs)
    assert spec.green_limit(s_keep5, 0) == (True, 5.0)
    # with the same waits but no starving link every conflict-free phase is admissible
    s_free = state(table, now=now, elapsed=20.0, red_since=np.where(g0, now, now - 20.0))
    ok_free = spec.feasible_mask(s_free, spec.candidates(s_free))
    assert ok_free.sum() > ok.sum()


def test_projection_is_feasible_for_hostile_latents(table):
    spec = TrafficSpec()
    proj = Projector(spec)
    checker = Checker(spec)
    rng = np.random.default_rng(0)
    now = 200.0
    for z in [np.full(7, np.nan), np.full(7, np.inf), -np.full(7, 1e9), *rng.uniform(-3, 3, (40, 7))]:
        rs = now - rng.uniform(0, 100, table.n)
        cur = int(rng.integers(0, 4))
        rs = np.where(table.green[cur], now, rs)
        s = state(table, now=now, current=cur, elapsed=float(rng.uniform(5, 60)), red_since=rs)
        res = proj.project(s, z)
        assert res.status == "ok"
        assert checker.total(s, res.action) == 0
        d = float(res.action.x[0][0])
        assert RULES.min_green <= d <= RULES.max_green
        p = int(res.action.pairs[0, 0])
        g = spec.snap(s, p, d)  # executed green: transition + green ends on the 5 s grid
        assert RULES.min_green <= g <= spec.green_limit(s, p)[1]
        assert (g + table.switch_time(cur, p)) % RULES.decision_s == 0


def test_bad_rules_are_one_line_errors(table):
    with pytest.raises(SumoInputError, match="above max_green"):
        TrafficSpec(SignalRules(min_green=30, max_green=20))
    with pytest.raises(SumoInputError, match="shorter than 3 s"):
        SignalRules(yellow_s=2).validate()
    with pytest.raises(SumoInputError, match="cannot be met"):
        PhaseTable(table.inter, SignalRules(max_red=20, derive=False))  # derive=True raises it, noted
    net = read_network(ROOT / "scenarios/sumo/grid3x5/grid3x5.net.xml")
    assert PhaseTable(net.intersections[0], SignalRules(yellow_s=4)).yellow_s == 4
