"""Traffic rules derived from the network: the conflict rule on a hand-made foe matrix, crossings, ``s`` and ``g``
links, rules taken from the program, and SUMO's own programs passing the checker (offline replay of every RESCO
and shipped network, and through SUMO on the RESCO maps)."""

from __future__ import annotations

import csv
import importlib.util
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sumolib")

from cps_lirl.domains.traffic.network import (  # noqa: E402
    MINOR, classify, conflict_matrix, conflicting_pairs, green_of, read_network, stop_of,
)
from cps_lirl.domains.traffic.program import program_timing  # noqa: E402
from cps_lirl.domains.traffic.spec import (  # noqa: E402
    REPORT_FIELDS, PhaseTable, SignalMonitor, SignalRules, SignalState, format_rules_report, intersection_rules,
    rules_report,
)
from cps_lirl.errors import ConfigError  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = [ROOT / "scenarios/sumo/grid3x5/grid3x5.net.xml", ROOT / "scenarios/sumo/spider/spider.net.xml"]
RESCO_MAPS = ("grid4x4", "arterial4x4", "cologne1", "cologne3", "cologne8", "ingolstadt1", "ingolstadt7", "ingolstadt21")


def resco_dir() -> Path | None:
    spec = importlib.util.find_spec("sumo_rl")
    if spec is None or not spec.submodule_search_locations:
        return None
    d = Path(list(spec.submodule_search_locations)[0]) / "nets" / "RESCO"
    return d if d.is_dir() else None


def resco_net(name: str) -> Path:
    d = resco_dir()
    if d is None:
        pytest.skip("sumo-rl's RESCO maps are not installed")
    return d / name / f"{name}.net.xml"


def random_latent_episode(env, seed: int = 0, before_step=None) -> dict:
    """One episode of uniform random latents (rng seeded ``seed``, env reset with ``seed``) on a live traffic env;
    ``before_step()`` runs before every step. Returns the episode metrics."""
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    info: dict = {}
    while env.agents:
        if before_step is not None:
            before_step()
        acts = {a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents}
        _, _, _, _, infos = env.step(acts)
        info = next(iter(infos.values()))
    return info["episode_metrics"]


def netgenerate(tmp: Path, name: str, *args: str) -> Path:
    sumo = pytest.importorskip("sumo")
    exe = Path(sumo.SUMO_HOME) / "bin" / "netgenerate"
    if not exe.is_file():
        pytest.skip("netgenerate is not installed")
    out = tmp / f"{name}.net.xml"
    subprocess.run([str(exe), "--grid", "--grid.number", "2", "--grid.attach-length", "100", *args, "-o", str(out)],
                   check=True, capture_output=True)
    return out


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    """Generated 2x2 grids: pedestrian crossings with minor greens, the same with actuated programs, right on red."""
    tmp = tmp_path_factory.mktemp("nets")
    ped = ("-j", "traffic_light", "--sidewalks.guess", "--crossings.guess")
    return {
        "crossings": netgenerate(tmp, "crossings", *ped),
        "actuated": netgenerate(tmp, "actuated", *ped, "--tls.default-type", "actuated"),
        "right_on_red": netgenerate(tmp, "ror", "-j", "traffic_light_right_on_red", "--turn-lanes", "1",
                                    "--tls.allred.time", "2"),
    }


def replay(path: Path, seconds: int = 900, rules: SignalRules | None = None) -> dict[str, int]:
    """Every light's program (durations as written, offset 0) shown to the monitor second by second."""
    rules = rules or SignalRules()
    net = read_network(path)
    tables = [PhaseTable(it, rules) for it in net.intersections]
    mon = SignalMonitor(tables, rules)
    seqs = [[st for d, st in t.inter.program for _ in range(int(round(d)))] for t in tables]
    for t in range(seconds):
        mon.observe(t, [s[t % len(s)] for s in seqs])
        mon.check_running(t + 1)
    return mon.counts


