"""User-facing errors: one line that names the field and the allowed values."""

from __future__ import annotations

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


def check_alpha(alpha: Any, where: str = "option") -> float:
    """``alpha`` must be a number in [0, 1]."""
    try:
        a = float(alpha)
    except (TypeError, ValueError):
        raise ConfigError(where, "alpha", f"is {alpha!r}, not a number", "a number in [0, 1]") from None
    if not (0.0 <= a <= 1.0):
        raise ConfigError(where, "alpha", f"is {a}", "a number in [0, 1]")
    return a
