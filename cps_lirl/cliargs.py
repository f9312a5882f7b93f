"""The command line's shared argument readers: ``KEY=VALUE`` lists, comma lists, seed ranges, agent options checked.

Each raises a one-line :class:`~cps_lirl.errors.UserError` naming the flag (the CLI prints it, exit status 2), but
:func:`seed_list`, an ``argparse`` type for the scripts, which raises ``argparse.ArgumentTypeError``.
"""

from __future__ import annotations

import argparse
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


def seed_list(text: str) -> list[int]:
    """``"0-4"``, ``"0,3,7"`` or a mix -> the seeds (an ``argparse`` type: a bad text is
    ``argparse.ArgumentTypeError``, which argparse prints as one line naming the flag)."""
    out: list[int] = []
    for part in text.split(","):
        lo, sep, hi = part.strip().partition("-")
        try:
            a, b = int(lo), int(hi) if sep else int(lo)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r}: seeds are 'A-B' or 'A,B,C' (integers)") from None
        if b < a:
            raise argparse.ArgumentTypeError(f"{text!r}: in 'A-B', B must not be below A")
        out.extend(range(a, b + 1))
    if not out:
        raise argparse.ArgumentTypeError(f"{text!r}: no seeds")
    return out