# -- the conflict rule, worked by hand ---------------------------------------------------------------------------
def test_conflict_rule_on_a_small_foe_matrix():
    # links: 0 through, 1 opposing left (crosses 0, yields to it), 2 right turn merging with 1 into one lane
    # (1 yields to 2 there), 3 a second left lane merging with 1 (3 yields to 1), 4 unrelated
    foes = np.zeros((5, 5), bool)
    for i, j in ((0, 1), (1, 2), (1, 3)):
        foes[i, j] = foes[j, i] = True
    yields = np.zeros((5, 5), bool)
    yields[1, 0] = yields[1, 2] = yields[3, 1] = True
    merge = np.zeros((5, 5), bool)
    merge[1, 2] = merge[3, 1] = True  # the merging pairs, as read: yields restricted to one target lane

    def pairs(state, merge_yields=merge):
        cm = conflict_matrix(foes, yields, classify(state), stop_of(state), merge_yields)
        return {(int(a), int(b)) for a, b in zip(*np.nonzero(np.triu(cm, 1)))}

    assert pairs("GGrrG") == {(0, 1)}  # two priority greens that cross: a conflict
    assert pairs("GgrrG") == set()  # the left as g, yielding by its response: none
    assert pairs("gGrrr") == {(0, 1)}  # the through as g does not yield to the left (no response bit)
    assert pairs("rgrrr") == set()  # one green alone
    assert pairs("GsrrG") == set()  # s yields to every foe, whatever the response
    assert pairs("rGsrr") == set()  # s against the link it merges with (its response does not yield)
    # the merge of 3 into 1's lane, both G: excused by the merge response, a conflict without it
    assert pairs("rGrGr") == set()
    assert pairs("rGrGr", None) == {(1, 3)}
    # the left as g against the right turn as G: 1 yields to 2 by response and is g: excused
    assert pairs("rgGrr") == set()
    # counted once per unordered pair, and the same through conflicting_pairs
    assert conflicting_pairs(foes, yields, "GGrrG", merge) == 1
    assert conflicting_pairs(foes, yields, "GsrrG", merge) == 0


# -- what the reader finds on generated networks ------------------------------------------------------------------
def test_crossings_are_links_with_foes(generated):
    net = read_network(generated["crossings"])
    inner = [it for it in net.intersections if "crossing" in it.link_kind]
    assert inner, "the generated grid has crossings"
    for it in inner:
        cross = np.array([k == "crossing" for k in it.link_kind])
        assert len(it.program[0][1]) == it.n_links  # the state covers the crossings (20 links, 16 vehicle)
        assert it.vehicle.sum() == it.n_links - cross.sum()
        # a crossing is a foe of the vehicle links that cross it, and turning vehicles yield to walkers
        assert it.foes[cross][:, ~cross].any()
        assert (it.yields[~cross][:, cross] & it.foes[~cross][:, cross]).any()
        # crossings carry no lane: approach and lane lists hold vehicle lanes only
        assert not any(ln.startswith(":") for ln in (*it.in_lanes, *it.out_lanes, *it.approach_lanes))
        # minor greens g in the program, no conflict under the rule
        assert any((classify(st) == MINOR).any() for _, st in it.program)
        for g in it.greens:
            assert it.conflicts(g) == 0, (it.tls_id, g)
        # the walk signal ends with red, not yellow: exempt from the yellow rule, by construction
        tab = PhaseTable(it, SignalRules())
        assert np.array_equal(tab.yellow_exempt & ~it.vehicle, cross)
        assert not tab.yellow_exempt[it.vehicle].any()


def test_s_links_yield_and_go_to_red_without_yellow():
    it = read_network(resco_net("grid4x4")).intersections[0]
    states = [st for _, st in it.program]
    assert any(stop_of(st).any() for st in states)
    for g in it.greens:
        assert it.conflicts(g) == 0
    # the program's s links (and only those) go straight to red; the checker asks no yellow of them
    t = program_timing(it)
    assert not t.no_yellow.any()
    counts = replay(resco_net("arterial4x4"), 600)
    assert sum(counts.values()) == 0, counts


