"""Cars pinned to the charger of their session (``pin=True``, issue 20): an ACN session's mapped charger, the charger
named by its stationID/spaceID, a CSV ``charger`` column; the projection's mask, the raw mode's rejection and the
checker's count (cps_lirl/domains/evgrid/sessions.py, docs/evgrid.md)."""

from __future__ import annotations

import csv
import json
import logging
from pathlib import Path

import numpy as np
import pytest

from cps_lirl.domains.evgrid.controllers import EDFPolicy
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.sessions import pinned_types, read_session_file
from cps_lirl.domains.evgrid.station import parse_station
from cps_lirl.errors import ConfigError
from cps_lirl.experiments.rollout import run_episode
from tests.test_evgrid_outcomes import hourly_station

LOGGER = "cps_lirl.domains.evgrid.sessions"


def _item(sid: str, station: str, connect: str, leave: str, kwh: float = 10.0) -> dict:
    """One ACN-Data session on 1 May 2019 (UTC, times ``HH:MM``), the user's request ``kwh`` until ``leave``."""
    t = lambda hm: f"Wed, 01 May 2019 {hm}:00 GMT"  # noqa: E731
    return {"sessionID": sid, "stationID": station, "spaceID": f"space-{station}", "timezone": "UTC",
            "connectionTime": t(connect), "disconnectTime": t(leave), "doneChargingTime": None, "kWhDelivered": kwh,
            "userInputs": [{"kWhRequested": kwh, "requestedDeparture": t(leave), "modifiedAt": t(connect)}]}


def _files(tmp_path: Path, items: list[dict], mapping: dict | None, n: int = 2) -> tuple[Path, Path, Path | None]:
    sp, ap = tmp_path / "station.json", tmp_path / "acn.json"
    sp.write_text(json.dumps(hourly_station(n=n)))
    ap.write_text(json.dumps({"_items": items}))
    mp = None
    if mapping is not None:
        mp = tmp_path / "map.json"
        mp.write_text(json.dumps(mapping))
    return sp, ap, mp


#: A at 08:00 (leaving at 11:00) and B at 08:30 (12:00) at ACN station S1 (mapped onto AC1), 10 kWh each (one
#: 11 kW hour); C at S9, unmapped
HAND = [_item("A", "S1", "08:00", "11:00"), _item("B", "S1", "08:30", "12:00"), _item("C", "S9", "08:00", "12:00")]


def _edf_day(env: EVGridEnv) -> dict:
    pol = EDFPolicy()
    pol.reset(env, 0)
    return run_episode(env, lambda o, a: pol.act(env, o, a), 0)


def _cars(out: Path) -> dict[str, dict]:
    with (out / "cars.csv").open() as f:
        return {r["session_id"]: r for r in csv.DictReader(f)}


def test_two_cars_pinned_to_one_charger_the_second_waits(tmp_path, caplog):
    sp, ap, mp = _files(tmp_path, HAND, {"S1": "AC1"})
    with caplog.at_level(logging.INFO, logger=LOGGER):
        env = EVGridEnv(sp, sessions=ap, station_map=mp, pin=True)
    assert "dropped 1 (station not in station_map)" in caplog.text  # C, as without pin
    assert caplog.text.count("pinned 2 cars to their station_map charger") == 1
    m = _edf_day(env)
    assert m["violations"] == 0
    env.export_record(tmp_path / "pinned")
    cars = _cars(tmp_path / "pinned")
    assert set(cars) == {"A", "B"}
    assert (cars["A"]["charger"], cars["A"]["plug_in"], cars["A"]["pinned_to"]) == ("AC1", "08:00", "AC1")
    # AC2 stays free, B waits for AC1 until A is full and gone (one hour-long step)
    assert (cars["B"]["charger"], cars["B"]["plug_in"], cars["B"]["pinned_to"]) == ("AC1", "09:00", "AC1")
    assert float(cars["B"]["waiting_min"]) == pytest.approx(30.0) and cars["B"]["outcome"] == "full"
    with (tmp_path / "pinned" / "charging.csv").open() as f:
        assert all(float(r["power_kw"]) == 0.0 for r in csv.DictReader(f) if r["charger"] == "AC2")
    # the same day unpinned: B takes the free AC2 at once, and cars.csv has no pinned_to column
    free = EVGridEnv(sp, sessions=ap, station_map=mp)
    _edf_day(free)
    free.export_record(tmp_path / "free")
    cars = _cars(tmp_path / "free")
    assert (cars["B"]["charger"], cars["B"]["plug_in"]) == ("AC2", "08:30") and "pinned_to" not in cars["B"]


