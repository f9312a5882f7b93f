"""Registries that fail loudly: scenarios, agents and policies, each by name.

Entries are registered lazily as ``"module:attr"`` strings so that a missing optional simulator
(SUMO, say) does not break ``import cps_lirl``; the module is imported when the entry is used.
Unknown or duplicate names raise with the list of known ones.
"""

from __future__ import annotations

import importlib
import inspect
import json
import re
from pathlib import Path
from dataclasses import dataclass, field
from typing import Any, Callable

from cps_lirl.domains.traffic.resco import MAPS as RESCO_MAPS, describe as resco_describe
from cps_lirl.errors import ConfigError, UserError, check_alpha
from cps_lirl.options import parse_options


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
    options: str | type | None = None
    """The options dataclass (``"module:Class"``, lazily): what ``--set``/``--env-opt``/``--policy-opt`` take."""


class Registry:
    """Name -> lazily imported factory, and the dataclass of its options.

    ``checks_at_build``: :meth:`build` checks its keyword arguments against the options class (policies);
    an agent's constructor takes more than its options and checks its config itself.
    """

    def __init__(self, kind: str, checks_at_build: bool = True) -> None:
        self.kind = kind
        self.checks_at_build = checks_at_build
        self._entries: dict[str, Entry] = {}

    def register(self, name: str, target: str | Callable[..., Any], *, description: str = "", domain: str = "",
                 options: str | type | None = None, **kwargs: Any) -> None:
        if name in self._entries:
            raise ValueError(f"duplicate {self.kind} {name!r}; already registered: {', '.join(self.names())}")
        self._entries[name] = Entry(name, target, kwargs, description, domain, options)

    def names(self, domain: str | None = None) -> list[str]:
        return sorted(n for n, e in self._entries.items() if domain is None or e.domain == domain)

    def entry(self, name: str) -> Entry:
        try:
            return self._entries[name]
        except KeyError:
            raise UnknownNameError(self.kind, name, self.names()) from None

    def __contains__(self, name: str) -> bool:
        return name in self._entries

    def options_class(self, name: str) -> type | None:
        """The dataclass of ``name``'s options (None: it declares none)."""
        e = self.entry(name)
        return None if e.options is None else load_entry(e.options)

    def parse(self, name: str, options: dict[str, Any], *, internal: bool = False) -> dict[str, Any]:
        """``options`` typed and checked against ``name``'s options class (:func:`cps_lirl.options.parse_options`),
        building nothing; one-line ConfigError for a bad value or an unknown key. Without a class, the keys
        are checked against the factory's signature. ``internal``: the caller may also set the fields that
        a person sets another way (the scenario, ``alpha``)."""
        cls = self.options_class(name)
        if cls is None:
            _check_options(self.kind, name, load_entry(self.entry(name).target), options)
            return dict(options)
        return parse_options(cls, options, f"{self.kind} {name!r}", internal=internal)

    def check_options(self, name: str, options: dict[str, Any]) -> dict[str, Any]:
        """Raise the one-line error :meth:`build` would for an option ``name`` does not take, building nothing."""
        return self.parse(name, options)

    def build(self, name: str, **overrides: Any) -> Any:
        e = self.entry(name)
        factory = load_entry(e.target)
        if self.checks_at_build:
            overrides = self.parse(name, overrides, internal=True)
        else:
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


#: the options dataclasses of the envs (``--env-opt``), one beside each env
ASSEMBLY_OPTIONS = "cps_lirl.domains.assembly.options:AssemblyEnvOptions"
EVGRID_OPTIONS = "cps_lirl.domains.evgrid.options:EVGridEnvOptions"
EVGRID_PARALLEL_OPTIONS = "cps_lirl.domains.evgrid.options:EVGridParallelEnvOptions"
TRAFFIC_OPTIONS = "cps_lirl.domains.traffic.options:TrafficEnvOptions"


