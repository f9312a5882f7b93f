"""Session files of the EV station: ACN-Data JSON exports, RFC 1123 / ISO times, time zones, the station map,
multi-day files replayed one day per episode (cps_lirl/domains/evgrid/sessions.py, docs/evgrid.md)."""

from __future__ import annotations

import csv
import importlib.util
import json
import logging
from pathlib import Path

import numpy as np
import pytest

from cps_lirl.cli import main
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.sessions import read_session_file, select_days
from cps_lirl.domains.evgrid.station import read_sessions, resolve_station
from cps_lirl.errors import ConfigError, UserError
from cps_lirl.registry import make

ROOT = Path(__file__).resolve().parents[1]
SAMPLE = ROOT / "tests" / "data" / "acn_sample.json"
DAYS = ["2019-05-01", "2019-05-02", "2019-05-03"]
CARS = [20, 22, 18]  # per day (61 sessions, one without energy dropped)


@pytest.fixture(scope="module")
def station():
    return resolve_station("evgrid/default")


def _items() -> list[dict]:
    return json.loads(SAMPLE.read_text())["_items"]


def _acn_file(path: Path, items: list[dict]) -> Path:
    path.write_text(json.dumps({"_items": items, "_meta": {"total": len(items)}}))
    return path


def _csv(path: Path, rows: list[dict], extra: tuple[str, ...] = ()) -> Path:
    cols = ["session_id", "arrival", "departure", "energy_kwh", "max_power_kw", "connector", *extra]
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    return path


def _row(sid: str, a: str, d: str, **kw) -> dict:
    return {"session_id": sid, "arrival": a, "departure": d, "energy_kwh": 10, "max_power_kw": 11,
            "connector": "type2", **kw}


