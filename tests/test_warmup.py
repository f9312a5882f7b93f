"""``cps-lirl warmup``: plays the named scenarios' steps (so their kernels are compiled and cached), and refuses an
unknown scenario before building anything."""

from __future__ import annotations

import pytest

from cps_lirl.errors import UserError
from cps_lirl.warmup import warm_up


def test_warm_up_plays_the_steps_asked_for():
    ((name, steps, seconds),) = warm_up(["assembly/J10R3"], steps=3)
    assert (name, steps) == ("assembly/J10R3", 3) and seconds > 0


def test_an_unknown_scenario_is_refused_first(monkeypatch):
    played = []
    monkeypatch.setattr("cps_lirl.warmup.play", lambda name, steps: played.append(name) or (steps, 0.0))
    with pytest.raises(UserError, match="assembly/J10R3"):  # the message lists the known names
        warm_up(["assembly/J10R3", "assembly/nope"], steps=1)
    assert not played