class ScenarioRegistry(Registry):
    """Scenarios by name, or by the path of a scenario file (its domain read from its contents).

    ``cps-lirl evaluate path/to/my-line.json --policy random`` works like a registered name, so a
    user's own (or malformed) file reaches the domain's own loader and its field-naming errors.
    """

    #: keys that identify a domain's scenario file -> the env that reads it
    FILE_DOMAINS = (({"operations", "workcells"}, "assembly", "cps_lirl.domains.assembly.env:AssemblyEnv", ASSEMBLY_OPTIONS),
                    ({"chargers", "grid"}, "evgrid", "cps_lirl.domains.evgrid.env:EVGridEnv", EVGRID_OPTIONS))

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
                         f"elevator door-header lines, {int(m.group(1))} workpieces (from elevator-pilot)", "assembly",
                         ASSEMBLY_OPTIONS)
        path = Path(name)
        if path.suffix == ".json" and path.is_file():
            try:
                data = json.loads(path.read_text())
            except (OSError, json.JSONDecodeError) as e:
                raise UserError(f"scenario file {path}: not valid JSON ({e})") from None
            keys = set(data) if isinstance(data, dict) else set()
            for need, domain, target, options in self.FILE_DOMAINS:
                if need <= keys:
                    return Entry(str(path), target, {"scenario": str(path)}, f"{domain} scenario file", domain, options)
            raise UserError(f"scenario file {path}: cannot tell its domain; an assembly file has the keys "
                            f"'operations' and 'workcells', an evgrid station file 'chargers' and 'grid'")
        if path.suffix == ".json" and name not in self._entries:
            where = "is a directory" if path.is_dir() else "not found"
            raise UserError(f"scenario file {path}: {where} (from {Path.cwd()}); a scenario is a file of an "
                            f"assembly line or an EV station, or one of: {', '.join(self.names())}")
        return super().entry(name)

    def __contains__(self, name: str) -> bool:
        return name in self._entries or bool(self.ELEVATOR.match(name))


SCENARIOS = ScenarioRegistry("scenario")
AGENTS = Registry("agent", checks_at_build=False)
POLICIES = Registry("policy")

# --- scenarios -------------------------------------------------------------------------------
for _name in ("J10R3", "J20R3", "J50R5", "J100R5"):
    SCENARIOS.register(f"assembly/{_name}", "cps_lirl.domains.assembly.env:AssemblyEnv", scenario=f"assembly/{_name}",
                       domain="assembly", options=ASSEMBLY_OPTIONS, description=f"robotic reducer assembly {_name}")
SCENARIOS.register("assembly/family", "cps_lirl.domains.assembly.family:AssemblyFamilyEnv", scenario="assembly/family",
                   domain="assembly", options="cps_lirl.domains.assembly.options:AssemblyFamilyOptions",
                   description="generated reducer instances (8-30 jobs, 2-6 workcells), one per reset; portable observation")
SCENARIOS.register("assembly/elevator-pilot", "cps_lirl.domains.assembly.env:AssemblyEnv", scenario="assembly/elevator-pilot",
                   domain="assembly", options=ASSEMBLY_OPTIONS,
                   description="elevator door-header lines, 5-workpiece pilot order (2 lines x 2 UR10)")
SCENARIOS.register("assembly/elevator-20", "cps_lirl.domains.assembly.env:AssemblyEnv", scenario="assembly/elevator-20",
                   domain="assembly", options=ASSEMBLY_OPTIONS,
                   description="elevator door-header lines, 20 workpieces; any assembly/elevator-<N>")
SCENARIOS.register("evgrid/default", "cps_lirl.domains.evgrid.env:EVGridEnv", scenario="evgrid/default", domain="evgrid",
                   options=EVGRID_OPTIONS, description="EV station, 10 chargers on a 315 kVA feeder (LinDistFlow projection, exact check)")
SCENARIOS.register("evgrid/large", "cps_lirl.domains.evgrid.env:EVGridEnv", scenario="evgrid/large", domain="evgrid",
                   options=EVGRID_OPTIONS, description="EV station, 32 chargers on an 800 kVA feeder (LinDistFlow projection, exact check)")
for _name in ("default", "large"):
    SCENARIOS.register(f"evgrid/{_name}-parallel", "cps_lirl.domains.evgrid.parallel:EVGridParallelEnv",
                       scenario=f"evgrid/{_name}", domain="evgrid", options=EVGRID_PARALLEL_OPTIONS,
                       description=f"evgrid/{_name}, one agent per charger (PettingZoo), one joint projection")
