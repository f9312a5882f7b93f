"""SUMO network helpers: signal programs, controlled links and the conflict (foe) relation.

Everything here is *read from the network file* (with ``sumolib``), never typed in by hand:

* every traffic light's controlled links (tls link index -> incoming lane, outgoing lane, direction);
* the junction's right-of-way table: which links are *foes* (their paths cross or merge) and which
  link must *yield* to which (the ``response`` bits), mapped from junction request indices to tls
  link indices through the connections;
* the signal program: its green phases, the yellow time and the all-red time it uses.

From these the module derives what the traffic logic needs: the candidate green phases an
intersection may show (the program's own greens, one "split" phase per approach, and pairwise
unions of program greens -- a phase the agent can compose, which may well conflict), whether a
phase is conflict-free, and the yellow / all-red transition between two phases.

Signal state characters follow SUMO (``r`` red, ``y`` yellow, ``g`` green that yields, ``G``
priority green, ``s`` green after stopping, ``o``/``O`` off).  The conflict rule, from the
junction's ``foes`` (paths cross or merge) and ``response`` (who yields to whom) bits: two foe
links ``i``, ``j`` shown green at once are a conflict unless

* one of them is a yielding green ``g``/``o`` whose response says it yields to the other (SUMO's
  permissive left: ``g`` turning left across a ``G`` through movement), or
* the two merge into the same outgoing lane and the response says one yields to the other,
  whatever their greens (SUMO resolves a merge on its internal lanes by that response even between
  two ``G``: on RESCO's ingolstadt7 two left-turn lanes shown ``G`` merge into one lane), or
* one of them is ``s`` (stop, then go): SUMO lets a vehicle on an ``s`` link pass only after a full
  stop and "if no vehicle uses a higher priority foe edge", i.e. it yields to *every* foe, whatever
  the response bits say (those are computed for the right-on-red junction as if it were green:
  on RESCO's grid4x4 the ``s`` right turn does not "yield" to the merging opposite left, yet SUMO
  keeps it stopped while that left runs).

Two priority greens ``G`` whose paths cross always conflict, as do two yielding greens of which neither
yields to the other.  Pedestrian crossings are links of the traffic light like any other: their
request rows (walking area -> crossing connections, which ``sumolib`` does not list among the
light's connections) are read from the file, so the conflict rule covers walkers and vehicles.
A link index that no connection uses (SUMO allows them) is kept in the state, never a foe, and
serves nothing.

Bad input raises :class:`SumoInputError` (a :class:`~cps_lirl.errors.UserError`, hence a
``ValueError``) with a one-line message, before any simulation starts.
"""

from __future__ import annotations

import itertools
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from cps_lirl.errors import UserError

#: classes of signal characters
RED, YELLOW, MINOR, MAJOR = 0, 1, 2, 3
_CLASS = np.zeros(256, dtype=np.uint8)  # unknown characters are red
for _c in "yY":
    _CLASS[ord(_c)] = YELLOW
for _c in "gso":
    _CLASS[ord(_c)] = MINOR
for _c in "GO":
    _CLASS[ord(_c)] = MAJOR

#: effective length of one queued vehicle (default car 5 m + min gap 2.5 m)
VEHICLE_SPACE_M = 7.5


class SumoInputError(UserError):
    """A SUMO network or route file (or a signal option) cannot be used; the message is one line."""


def classify(state: str | bytes | np.ndarray) -> np.ndarray:
    """Per-link class (RED, YELLOW, MINOR, MAJOR) of a SUMO state string (or its ASCII codes)."""
    if isinstance(state, str):
        state = state.encode("ascii")
    if isinstance(state, (bytes, bytearray)):
        state = np.frombuffer(state, dtype=np.uint8)
    return _CLASS[state]


def stop_of(state: str | bytes | np.ndarray) -> np.ndarray:
    """Boolean mask of links shown ``s`` (green after a full stop: yields to every foe)."""
    if isinstance(state, str):
        state = state.encode("ascii")
    if isinstance(state, (bytes, bytearray)):
        state = np.frombuffer(state, dtype=np.uint8)
    return np.asarray(state) == ord("s")


def green_of(state: str | bytes | np.ndarray) -> np.ndarray:
    """Boolean mask of links shown green (``G``, ``g``, ``s``, ``o``, ``O``)."""
    return classify(state) >= MINOR


