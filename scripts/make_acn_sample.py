"""A small synthetic session file in the exact ACN-Data JSON format (``tests/data/acn_sample.json``).

Three days (Wednesday 1 to Friday 3 May 2019) at a workplace garage in Pasadena (``America/Los_Angeles``,
UTC-7 in May), 61 sessions drawn deterministically from ``--seed``: the fields, their names and their
formats are those of the ACN-Data API's answer (``_items``, ``_meta``, ``_links``; times in RFC 1123 GMT,
``userInputs`` null or a list of entries), the values are made up. Fixed cases that the tests rely on:

* the first session arrives at 07:10:03 local (``Wed, 01 May 2019 14:10:03 GMT``, 430.05 min) with user inputs;
* a session arrives at 22:30 local on 1 May and leaves at 01:40 on 2 May (crosses midnight), ``userInputs`` null;
* a session on 2 May has two ``userInputs`` entries, the later one (by ``modifiedAt``) asking for 12 kWh by 15:00;
* a session on 3 May delivered 0 kWh and has no user inputs (dropped by the reader, counted);
* about a third of the others have ``userInputs`` null (the reader falls back to what was observed).

::

    python scripts/make_acn_sample.py                      # writes tests/data/acn_sample.json
    python scripts/make_acn_sample.py --out FILE --seed 1
"""

from __future__ import annotations

import argparse
import json
from datetime import datetime, timedelta, timezone
from email.utils import format_datetime
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = ROOT / "tests" / "data" / "acn_sample.json"
PDT = timezone(timedelta(hours=-7))  # Pasadena in May; the items carry the IANA name, the reader uses that
DAYS = (datetime(2019, 5, 1, tzinfo=PDT), datetime(2019, 5, 2, tzinfo=PDT), datetime(2019, 5, 3, tzinfo=PDT))
CARS_PER_DAY = (20, 22, 18)  # including the fixed cases; one more (the 0 kWh session) on the last day
STATIONS = [(f"2-39-{78 + k // 4}-{360 + k}", f"CA-{490 + k}") for k in range(12)]


def rfc1123(dt: datetime) -> str:
    """``Wed, 01 May 2019 14:10:03 GMT`` (ACN's format)."""
    return format_datetime(dt.astimezone(timezone.utc), usegmt=True)


def item(sid_n: int, conn: datetime, disc: datetime, kwh: float, station: int, inputs: list[dict] | None,
         user: int | None) -> dict[str, Any]:
    sta, space = STATIONS[station]
    conn_utc = conn.astimezone(timezone.utc)
    done = min(disc, conn + timedelta(hours=kwh / 6.6))
    return {
        "_id": f"5cc9{sid_n:020x}",
        "clusterID": "0039",
        "connectionTime": rfc1123(conn),
        "disconnectTime": rfc1123(disc),
        "doneChargingTime": rfc1123(done) if kwh > 0 else None,
        "kWhDelivered": round(kwh, 3),
        "sessionID": f"{sta.replace('-', '_')}_{conn_utc:%Y-%m-%d %H:%M:%S}.{(sid_n * 7919) % 1000000:06d}",
        "siteID": "0002",
        "spaceID": space,
        "stationID": sta,
        "timezone": "America/Los_Angeles",
        "userID": None if user is None else f"{user:09d}",
        "userInputs": inputs,
    }


def user_input(conn: datetime, minutes: int, kwh: float, user: int, modified: datetime) -> dict[str, Any]:
    wh_per_mile = 300
    return {"WhPerMile": wh_per_mile, "kWhRequested": round(kwh, 1), "milesRequested": int(round(kwh * 1000 / wh_per_mile)),
            "minutesAvailable": int(minutes), "modifiedAt": rfc1123(modified), "paymentRequired": True,
            "requestedDeparture": rfc1123(conn + timedelta(minutes=int(minutes))), "userID": user}


def sample(seed: int) -> dict[str, Any]:
    rng = np.random.default_rng(seed)
    items: list[dict[str, Any]] = []
    n = 0

    def add(conn: datetime, disc: datetime, kwh: float, with_inputs: bool, minutes: int | None = None,
            req: float | None = None) -> None:
        nonlocal n
        user = int(rng.integers(100, 2000)) if with_inputs else None
        inputs = None
        if with_inputs:
            minutes = int(rng.integers(120, 600)) if minutes is None else minutes
            req = float(rng.uniform(6.0, 40.0)) if req is None else req
            inputs = [user_input(conn, minutes, req, user, conn + timedelta(seconds=int(rng.integers(30, 300))))]
        items.append(item(n, conn, disc, kwh, int(rng.integers(len(STATIONS))), inputs, user))
        n += 1

    for d, (day, cars) in enumerate(zip(DAYS, CARS_PER_DAY)):
        fixed = 0
        if d == 0:  # 07:10:03 local with user inputs; 22:30 -> 01:40 across midnight, no user inputs
            add(day + timedelta(hours=7, minutes=10, seconds=3), day + timedelta(hours=15, minutes=2), 14.2, True, 470, 16.0)
            add(day + timedelta(hours=22, minutes=30), day + timedelta(days=1, hours=1, minutes=40), 9.8, False)
            fixed = 2
        if d == 1:  # two user inputs: the later one counts (12 kWh by 15:00 local)
            conn = day + timedelta(hours=8, minutes=5)
            first = user_input(conn, 540, 30.0, 777, conn + timedelta(minutes=2))
            later = user_input(conn, 415, 12.0, 777, conn + timedelta(minutes=40))
            items.append(item(n, conn, day + timedelta(hours=15, minutes=20), 11.6, 3, [later, first], 777))
            n += 1
            fixed = 1
        for _ in range(cars - fixed):
            # mostly morning commuters, some midday visitors, a few in the afternoon
            hour = float(rng.choice([rng.uniform(6.5, 10.5), rng.uniform(11.0, 14.0), rng.uniform(14.0, 18.0)],
                                    p=[0.65, 0.2, 0.15]))
            conn = day + timedelta(seconds=int(hour * 3600))
            stay_h = float(rng.uniform(1.0, 9.0)) if hour < 11 else float(rng.uniform(0.75, 4.0))
            disc = conn + timedelta(seconds=int(stay_h * 3600))
            kwh = float(min(rng.uniform(3.0, 30.0), 6.6 * stay_h * 0.9))
            add(conn, disc, kwh, bool(rng.uniform() < 0.65))
        if d == 2:  # nothing delivered, nothing requested: dropped, counted
            conn = day + timedelta(hours=12, minutes=3)
            items.append(item(n, conn, conn + timedelta(minutes=25), 0.0, 5, None, None))
            n += 1
    items.sort(key=lambda it: (datetime.strptime(it["connectionTime"], "%a, %d %b %Y %H:%M:%S GMT"), it["sessionID"]))
    return {
        "_items": items,
        "_meta": {"max_results": len(items), "page": 1, "total": len(items)},
        "_links": {"parent": {"title": "home", "href": "/"},
                   "self": {"title": "sessions/caltech", "href": "sessions/caltech?where=connectionTime>=\"Wed, 01 May "
                            "2019 07:00:00 GMT\" and connectionTime<=\"Sat, 04 May 2019 07:00:00 GMT\""}},
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=0, help="seed of the drawn sessions (default 0)")
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output file (default {DEFAULT_OUT.relative_to(ROOT)})")
    a = ap.parse_args(argv)
    data = sample(a.seed)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(data, indent=1) + "\n")
    nulls = sum(it["userInputs"] is None for it in data["_items"])
    print(f"{a.out}: {len(data['_items'])} sessions over {len(DAYS)} days, {nulls} with userInputs null")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