for _name, _net, _rou, _desc in (
        ("grid3x5", "grid3x5/grid3x5.net.xml", "grid3x5/grid3x5.rou.xml", "SUMO 3x5 grid, 15 signals, ~3,000 veh/h"),
        ("grid3x5-heavy", "grid3x5/grid3x5.net.xml", "grid3x5/grid3x5-heavy.rou.xml", "SUMO 3x5 grid, ~4,000 veh/h"),
        ("spider", "spider/spider.net.xml", "spider/spider.rou.xml", "SUMO spider network, 11 signals, ~2,000 veh/h")):
    SCENARIOS.register(f"traffic/{_name}", "cps_lirl.domains.traffic.env:make_traffic", net=f"sumo/{_net}",
                       routes=f"sumo/{_rou}", scenario_name=f"traffic/{_name}", domain="traffic", options=TRAFFIC_OPTIONS,
                       description=f"{_desc} (libsumo, PettingZoo)")
SCENARIOS.register("traffic/grid3x5-central", "cps_lirl.domains.traffic.env:make_traffic", net="sumo/grid3x5/grid3x5.net.xml",
                   routes="sumo/grid3x5/grid3x5.rou.xml", scenario_name="traffic/grid3x5-central", central=True,
                   domain="traffic", options=TRAFFIC_OPTIONS,
                   description="SUMO 3x5 grid, single-agent Gymnasium view (joint action)")
SCENARIOS.register("traffic", "cps_lirl.domains.traffic.env:make_traffic", scenario_name="traffic", domain="traffic",
                   options=TRAFFIC_OPTIONS,
                   description="any SUMO network by path: --net X.net.xml --routes Y.rou.xml, or --sumocfg X.sumocfg")
for _name in RESCO_MAPS:  # the installed sumo-rl's RESCO maps, each over its .sumocfg's begin-end (benchmark hour)
    SCENARIOS.register(f"traffic/resco-{_name}", "cps_lirl.domains.traffic.env:make_traffic", sumocfg=f"resco:{_name}",
                       scenario_name=f"traffic/resco-{_name}", domain="traffic", options=TRAFFIC_OPTIONS,
                       description=resco_describe(_name))
SCENARIOS.register("platform/platform", "cps_lirl.domains.platform.env:PlatformEnv", domain="platform",
                   options="cps_lirl.domains.platform.options:PlatformEnvOptions",
                   description="Platform (Masson et al. 2016; gym-platform): run / hop / leap, one parameter each")
POLICIES.register("fixed-time", "cps_lirl.domains.traffic.controllers:FixedTimePolicy", domain="traffic",
                  description="SUMO's own program run static, its durations (raw, no override)")
POLICIES.register("actuated", "cps_lirl.domains.traffic.controllers:ActuatedPolicy", domain="traffic",
                  description="SUMO's actuated programs from <net>.actuated.add.xml, else built from the net (raw)")
POLICIES.register("max-pressure", "cps_lirl.domains.traffic.controllers:MaxPressurePolicy", domain="traffic",
                  options="cps_lirl.domains.traffic.options:ScorePolicyOptions",
                  description="max-pressure phase, min-green steps (projected)")
POLICIES.register("greedy", "cps_lirl.domains.traffic.controllers:GreedyPolicy", domain="traffic",
                  options="cps_lirl.domains.traffic.options:ScorePolicyOptions",
                  description="longest queue served, min-green steps (projected)")

# --- agents ----------------------------------------------------------------------------------
AGENTS.register("lirl-ddpg", "cps_lirl.agents.ddpg:DDPGAgent", options="cps_lirl.agents.ddpg:DDPGConfig",
                description="DDPG on the latent, projection in the loop")
AGENTS.register("lirl-td3", "cps_lirl.agents.ddpg:TD3Agent", options="cps_lirl.agents.ddpg:DDPGConfig",
                description="TD3 on the latent (twin critics, delayed actor, target smoothing), projection in the loop")
