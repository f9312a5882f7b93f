"""User-facing errors: one line that names the field and the allowed values."""

from __future__ import annotations

import math
from typing import Any, Iterable


class UserError(ValueError):
    """Bad input from a person (file, flag, option). The CLI prints it on one line and exits 2."""


class ConfigError(UserError):
    """A field of a scenario file, config or option has a bad value."""

    def __init__(self, where: str, field: str, problem: str, allowed: Iterable[Any] | str | None = None) -> None:
        msg = f"{where}: field {field!r} {problem}"
        if allowed is not None:
            allowed_s = allowed if isinstance(allowed, str) else ", ".join(str(a) for a in allowed)
            msg += f" (allowed: {allowed_s})"
        self.where, self.field = where, field
        super().__init__(msg)


def check_number(where: str, name: str, value: Any, lo: float | None = None, hi: float | None = None,
                 lo_open: bool = False) -> float:
    """``value`` as a finite float in ``[lo, hi]`` (``(lo, hi]`` with ``lo_open``; a bound left out is infinite);
    otherwise a :class:`ConfigError` naming ``name`` and the interval. A bool is not a number."""
    try:
        if isinstance(value, bool):
            raise TypeError
        v = float(value)
    except (TypeError, ValueError):
        raise ConfigError(where, name, f"is {value!r}, not a number") from None
    bad = not math.isfinite(v) or (lo is not None and (v <= lo if lo_open else v < lo)) or (hi is not None and v > hi)
    if bad:
        lo_s = "-inf" if lo is None else f"{lo:g}"
        hi_s = "inf" if hi is None else f"{hi:g}"
        raise ConfigError(where, name, f"is {v:g}", f"a number in {'(' if lo_open else '['}{lo_s}, {hi_s}]")
    return v


def check_alpha(alpha: Any, where: str = "option") -> float:
    """``alpha`` must be a number in [0, 1]."""
    try:
        a = float(alpha)
    except (TypeError, ValueError):
        raise ConfigError(where, "alpha", f"is {alpha!r}, not a number", "a number in [0, 1]") from None
    if not (0.0 <= a <= 1.0):
        raise ConfigError(where, "alpha", f"is {a}", "a number in [0, 1]")
    return a
