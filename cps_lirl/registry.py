"""Registries that fail loudly: scenarios, agents and policies, each by name.

Entries are registered lazily as ``"module:attr"`` strings so that a missing optional simulator
(SUMO, say) does not break ``import cps_lirl``; the module is imported when the entry is used.
Unknown or duplicate names raise with the list of known ones.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any, Callable


from cps_lirl.errors import UserError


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

    def build(self, name: str, **overrides: Any) -> Any:
        e = self.entry(name)
        return load_entry(e.target)(**{**e.kwargs, **overrides})


SCENARIOS = Registry("scenario")
AGENTS = Registry("agent")
POLICIES = Registry("policy")

# --- scenarios -------------------------------------------------------------------------------
for _name in ("J10R3", "J20R3", "J50R5", "J100R5"):
    SCENARIOS.register(f"assembly/{_name}", "cps_lirl.envs.assembly:AssemblyEnv", scenario=f"assembly/{_name}",
                       domain="assembly", description=f"robotic reducer assembly {_name}")
SCENARIOS.register("evgrid/default", "cps_lirl.envs.evgrid:EVGridEnv", scenario="evgrid/default", domain="evgrid",
                   description="EV station, 10 chargers on a 315 kVA feeder (LinDistFlow projection, exact check)")
SCENARIOS.register("evgrid/large", "cps_lirl.envs.evgrid:EVGridEnv", scenario="evgrid/large", domain="evgrid",
                   description="EV station, 32 chargers on an 800 kVA feeder (LinDistFlow projection, exact check)")

# --- agents ----------------------------------------------------------------------------------
AGENTS.register("lirl-ddpg", "cps_lirl.agents.ddpg:DDPGAgent", description="DDPG on the latent, projection in the loop")
AGENTS.register("lirl-ppo", "cps_lirl.agents.ppo:PPOAgent", description="score-function policy gradient on the latent")

# --- policies (no learning) ------------------------------------------------------------------
POLICIES.register("random", "cps_lirl.agents.policies:RandomLatentPolicy",
                  description="uniform random latent through the projection (feasible)")
POLICIES.register("raw-random", "cps_lirl.agents.policies:RawRandomPolicy",
                  description="uniform random raw actions, unprojected; violations counted")


def scenario_names(domain: str | None = None) -> list[str]:
    return SCENARIOS.names(domain)


def make(name: str, **options: Any) -> Any:
    """The environment of a scenario by name (Gymnasium ``Env`` or PettingZoo ``ParallelEnv``)."""
    return SCENARIOS.build(name, **options)


def register_gymnasium() -> None:
    """Register every scenario with Gymnasium as ``cps_lirl/<name>`` (idempotent)."""
    import gymnasium

    for name in SCENARIOS.names():
        gid = "cps_lirl/" + name.replace("/", "-")
        if gid not in gymnasium.registry:
            gymnasium.register(id=gid, entry_point=f"cps_lirl.registry:make", kwargs={"name": name},
                               disable_env_checker=True)