def test_actuated_program_bounds_are_read(generated):
    net = read_network(generated["actuated"])
    it = next(i for i in net.intersections if "crossing" in i.link_kind)
    assert it.program_type == "actuated"
    greens = [k for k, (_, st) in enumerate(it.program) if green_of(st).any() and "y" not in st]
    assert any(it.phase_max[k] > it.program[k][0] for k in greens)  # maxDur above the written duration
    assert all(it.phase_min[k] <= it.program[k][0] <= it.phase_max[k] for k in range(len(it.program)))
    t = program_timing(it)
    # the longest red of a served link is measured with every phase at its longest
    assert float(t.longest_red[t.served].max()) >= max(it.phase_max[k] for k in greens)


def test_rules_taken_from_the_program_are_said():
    it = next(i for i in read_network(resco_net("cologne8")).intersections if i.tls_id == "32319828")
    rules, notes = intersection_rules(it, SignalRules())
    assert rules.max_green == 78 and "78 s" in notes["max_green"] and "60 s" in notes["max_green"]
    assert intersection_rules(it, SignalRules(derive=False)) == (SignalRules(derive=False), {})
    # a declared max red below what the program does: raised to the program's and noted
    low = PhaseTable(it, SignalRules(max_red=30))
    assert low.rules.max_red >= float(program_timing(it).longest_red[program_timing(it).served].max())
    assert "max_red" in low.notes


def test_rules_report_rows():
    net = read_network(resco_net("cologne8"))
    rows = rules_report(net, SignalRules())
    assert len(rows) == 7 * len(net.intersections)
    assert all(tuple(r) == REPORT_FIELDS for r in rows)
    by = {(r["tls_id"], r["rule"]): r for r in rows}
    mg = by[("32319828", "max_green")]
    assert mg["value"] == 78 and mg["declared"] == 60 and mg["source"] == "program"
    y = by[("32319828", "yellow")]
    assert y["executed"] >= y["value"] >= 3 and y["source"] == "network"
    assert by[("32319828", "conflict")]["value"] > 0
    text = format_rules_report(rows)
    assert text.splitlines()[0].split()[: len(REPORT_FIELDS)] == list(REPORT_FIELDS)
    assert len(text.splitlines()) == len(rows) + 1


def test_phases_choice():
    it = read_network(SHIPPED[0]).intersections[0]
    prog = PhaseTable(it, SignalRules(), phases="program")
    full = PhaseTable(it, SignalRules(), phases="all")
    assert prog.phases == list(it.greens) and prog.program.all() and (prog.conflicts == 0).all()
    assert full.phases[: len(it.greens)] == list(it.greens) and full.k > prog.k
    assert PhaseTable(it, SignalRules()).k == full.k  # the default
    with pytest.raises(ConfigError, match="phases"):
        PhaseTable(it, SignalRules(), phases="some")


# -- SUMO's own programs pass the checker ----------------------------------------------------------------------------
@pytest.mark.parametrize("name", RESCO_MAPS)
def test_resco_programs_replayed_pass(name):
    counts = replay(resco_net(name))
    assert sum(counts.values()) == 0, counts


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_programs_replayed_pass(path):
    counts = replay(path)
    assert sum(counts.values()) == 0, counts


@pytest.mark.parametrize("kind", ["crossings", "actuated", "right_on_red"])
def test_generated_programs_replayed_pass(generated, kind):
    counts = replay(generated[kind])
    assert sum(counts.values()) == 0, counts


def _routes_for(net_path: Path, tmp: Path) -> Path:
    """Flows between every pair of fringe edges of a generated grid (SUMO routes them)."""
    import sumolib  # lazy: optional extra [sumo]

    net = sumolib.net.readNet(str(net_path))
    fringe = {n.getID() for n in net.getNodes() if n.getID().startswith(("top", "bottom", "left", "right"))}
    edges = [e for e in net.getEdges() if e.allows("passenger")]
    ins = [e for e in edges if e.getFromNode().getID() in fringe]
    outs = [e for e in edges if e.getToNode().getID() in fringe]
    pairs = [(a.getID(), b.getID()) for a in ins for b in outs if b.getToNode() is not a.getFromNode()]
    flows = [f'  <flow id="f{k}" from="{a}" to="{b}" begin="0" end="600" vehsPerHour="30"/>'
             for k, (a, b) in enumerate(pairs)]
    path = tmp / "flows.rou.xml"
    path.write_text("<routes>\n" + "\n".join(flows) + "\n</routes>\n")
    return path