#: (domain, agent) -> the agent options ``cps-lirl train`` starts from on that domain's scenarios; ``--set`` overrides
#: any of them and the run's config.json records them as if set. Only where measured (docs/experiments.md, "The first
#: run"): on assembly one decision's latent moves the objective by about 0.02 and a held latent by about 1, so
#: lirl-ddpg holds its latent for a whole episode (the warm-up's uniform draw, then its exploration noise), learns
#: from the episode's Monte-Carlo return, and keeps its actor off the flat ends of tanh
TRAIN_DEFAULTS = {("assembly", "lirl-ddpg"): {"warmup": "episode", "noise_type": "episode", "noise_std": 0.5,
                                              "mc_mix": 1.0, "preact_penalty": 0.01}}
AGENTS.register("lirl-ppo", "cps_lirl.agents.ppo:PPOAgent", options="cps_lirl.agents.ppo:PPOConfig",
                description="score-function policy gradient on the latent")
AGENTS.register("hppo", "cps_lirl.agents.hppo:HPPOAgent", options="cps_lirl.agents.hppo:HPPOConfig",
                description="hybrid PPO on the parameterised view: categorical slot + Gaussian parameters, two clipped surrogates")
AGENTS.register("cpo", "cps_lirl.agents.cpo:CPOAgent", options="cps_lirl.agents.cpo:CPOConfig",
                description="constrained policy optimization on HPPO's hybrid policy: trust region, per-episode cost limit")
AGENTS.register("sac-lag", "cps_lirl.agents.sac_lag:SACLagAgent", options="cps_lirl.agents.sac_lag:SACLagConfig",
                description="hybrid SAC-Lagrangian on the parameterised view (slot categorical x Gaussian parameters)")
AGENTS.register("ddpg-raw", "cps_lirl.agents.ddpg_raw:DDPGRawAgent", options="cps_lirl.agents.ddpg_raw:DDPGRawConfig",
                description="lirl-ddpg without the projection: argmax slot scores plus parameters, executed raw")
AGENTS.register("pdqn", "cps_lirl.agents.pdqn:PDQNAgent", options="cps_lirl.agents.pdqn:PDQNConfig",
                description="P-DQN on the parameterised view: Q over slots, parameter net, inverting gradients")
AGENTS.register("mp-dqn", "cps_lirl.agents.pdqn:MPDQNAgent", options="cps_lirl.agents.pdqn:MPDQNConfig",
                description="MP-DQN: P-DQN with one Q pass per slot (only that slot's parameters)")
AGENTS.register("sb3-ppo", "cps_lirl.agents.sb3:SB3PPOAgent", options="cps_lirl.agents.sb3:SB3PPOConfig",
                description="Stable-Baselines3 PPO on the latent, SB3's own loop (extra: pip install 'cps-lirl[sb3]')")
AGENTS.register("sb3-sac", "cps_lirl.agents.sb3:SB3SACAgent", options="cps_lirl.agents.sb3:SB3SACConfig",
                description="Stable-Baselines3 SAC on the latent, SB3's own loop (extra: pip install 'cps-lirl[sb3]')")
AGENTS.register("hyar", "cps_lirl.agents.hyar:HyARAgent", options="cps_lirl.agents.hyar:HyARConfig",
                description="HyAR: TD3 in a learned latent action space (slot embeddings + conditional VAE), nearest-slot decoding")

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
                  options="cps_lirl.domains.evgrid.options:RulePolicyOptions",
                  description="earliest departure first (projected; --policy-opt battery=idle|price)")
POLICIES.register("llf", "cps_lirl.domains.evgrid.controllers:LLFPolicy", domain="evgrid",
                  options="cps_lirl.domains.evgrid.options:RulePolicyOptions",
                  description="least laxity first (projected; --policy-opt battery=idle|price)")
POLICIES.register("offline-plan", "cps_lirl.domains.evgrid.offline:OfflinePlanPolicy", domain="evgrid",
                  options="cps_lirl.domains.evgrid.options:OfflineOptimalOptions",
                  description="perfect knowledge of the day: MILP plan (HiGHS), replayed; status, bounds, gap")
