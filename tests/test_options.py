"""Options in one place: every option of every agent, env and policy rejects a wrong type, a value out of
range and NaN with a one-line error naming the field; the options classes match the constructors they
stand for; the CLI ends a bad option with exit status 2, one line, and nothing written."""

from __future__ import annotations

import dataclasses
import inspect
import math
from pathlib import Path

import pytest

from cps_lirl.errors import ConfigError
from cps_lirl.options import _choices, _elem, _hints, _split_optional, describe, option, parse_options, rule_of
from cps_lirl.registry import AGENTS, POLICIES, SCENARIOS, load_entry


def _classes() -> list[tuple[str, type]]:
    """(owner, options class) of every registered agent, scenario and policy that declares options."""
    out: dict[type, str] = {}
    for kind, reg in (("agent", AGENTS), ("scenario", SCENARIOS), ("policy", POLICIES)):
        for name in reg.names():
            cls = reg.options_class(name)
            if cls is not None:
                out.setdefault(cls, f"{kind} {name!r}")
    return [(owner, cls) for cls, owner in out.items()]


CLASSES = _classes()
FIELDS = [pytest.param(cls, f.name, owner, id=f"{cls.__name__}.{f.name}")
          for owner, cls in CLASSES for f in dataclasses.fields(cls)]


def _kind(cls: type, name: str) -> tuple[object, bool, tuple | None, tuple | None]:
    tp = _hints(cls)[name]
    base, optional = _split_optional(tp)
    el = _elem(base)
    return (el[0] if el else base), optional, _choices(base, rule_of(cls.__dataclass_fields__[name])), el


def _rejects(cls: type, name: str, value: object, owner: str) -> str:
    with pytest.raises(ConfigError) as e:
        parse_options(cls, {name: value}, owner, internal=True)
    msg = str(e.value)
    assert f"'{name}'" in msg and "allowed:" in msg and "\n" not in msg, msg
    return msg


def test_every_registered_name_declares_its_options() -> None:
    for reg in (AGENTS, SCENARIOS):
        for name in reg.names():
            assert reg.options_class(name) is not None, name
    for name in ("assembly/elevator-7",):  # generated names carry the class too
        assert SCENARIOS.options_class(name).__name__ == "AssemblyEnvOptions"


@pytest.mark.parametrize("cls,name,owner", FIELDS)
def test_default_is_allowed(cls: type, name: str, owner: str) -> None:
    f = cls.__dataclass_fields__[name]
    default = f.default if f.default is not dataclasses.MISSING else f.default_factory()
    assert parse_options(cls, {name: default}, owner, internal=True)[name] == default


@pytest.mark.parametrize("cls,name,owner", FIELDS)
def test_wrong_type(cls: type, name: str, owner: str) -> None:
    base, _, choices, el = _kind(cls, name)
    if base is object or base is typing_any():
        pytest.skip("takes any value (the scenario's name, file or object)")
    if base is str and choices is None and el is None:
        _rejects(cls, name, {"a": 1}, owner)  # every string is a string; a JSON object is not
        return
    _rejects(cls, name, "not-a-value", owner)
    _rejects(cls, name, {"a": 1}, owner)


@pytest.mark.parametrize("cls,name,owner", FIELDS)
def test_out_of_range(cls: type, name: str, owner: str) -> None:
    base, _, choices, el = _kind(cls, name)
    rule = rule_of(cls.__dataclass_fields__[name])
    bad: list[object] = []
    if choices is not None:
        bad.append("no-such-choice")
    if base is bool:
        bad.append(2)
    if rule.low is not None:
        bad.append(rule.low if rule.low_open else rule.low - 1)
    if rule.high is not None:
        bad.append(rule.high if rule.high_open else rule.high + 1)
    if base in (int, float) and rule.low is None and rule.high is None:
        bad.append(math.inf)
    if not bad:
        pytest.skip("no range: a free string (a path) or any value")
    for v in bad:
        _rejects(cls, name, [v] if el is not None else v, owner)
        _rejects(cls, name, str(v), owner)  # as typed on the command line


@pytest.mark.parametrize("cls,name,owner", FIELDS)
def test_nan(cls: type, name: str, owner: str) -> None:
    base, _, choices, el = _kind(cls, name)
    if (base is str and choices is None) or base is typing_any():
        pytest.skip("'nan' is a valid string (a path)")
    _rejects(cls, name, "nan", owner)
    _rejects(cls, name, "NaN", owner)
    if base in (int, float):
        _rejects(cls, name, [math.nan] if el is not None else math.nan, owner)


def typing_any() -> object:
    from typing import Any

    return Any