def run_program(net: Path, routes: Path, horizon: int) -> dict[str, float]:
    pytest.importorskip("libsumo")
    from cps_lirl.domains.traffic.env import make_traffic  # lazy: libsumo is optional

    env = make_traffic(net, routes, horizon=horizon, signals="fixed-time")
    try:
        env.reset(seed=0)
        info: dict = {}
        while env.agents:
            _, _, _, _, infos = env.step({})
            info = next(iter(infos.values()))
        return info["episode_metrics"]
    finally:
        env.close()


@pytest.mark.parametrize("name", RESCO_MAPS)
def test_resco_fixed_time_through_sumo_has_no_violation(name):
    net = resco_net(name)
    routes = sorted(net.parent.glob("*.rou.xml"))[0]
    m = run_program(net, routes, 300)
    assert m["violations"] == 0, {k: v for k, v in m.items() if k.startswith("violations/") and v}


@pytest.mark.parametrize("kind", ["crossings", "actuated"])
def test_generated_programs_through_sumo_have_no_violation(generated, kind, tmp_path):
    m = run_program(generated[kind], _routes_for(generated[kind], tmp_path), 300)
    assert m["arrived"] > 0
    assert m["violations"] == 0, {k: v for k, v in m.items() if k.startswith("violations/") and v}


def test_rules_follow_an_additional_actuated_program():
    from cps_lirl.domains.traffic.network import with_programs  # lazy: the one test of the additional reader

    net = read_network(SHIPPED[1])
    act = with_programs(net, SHIPPED[1].with_name("spider.actuated.add.xml"))
    it, base = act.intersections[1], net.intersections[1]
    assert it.program_type == "actuated" and base.program_type == "static"
    assert it.greens == base.greens and max(it.phase_max) == 50
    t = program_timing(it)
    tab = PhaseTable(it, SignalRules())
    # every other green at its maxDur, with the yellows and all-reds between: what a served link may wait
    assert tab.rules.max_red == float(t.longest_red[t.served].max()) > 120 and "max_red" in tab.notes
    assert PhaseTable(base, SignalRules()).rules.max_red == 120


def test_the_record_replays_exactly_in_plain_sumo(generated, tmp_path):
    """The exported ``signals.csv`` is what SUMO showed each second: set second by second in plain SUMO (libsumo,
    no program), it gives every vehicle the same trip as the program run (tripinfo equal). Cologne8's light
    32319828 opens with its 78 s green, its max_green: exactly at the limit, not a second over."""
    pytest.importorskip("libsumo")
    import libsumo  # lazy: optional extra [sumo]

    from cps_lirl.domains.traffic.env import make_traffic  # lazy: libsumo is optional
    from cps_lirl.domains.traffic.sumocfg import sumo_command  # lazy: with the env above

    def trips(path: Path) -> dict[str, tuple[str, str]]:
        return {t.get("id"): (t.get("arrival"), t.get("timeLoss")) for t in ET.parse(path).getroot().iter("tripinfo")}

    c8 = resco_net("cologne8")
    c8_routes = sorted(c8.parent.glob("*.rou.xml"))[0]
    for net, routes, begin in ((c8, c8_routes, 0), (c8, c8_routes, 25200),
                               (generated["crossings"], _routes_for(generated["crossings"], tmp_path), 0)):
        out = tmp_path / f"{net.name}.{begin}"
        env = make_traffic(net, routes, horizon=300, begin=begin, signals="fixed-time", tripinfo=True)
        try:
            env.reset(seed=0)
            while env.agents:
                env.step({})
            assert env.monitor.total() == 0, env.monitor.counts
            env.export_record(out)
        finally:
            env.close()
        if net == c8 and begin == 0:  # no traffic yet: the program's first green, then the next light
            run = [r["state"] for r in csv.DictReader((out / "signals.csv").open()) if r["tls_id"] == "32319828"]
            assert len(run) == 300 and run[:78] == [run[0]] * 78 and run[78] != run[0]
            continue
        by_t: dict[int, list[tuple[str, str]]] = {}
        for r in csv.DictReader((out / "signals.csv").open()):
            by_t.setdefault(int(r["time"]), []).append((r["tls_id"], r["state"]))
        again = tmp_path / f"{net.name}.{begin}.replay.xml"
        seed = int(np.random.default_rng(0).integers(0, 2**31 - 1))  # the SUMO seed reset(seed=0) gave
        libsumo.start(sumo_command(net, [routes], begin, seed, str(again), None, [], []))
        shown: dict[str, str] = {}
        try:
            for t in range(300):
                for tid, st in by_t[t]:
                    if shown.get(tid) != st:
                        libsumo.trafficlight.setRedYellowGreenState(tid, st)
                        shown[tid] = st
                libsumo.simulationStep()
        finally:
            libsumo.close()
        a, b = trips(out / "tripinfo.xml"), trips(again)
        assert len(a) > 0 and a == b, (net.name, len(a), len(b))


