"""Registries that fail loudly: scenarios, agents and policies, each by name.

Entries are registered lazily as ``"module:attr"`` strings so that a missing optional simulator
(SUMO, say) does not break ``import cps_lirl``; the module is imported when the entry is used.
Unknown or duplicate names raise with the list of known ones.
"""

from __future__ import annotations

import importlib
import inspect
import re
from pathlib import Path
from dataclasses import dataclass, field
from typing import Any, Callable


from cps_lirl.errors import ConfigError, UserError


class UnknownNameError(UserError):
    """A registry lookup failed; ``str()`` names the field and the allowed values."""

    def __init__(self, kind: str, name: str, known: list[str]) -> None:
        self.kind, self.name, self.known = kind, name, known
        super().__init__(f"unknown {kind} {name!r}; allowed: {', '.join(known)}")

    def __str__(self) -> str:
        return self.args[0]


def load_entry(entry: str | Callable[..., Any]) -> Callable[..., Any]:
    """Resolve ``"package.module:attr"`` (or pass a callable through)."""
    if callable(entry):
        return entry
    module, _, attr = entry.partition(":")
    obj: Any = importlib.import_module(module)
    for part in attr.split("."):
        obj = getattr(obj, part)
    return obj


@dataclass
class Entry:
    name: str
    target: str | Callable[..., Any]
    kwargs: dict[str, Any] = field(default_factory=dict)
    description: str = ""
    domain: str = ""


