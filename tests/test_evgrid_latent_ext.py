"""The extended EV latent (``latent=extended``, :mod:`cps_lirl.domains.evgrid.latent_ext`): off by default and then
the seeded days of before; at zero on its new weights the default's decisions bit for bit; every random or hostile
latent feasible under the independent checker on both stations; the tariff weight's effect worked by hand."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.latent_ext import ExtendedEVSpec, arrivals_soon
from cps_lirl.domains.evgrid.options import EVGridEnvOptions
from cps_lirl.errors import ConfigError
from cps_lirl.options import parse_options
from tests.test_evgrid_env import one_charger_station, write_sessions

_spec = importlib.util.spec_from_file_location("make_user_station",
                                               Path(__file__).resolve().parents[1] / "scripts" / "make_user_station.py")
mus = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(mus)


@pytest.fixture(scope="module")
def user_station(tmp_path_factory) -> Path:
    """The analyst's station (``scripts/make_user_station.py --seed 0``)."""
    st, _ = mus.user_case(0)
    path = tmp_path_factory.mktemp("user") / "station.json"
    path.write_text(json.dumps(st))
    return path


def _day(env: EVGridEnv, z, seed: int) -> tuple[dict, list[float]]:
    env.reset(seed=seed)
    done, rewards = False, []
    while not done:
        _, r, term, trunc, info = env.step(z(env) if callable(z) else z)
        assert info["cost"] == 0
        rewards.append(r)
        done = term or trunc
    return info["episode_metrics"], rewards


def test_option_off_reproduces_the_seeded_days_of_before():
    """``latent`` unset (and ``default``) is the 12-entry latent; its seeded half-days equal the numbers the code
    before the option gave (commit 448b58a, same calls: zero latent at seed 3, a fixed random latent at seed 4)."""
    rng = np.random.default_rng(5)
    zs = {3: np.zeros(12), 4: 0.3 * rng.uniform(-1, 1, 12)}
    before = {3: (200.96057443655502, 573.8632643580082), 4: (231.2621513671142, 650.9077409935114)}
    for env in (EVGridEnv("evgrid/default", horizon=144), EVGridEnv("evgrid/default", horizon=144, latent="default")):
        assert env.action_space.shape == (12,)
        for seed, z in zs.items():
            m, _ = _day(env, z, seed)
            assert (m["revenue"], m["energy_delivered_kwh"]) == before[seed]


@pytest.mark.parametrize("station", ["evgrid/default", "user"])
def test_extended_at_zero_is_the_default_bit_for_bit(station, user_station):
    """The new weights are 0 in the extended prior: ``z = 0`` makes the same day, reward for reward."""
    sc = user_station if station == "user" else station
    d, e = EVGridEnv(sc, horizon=120), EVGridEnv(sc, horizon=120, latent="extended")
    assert e.action_space.shape == (15,) and isinstance(e.spec_logic, ExtendedEVSpec)
    md, rd = _day(d, np.zeros(12), 7)
    me, re_ = _day(e, np.zeros(15), 7)
    assert rd == re_
    assert md == me


@pytest.mark.parametrize("station", ["evgrid/default", "user"])
def test_random_and_hostile_extended_latents_are_feasible(station, user_station):
    """Random latents (a new one every step) over three half-days, and hostile entries, on both stations: the
    independent checker counts no violation (``_day`` asserts ``cost == 0`` at every step)."""
    sc = user_station if station == "user" else station
    env = EVGridEnv(sc, horizon=144, latent="extended")
    rng = np.random.default_rng(1)
    for seed in (0, 1, 2):
        m, _ = _day(env, lambda _e: rng.uniform(-1, 1, 15), seed)
        assert m["violations"] == 0
    hostile = np.array([np.nan, np.inf, -np.inf, 1e9, -1e9] * 3)
    m, _ = _day(env, hostile, 3)
    assert m["violations"] == 0 and m["energy_delivered_kwh"] >= 0