def test_a_pinned_car_that_waits_too_long_gives_up(tmp_path):
    """B arrives at 08:00 too, but A wants 44 kWh (four hours on AC1): B's two-hour wait runs out."""
    items = [_item("A", "S1", "08:00", "13:00", kwh=44.0), _item("B", "S1", "08:00", "16:00")]
    sp, ap, mp = _files(tmp_path, items, {"S1": "AC1"})
    env = EVGridEnv(sp, sessions=ap, station_map=mp, pin=True)
    m = _edf_day(env)
    env.export_record(tmp_path)
    cars = _cars(tmp_path)
    assert cars["B"]["outcome"] == "gave up waiting" and cars["B"]["charger"] == "" and cars["B"]["pinned_to"] == "AC1"
    assert m["unsatisfied_cars"] == 1 and m["violations"] == 0


def test_without_a_map_the_charger_ids_pin_and_the_rest_follow_the_unpinned_rule(tmp_path, caplog):
    items = [_item("A", "AC2", "08:00", "12:00"), _item("B", "X-7", "08:00", "12:00")]
    sp, ap, _ = _files(tmp_path, items, None)
    st = parse_station(json.loads(sp.read_text()))
    with caplog.at_level(logging.INFO, logger=LOGGER):
        day = read_session_file(ap, st, pin=True).days[0]
    assert day.ids == ["A", "B"] and day.pinned.tolist() == [1, -1]
    line = [r.getMessage() for r in caplog.records if "pinned" in r.getMessage()]
    assert len(line) == 1 and "pinned 1 cars to the charger named by their stationID/spaceID, 1 whose station is " \
        "no charger id not pinned" in line[0]
    assert read_session_file(ap, st).days[0].pinned.size == 0  # pin off: no pins at all
    ap.write_text(json.dumps({"_items": [_item("B", "X-7", "08:00", "12:00")]}))
    with pytest.raises(ConfigError, match="names no charger id of the station") as e:
        read_session_file(ap, st, pin=True)
    assert "\n" not in str(e.value)


def test_csv_charger_column(tmp_path):
    st = parse_station(hourly_station(n=2))
    path = tmp_path / "s.csv"
    cols = "session_id,arrival,departure,energy_kwh,max_power_kw,connector"

    def write(header: str, *rows: str) -> Path:
        path.write_text("\n".join((header,) + rows) + "\n")
        return path

    got = read_session_file(write(cols + ",charger", "a,480,720,10,11,type2,AC2", "b,500,720,10,11,type2,"), st,
                            pin=True).days[0]
    assert got.pinned.tolist() == [1, -1]
    assert read_session_file(path, st).days[0].pinned.size == 0  # the column is read with pin only
    with pytest.raises(ConfigError, match="field 'charger' is 'AC9'"):
        read_session_file(write(cols + ",charger", "a,480,720,10,11,type2,AC9"), st, pin=True)
    with pytest.raises(ConfigError, match="field 'charger' is missing"):
        read_session_file(write(cols, "a,480,720,10,11,type2"), st, pin=True)
    with pytest.raises(ConfigError, match="set sessions=FILE too"):
        EVGridEnv(parse_station(hourly_station()), pin=True)


def test_the_export_reads_back_pinned(tmp_path):
    sp, ap, mp = _files(tmp_path, HAND, {"S1": "AC1"})
    env = EVGridEnv(sp, sessions=ap, station_map=mp, pin=True)
    _edf_day(env)
    env.export_record(tmp_path / "out")
    back = read_session_file(tmp_path / "out" / "sessions.csv", env.station, pin=True).days[0]
    assert back.ids == env.sessions.ids and back.pinned.tolist() == env.sessions.pinned.tolist() == [0, 0]


def test_pinned_types():
    elig = np.array([[True, True, False], [False, True, True]])
    tt, el = pinned_types(elig, np.array([0, 1, 1]), np.array([-1, 2, -1]))
    assert tt.tolist() == [0, 4, 1] and el.shape == (5, 3)
    assert el[4].tolist() == [False, False, True] and (el[:2] == elig).all()
    tt, el = pinned_types(elig, np.array([0, 1]), np.zeros(0, dtype=np.int64))
    assert el is elig and tt.tolist() == [0, 1]