def test_parse_reads_command_line_strings() -> None:
    from cps_lirl.agents.ddpg import DDPGConfig

    got = parse_options(DDPGConfig, {"actor_lr": "1e-3", "batch_size": "64", "twin_critic": "true",
                                     "actor_hidden": "256,128", "noise_type": "ou", "gamma": 1}, "agent x")
    assert got == {"actor_lr": 1e-3, "batch_size": 64, "twin_critic": True, "actor_hidden": (256, 128),
                   "noise_type": "ou", "gamma": 1.0}
    assert isinstance(got["gamma"], float)
    with pytest.raises(ConfigError, match="'batch_size' is 1.5"):
        parse_options(DDPGConfig, {"batch_size": 1.5}, "agent x")
    with pytest.raises(ConfigError, match=r"'nope' is not an option \(allowed: actor_hidden, "):
        parse_options(DDPGConfig, {"nope": 1}, "agent x")


def test_set_by_fields_say_how_to_set_them() -> None:
    from cps_lirl.domains.assembly.options import AssemblyEnvOptions

    with pytest.raises(ConfigError, match="'alpha' is set by the --alpha flag"):
        parse_options(AssemblyEnvOptions, {"alpha": 0.5}, "scenario x")
    assert parse_options(AssemblyEnvOptions, {"alpha": "0.5"}, "scenario x", internal=True) == {"alpha": 0.5}
    with pytest.raises(ConfigError, match="'alpha' is 2"):
        parse_options(AssemblyEnvOptions, {"alpha": 2}, "scenario x", internal=True)


def test_option_help_comes_from_the_field_docstring() -> None:
    from cps_lirl.agents.ppo import PPOConfig

    lr = {o.name: o for o in describe(PPOConfig)}["lr"]
    assert lr.help.startswith("Adam learning rate") and lr.allowed == "a number > 0" and lr.default == 3e-4

    @dataclasses.dataclass
    class C:
        x: float = option(1.0, help="given help", low=0, high=2, low_open=True)

    (o,) = describe(C)
    assert o.help == "given help" and o.allowed == "a number in (0, 2]"


# -- the options classes and the constructors they stand for cannot drift apart ---------------------------
def _params(fn: object) -> set[str]:
    """Keyword parameters of a callable, following ``*args, **kwargs`` up a class's bases."""
    if inspect.isclass(fn):
        names: set[str] = set()
        for klass in fn.__mro__:
            init = klass.__dict__.get("__init__")
            if init is None:
                continue
            ps = list(inspect.signature(init).parameters.values())[1:]
            names |= {p.name for p in ps if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)}
            if not any(p.kind is p.VAR_KEYWORD for p in ps):
                break
        return names
    ps = inspect.signature(fn).parameters.values()
    return {p.name for p in ps if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)}


def _fields(cls: type | None) -> set[str]:
    return set() if cls is None else {f.name for f in dataclasses.fields(cls)}


def test_env_options_match_the_constructors() -> None:
    from cps_lirl.domains.assembly.env import AssemblyEnv
    from cps_lirl.domains.assembly.options import AssemblyEnvOptions
    from cps_lirl.domains.evgrid.env import EVGridEnv
    from cps_lirl.domains.evgrid.options import EVGridEnvOptions, EVGridParallelEnvOptions
    from cps_lirl.domains.evgrid.parallel import EVGridParallelEnv
    from cps_lirl.domains.traffic.env import TrafficEnv, make_traffic
    from cps_lirl.domains.traffic.options import TrafficEnvOptions

    assert _fields(AssemblyEnvOptions) == _params(AssemblyEnv)
    assert _fields(EVGridEnvOptions) == _params(EVGridEnv)
    assert _fields(EVGridParallelEnvOptions) == _params(EVGridParallelEnv)
    assert _fields(TrafficEnvOptions) == _params(make_traffic) | _params(TrafficEnv)
    for name in SCENARIOS.names():  # every registered scenario: its options cover its factory's
        e = SCENARIOS.entry(name)
        factory = load_entry(e.target)
        assert _params(factory) <= _fields(SCENARIOS.options_class(name)), name
        assert set(e.kwargs) <= _fields(SCENARIOS.options_class(name)), name


def test_policy_options_match_the_constructors() -> None:
    for name in POLICIES.names():
        assert _fields(POLICIES.options_class(name)) == _params(load_entry(POLICIES.entry(name).target)), name


def test_agent_configs_are_the_agents_options() -> None:
    from cps_lirl.agents.ddpg import DDPGConfig, TD3Agent

    assert set(TD3Agent.defaults) <= _fields(DDPGConfig)
    parse_options(DDPGConfig, TD3Agent.defaults, "agent lirl-td3")


