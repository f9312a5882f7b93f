"""``--station-opt KEY=VALUE``: a station file's fields changed from the command line, through the file's own
parser (one-line errors naming the field and the allowed values)."""

from __future__ import annotations

import json

import pytest

from cps_lirl.cli import main
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.station import apply_station_opts, parse_station, resolve_station
from cps_lirl.errors import ConfigError
from tests.test_evgrid_outcomes import hourly_station, write_day


def test_transformer_and_charger_fields():
    base = parse_station(hourly_station())
    st = apply_station_opts(base, ["transformer.kva=200", "chargers[1].max_power_kw=7.4",
                                   "chargers[AC1].max_current_a=16", "voltage_band_pu=[0.94, 1.06]",
                                   "arrivals.queue_size=2", "currency=SEK"])
    assert st.transformer_kva == 200.0 and st.grid.kva == 200.0
    assert [c.max_power_kw for c in st.chargers] == [11.0, 7.4]
    assert st.chargers[0].max_current_a == 16.0 and st.v_band == (0.94, 1.06) and st.queue_size == 2
    assert st.path is None and st.raw["grid"]["transformer"]["kva"] == 200.0 and st.raw["currency"] == "SEK"
    assert base.transformer_kva == 400.0 and base.raw["grid"]["transformer"]["kva"] == 400.0  # not edited in place
    # the file's real key names, a dict, and the env option
    assert apply_station_opts(base, {"grid.transformer.kva": 250}).transformer_kva == 250.0
    env = EVGridEnv("evgrid/default", station_opt=["grid.transformer.kva=500"])
    assert env.station.transformer_kva == 500.0 and env.limits()["transformer_kva"] == 500.0
    assert resolve_station("evgrid/default").transformer_kva == 315.0


@pytest.mark.parametrize("item, needles", [
    ("transformer.kvaa=1", ["'transformer.kvaa'", "'kvaa'", "kva", "uk_percent"]),
    ("transformer.kva=-5", ["'grid.transformer.kva'", "is -5", "a number in (0, inf]"]),
    ("transformer.kva=big", ["'grid.transformer.kva'", "not a number"]),
    ("chargers[7].max_power_kw=22", ["'chargers[7].max_power_kw'", "has 2", "0..1"]),
    ("chargers[DC9].max_power_kw=22", ["'DC9'", "AC1, AC2"]),
    ("chargers[0].kind=XX", ["chargers[0]", "'kind'", "AC, DC"]),
    ("transformer..kva=1", ["not a key of the station file"]),
    ("transformer.kva", ["is not KEY=VALUE"]),
])
def test_bad_key_or_value_is_one_line(item, needles):
    with pytest.raises(ConfigError) as e:
        apply_station_opts(parse_station(hourly_station()), [item])
    msg = str(e.value)
    assert "\n" not in msg
    for n in needles:
        assert n in msg, msg


def test_cli_station_opt_changes_the_transformer(tmp_path, capsys):
    sp, cp = write_day(tmp_path, hourly_station(), [("EV1", 60, 240, 20, 11, "type2"),
                                                    ("EV2", 60, 180, 30, 7, "type2")])
    out = tmp_path / "export"
    assert main(["evaluate", str(sp), "--policy", "edf", "--episodes", "1", "--env-opt", f"sessions={cp}",
                 "--station-opt", "transformer.kva=200", "--station-opt", "chargers[1].max_power_kw=7.4",
                 "--export", str(out)]) == 0
    printed = capsys.readouterr().out
    assert json.loads((out / "limits.json").read_text())["transformer_kva"] == 200.0
    station = json.loads((out / "station.json").read_text())
    assert station["grid"]["transformer"]["kva"] == 200.0 and station["chargers"][1]["max_power_kw"] == 7.4
    # the summary: cars, energy delivered and unmet, revenue with its currency
    line = next(ln for ln in printed.splitlines() if ln.strip().startswith("cars:"))
    assert "1 of 2 got their energy" in line and "1 unsatisfied" in line
    assert "energy delivered 34.0 kWh" in line and "unmet 16.0 kWh" in line and "revenue 10.20 CHF" in line
    # a bad one: exit 2, one line naming the field, nothing written
    bad = tmp_path / "bad"
    assert main(["evaluate", str(sp), "--policy", "edf", "--episodes", "1", "--station-opt", "transformer.kva=0",
                 "--export", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "'grid.transformer.kva'" in err and "is 0" in err
    assert not bad.exists()


def test_cli_station_opt_on_another_domain_is_refused(capsys):
    assert main(["evaluate", "assembly/J10R3", "--policy", "random", "--episodes", "1",
                 "--station-opt", "transformer.kva=200"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "station_opt" in err