def _busy_day(tmp_path: Path) -> tuple[EVGridEnv, np.ndarray]:
    """Four chargers, 14 cars between 06:00 and 13:00: eight pinned (S1 -> the first charger, S2 -> the third),
    six at S9 unpinned."""
    rng = np.random.default_rng(7)
    items = []
    for k in range(14):
        h = int(rng.integers(6, 14))
        items.append(_item(f"car{k:02d}", ("S1", "S2", "S9")[k % 3] if k < 12 else "S9", f"{h:02d}:{15 * (k % 4):02d}",
                           f"{min(h + int(rng.integers(2, 6)), 23):02d}:00", kwh=float(rng.uniform(5, 30))))
    sp, ap, _ = _files(tmp_path, items, None, n=4)
    raw = json.loads(sp.read_text())
    raw["chargers"][0]["id"], raw["chargers"][2]["id"] = "S1", "S2"  # chargers named by ACN station ids
    sp.write_text(json.dumps(raw))
    return EVGridEnv(sp, sessions=ap, pin=True), items


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_projection_never_puts_a_pinned_car_elsewhere(tmp_path, seed):
    env, _ = _busy_day(tmp_path)
    env.reset(seed=seed)
    pinned = env.sessions.pinned
    assert (pinned >= 0).sum() == 8 and set(pinned[pinned >= 0].tolist()) == {0, 2}
    rng = np.random.default_rng(seed)
    done = False
    while not done:
        cands, feas = env.candidates()
        bad = (pinned[cands.tasks] >= 0) & (pinned[cands.tasks] != cands.resources)
        assert not np.any(feas & bad)  # masked
        _, _, done, _, info = env.step(rng.uniform(-1, 1, env.action_space.shape) * 3.0)
        assert info["cost"] == 0
    m = info["episode_metrics"]
    assert m["violations"] == 0 and m["violations/eligibility"] == 0
    ids = [c.id for c in env.station.chargers]
    index = {sid: k for k, sid in enumerate(env.sessions.ids)}
    got = [(pinned[index[r.session_id]], ids.index(r.charger)) for r in env.car_rows() if r.charger]
    assert all(p < 0 or p == r for p, r in got)
    assert sum(p >= 0 for p, _ in got) >= 2 and sum(p < 0 for p, _ in got) >= 2  # both kinds were served


def test_raw_mode_on_another_charger_is_counted(tmp_path):
    sp, ap, mp = _files(tmp_path, HAND, {"S1": "AC1"})
    env = EVGridEnv(sp, sessions=ap, station_map=mp, pin=True, projection="raw")
    env.reset(seed=0)
    assert env.state.t == 8 and env.queue().tolist() == [0, 1]
    _, _, _, _, info = env.step(env.raw_action({0: 1, 1: 0}))  # A onto AC2 (not its own), B onto AC1
    assert info["violations"]["eligibility"] == 1 and info["cost"] == 1
    assert env.state.waiting[0] and not env.state.waiting[1]  # A rejected, still waiting; B was plugged in
    assert env.state.t == 9
    _, _, _, _, info = env.step(env.raw_action({0: 0}))  # B is full and gone: A onto its own AC1
    assert info["violations"]["eligibility"] == 0 and info["cost"] == 0
    done = env.state.t >= env.horizon
    while not done:
        _, _, done, _, info = env.step(env.raw_action({}))
    m = info["episode_metrics"]
    assert m["violations/eligibility"] == 1 and m["violations"] == 1 and m["rejected"] == 1
    rows = {r.session_id: r for r in env.car_rows()}
    assert (rows["A"].charger, rows["A"].plug_in_min, rows["B"].charger) == ("AC1", 540.0, "AC1")


def test_the_offline_plan_and_its_bounds_keep_the_pins(tmp_path):
    """A charger a car is pinned to is a group of its own (groups.charger_groups), the plan and the session bound
    read the state's eligibility: the plan's replay has every pinned car on its own charger, no violation, and the
    pins cost money against the same day unpinned."""
    from cps_lirl.registry import POLICIES  # lazy: the offline plan's HiGHS model is this test's alone

    out = {}
    for pin in (True, False):
        (tmp_path / str(pin)).mkdir()
        env, _ = _busy_day(tmp_path / str(pin))
        if not pin:
            env = EVGridEnv(env.station, sessions=env._sessions_path)
        pol = POLICIES.build("offline-plan", time_limit=10)
        pol.reset(env, 0)
        m = run_episode(env, lambda o, a: pol.act(env, o, a), 0)
        info = pol.episode_info()
        assert m["violations"] == 0 and info["offline/status"] != "fallback-edf"
        assert m["revenue"] <= info["offline/session_bound_revenue"] + 1e-6
        if pin:
            ids = [c.id for c in env.station.chargers]
            index = {sid: k for k, sid in enumerate(env.sessions.ids)}
            for r in env.car_rows():
                p = env.sessions.pinned[index[r.session_id]]
                assert not r.charger or p < 0 or ids[p] == r.charger
        out[pin] = m["revenue"]
    assert out[True] < out[False]


def test_the_per_charger_view_keeps_the_pins(tmp_path):
    from cps_lirl.domains.evgrid.parallel import EVGridParallelEnv  # lazy: the PettingZoo view is this test's alone

    env, _ = _busy_day(tmp_path)
    par = EVGridParallelEnv(env.station, sessions=env._sessions_path, pin=True)
    par.reset(seed=0)
    c = par.central
    rng = np.random.default_rng(0)
    while par.agents:
        _, _, _, _, infos = par.step({a: rng.uniform(-1, 1, par.action_space(a).shape) for a in par.agents})
        assert all(i["cost"] == 0 for i in infos.values())
    ids = [ch.id for ch in c.station.chargers]
    index = {sid: k for k, sid in enumerate(c.sessions.ids)}
    got = [(c.sessions.pinned[index[r.session_id]], ids.index(r.charger)) for r in c.car_rows() if r.charger]
    assert any(p >= 0 for p, _ in got) and all(p < 0 or p == r for p, r in got)
