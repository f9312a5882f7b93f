"""The command line's shared argument readers: ``KEY=VALUE`` lists, comma lists, agent options checked.

Each raises a one-line :class:`~cps_lirl.errors.UserError` naming the flag (the CLI prints it, exit status 2).
"""

from __future__ import annotations

import json
from typing import Any, Sequence

from cps_lirl.errors import UserError
from cps_lirl.registry import AGENTS


def _kv(items: Sequence[str] | None, flag: str) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for it in items or []:
        key, sep, val = it.partition("=")
        if not sep or not key:
            raise UserError(f"{flag} {it!r}: expected KEY=VALUE")
        try:
            out[key] = json.loads(val)
        except json.JSONDecodeError:
            out[key] = val
    return out


def _checked_agent_opts(agent: str, opts: dict[str, Any]) -> dict[str, Any]:
    """``--set`` typed and checked against the agent's config dataclass."""
    return AGENTS.parse(agent, opts)


def _csv(text: str, kind: type, flag: str) -> tuple:
    try:
        return tuple(kind(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise UserError(f"{flag} {text!r}: expected a comma-separated list of {kind.__name__}") from None