def excused_by(yields: np.ndarray, cls: np.ndarray, stop: np.ndarray | None = None,
               merge_yields: np.ndarray | None = None) -> np.ndarray:
    """``(n, n)`` bool: ``[i, j]`` -- link ``i``, green in this state, gives way to foe ``j``.

    True when ``i`` is a yielding green (``g``/``o``) whose response yields to ``j``, when ``i``
    yields to ``j`` where they merge (``merge_yields``), or when ``i`` is ``s`` (stop then go: it
    yields to every foe).
    """
    minor = cls == MINOR
    out = minor[:, None] & yields
    if merge_yields is not None:
        out = out | merge_yields
    if stop is not None and stop.any():
        out = out | stop[:, None]
    return out


def conflict_matrix(foes: np.ndarray, yields: np.ndarray, cls: np.ndarray,
                    stop: np.ndarray | None = None, merge_yields: np.ndarray | None = None) -> np.ndarray:
    """``(n, n)`` bool: pairs of links in conflict under per-link classes ``cls``.

    A pair conflicts when both links are green, they are foes, and neither gives way to the other
    (:func:`excused_by`; ``stop``: the links shown ``s``, see the module docstring).
    """
    green = cls >= MINOR
    both = green[:, None] & green[None, :]
    ex = excused_by(yields, cls, stop, merge_yields)
    return foes & both & ~(ex | ex.T)


def conflicting_pairs(foes: np.ndarray, yields: np.ndarray, state: str | bytes,
                      merge_yields: np.ndarray | None = None) -> int:
    """Number of unordered link pairs in conflict in ``state``."""
    cm = conflict_matrix(foes, yields, classify(state), stop_of(state), merge_yields)
    return int(np.count_nonzero(np.triu(cm, 1)))


@dataclass(frozen=True, eq=False)
class Intersection:
    """One traffic light as read from the network.

    Attributes:
        tls_id: the traffic light id.
        n_links: number of controlled links (length of its state strings).
        link_from, link_to: incoming / outgoing lane of each tls link.
        link_dir: SUMO direction of each link (``s``, ``l``, ``r``, ``t``, ...).
        foes: ``(n, n)`` bool, symmetric: the links' paths cross or merge (from the junction's
            ``foes`` bits).
        yields: ``(n, n)`` bool: ``yields[i, j]`` -- link ``i`` must yield to link ``j`` (from the
            junction's ``response`` bits).
        program: the network's default program as ``(duration_s, state)`` phases.
        program_id: its id.
        program_type: its SUMO type (``static``, ``actuated``, ``delay_based``, ...).
        phase_min, phase_max: per program phase, the shortest and longest time it may run
            (``minDur`` / ``maxDur`` of an actuated phase; the duration of a static one).
        merge_yields: ``(n, n)`` bool: ``yields`` restricted to links into the same outgoing lane.
        link_kind: per link ``vehicle``, ``crossing`` (a pedestrian crossing) or ``none`` (a link
            index no connection uses).
        greens: the program's green phases (a green and no yellow), in program order, unique.
        yellow_s: shortest yellow the program shows (s).
        allred_s: all-red time after a yellow in the program (0 when it has none).
        approach_lanes: the lanes whose queues belong to this intersection: each controlled incoming
            lane, then the lanes upstream of it through plain (unsignalised, single-input) nodes,
            up to about 200 m.
        out_lanes: distinct outgoing lanes of the controlled links.
    """

    tls_id: str
    n_links: int
    link_from: tuple[str, ...]
    link_to: tuple[str, ...]
    link_dir: tuple[str, ...]
    foes: np.ndarray
    yields: np.ndarray
    program: tuple[tuple[float, str], ...]
    program_id: str
    greens: tuple[str, ...]
    yellow_s: int
    allred_s: int
    approach_lanes: tuple[str, ...]
    out_lanes: tuple[str, ...]
    in_lanes: tuple[str, ...] = ()
    program_type: str = "static"
    phase_min: tuple[float, ...] = ()
    phase_max: tuple[float, ...] = ()
    link_kind: tuple[str, ...] = ()
    merge_yields: np.ndarray | None = None

    @property
    def vehicle(self) -> np.ndarray:
        """``(n,)`` bool: links that carry vehicles (not a crossing, not an unused index)."""
        if not self.link_kind:
            return np.ones(self.n_links, dtype=bool)
        return np.array([k == "vehicle" for k in self.link_kind], dtype=bool)

    def conflicts(self, state: str | bytes) -> int:
        """Conflicting link pairs shown green together in ``state``."""
        return conflicting_pairs(self.foes, self.yields, state, self.merge_yields)

    def approaches(self) -> list[str]:
        """Incoming edges (approaches) in the order their links first appear."""
        out: list[str] = []
        for lane, veh in zip(self.link_from, self.vehicle):
            if not veh:
                continue
            e = lane.rsplit("_", 1)[0]
            if e not in out:
                out.append(e)
        return out