def test_sample_is_what_the_script_writes(tmp_path):
    spec = importlib.util.spec_from_file_location("make_acn_sample", ROOT / "scripts" / "make_acn_sample.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out = tmp_path / "s.json"
    assert mod.main(["--out", str(out)]) == 0
    assert out.read_text() == SAMPLE.read_text()


def test_acn_sample_days_counts_and_local_times(station, caplog):
    with caplog.at_level(logging.INFO, logger="cps_lirl.domains.evgrid.sessions"):
        got = read_session_file(SAMPLE, station)
    assert got.labels == DAYS and got.picked == [0, 1, 2] and got.timezone == "America/Los_Angeles"
    assert [len(d) for d in got.days] == CARS
    assert [d.day for d in got.days] == DAYS
    # Wed, 01 May 2019 14:10:03 GMT is 07:10:03 in Pasadena (PDT, UTC-7): 430.05 min, not 850
    first = got.days[0]
    assert first.arrival_min[0] == pytest.approx(7 * 60 + 10 + 3 / 60)
    assert first.source[0] == "user" and first.energy_kwh[0] == 16.0  # kWhRequested, not kWhDelivered 14.2
    assert first.departure_min[0] == pytest.approx(430.05 + 470)  # requestedDeparture = connection + 470 min
    # 22:30 -> 01:40 the next day: kept on 1 May, its stay as given (1350 -> 1540 min), observed (no user inputs)
    k = int(np.flatnonzero(np.isclose(first.arrival_min, 22 * 60 + 30))[0])
    assert first.departure_min[k] == pytest.approx(1440 + 100) and first.source[k] == "observed"
    assert first.energy_kwh[k] == pytest.approx(9.8)
    # ACN gives no car power and no connector: the station's AC inlet and its fastest AC charger
    assert {station.connector_types[c] for d in got.days for c in d.connector} == {"type2"}
    assert {float(p) for d in got.days for p in d.max_power_kw} == {22.0}
    lines = [r.getMessage() for r in caplog.records if "acn_sample.json" in r.getMessage()]
    assert len(lines) == 1
    assert "source=user 42, source=observed 18" in lines[0]
    assert "dropped 1 (no energy delivered and no usable request)" in lines[0]
    assert "5 stays past the day's end" in lines[0]


def test_latest_user_input_and_observed_fallback(station, tmp_path):
    got = read_session_file(SAMPLE, station, days="2019-05-02")
    d = got.days[0]
    k = int(np.flatnonzero(np.isclose(d.arrival_min, 8 * 60 + 5))[0])  # two userInputs, the later one counts
    assert d.source[k] == "user" and d.energy_kwh[k] == 12.0 and d.departure_min[k] == pytest.approx(15 * 60)
    items = _items()[:3]
    for it in items:
        it["userInputs"] = None
    base = items[0]
    conn = base["connectionTime"]
    items[1] = dict(base, sessionID="minutes", userInputs=[{"kWhRequested": 8.0, "minutesAvailable": 90,
                                                           "modifiedAt": conn}])  # no requestedDeparture
    items[2] = dict(base, sessionID="no-energy", kWhDelivered=5.5,
                    userInputs=[{"kWhRequested": 0, "minutesAvailable": 90, "requestedDeparture": None}])
    got = read_session_file(_acn_file(tmp_path / "a.json", items), station).days[0]
    by = dict(zip(got.ids, range(len(got))))
    obs, mins, bad = by[base["sessionID"]], by["minutes"], by["no-energy"]
    assert got.source[obs] == "observed" and got.energy_kwh[obs] == pytest.approx(base["kWhDelivered"])
    assert got.departure_min[obs] == pytest.approx(15 * 60 + 2)  # disconnectTime 22:02 GMT = 15:02 local
    assert got.source[mins] == "user" and got.energy_kwh[mins] == 8.0
    assert got.departure_min[mins] == pytest.approx(got.arrival_min[mins] + 90)
    assert got.source[bad] == "observed" and got.energy_kwh[bad] == 5.5  # an unusable request falls back


@pytest.mark.parametrize("arrival, departure, tz, expected", [
    ("Wed, 01 May 2019 14:10:03 GMT", "Wed, 01 May 2019 16:10:03 GMT", "America/Los_Angeles", 430.05),
    ("Wed, 01 May 2019 14:10:03 GMT", "Wed, 01 May 2019 16:10:03 GMT", None, 850.05),  # UTC without a zone
    ("2019-05-01T14:10:03Z", "2019-05-01T16:10:03Z", "America/Los_Angeles", 430.05),
    ("2019-05-01T07:10:03-07:00", "2019-05-01T09:10:03-07:00", "America/Los_Angeles", 430.05),
    ("2019-05-01T07:10:03", "2019-05-01T09:10:03", "America/Los_Angeles", 430.05),  # naive: local already
    ("2019-05-01T07:10:03", "2019-05-01T09:10:03", "Europe/Berlin", 430.05),
])
def test_csv_times_rfc1123_and_iso_on_the_local_clock(station, tmp_path, arrival, departure, tz, expected):
    path = _csv(tmp_path / "s.csv", [_row("a", arrival, departure)])
    ses = read_sessions(path, station, timezone=tz)
    assert ses.arrival_min[0] == pytest.approx(expected) and ses.departure_min[0] == pytest.approx(expected + 120)
    assert ses.source == ["file"]


def test_timezone_option_and_the_files_own_zone(station, tmp_path):
    utc = read_session_file(SAMPLE, station, timezone="UTC")
    assert utc.days[0].arrival_min[0] == pytest.approx(850.05)
    berlin = read_session_file(SAMPLE, station, timezone="Europe/Berlin")  # CEST, UTC+2
    assert berlin.days[0].arrival_min[0] == pytest.approx(16 * 60 + 10.05)
    # a CSV timezone column is the file's own zone; the option wins over it
    path = _csv(tmp_path / "s.csv", [_row("a", "2019-05-01T14:10:03Z", "2019-05-01T16:00:00Z",
                                          timezone="America/Los_Angeles")], extra=("timezone",))
    assert read_sessions(path, station).arrival_min[0] == pytest.approx(430.05)
    assert read_sessions(path, station, timezone="UTC").arrival_min[0] == pytest.approx(850.05)


def test_bad_zone_is_one_line_naming_the_field(station, tmp_path, capsys):
    with pytest.raises(ConfigError) as e:
        read_session_file(SAMPLE, station, timezone="Mars/Olympus_Mons")
    assert e.value.field == "timezone" and "Mars/Olympus_Mons" in str(e.value)
    items = _items()[:2]
    items[1]["timezone"] = "Pacific/Nowhere"
    for zones in (["Pacific/Nowhere"], ["America/Los_Angeles", "Europe/Berlin"]):
        for it, z in zip(items, zones * 2):
            it["timezone"] = z
        with pytest.raises(ConfigError) as e:
            read_session_file(_acn_file(tmp_path / "z.json", items), station)
        assert e.value.field == "timezone"
    out = tmp_path / "export"
    assert main(["evaluate", "evgrid/default", "--policy", "edf", "--export", str(out), "--env-opt",
                 f"sessions={SAMPLE}", "--env-opt", "timezone=Mars/Olympus_Mons"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "'timezone'" in err[0] and "Mars/Olympus_Mons" in err[0]
    assert not out.exists()


@pytest.mark.parametrize("days, picked", [
    ("all", [0, 1, 2]), (None, [0, 1, 2]), ("2019-05-02", [1]), ("2019-05-02:2019-05-03", [1, 2]),
    ("2019-04-30:2019-05-01", [0]), ("2,0", [2, 0]), (1, [1]), ([0, 2], [0, 2]),
])
def test_days_option_picks_and_orders(station, days, picked):
    got = read_session_file(SAMPLE, station, days=days)
    assert got.picked == picked and [len(d) for d in got.days] == [CARS[k] for k in picked]


@pytest.mark.parametrize("days", ["2019-06-01", "3", "2019-05-03:2019-05-01", "monday", [0, 9], True])
def test_bad_days_name_the_field(days):
    with pytest.raises(ConfigError) as e:
        select_days(days, DAYS)
    assert e.value.field == "days" and "2019-05-01..2019-05-03" in str(e.value)


def test_csv_of_two_days_keeps_the_second_day(station, tmp_path, caplog):
    """The analyst's third finding: a CSV spanning two days silently dropped the second day's cars."""
    rows = [_row("d1a", "2019-05-01T08:00:00", "2019-05-01T10:00:00"),
            _row("d1b", "2019-05-01T23:00:00", "2019-05-02T01:00:00"),
            _row("d2a", "2019-05-02T09:30:00", "2019-05-02T11:00:00")]
    path = _csv(tmp_path / "two.csv", rows)
    with caplog.at_level(logging.INFO, logger="cps_lirl.domains.evgrid.sessions"):
        got = read_session_file(path, station)
    assert got.labels == ["2019-05-01", "2019-05-02"] and [d.ids for d in got.days] == [["d1a", "d1b"], ["d2a"]]
    assert got.days[0].departure_min[1] == pytest.approx(25 * 60)
    assert "1 stays past the day's end" in caplog.text and "dropped none" in caplog.text
    with pytest.raises(UserError, match="2 days"):
        read_sessions(path, station)
    # minutes from the start of the first day: 1500 min is 01:00 on day1
    mins = _csv(tmp_path / "m.csv", [_row("a", "60", "120"), _row("b", "1500", "1600")])
    got = read_session_file(mins, station)
    assert got.labels == ["day0", "day1"] and got.days[1].arrival_min[0] == pytest.approx(60)
    # every calendar day between the first and the last counts: an empty one is an episode without cars
    gap = _csv(tmp_path / "g.csv", [_row("a", "2019-05-01T08:00:00", "2019-05-01T10:00:00"),
                                    _row("b", "2019-05-03T09:00:00", "2019-05-03T11:00:00")])
    got = read_session_file(gap, station)
    assert got.labels == DAYS and [d.ids for d in got.days] == [["a"], [], ["b"]]
    mixed = _csv(tmp_path / "x.csv", [_row("a", "60", "120"), _row("b", "2019-05-01T08:00:00", "2019-05-01T09:00:00")])
    with pytest.raises(ConfigError, match="row 3"):
        read_session_file(mixed, station)


def test_station_map(station, tmp_path, caplog):
    items = _items()
    sta = sorted({it["stationID"] for it in items})
    space_of = {it["stationID"]: it["spaceID"] for it in items}
    m = {sta[0]: "DC4", space_of[sta[1]]: {"charger": "DC1", "connector": "chademo"}, sta[2]: "AC3"}
    mp = tmp_path / "map.json"
    mp.write_text(json.dumps(m))
    with caplog.at_level(logging.INFO, logger="cps_lirl.domains.evgrid.sessions"):
        got = read_session_file(SAMPLE, station, station_map=mp)
    ct = station.connector_types
    want = {sta[0]: ("ccs", 150.0), sta[1]: ("chademo", 50.0), sta[2]: ("type2", 22.0)}
    station_of = {it["sessionID"]: it["stationID"] for it in items}
    n = 0
    for d in got.days:
        for k, sid in enumerate(d.ids):
            assert (ct[d.connector[k]], float(d.max_power_kw[k])) == want[station_of[sid]]
            n += 1
    unmapped = sum(it["stationID"] not in want for it in items)
    assert n > 0 and f"{unmapped} (station not in station_map)" in caplog.text
    for bad, field in (({sta[0]: "DC9"}, sta[0]), ({sta[0]: {"charger": "DC4", "connector": "type2"}}, f"{sta[0]}.connector")):
        mp.write_text(json.dumps(bad))
        with pytest.raises(ConfigError) as e:
            read_session_file(SAMPLE, station, station_map=mp)
        assert e.value.field == field
    with pytest.raises(ConfigError, match="station_map"):
        read_session_file(_csv(tmp_path / "s.csv", [_row("a", "60", "120")]), station, station_map=mp)


def test_env_replays_one_day_per_reset_in_order(tmp_path):
    env = EVGridEnv("evgrid/default", sessions=str(SAMPLE))
    assert env.n_days == 3
    seen = []
    for ep in range(4):
        _, info = env.reset(seed=ep)
        seen.append((info["day"], len(env.sessions)))
    assert seen == [(DAYS[0], 20), (DAYS[1], 22), (DAYS[2], 18), (DAYS[0], 20)]
    _, info = env.reset(seed=0, options={"day": 2})
    assert info["day"] == DAYS[2] and env.reset(seed=0)[1]["day"] == DAYS[0]  # then on from there
    picked = EVGridEnv("evgrid/default", sessions=str(SAMPLE), days="2019-05-03")
    assert picked.n_days == 1 and picked.reset(seed=0)[1]["day"] == DAYS[2]
    with pytest.raises(ConfigError, match="'day'"):
        env.reset(seed=0, options={"day": 3})
    with pytest.raises(ConfigError, match="'timezone'"):
        EVGridEnv("evgrid/default", timezone="UTC")  # a zone without a session file
    assert EVGridEnv("evgrid/default").n_days is None
    par = make("evgrid/default-parallel", sessions=str(SAMPLE), days="1,2")  # the per-charger view replays the same
    assert par.unwrapped.n_days == 2
    par.reset(seed=0)
    assert par.central.sessions.day == DAYS[1] and (par.reset(seed=1), par.central.sessions.day)[1] == DAYS[2]


@pytest.mark.parametrize("horizon", [108, pytest.param(None, marks=pytest.mark.slow)])
def test_evaluate_acn_export_one_episode_per_day(tmp_path, capsys, horizon):
    """``cps-lirl evaluate evgrid/default --policy edf --env-opt sessions=tests/data/acn_sample.json``: one
    episode per day (no --episodes given), the day's cars arrive, sessions.csv says where each car's data came from.
    The default run stops at 09:00 (``horizon=108``, about 40 s on a loaded 2-core machine for the whole day)."""
    out = tmp_path / "export"
    extra = [] if horizon is None else ["--env-opt", f"horizon={horizon}"]
    assert main(["evaluate", "evgrid/default", "--policy", "edf", "--json", "--export", str(out),
                 "--env-opt", f"sessions={SAMPLE}", *extra]) == 0
    s = json.loads(capsys.readouterr().out)
    assert s["n_episodes"] == 3 and s["settings"]["episodes"] == 3
    end = 5.0 * (288 if horizon is None else horizon)
    days = read_session_file(SAMPLE, resolve_station("evgrid/default")).days
    arrivals = [int(np.count_nonzero(d.arrival_min < end)) for d in days]
    assert [e["arrivals"] for e in s["episodes"]] == arrivals and min(arrivals) > 0
    assert horizon is not None or arrivals == CARS
    assert all(e["violations"] == 0 and e["served"] > 0 for e in s["episodes"])
    with (out / "sessions.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == CARS[0] and {r["day"] for r in rows} == {DAYS[0]}
    assert {r["source"] for r in rows} == {"user", "observed"}
    assert read_sessions(out / "sessions.csv", resolve_station("evgrid/default")).ids == [r["session_id"] for r in rows]
