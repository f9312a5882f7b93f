"""A trained run evaluated on another scenario of its domain (``cps-lirl evaluate RUN --scenario OTHER``, or the run's
scenario with another network: ``--net`` / ``--sumocfg``).

Env options (:func:`transfer_options`): the run's, less the network inputs that its domain's options class names in
``scenario_inputs`` (traffic: ``sumocfg``, ``net``, ``routes``, ``additional``, ``additional_files``, ``begin``), then
OTHER's registered ones and the flags given (the caller merges those). Everything else the run trained with (the
observation, the reward, the rules, the horizon, ...) is kept, the trained scenario's own defaults included where
OTHER's options class defaults the same field otherwise (:func:`trained_defaults`).

Spaces (:func:`check_spaces`): the policy's networks are sized by the spaces it trained on, so the trained scenario's
env is built (not run: a traffic env reads its network file, SUMO is not started) and its per-agent observation and
action spaces are compared with the new env's. The first part that differs is one :class:`~cps_lirl.errors.UserError`
line (``observation part 'queue' is Box(0.0, 1.0, (12,)) on traffic/grid3x5 (trained), ... on traffic/spider``) with
the domain's ``transfer_hint`` for an observation that depends on the network, instead of torch's size mismatch.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from gymnasium import spaces

from cps_lirl.domains.base import is_multiagent
from cps_lirl.errors import UserError
from cps_lirl.options import option_fields
from cps_lirl.registry import SCENARIOS

#: the flags that name another network; given without ``--scenario``, they replace the run's network inputs whole
NETWORK_FLAGS = ("net", "sumocfg")


def scenario_inputs(scenario: str) -> tuple[str, ...]:
    """The env options of ``scenario``'s domain that say which network and demand it runs (its options class's
    ``scenario_inputs``; none declared: ``()``)."""
    cls = SCENARIOS.options_class(scenario)
    return tuple(getattr(cls, "scenario_inputs", ())) if cls is not None else ()


def trained_defaults(trained: str, target: str) -> dict[str, Any]:
    """The option defaults ``trained``'s options class has and ``target``'s has otherwise (the same field, another
    default): what the run trained with without saying so (``assembly/family``'s ``observation=portable``), kept on
    the target. Scenario inputs and the fields a person sets another way (``set_by``) are not carried."""
    a, b = SCENARIOS.options_class(trained), SCENARIOS.options_class(target)
    if a is None or b is None or a is b:
        return {}
    theirs = option_fields(b)
    out: dict[str, Any] = {}
    for name, f in option_fields(a, settable=True).items():
        g = theirs.get(name)
        if g is None or f.default is dataclasses.MISSING:
            continue
        if g.default is dataclasses.MISSING or g.default != f.default:
            out[name] = f.default
    return out


def transfer_options(trained: str, target: str | None, run_options: dict[str, Any],
                     given: dict[str, Any]) -> tuple[str, dict[str, Any], bool]:
    """``(scenario, run options to keep, moved)`` for evaluating a run trained on ``trained`` (with env options
    ``run_options``) on ``target`` (None: its own) with the flags ``given``; ``moved``: the network may differ from
    the trained one, so the spaces must be checked. Another domain's scenario is a one-line UserError."""
    if target is not None and target != trained:
        dom = SCENARIOS.entry(trained).domain
        if SCENARIOS.entry(target).domain != dom:
            raise UserError(f"--scenario {target}: the run was trained on {trained!r} (domain {dom or 'none'}); "
                            f"allowed: {', '.join(SCENARIOS.names(dom))}")
        drop = set(scenario_inputs(target)) | set(scenario_inputs(trained))
        kept = {**trained_defaults(trained, target), **run_options}
        return target, {k: v for k, v in kept.items() if k not in drop}, True
    drop = set(scenario_inputs(trained))
    if drop and any(given.get(k) is not None for k in NETWORK_FLAGS if k in drop):
        return trained, {k: v for k, v in run_options.items() if k not in drop}, True
    return trained, dict(run_options), False


def agent_spaces(env: Any) -> tuple[spaces.Space, spaces.Space]:
    """The spaces one policy acts on: an agent's (PettingZoo, parameter sharing), else the env's."""
    if is_multiagent(env):
        a0 = env.possible_agents[0]
        return env.observation_space(a0), env.action_space(a0)
    return env.observation_space, env.action_space


def _listed(keys: Any, most: int = 8) -> str:
    names = sorted(keys)
    return str(names) if len(names) <= most else f"[{', '.join(map(repr, names[:most]))}, ... ({len(names)} in all)]"


def space_difference(a: spaces.Space, b: spaces.Space, what: str, on_a: str, on_b: str) -> str | None:
    """The first difference between the space ``a`` (on ``on_a``) and ``b`` (on ``on_b``), as ``"<what> [part 'k']
    is A on on_a, B on on_b"``; None when they are equal."""
    if isinstance(a, spaces.Dict) and isinstance(b, spaces.Dict):
        if set(a.spaces) != set(b.spaces):
            return f"{what} has parts {_listed(a.spaces)} on {on_a}, {_listed(b.spaces)} on {on_b}"
        for k in a.spaces:
            d = space_difference(a.spaces[k], b.spaces[k], f"{what} part {k!r}", on_a, on_b)
            if d is not None:
                return d
        return None
    if a == b:
        return None
    return f"{what} is {a} on {on_a}, {b} on {on_b}"


def check_spaces(trained_env: Any, env: Any, trained: str, target: str) -> None:
    """One UserError line when the policy trained on ``trained_env`` cannot act on ``env`` (its spaces differ): the
    action first (an agent on a network's own slots, the parameterised baselines), then the observation, which
    carries the domain's ``transfer_hint``."""
    (obs_a, act_a), (obs_b, act_b) = agent_spaces(trained_env), agent_spaces(env)
    on_a = f"{trained} (trained)"
    if is_multiagent(trained_env) != is_multiagent(env):
        kind = {True: "one policy per agent (PettingZoo)", False: "one joint policy (Gymnasium)"}
        raise UserError(f"evaluate on {target}: the run acts as {kind[is_multiagent(trained_env)]}, {target} needs "
                        f"{kind[is_multiagent(env)]}")
    d = space_difference(act_a, act_b, "the action", on_a, target)  # first: no observation makes it portable
    if d is not None:
        raise UserError(f"evaluate on {target}: {d} (this agent's action is sized by the scenario; no "
                        "observation option changes that)")
    d = space_difference(obs_a, obs_b, "the observation", on_a, target)
    if d is not None:
        cls = SCENARIOS.options_class(trained)
        hint = getattr(cls, "transfer_hint", None) if cls is not None else None
        raise UserError(f"evaluate on {target}: {d}" + (f"; {hint}" if hint else ""))


__all__ = ["NETWORK_FLAGS", "agent_spaces", "check_spaces", "scenario_inputs", "space_difference", "trained_defaults",
           "transfer_options"]