@dataclass(frozen=True, eq=False)
class SignalNetwork:
    """All traffic lights of a network and the lanes they see."""

    path: Path
    intersections: tuple[Intersection, ...]
    lane_length: dict[str, float] = field(default_factory=dict)

    @property
    def tls_ids(self) -> list[str]:
        return [i.tls_id for i in self.intersections]

    def capacity(self, lane: str) -> float:
        """Vehicles a lane holds when jammed (length / 7.5 m), at least 1."""
        return max(1.0, self.lane_length.get(lane, VEHICLE_SPACE_M) / VEHICLE_SPACE_M)


# ------------------------------------------------------------------------------------------------
# reading
# ------------------------------------------------------------------------------------------------
def check_xml(path: Path, kind: str, root_tags: tuple[str, ...]) -> ET.Element:
    """The root element of a SUMO XML input (``kind`` names it in errors): missing file, malformed XML and an
    unexpected root tag are each a one-line :class:`SumoInputError`."""
    if not path.is_file():
        raise SumoInputError(f"{kind} file {path} not found")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise SumoInputError(f"{kind} file {path} is not well-formed XML ({e})") from None
    if root.tag not in root_tags:
        raise SumoInputError(f"{kind} file {path} has root <{root.tag}>, expected <{'> or <'.join(root_tags)}>")
    return root


def check_routes(path: str | Path, edges: set[str] | None = None) -> int:
    """Validate a route file before SUMO starts; returns the number of vehicles, trips and flows.

    Checks: the file exists, is well-formed XML with a ``<routes>`` root, defines at least one
    vehicle / trip / flow, and (when ``edges`` is given) every edge it names is in the network.
    """
    path = Path(path)
    root = check_xml(path, "route", ("routes",))
    n = 0
    for el in root.iter():
        if el.tag in ("vehicle", "trip", "flow", "person"):
            n += 1
        if edges is None:
            continue
        names: list[str] = []
        if el.tag == "route":
            names = (el.get("edges") or "").split()
        elif el.tag in ("trip", "flow"):
            names = [x for x in (el.get("from"), el.get("to")) if x] + (el.get("via") or "").split()
        for e in names:
            if e not in edges:
                raise SumoInputError(f"route file {path}: {el.tag} {el.get('id', '?')!r} uses edge {e!r}, "
                                     "which is not in the network")
    if n == 0:
        raise SumoInputError(f"route file {path} defines no vehicle, trip or flow")
    return n


def _program_timing(phases: list[tuple[float, str]]) -> tuple[list[str], int, int]:
    greens: list[str] = []
    yellows: list[int] = []
    allreds: list[int] = []
    n = len(phases)
    for k, (dur, st) in enumerate(phases):
        cls = classify(st)
        if np.any(cls == YELLOW):
            yellows.append(int(round(dur)))
            nxt_dur, nxt = phases[(k + 1) % n]
            ncls = classify(nxt)
            if not np.any(ncls >= YELLOW):  # all red after the yellow
                allreds.append(int(round(nxt_dur)))
        elif np.any(cls >= MINOR) and st not in greens:
            greens.append(st)
    yellow = min(yellows) if yellows else 0
    allred = min(allreds) if allreds else 0
    return greens, yellow, allred