class Registry:
    """Name -> lazily imported factory."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._entries: dict[str, Entry] = {}

    def register(self, name: str, target: str | Callable[..., Any], *, description: str = "", domain: str = "",
                 **kwargs: Any) -> None:
        if name in self._entries:
            raise ValueError(f"duplicate {self.kind} {name!r}; already registered: {', '.join(self.names())}")
        self._entries[name] = Entry(name, target, kwargs, description, domain)

    def names(self, domain: str | None = None) -> list[str]:
        return sorted(n for n, e in self._entries.items() if domain is None or e.domain == domain)

    def entry(self, name: str) -> Entry:
        try:
            return self._entries[name]
        except KeyError:
            raise UnknownNameError(self.kind, name, self.names()) from None

    def __contains__(self, name: str) -> bool:
        return name in self._entries

    def check_options(self, name: str, options: dict[str, Any]) -> None:
        """Raise the one-line error :meth:`build` would for an option ``name`` does not take, building nothing."""
        _check_options(self.kind, name, load_entry(self.entry(name).target), options)

    def build(self, name: str, **overrides: Any) -> Any:
        e = self.entry(name)
        factory = load_entry(e.target)
        _check_options(self.kind, name, factory, overrides)
        return factory(**{**e.kwargs, **overrides})


def _check_options(kind: str, name: str, factory: Callable[..., Any], options: dict[str, Any]) -> None:
    """Options a factory does not take are a one-line error naming the option and those it takes."""
    if not options:
        return
    try:
        sig = inspect.signature(factory)
    except (TypeError, ValueError):
        return
    params = sig.parameters.values()
    if any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params):
        return
    takes = [p.name for p in params if p.kind in (inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.KEYWORD_ONLY)]
    for key in options:
        if key not in takes:
            hint = " (--time-limit applies to planner policies)" if key == "time_limit" else ""
            raise ConfigError(f"{kind} {name!r}", key, f"is not an option of this {kind}{hint}",
                              takes if takes else "none")


class ScenarioRegistry(Registry):
    """Scenarios by name, or by the path of a scenario file (its domain read from its contents).

    ``cps-lirl evaluate path/to/my-line.json --policy random`` works like a registered name, so a
    user's own (or malformed) file reaches the domain's own loader and its field-naming errors.
    """

    #: keys that identify a domain's scenario file -> the env that reads it
    FILE_DOMAINS = (({"operations", "workcells"}, "assembly", "cps_lirl.domains.assembly.env:AssemblyEnv"),
                    ({"chargers", "grid"}, "evgrid", "cps_lirl.domains.evgrid.env:EVGridEnv"))

    #: ``assembly/elevator-<N>``: the elevator door-header lines with an order of N workpieces
    ELEVATOR = re.compile(r"^assembly/elevator-([0-9]+)$")

    def entry(self, name: str) -> Entry:
        if name in self._entries:
            return self._entries[name]
        m = self.ELEVATOR.match(name)
        if m:
            if int(m.group(1)) < 1:
                raise UserError(f"scenario {name!r}: the order needs at least 1 workpiece (assembly/elevator-<N>, N >= 1)")
            return Entry(name, "cps_lirl.domains.assembly.env:AssemblyEnv", {"scenario": name},
                         f"elevator door-header lines, {int(m.group(1))} workpieces (from elevator-pilot)", "assembly")
        path = Path(name)
        if path.suffix == ".json" and path.is_file():
            import json

            try:
                data = json.loads(path.read_text())
            except (OSError, json.JSONDecodeError) as e:
                raise UserError(f"scenario file {path}: not valid JSON ({e})") from None
            keys = set(data) if isinstance(data, dict) else set()
            for need, domain, target in self.FILE_DOMAINS:
                if need <= keys:
                    return Entry(str(path), target, {"scenario": str(path)}, f"{domain} scenario file", domain)
            raise UserError(f"scenario file {path}: cannot tell its domain; an assembly file has the keys "
                            f"'operations' and 'workcells', an evgrid station file 'chargers' and 'grid'")
        return super().entry(name)

    def __contains__(self, name: str) -> bool:
        return name in self._entries or bool(self.ELEVATOR.match(name))


SCENARIOS = ScenarioRegistry("scenario")
AGENTS = Registry("agent")
POLICIES = Registry("policy")

# --- scenarios -------------------------------------------------------------------------------
for _name in ("J10R3", "J20R3", "J50R5", "J100R5"):
    SCENARIOS.register(f"assembly/{_name}", "cps_lirl.domains.assembly.env:AssemblyEnv", scenario=f"assembly/{_name}",
                       domain="assembly", description=f"robotic reducer assembly {_name}")
SCENARIOS.register("assembly/elevator-pilot", "cps_lirl.domains.assembly.env:AssemblyEnv", scenario="assembly/elevator-pilot",
                   domain="assembly", description="elevator door-header lines, 5-workpiece pilot order (2 lines x 2 UR10)")
SCENARIOS.register("assembly/elevator-20", "cps_lirl.domains.assembly.env:AssemblyEnv", scenario="assembly/elevator-20",
                   domain="assembly", description="elevator door-header lines, 20 workpieces; any assembly/elevator-<N>")
SCENARIOS.register("evgrid/default", "cps_lirl.domains.evgrid.env:EVGridEnv", scenario="evgrid/default", domain="evgrid",
                   description="EV station, 10 chargers on a 315 kVA feeder (LinDistFlow projection, exact check)")
SCENARIOS.register("evgrid/large", "cps_lirl.domains.evgrid.env:EVGridEnv", scenario="evgrid/large", domain="evgrid",
                   description="EV station, 32 chargers on an 800 kVA feeder (LinDistFlow projection, exact check)")
for _name in ("default", "large"):
    SCENARIOS.register(f"evgrid/{_name}-parallel", "cps_lirl.domains.evgrid.parallel:EVGridParallelEnv",
                       scenario=f"evgrid/{_name}", domain="evgrid",
                       description=f"evgrid/{_name}, one agent per charger (PettingZoo), one joint projection")
for _name, _net, _rou, _desc in (
        ("grid3x5", "grid3x5/grid3x5.net.xml", "grid3x5/grid3x5.rou.xml", "SUMO 3x5 grid, 15 signals, ~3,000 veh/h"),
        ("grid3x5-heavy", "grid3x5/grid3x5.net.xml", "grid3x5/grid3x5-heavy.rou.xml", "SUMO 3x5 grid, ~4,000 veh/h"),
        ("spider", "spider/spider.net.xml", "spider/spider.rou.xml", "SUMO spider network, 11 signals, ~2,000 veh/h")):
    SCENARIOS.register(f"traffic/{_name}", "cps_lirl.domains.traffic.env:make_traffic", net=f"sumo/{_net}",
                       routes=f"sumo/{_rou}", scenario_name=f"traffic/{_name}", domain="traffic",
                       description=f"{_desc} (libsumo, PettingZoo)")
SCENARIOS.register("traffic/grid3x5-central", "cps_lirl.domains.traffic.env:make_traffic", net="sumo/grid3x5/grid3x5.net.xml",
                   routes="sumo/grid3x5/grid3x5.rou.xml", scenario_name="traffic/grid3x5-central", central=True,
                   domain="traffic", description="SUMO 3x5 grid, single-agent Gymnasium view (joint action)")
SCENARIOS.register("traffic", "cps_lirl.domains.traffic.env:make_traffic", scenario_name="traffic", domain="traffic",
                   description="any SUMO network by path: --net X.net.xml --routes Y.rou.xml")
POLICIES.register("fixed-time", "cps_lirl.domains.traffic.controllers:FixedTimePolicy", domain="traffic",
                  description="SUMO's own fixed-time program (raw, no override)")
POLICIES.register("actuated", "cps_lirl.domains.traffic.controllers:ActuatedPolicy", domain="traffic",
                  description="SUMO's actuated program from <net>.actuated.add.xml (raw)")
POLICIES.register("max-pressure", "cps_lirl.domains.traffic.controllers:MaxPressurePolicy", domain="traffic",
                  description="max-pressure phase, min-green steps (projected)")
POLICIES.register("greedy", "cps_lirl.domains.traffic.controllers:GreedyPolicy", domain="traffic",
                  description="longest queue served, min-green steps (projected)")

# --- agents ----------------------------------------------------------------------------------
AGENTS.register("lirl-ddpg", "cps_lirl.agents.ddpg:DDPGAgent", description="DDPG on the latent, projection in the loop")
AGENTS.register("lirl-td3", "cps_lirl.agents.ddpg:TD3Agent",
                description="TD3 on the latent (twin critics, delayed actor, target smoothing), projection in the loop")
AGENTS.register("lirl-ppo", "cps_lirl.agents.ppo:PPOAgent", description="score-function policy gradient on the latent")

# --- policies (no learning) ------------------------------------------------------------------
POLICIES.register("random", "cps_lirl.agents.policies:RandomLatentPolicy",
                  description="uniform random latent through the projection (feasible)")
POLICIES.register("zero-latent", "cps_lirl.agents.policies:ZeroLatentPolicy",
                  description="the latent 0 through the projection: the domain's default decision")
POLICIES.register("raw-random", "cps_lirl.agents.policies:RawRandomPolicy",
                  description="uniform random raw actions, unprojected; violations counted")
POLICIES.register("uncontrolled", "cps_lirl.domains.evgrid.controllers:UncontrolledPolicy", domain="evgrid",
                  description="first come, maximum power, executed raw (shows what the limits prevent)")
POLICIES.register("equal-share", "cps_lirl.domains.evgrid.controllers:EqualSharePolicy", domain="evgrid",
                  description="plug in every car that fits, max-min fair power (projected)")
POLICIES.register("edf", "cps_lirl.domains.evgrid.controllers:EDFPolicy", domain="evgrid",
                  description="earliest departure first (projected)")
POLICIES.register("llf", "cps_lirl.domains.evgrid.controllers:LLFPolicy", domain="evgrid",
                  description="least laxity first (projected)")
POLICIES.register("offline-optimal", "cps_lirl.domains.evgrid.controllers:OfflineOptimalPolicy", domain="evgrid",
                  description="perfect knowledge of the day: MILP over the horizon (HiGHS), replayed")
POLICIES.register("energy-opt", "cps_lirl.domains.assembly.planners:EnergyOptPolicy", domain="assembly",
                  description="hierarchical: energy-optimal trajectories, then CP-SAT makespan schedule")
POLICIES.register("time-opt", "cps_lirl.domains.assembly.planners:TimeOptPolicy", domain="assembly",
                  description="hierarchical: time-optimal trajectories, then CP-SAT makespan schedule")
POLICIES.register("cpsat-ref", "cps_lirl.domains.assembly.planners:CPSatRefPolicy", domain="assembly",
                  description="CP-SAT over allocation, sequencing and 8+ trajectory modes; weighted objective, bound, gap")
POLICIES.register("dispatch", "cps_lirl.domains.assembly.planners:DispatchPolicy", domain="assembly",
                  description="non-delay FIFO dispatching at energy-optimal trajectories")
POLICIES.register("line0-first", "cps_lirl.domains.assembly.planners:LineFirstPolicy", domain="assembly",
                  description="elevator plant rule: fill line 0 first, fixed nominal speed (--policy-opt speed=...)")


def scenario_names(domain: str | None = None) -> list[str]:
    return SCENARIOS.names(domain)


def make(name: str, **options: Any) -> Any:
    """The environment of a scenario by name (Gymnasium ``Env`` or PettingZoo ``ParallelEnv``)."""
    e = SCENARIOS.entry(name)
    return load_entry(e.target)(**{**e.kwargs, **options})


def register_gymnasium() -> None:
    """Register every scenario with Gymnasium as ``cps_lirl/<name>`` (idempotent)."""
    import gymnasium

    for name in SCENARIOS.names():
        gid = "cps_lirl/" + name.replace("/", "-")
        if gid not in gymnasium.registry:
            gymnasium.register(id=gid, entry_point=f"cps_lirl.registry:make", kwargs={"name": name},
                               disable_env_checker=True)