@pytest.mark.parametrize("name", RESCO_MAPS)
def test_resco_actuated_through_sumo_has_no_violation(name):
    """``signals="actuated"`` on a RESCO map (no ``.actuated.add.xml``): the generated programs keep ``max_red``,
    the rules are derived from them (:func:`~cps_lirl.domains.traffic.network.with_programs`), and what SUMO shows
    over the first 300 s of the benchmark hour keeps every rule."""
    resco_net(name)
    pytest.importorskip("libsumo")
    from cps_lirl.domains.traffic.env import make_traffic  # lazy: libsumo is optional

    env = make_traffic(sumocfg=f"resco:{name}", horizon=300, signals="actuated")
    try:
        assert env.generated is not None
        for tab in env.tables:
            assert tab.inter.program_type == "actuated" and tab.inter.program_id == "actuated"
            assert max(tab.inter.phase_max) <= env.rules.max_green and tab.rules.max_red <= env.rules.max_red
        env.reset(seed=0)
        while env.agents:
            _, _, _, _, infos = env.step({})
        m = next(iter(infos.values()))["episode_metrics"]
        assert m["arrived"] > 0
        assert m["violations"] == 0, {k: v for k, v in m.items() if k.startswith("violations/") and v}
    finally:
        env.close()


def test_a_run_in_progress_at_the_first_second_is_not_held_to_the_shortest_durations():
    """A light that opens in the last second of a yellow (a program mid-phase at ``begin``: ingolstadt21's
    243641585 at 57600 s) is not a short yellow; the same 1 s yellow after an observed green is."""
    net = read_network(SHIPPED[0])
    tab = PhaseTable(net.intersections[0], SignalRules())
    prog = [st for _, st in tab.inter.program]
    k = next(i for i, st in enumerate(prog) if "y" in st.lower())
    green, yellow, after = prog[k - 1], prog[k], prog[(k + 1) % len(prog)]

    def count(seq: list[str]) -> dict[str, int]:
        mon = SignalMonitor([tab], SignalRules())
        for t, st in enumerate(seq):
            mon.observe(t, [st])
            mon.check_running(t + 1)
        return mon.counts

    assert count([yellow] + [after] * 20)["yellow"] == 0
    assert count([green] * 20 + [yellow] + [after] * 20)["yellow"] >= 1
    opened_green = count([green] * 2 + [yellow] * 3 + [after] * 20)
    assert opened_green["min_green"] == 0 and opened_green["yellow"] == 0
    assert count([after] * 3 + [green] * 2 + [yellow] * 3 + [after] * 20)["min_green"] >= 1