def _upstream(lane, max_len: float) -> list:
    """Lanes feeding ``lane`` through plain nodes (one incoming edge, not signalised), up to ``max_len``."""
    out = []
    total = lane.getLength()
    edge = lane.getEdge()
    seen = {edge.getID()}
    while total < max_len:
        node = edge.getFromNode()
        incoming = [e for e in node.getIncoming() if e.getFunction() != "internal"]
        if node.getType() == "traffic_light" or len(incoming) != 1:
            break
        up = incoming[0]
        if up.getID() in seen:
            break
        seen.add(up.getID())
        lanes = [ln for ln in up.getLanes() if any(c.getToLane().getEdge() is edge for c in ln.getOutgoing())]
        if not lanes:
            break
        out.extend(lanes)
        total += up.getLength()
        edge = up
    return out


def read_network(net_file: str | Path, approach_m: float = 200.0) -> SignalNetwork:
    """Read every traffic light of a SUMO ``.net.xml``: links, foes, yields, program timing.

    Raises:
        SumoInputError: missing or malformed file, or a network without traffic lights.
    """
    import sumolib  # lazy: optional extra [sumo]

    path = Path(net_file)
    root = check_xml(path, "net", ("net",))
    if root.find("tlLogic") is None:
        raise SumoInputError(f"net file {path} has no traffic lights (no <tlLogic>); signal control needs at least one")
    try:
        net = sumolib.net.readNet(str(path), withPrograms=True, withFoes=True)
    except Exception as e:  # sumolib raises assorted errors on broken content
        raise SumoInputError(f"net file {path} cannot be read by sumolib ({type(e).__name__}: {e})") from None
    # pedestrian crossings: walking area -> crossing connections controlled by a light (sumolib,
    # reading without internal edges, does not list them among the light's connections)
    crossings: dict[str, list[tuple[int, str, str]]] = {}
    for c in root.iter("connection"):
        tl, frm = c.get("tl"), c.get("from") or ""
        if tl is None or not frm.startswith(":") or c.get("linkIndex") is None:
            continue
        crossings.setdefault(tl, []).append((int(c.get("linkIndex")), f"{frm}_{c.get('fromLane', '0')}",
                                             f"{c.get('to')}_{c.get('toLane', '0')}"))
    int_lanes = {j.get("id"): (j.get("intLanes") or "").split() for j in root.iter("junction")}
    inters = []
    lane_len: dict[str, float] = {}
    for tls in sorted(net.getTrafficLights(), key=lambda t: t.getID()):
        inters.append(_read_tls(net, tls, approach_m, lane_len, path, crossings.get(tls.getID(), []), int_lanes))
    if not inters:
        raise SumoInputError(f"net file {path} has no traffic lights")
    return SignalNetwork(path, tuple(inters), lane_len)


