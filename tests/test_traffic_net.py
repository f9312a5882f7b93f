"""SUMO network helpers read from the committed networks: links, foes, programs, candidate phases, transitions."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sumolib")

from cps_lirl.domains.traffic.network import (  # noqa: E402
    SumoInputError, candidate_phases, check_routes, classify, green_of, read_network, transition, YELLOW,
)

ROOT = Path(__file__).resolve().parents[1]
GRID = ROOT / "scenarios/sumo/grid3x5/grid3x5.net.xml"
SPIDER = ROOT / "scenarios/sumo/spider/spider.net.xml"


@pytest.fixture(scope="module")
def grid():
    return read_network(GRID)


@pytest.fixture(scope="module")
def spider():
    return read_network(SPIDER)


def test_grid_has_fifteen_lights_with_four_greens(grid):
    assert len(grid.tls_ids) == 15
    for it in grid.intersections:
        assert it.n_links == 16
        assert len(it.greens) >= 4  # protected lefts: through+right, left, for each axis
        assert it.yellow_s >= 3
        assert it.allred_s == 0
        assert len(it.approaches()) == 4
        # every controlled link is green in some program phase
        served = np.any([green_of(g) for g in it.greens], axis=0)
        assert served.all()


def test_foes_are_symmetric_and_programs_conflict_free(grid, spider):
    for net in (grid, spider):
        for it in net.intersections:
            assert np.array_equal(it.foes, it.foes.T)
            assert not np.any(np.diag(it.foes))
            assert it.foes.any()
            for g in it.greens:
                assert it.conflicts(g) == 0, (it.tls_id, g)


def test_through_and_opposing_left_are_foes_and_left_yields(grid):
    it = grid.intersections[0]
    # links 0..3 are one approach (right, straight, straight, left), 8..11 the opposite approach
    assert it.link_dir[:4] == ("r", "s", "s", "l")
    left, opp_through = 3, 9
    assert it.link_from[left].rsplit("_", 1)[0] != it.link_from[opp_through].rsplit("_", 1)[0]
    assert it.foes[left, opp_through]
    assert it.yields[left, opp_through] and not it.yields[opp_through, left]


def test_conflicting_union_is_flagged(grid):
    it = grid.intersections[0]
    cands = candidate_phases(it)
    assert cands[: len(it.greens)] == list(it.greens)
    # the union of the through phase and its protected-left phase makes the left a priority green
    # against the opposing through traffic: a conflict the foe relation must catch
    union = "GGGGrrrrGGGGrrrr"
    assert union in cands
    assert it.conflicts(union) > 0
    # the permissive version (left yields, 'g') is SUMO's own phase and conflict-free
    assert it.conflicts("GGGgrrrrGGGgrrrr") == 0
    # all four approaches green at once crosses everything
    assert it.conflicts("GGGgGGGgGGGgGGGg") > it.conflicts(union)
    # split phases (one approach at a time) never conflict
    for st in cands:
        n_app = {it.link_from[k].rsplit("_", 1)[0] for k in np.flatnonzero(green_of(st))}
        if len(n_app) == 1:
            assert it.conflicts(st) == 0
    n_bad = sum(it.conflicts(st) > 0 for st in cands)
    assert 0 < n_bad < len(cands)


def test_transition_yellow_at_least_three_seconds(grid, spider):
    it = grid.intersections[0]
    a, b = it.greens[0], it.greens[2]
    tr = transition(a, b, it.yellow_s, it.allred_s)
    assert len(tr) == 1
    y, secs = tr[0]
    assert secs >= 3
    cls = classify(y)
    leaving = green_of(a) & ~green_of(b)
    assert np.all(cls[leaving] == YELLOW)
    assert not np.any(green_of(y) & ~green_of(a))  # nothing gains green during the yellow
    assert transition(a, a, 3, 0) == []
    # keeping the left green while the through stops: the left keeps its character
    tr2 = transition(it.greens[0], it.greens[1], 3, 0)
    assert tr2[0][0][3] == it.greens[0][3]
    # spider has all-red 2 s: yellow, then all-red for the links that left
    s = spider.intersections[1]
    tr3 = transition(s.greens[0], s.greens[-1], s.yellow_s, s.allred_s)
    assert [d for _, d in tr3] == [3, 2]
    assert not green_of(tr3[1][0]).any() or np.all(green_of(tr3[1][0]) <= green_of(s.greens[0]) & green_of(s.greens[-1]))


def test_bad_inputs_are_one_line_errors(tmp_path):
    with pytest.raises(SumoInputError, match="not found"):
        read_network(tmp_path / "nope.net.xml")
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge")
    with pytest.raises(SumoInputError, match="not well-formed"):
        read_network(bad)
    notl = tmp_path / "notl.net.xml"
    notl.write_text('<net version="1.20"><location netOffset="0,0" convBoundary="0,0,1,1" '
                    'origBoundary="0,0,1,1" projParameter="!"/></net>')
    with pytest.raises(SumoInputError, match="no traffic lights"):
        read_network(notl)
    r = tmp_path / "r.rou.xml"
    r.write_text("<routes></routes>")
    with pytest.raises(SumoInputError, match="no vehicle"):
        check_routes(r)
    r.write_text('<routes><trip id="x" depart="0" from="nope" to="A0B0"/></routes>')
    with pytest.raises(SumoInputError, match="not in the network"):
        check_routes(r, {"A0B0"})
    assert check_routes(ROOT / "scenarios/sumo/grid3x5/grid3x5.rou.xml") > 2500