# -- lights with a single green (issue 23) ------------------------------------------------------------------------
@pytest.fixture(scope="module")
def single_green(tmp_path_factory):
    """A 2x2 grid where every junction is a light, the fringe ones with one link: program ``G`` 82 s, ``y``, ``r``."""
    tmp = tmp_path_factory.mktemp("single")
    return netgenerate(tmp, "single", "--tls.guess", "--tls.guess.threshold", "0", "--sidewalks.guess",
                       "--crossings.guess", "-j", "traffic_light")


def _fringe_tables(net_path: Path, phases: str = "all") -> list[PhaseTable]:
    tabs = [PhaseTable(it, SignalRules(), phases) for it in read_network(net_path).intersections]
    return [t for t in tabs if len(t.inter.greens) == 1]


@pytest.mark.parametrize("phases", ["all", "program"])
def test_a_single_green_light_gets_all_red_to_end_its_green(single_green, phases):
    from cps_lirl.domains.traffic.spec import TrafficSpec  # lazy: only these tests build decision states

    tabs = _fringe_tables(single_green, phases)
    assert tabs, "the generated grid has no light with a single green"
    spec = TrafficSpec(SignalRules())
    for t in tabs:
        assert t.phases[-1] == "r" * t.n and int((t.conflicts == 0).sum()) == 2 and "phases" in t.notes
        assert not t.program[-1] and not t.green[-1].any()  # no max-red deadline of its own, not a program green
        g = t.prog_order[0]
        r = t.rules
        # at the maximum green: keeping is masked, all-red is the only feasible phase and the fallback's choice
        s = SignalState(t, 500.0, g, r.max_green - 1, np.full(t.n, 500.0), t.green[g].copy(),
                        np.zeros(len(t.in_lanes)), np.zeros(len(t.in_lanes)), np.zeros(len(t.out_lanes)))
        ok = spec.feasible_mask(s, spec.candidates(s))
        assert ok.tolist() == [q == t.k - 1 for q in range(t.k)]
        assert spec.fallback(s) == t.k - 1
        # after all-red the fallback goes back to the green (all-red is never held by it)
        s2 = SignalState(t, 515.0, t.k - 1, 0.0, np.full(t.n, 500.0), np.zeros(t.n, bool),
                         np.zeros(len(t.in_lanes)), np.zeros(len(t.in_lanes)), np.zeros(len(t.out_lanes)))
        assert spec.fallback(s2) == g


def test_projected_random_on_single_green_lights_cycles_and_keeps_every_rule(single_green, tmp_path):
    """Issue 23: the projection kept a one-green light's ``G`` for the whole run (a max_green violation per light);
    now it ends each green within max_green through yellow and red, as the light's program does."""
    pytest.importorskip("libsumo")
    from cps_lirl.domains.traffic.env import make_traffic  # lazy: libsumo is optional

    env = make_traffic(single_green, _routes_for(single_green, tmp_path), horizon=400)
    fringe = {t.inter.tls_id: t for t in _fringe_tables(single_green)}
    try:
        m = random_latent_episode(env)
        assert m["decisions"] > 0 and m["arrived"] > 0
        assert m["violations"] == 0, {k: v for k, v in m.items() if k.startswith("violations/") and v}
        for i, tid in enumerate(env.possible_agents):
            if tid not in fringe:
                continue
            seq = "".join(states[i] for _, states in env.signal_log)
            runs = [len(x) for x in seq.replace("y", " ").replace("r", " ").split()]
            assert "y" in seq and "r" in seq and max(runs) <= fringe[tid].rules.max_green, (tid, runs)
    finally:
        env.close()


def test_rules_report_lists_every_light_and_needs_no_routes(single_green):
    from cps_lirl.domains.traffic.env import TrafficEnv  # lazy: the env module, SUMO is not started

    env = TrafficEnv(single_green, None)
    try:
        rows = rules_report(env.network, env.rules, env.phases)
        assert list(dict.fromkeys(r["tls_id"] for r in rows)) == env.possible_agents
        assert set(_fringe_tables(single_green, "all")[0].notes) >= {"phases", "max_green"}
        with pytest.raises(ConfigError, match="routes"):
            env.reset(seed=0)
    finally:
        env.close()