def _price_step_env(tmp_path: Path) -> EVGridEnv:
    """One 50 kW charger, no base load, 200 kVA; tariff 0.40 in the first hour, 0.10 after; one car at 00:00 that
    leaves at 03:00 wanting 20 kWh (24 minutes at 50 kW)."""
    st = one_charger_station()
    st["grid"]["transformer"]["kva"] = 200.0
    st["base_load"]["kw_by_hour"] = [0.0] * 24
    st["tariff"]["price_per_kwh_by_hour"] = [0.4] + [0.1] * 23
    path = tmp_path / "step.json"
    path.write_text(json.dumps(st))
    ses = write_sessions(tmp_path / "s.csv", [{"session_id": "car", "arrival": 0, "departure": 180,
                                               "energy_kwh": 20, "max_power_kw": 50, "connector": "ccs"}])
    return EVGridEnv(path, sessions=ses, horizon=48, latent="extended")


def test_hand_worked_price_step_moves_the_energy_to_the_cheaper_hour(tmp_path):
    """By hand: at 00:00 the car's slack is 3 h - 20/50 h = 2.6 h (31 steps), which reaches the 0.10 hour, so
    ``cheaper = clip(2 (0.40 - 0.10) / 0.60, 0, 1) = 1``; ``dearer = 0`` (the tariff never rises). The default latent
    charges at full power at once: 20 kWh at 0.40, revenue 20 (0.60 - 0.40) = 4.00. With ``cheaper``'s weight -0.5
    (the rest the default's) the set-point is capped at ``50 max(0, 1 - 2 0.5 1) = 0`` (50 kW the pair's rate)
    through the first hour and not at all from 01:00 (no cheaper step ahead), where the default's wish gives 50 kW:
    20 kWh at 0.10, revenue 10.00. With weight -0.25 the cap is 25 kW in the first hour: 12 steps x 25 kW / 12 =
    25 kWh > 20, so all of it at 0.40 again, at half the power."""
    env = _price_step_env(tmp_path)
    spec = env.spec_logic
    env.reset(seed=0)
    env.step(np.zeros(15))  # the default latent plugs the car in
    blk = env.last_projection.action.blocks[0]
    s = env.decision_state()
    assert spec.tariff_features(s, blk.label["cars"], blk.label["chargers"], blk.ub).tolist() == [[1.0, 0.0]]
    m0, _ = _day(env, np.zeros(15), 0)
    assert m0["revenue"] == pytest.approx(4.0, rel=1e-9)
    for w, first_hour_kw, revenue in ((-0.5, 0.0, 10.0), (-0.25, 25.0, 4.0)):
        z = np.zeros(15)
        z[13] = w  # cheaper's weight (its prior is 0)
        env.reset(seed=0)
        powers = []
        for _ in range(13):
            env.step(z)
            x = env.last_projection.action.x
            powers.append(float(x[0][0]) if x else 0.0)
        assert powers[0] == pytest.approx(first_hour_kw, abs=1e-9)
        m1, _ = _day(env, z, 0)
        assert m1["revenue"] == pytest.approx(revenue, rel=1e-9)
        assert m1["energy_delivered_kwh"] == pytest.approx(20.0, rel=1e-9)
    assert powers[:10] == pytest.approx([25.0] * 9 + [15.0], rel=1e-9)  # 18.75 kWh, then the last 1.25


def test_arrivals_soon_is_the_next_hours_rate_over_the_highest():
    rate = np.zeros(24)
    rate[1], rate[2] = 2.0, 4.0
    rho = arrivals_soon(rate, 288, 5.0)
    # step 0 (00:00): the next hour is steps 1-12, steps 1-11 of hour 0 (rate 0) and step 12 of hour 1 (2.0)
    assert rho[0] == pytest.approx((2.0 / 12) / 4.0, rel=1e-12)
    assert rho[11] == pytest.approx(2.0 / 4.0, rel=1e-12)  # steps 12-23: all of hour 1
    assert rho[23] == pytest.approx(4.0 / 4.0, rel=1e-12)  # steps 24-35: hour 2
    assert not arrivals_soon(np.zeros(24), 288, 5.0).any()


def test_latent_option_is_validated_in_one_line():
    with pytest.raises(ConfigError) as e:
        parse_options(EVGridEnvOptions, {"latent": "big"}, "env")
    msg = str(e.value)
    assert "latent" in msg and "default" in msg and "extended" in msg and "\n" not in msg
    with pytest.raises(ConfigError, match="latent"):
        EVGridEnv("evgrid/default", latent="big")