def test_copied_choices_match_their_sources() -> None:
    from cps_lirl.agents.ddpg import NOISE_TYPES, DDPGConfig
    from cps_lirl.domains.assembly import options as ao
    from cps_lirl.domains.assembly.env import TRAJECTORY_DECODES
    from cps_lirl.domains.assembly.planners import SPEEDS
    from cps_lirl.domains.assembly.schedule import SETUPS
    from cps_lirl.domains.evgrid import options as eo
    from cps_lirl.domains.traffic import options as to
    from cps_lirl.domains.traffic.env import SIGNALS
    from cps_lirl.domains.traffic.observe import OBSERVATIONS
    from cps_lirl.domains.traffic.reward import REWARDS
    from cps_lirl.projection.qp import BACKENDS

    assert ao.TRAJECTORY_DECODES == TRAJECTORY_DECODES and ao.SETUPS == SETUPS and ao.SPEEDS == SPEEDS
    assert ao.QP_BACKENDS == eo.QP_BACKENDS == to.QP_BACKENDS == BACKENDS
    assert to.SIGNALS == SIGNALS
    assert to.REWARDS == tuple(REWARDS) and to.OBSERVATIONS == tuple(OBSERVATIONS)
    assert rule_of(DDPGConfig.__dataclass_fields__["noise_type"]).choices == NOISE_TYPES


def test_make_checks_options_before_building() -> None:
    import cps_lirl

    with pytest.raises(ConfigError, match="'arrival_scale' is -1"):
        cps_lirl.make("evgrid/default", arrival_scale=-1)
    with pytest.raises(ConfigError, match="'foo' is not an option"):
        cps_lirl.make("evgrid/default", foo=1)
    with pytest.raises(ConfigError, match="'alpha' is not an option"):
        cps_lirl.make("evgrid/default", alpha=0.5)


def test_policy_build_checks_options() -> None:
    with pytest.raises(ConfigError, match="'max_rounds' is 'x'"):
        POLICIES.build("offline-plan", max_rounds="x")
    assert POLICIES.build("offline-plan", time_limit="5").time_limit == 5.0


# -- run names -----------------------------------------------------------------------------------------
def test_run_name_of_a_scenario_file_is_its_stem() -> None:
    from cps_lirl.experiments.run import RunConfig, run_name

    assert run_name(RunConfig("/tmp/x/station.json", "lirl-ppo"), time="T") == "station__lirl-ppo__0__T"
    assert run_name(RunConfig("evgrid/default", "lirl-ppo", seed=3), time="T") == "evgrid-default__lirl-ppo__3__T"
    assert not run_name(RunConfig("-/--x", "lirl-ppo")).startswith("-")


# -- the command line ----------------------------------------------------------------------------------
STATION = Path(__file__).resolve().parents[1] / "scenarios" / "evgrid" / "default.json"


@pytest.mark.parametrize("argv,field", [
    (["train", "evgrid/default", "--agent", "lirl-ddpg", "--set", "actor_lr=abc"], "actor_lr"),
    (["train", "evgrid/default", "--agent", "lirl-ppo", "--set", "lr=nan"], "lr"),
    (["train", "evgrid/default", "--agent", "lirl-ddpg", "--set", "actor_lr=-1"], "actor_lr"),
    (["train", "evgrid/default", "--agent", "lirl-ddpg", "--set", "gamma=1.5"], "gamma"),
    (["train", "evgrid/default", "--agent", "lirl-ddpg", "--set", "batch_size=0"], "batch_size"),
    (["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--env-opt", "alpha=2"], "alpha"),
    (["train", str(STATION), "--agent", "lirl-ppo", "--env-opt", "foo=1"], "foo"),
    (["evaluate", "evgrid/default", "--policy", "max-pressure"], "policy"),
    (["evaluate", "evgrid/default", "--policy", "offline-plan", "--policy-opt", "max_rounds=nan"], "max_rounds"),
])
def test_cli_bad_option_is_one_line_and_writes_nothing(argv: list[str], field: str, tmp_path: Path,
                                                       capsys: pytest.CaptureFixture, monkeypatch) -> None:
    from cps_lirl.cli import main

    monkeypatch.chdir(tmp_path)
    out = tmp_path / "runs"
    extra = ["--out", str(out), "--episodes", "1", "--no-progress"] if argv[0] == "train" else \
        ["--episodes", "1", "--export", str(out)]
    assert main(argv + extra) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("cps-lirl: error: ") and "\n" not in err and f"'{field}'" in err, err
    assert list(tmp_path.iterdir()) == []


def test_cli_lists_options(capsys: pytest.CaptureFixture) -> None:
    from cps_lirl.cli import main

    assert main(["agents", "--options", "lirl-ddpg"]) == 0
    out = capsys.readouterr().out
    assert "actor_lr (float, default 0.0005): a number > 0" in out and "Actor learning rate." in out
    assert main(["policies", "--options", "equal-share"]) == 0
    assert "(no options)" in capsys.readouterr().out
    assert main(["policies", "--options", "edf"]) == 0
    assert "battery (str, default idle): one of idle, price" in capsys.readouterr().out
    assert main(["scenarios", "--options", "evgrid/default"]) == 0
    out = capsys.readouterr().out
    assert "arrival_scale (float, default 1.0): a number >= 0" in out and "--env-opt" in out
    assert main(["agents", "--options", "nope"]) == 2