def _read_tls(net, tls, approach_m: float, lane_len: dict[str, float], path: Path,
              crossings: list[tuple[int, str, str]] = (), int_lanes: dict[str, list[str]] | None = None
              ) -> Intersection:
    tid = tls.getID()
    conns = tls.getConnections()  # [inLane, outLane, linkIndex]
    if not conns:
        raise SumoInputError(f"net file {path}: traffic light {tid!r} controls no links")
    n = 1 + max([c[2] for c in conns] + [k for k, _, _ in crossings])
    link_from: list[str | None] = [None] * n
    link_to: list[str | None] = [None] * n
    link_dir: list[str] = ["?"] * n
    kind = ["none"] * n
    link_conn: list[list] = [[] for _ in range(n)]
    req: list[list[tuple[object, int]]] = [[] for _ in range(n)]
    for in_lane, out_lane, k in conns:
        link_from[k] = link_from[k] or in_lane.getID()
        link_to[k] = link_to[k] or out_lane.getID()
        kind[k] = "vehicle"
        for c in in_lane.getOutgoing():
            if c.getToLane() is out_lane and c.getTLLinkIndex() == k:
                link_conn[k].append(c)
                link_dir[k] = c.getDirection()
        lane_len[in_lane.getID()] = in_lane.getLength()
        lane_len[out_lane.getID()] = out_lane.getLength()
    # junction request index of every connection, then foes / yields between tls links
    for k in range(n):
        for c in link_conn[k]:
            node = c.getFrom().getToNode()
            req[k].append((node, node.getLinkIndex(c)))
    for k, frm, to in crossings:  # the crossing's request row: its lane's place in the junction's intLanes
        if kind[k] == "vehicle":
            continue
        jid = frm[1:].rsplit("_", 2)[0]
        node = net.getNode(jid) if net.hasNode(jid) else None
        lanes = (int_lanes or {}).get(jid, [])
        if node is None or to not in lanes:
            raise SumoInputError(f"net file {path}: traffic light {tid!r} link {k} ({frm} -> {to}) is not a lane "
                                 "of its junction's internal lanes")
        link_from[k], link_to[k], link_dir[k], kind[k] = frm, to, "c", "crossing"
        req[k].append((node, lanes.index(to)))
    for k in range(n):  # an index no connection uses: kept in the state, serves nothing
        if link_from[k] is None:
            link_from[k], link_to[k] = "", ""
    if not any(x == "vehicle" for x in kind):
        raise SumoInputError(f"net file {path}: traffic light {tid!r} controls no vehicle link")
    foes = np.zeros((n, n), dtype=bool)
    yields = np.zeros((n, n), dtype=bool)
    for i, j in itertools.permutations(range(n), 2):
        for node_i, ri in req[i]:
            for node_j, rj in req[j]:
                if node_i is not node_j or ri < 0 or rj < 0:
                    continue
                if ri in node_i._foes and node_i.areFoes(ri, rj):
                    foes[i, j] = True
                resp = node_i._prohibits.get(ri)
                if resp is not None and resp[len(resp) - rj - 1] == "1":
                    yields[i, j] = True
    foes |= foes.T
    veh = np.array([kd == "vehicle" for kd in kind])
    same_to = np.array([[a == b for b in link_to] for a in link_to]) & veh[:, None] & veh[None, :]
    merge_yields = yields & foes & same_to
    programs = tls.getPrograms()
    if not programs:
        raise SumoInputError(f"net file {path}: traffic light {tid!r} has no program")
    pid = "0" if "0" in programs else sorted(programs)[0]
    prog = programs[pid]
    raw = prog.getPhases()
    phases = [(float(p.duration), p.state) for p in raw]
    ptype = str(getattr(prog, "_type", "static") or "static")
    dyn = ptype != "static"
    # an actuated phase runs its duration first, then between minDur and maxDur
    pmin = tuple(min(float(p.duration), float(p.minDur)) if dyn and float(p.minDur) >= 0 else float(p.duration)
                 for p in raw)
    pmax = tuple(max(float(p.duration), float(p.maxDur)) if dyn and float(p.maxDur) >= 0 else float(p.duration)
                 for p in raw)
    bad = [st for _, st in phases if len(st) != n]
    if bad:
        raise SumoInputError(f"net file {path}: traffic light {tid!r} program {pid!r} has a state of length "
                             f"{len(bad[0])}, expected {n} links")
    greens, yellow, allred = _program_timing(phases)
    if not greens:
        raise SumoInputError(f"net file {path}: traffic light {tid!r} program {pid!r} has no green phase")
    in_lanes = list(dict.fromkeys(f for f, kd in zip(link_from, kind) if kd == "vehicle"))
    approach: list[str] = []
    for lid in in_lanes:
        approach.append(lid)
    for lid in in_lanes:
        for up in _upstream(net.getLane(lid), approach_m):
            if up.getID() not in approach:
                approach.append(up.getID())
                lane_len[up.getID()] = up.getLength()
    return Intersection(
        tls_id=tid, n_links=n, link_from=tuple(link_from), link_to=tuple(link_to), link_dir=tuple(link_dir),
        foes=foes, yields=yields, program=tuple(phases), program_id=pid, greens=tuple(greens), yellow_s=yellow,
        allred_s=allred, approach_lanes=tuple(approach),
        out_lanes=tuple(dict.fromkeys(t for t, kd in zip(link_to, kind) if kd == "vehicle")),
        in_lanes=tuple(in_lanes), program_type=ptype, phase_min=pmin, phase_max=pmax, link_kind=tuple(kind),
        merge_yields=merge_yields,
    )