POLICIES.register("offline-optimal", "cps_lirl.domains.evgrid.offline:OfflineOptimalPolicy", domain="evgrid",
                  options="cps_lirl.domains.evgrid.options:OfflineOptimalOptions",
                  description="deprecated name of offline-plan")
POLICIES.register("energy-opt", "cps_lirl.domains.assembly.planners:EnergyOptPolicy", domain="assembly",
                  options="cps_lirl.domains.assembly.options:PlanPolicyOptions",
                  description="hierarchical: energy-optimal trajectories, then CP-SAT makespan schedule")
POLICIES.register("time-opt", "cps_lirl.domains.assembly.planners:TimeOptPolicy", domain="assembly",
                  options="cps_lirl.domains.assembly.options:PlanPolicyOptions",
                  description="hierarchical: time-optimal trajectories, then CP-SAT makespan schedule")
POLICIES.register("cpsat-ref", "cps_lirl.domains.assembly.planners:CPSatRefPolicy", domain="assembly",
                  options="cps_lirl.domains.assembly.options:CPSatRefOptions",
                  description="CP-SAT over allocation, sequencing and 8+ trajectory modes; weighted objective, bound, gap")
POLICIES.register("dispatch", "cps_lirl.domains.assembly.planners:DispatchPolicy", domain="assembly",
                  options="cps_lirl.domains.assembly.options:DispatchOptions",
                  description="non-delay FIFO dispatching at energy-optimal trajectories")
POLICIES.register("line0-first", "cps_lirl.domains.assembly.planners:LineFirstPolicy", domain="assembly",
                  options="cps_lirl.domains.assembly.options:LineFirstOptions",
                  description="elevator plant rule: fill line 0 first, fixed nominal speed (--policy-opt speed=...)")


def scenario_names(domain: str | None = None) -> list[str]:
    return SCENARIOS.names(domain)


def check_policy_domain(policy: str, scenario: str) -> None:
    """A policy of another domain than the scenario's is a one-line error naming both domains and the
    policies that fit (a policy without a domain, like ``random``, fits every scenario)."""
    pol, sc = POLICIES.entry(policy), SCENARIOS.entry(scenario)
    if pol.domain and sc.domain and pol.domain != sc.domain:
        fit = [n for n in POLICIES.names() if POLICIES.entry(n).domain in ("", sc.domain)]
        raise ConfigError("evaluate", "policy", f"is {policy!r}, a {pol.domain} policy, but scenario {scenario!r} "
                          f"is {sc.domain}", fit)


def train_defaults(scenario: str, agent: str) -> dict[str, Any]:
    """The agent options ``cps-lirl train`` starts ``agent`` from on ``scenario`` (:data:`TRAIN_DEFAULTS` of its
    domain; empty elsewhere)."""
    return dict(TRAIN_DEFAULTS.get((SCENARIOS.entry(scenario).domain, agent), {}))


def make(name: str, **options: Any) -> Any:
    """The environment of a scenario by name (Gymnasium ``Env`` or PettingZoo ``ParallelEnv``); the options are
    checked against the scenario's options class first (one-line ConfigError, nothing built)."""
    e = SCENARIOS.entry(name)
    return load_entry(e.target)(**{**e.kwargs, **SCENARIOS.parse(name, options, internal=True)})


def make_env(scenario: str, alpha: float | None = None, **options: Any) -> Any:
    """The environment of a scenario for a run: :func:`make` with the run's trade-off weight ``alpha``
    (``None``: the scenario's own) checked and passed on where given. Torch-free, so subprocess envs use it."""
    if alpha is not None:
        options["alpha"] = check_alpha(alpha)
    return make(scenario, **options)


def register_gymnasium() -> None:
    """Register every scenario with Gymnasium as ``cps_lirl/<name>`` (idempotent)."""
    import gymnasium  # lazy: start-up: with numpy +0.17 s on every `import cps_lirl` (0.03 s without)

    for name in SCENARIOS.names():
        gid = "cps_lirl/" + name.replace("/", "-")
        if gid not in gymnasium.registry:
            gymnasium.register(id=gid, entry_point=f"cps_lirl.registry:make", kwargs={"name": name},
                               disable_env_checker=True)
