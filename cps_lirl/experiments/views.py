"""Which view of a scenario an agent acts on, built in one place for training, selection and evaluation.

LIRL agents act on the latent of the projected env. The baselines that act on raw hybrid actions
(``action_kind = "parameterised"``, :class:`~cps_lirl.agents.param.ParamAgent`) get the env in ``raw`` mode
under the parameterised view of :mod:`cps_lirl.domains.base` (one slot and its parameters per decision), and
their ``act`` is handed the slot mask.
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

from cps_lirl.agents.base import Agent
from cps_lirl.domains.base import ParameterisedEnv, ParameterisedParallelEnv, is_multiagent
from cps_lirl.errors import ConfigError
from cps_lirl.registry import AGENTS, SCENARIOS, load_entry, make_env

PARAMETERISED = "parameterised"


def acts_on_slots(agent: str) -> bool:
    """Whether the agent of this name acts on the parameterised view (raw hybrid actions)."""
    return getattr(load_entry(AGENTS.entry(agent).target), "action_kind", "latent") == PARAMETERISED


def make_agent_env(scenario: str, agent: str, alpha: float | None = None, **options: Any) -> Any:
    """The env ``agent`` trains and is evaluated on: the scenario's env, or its parameterised view in raw mode
    (a scenario whose env is natively parameterised, such as Platform, as it is)."""
    native = getattr(load_entry(SCENARIOS.entry(scenario).target), "action_view", "latent") == PARAMETERISED
    slots = acts_on_slots(agent)
    if native and not slots:
        raise ConfigError(f"scenario {scenario!r}", "agent", f"is {agent!r}, which acts on a projected latent; this "
                          "scenario has parameterised actions only", sorted(a for a in AGENTS.names() if acts_on_slots(a)))
    if native or not slots:
        return make_env(scenario, alpha, **options)
    if options.get("projection", "raw") != "raw":
        raise ConfigError(f"agent {agent!r}", "projection", f"is {options['projection']!r}: this baseline acts on "
                          "raw hybrid actions (the parameterised view), unprojected", ("raw",))
    env = make_env(scenario, alpha, **{**options, "projection": "raw"})
    return ParameterisedParallelEnv(env) if is_multiagent(env) else ParameterisedEnv(env)


def agent_act(agent: Agent, explore: bool) -> Callable[..., Any]:
    """``act(obs, agent_id[, mask])`` for the episode loops: the mask goes to agents that act on slots."""
    if getattr(agent, "action_kind", "latent") == "parameterised":
        return lambda o, _a, mask=None: agent.act(o, explore=explore, mask=mask)
    return lambda o, _a: agent.act(o, explore=explore)


def agent_dims(env: Any, obs_dim: int, act_space: Any) -> dict[str, int]:
    """The size arguments of an agent on ``env``: the latent's dimension, or the slots and their parameters."""
    if getattr(env, "action_view", None) == PARAMETERISED:
        return {"obs_dim": obs_dim, "n_slots": env.n_slots, "n_params": env.n_params}
    return {"obs_dim": obs_dim, "act_dim": int(np.prod(act_space.shape))}