def with_programs(network: SignalNetwork, additional: str | Path, program_id: str | None = None) -> SignalNetwork:
    """``network`` with each light's program replaced by the one an additional file gives it.

    For the rules of a run that does not use the net's default program (``signals="actuated"`` with an
    ``.actuated.add.xml``): the program timing the rules are derived from (phases, ``minDur`` /
    ``maxDur``, type, greens, yellow, all-red) is then the program SUMO runs.  ``program_id``: which
    of a light's programs in the file (default: the first).  Lights the file does not name keep theirs;
    a program whose state length does not match the light's links raises :class:`SumoInputError`.
    """
    path = Path(additional)
    root = check_xml(path, "additional", ("additional", "add"))
    found: dict[str, ET.Element] = {}
    for tl in root.iter("tlLogic"):
        tid = tl.get("id")
        if tid and tid not in found and (program_id is None or tl.get("programID") == program_id):
            found[tid] = tl
    out = []
    for it in network.intersections:
        tl = found.get(it.tls_id)
        if tl is None:
            out.append(it)
            continue
        ptype = tl.get("type", "static")
        rows = []
        for ph in tl.iter("phase"):
            d, st = float(ph.get("duration", "0")), ph.get("state", "")
            lo, hi = float(ph.get("minDur", d)), float(ph.get("maxDur", d))
            rows.append((d, st, min(d, lo) if ptype != "static" else d, max(d, hi) if ptype != "static" else d))
        bad = [st for _, st, _, _ in rows if len(st) != it.n_links]
        if not rows or bad:
            raise SumoInputError(f"additional file {path}: traffic light {it.tls_id!r} program {tl.get('programID')!r} "
                                 f"has {'no phase' if not rows else f'a state of length {len(bad[0])}'}, expected "
                                 f"{it.n_links} links")
        phases = [(d, st) for d, st, _, _ in rows]
        greens, yellow, allred = _program_timing(phases)
        if not greens:
            raise SumoInputError(f"additional file {path}: traffic light {it.tls_id!r} program has no green phase")
        out.append(replace(it, program=tuple(phases), program_id=str(tl.get("programID", "")), program_type=ptype,
                           phase_min=tuple(r[2] for r in rows), phase_max=tuple(r[3] for r in rows),
                           greens=tuple(greens), yellow_s=yellow, allred_s=allred))
    return replace(network, intersections=tuple(out))


# ------------------------------------------------------------------------------------------------
# phases and transitions
# ------------------------------------------------------------------------------------------------
def _union(a: str, b: str) -> str:
    """Character-wise union of two states (priority green over yielding green over red)."""
    rank = {RED: 0, YELLOW: 0, MINOR: 1, MAJOR: 2}
    out = []
    for x, y in zip(a, b):
        cx, cy = int(classify(x)[0]), int(classify(y)[0])
        out.append(x if rank[cx] >= rank[cy] else y)
    return "".join(c if classify(c)[0] >= MINOR else "r" for c in out)


def candidate_phases(inter: Intersection) -> list[str]:
    """The green phases an agent may ask for at ``inter`` (conflicting ones included).

    In order: the program's greens; one split phase per approach (every link of that approach
    priority green, everything else red); the pairwise unions of program greens.  Duplicates are
    dropped.  Which of them are conflict-free is decided by the foe relation, not here.
    """
    out = list(inter.greens)
    for edge in inter.approaches():
        st = "".join("G" if lf.rsplit("_", 1)[0] == edge else "r" for lf in inter.link_from)
        if st not in out:
            out.append(st)
    for a, b in itertools.combinations(inter.greens, 2):
        u = _union(a, b)
        if u not in out:
            out.append(u)
    return out


def transition(current: str, nxt: str, yellow_s: int, allred_s: int) -> list[tuple[str, int]]:
    """Yellow (and all-red) states shown between two green phases, as ``(state, seconds)``.

    Links green in both phases keep their current character; links that lose green show ``y`` for
    ``yellow_s`` seconds, then red for ``allred_s`` seconds (when > 0); links that gain green wait
    for the end of the transition.  Empty when no link loses green.
    """
    c, n = classify(current), classify(nxt)
    leaving = (c >= MINOR) & (n < MINOR)
    if not leaving.any():
        return []
    keep = (c >= MINOR) & (n >= MINOR)
    cur = np.frombuffer(current.encode("ascii"), dtype=np.uint8)
    r = np.uint8(ord("r"))
    y_state = np.where(leaving, np.uint8(ord("y")), np.where(keep, cur, r)).tobytes().decode("ascii")
    out = [(y_state, int(yellow_s))]
    if allred_s > 0:
        out.append((np.where(keep, cur, r).tobytes().decode("ascii"), int(allred_s)))
    return out
