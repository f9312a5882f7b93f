"""Options of agents, environments and policies: each a field of a config dataclass, validated in one place.

A field says its type (the annotation), its range and allowed values (:func:`option` metadata) and what it
means (the docstring under the field, or ``help=``). :func:`parse_options` turns what a person typed
(``--set``, ``--env-opt``, ``--policy-opt``: strings, or values already read as JSON) into typed values, or
raises a :class:`~cps_lirl.errors.ConfigError` of one line naming the owner, the field, what was given and
what is allowed. :func:`describe` lists a class's options for ``cps-lirl agents --options NAME``.

::

    @dataclass
    class MyConfig:
        lr: float = option(3e-4, low=0, low_open=True)
        \"\"\"Learning rate.\"\"\"
        kind: str = option("a", choices=("a", "b"))
        \"\"\"Which kind.\"\"\"

    parse_options(MyConfig, {"lr": "1e-3"}, "agent x")   # {"lr": 0.001}
    parse_options(MyConfig, {"lr": "nan"}, "agent x")    # ConfigError: agent x: field 'lr' is 'nan' (allowed: a number > 0)
"""

from __future__ import annotations

import ast
import dataclasses
import inspect
import math
import os
import textwrap
import types
import typing
from functools import lru_cache
from typing import Any, Iterable, Literal, NamedTuple, Union

from cps_lirl.errors import ConfigError

_META = "cps_lirl.option"
_NONE = ("none", "null")
_TRUE = ("true", "yes", "on", "1")
_FALSE = ("false", "no", "off", "0")


@dataclasses.dataclass(frozen=True)
class Rule:
    """What :func:`option` stores in a field's metadata."""

    help: str = ""
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False
    choices: tuple[Any, ...] | None = None
    allow_nan: bool = False
    allow_inf: bool = False
    set_by: str | None = None


def option(default: Any = dataclasses.MISSING, *, help: str = "", low: float | None = None, high: float | None = None,
           low_open: bool = False, high_open: bool = False, choices: Iterable[Any] | None = None,
           allow_nan: bool = False, allow_inf: bool = False, set_by: str | None = None,
           default_factory: Any = dataclasses.MISSING) -> Any:
    """A dataclass field with its range and allowed values.

    Args:
        default, default_factory: as :func:`dataclasses.field`.
        help: one line of meaning (default: the docstring written under the field).
        low, high: bounds of a number (of each entry of a list of numbers); inclusive unless ``*_open``.
        choices: the allowed values (a ``Literal`` annotation says the same).
        allow_nan, allow_inf: NaN / infinite numbers are rejected unless allowed.
        set_by: the option is given another way (``"the --alpha flag"``); as an option it is an error.
    """
    rule = Rule(help, low, high, low_open, high_open, None if choices is None else tuple(choices), allow_nan,
                allow_inf, set_by)
    return dataclasses.field(default=default, default_factory=default_factory, metadata={_META: rule})


class OptionInfo(NamedTuple):
    """One option as :func:`describe` lists it."""

    name: str
    type: str
    default: Any
    allowed: str
    help: str
    set_by: str | None


def rule_of(f: dataclasses.Field) -> Rule:
    return f.metadata.get(_META, Rule())


@lru_cache(maxsize=None)
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


@lru_cache(maxsize=None)
def field_docs(cls: type) -> dict[str, str]:
    """The docstring written under each field of ``cls`` (and of its dataclass bases), first paragraph."""
    docs: dict[str, str] = {}
    for klass in reversed(cls.__mro__):
        if not dataclasses.is_dataclass(klass) or klass is object:
            continue
        try:
            tree = ast.parse(textwrap.dedent(inspect.getsource(klass)))
        except (OSError, TypeError, SyntaxError):
            continue
        body = tree.body[0].body if tree.body and isinstance(tree.body[0], ast.ClassDef) else []
        for a, b in zip(body, body[1:]):
            if (isinstance(a, ast.AnnAssign) and isinstance(a.target, ast.Name) and isinstance(b, ast.Expr)
                    and isinstance(b.value, ast.Constant) and isinstance(b.value.value, str)):
                text = inspect.cleandoc(b.value.value).split("\n\n")[0]
                docs[a.target.id] = " ".join(text.split())
    return docs


# -- types ----------------------------------------------------------------------------------------------
def _split_optional(tp: Any) -> tuple[Any, bool]:
    """``X | None`` -> ``(X, True)``; other unions keep their non-None members."""
    if typing.get_origin(tp) in (Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        optional = len(args) < len(typing.get_args(tp))
        return (args[0] if len(args) == 1 else Union[tuple(args)]), optional
    return tp, False


def _elem(tp: Any) -> tuple[Any, type] | None:
    """The entry type and container of ``tuple[X, ...]`` / ``list[X]``; None for other types."""
    origin = typing.get_origin(tp)
    if origin in (tuple, list):
        args = [a for a in typing.get_args(tp) if a is not Ellipsis]
        return (args[0] if args else Any), origin
    return None


def _choices(tp: Any, rule: Rule) -> tuple[Any, ...] | None:
    if rule.choices is not None:
        return rule.choices
    if typing.get_origin(tp) is Literal:
        return typing.get_args(tp)
    return None


def _type_name(tp: Any) -> str:
    base, optional = _split_optional(tp)
    el = _elem(base)
    if el is not None:
        name = f"list of {_type_name(el[0])}"
    elif typing.get_origin(base) is Literal:
        name = "str"
    elif base is Any:
        name = "any"
    else:
        name = getattr(base, "__name__", str(base))
    return f"{name} or none" if optional else name


def _num(x: float) -> str:
    return f"{x:g}" if isinstance(x, float) else str(x)


def _range(rule: Rule) -> str:
    lo, hi = rule.low, rule.high
    if lo is not None and hi is not None:
        return f" in {'(' if rule.low_open else '['}{_num(lo)}, {_num(hi)}{')' if rule.high_open else ']'}"
    if lo is not None:
        return f" {'>' if rule.low_open else '>='} {_num(lo)}"
    if hi is not None:
        return f" {'<' if rule.high_open else '<='} {_num(hi)}"
    return ""


def allowed(tp: Any, rule: Rule) -> str:
    """What a field takes, in words (``a number in [0, 1]``, ``one of lirl, raw``, ...)."""
    base, optional = _split_optional(tp)
    choices = _choices(base, rule)
    el = _elem(base)
    if choices is not None:
        text = "one of " + ", ".join(str(c) for c in choices)
    elif base is bool:
        text = "true or false"
    elif base is int:
        text = "an integer" + _range(rule)
    elif base is float:
        text = ("a number" if rule.allow_nan or rule.allow_inf else "a finite number" if not _range(rule)
                else "a number") + _range(rule)
    elif el is not None:
        inner = {int: "integers", float: "numbers"}.get(el[0], _type_name(el[0]) + "s")
        text = f"a comma-separated list of {inner}" + (f", each{_range(rule)}" if _range(rule) else "")
    elif base is str:
        text = "a string"
    else:
        text = _type_name(base)
    return text + (", or none" if optional else "")


class _Bad(Exception):
    """A value that does not fit the type (the caller says what is allowed)."""


def _to_bool(v: Any) -> bool:
    if isinstance(v, bool):
        return v
    if isinstance(v, int) and v in (0, 1):
        return bool(v)
    if isinstance(v, str) and v.strip().lower() in _TRUE + _FALSE:
        return v.strip().lower() in _TRUE
    raise _Bad


def _to_float(v: Any) -> float:
    if isinstance(v, bool):
        raise _Bad
    if isinstance(v, (int, float)):
        return float(v)
    if isinstance(v, str):
        try:
            return float(v.strip())
        except ValueError:
            raise _Bad from None
    raise _Bad


def _to_int(v: Any) -> int:
    if isinstance(v, bool):
        raise _Bad
    if isinstance(v, int):
        return v
    if isinstance(v, str):
        try:
            return int(v.strip())
        except ValueError:
            pass
    x = _to_float(v)
    if not math.isfinite(x) or not x.is_integer():
        raise _Bad
    return int(x)


def _check_number(x: float, rule: Rule) -> None:
    if math.isnan(x) and not rule.allow_nan or math.isinf(x) and not rule.allow_inf:
        raise _Bad
    if rule.low is not None and (x <= rule.low if rule.low_open else x < rule.low):
        raise _Bad
    if rule.high is not None and (x >= rule.high if rule.high_open else x > rule.high):
        raise _Bad


def _coerce(tp: Any, v: Any, rule: Rule) -> Any:
    base, optional = _split_optional(tp)
    if optional and (v is None or isinstance(v, str) and v.strip().lower() in _NONE):
        return None
    if base is Any:
        return v
    choices = _choices(base, rule)
    el = _elem(base)
    if el is not None:
        if isinstance(v, str):
            text = v.strip().strip("[]()").strip()
            items: list[Any] = [s for s in (p.strip() for p in text.split(",")) if s] if text else []
        elif isinstance(v, (list, tuple)):
            items = list(v)
        else:
            raise _Bad
        out = [_coerce(el[0], x, dataclasses.replace(rule, choices=None)) for x in items]
        return tuple(out) if el[1] is tuple else out
    if base is bool:
        v = _to_bool(v)
    elif base is int:
        v = _to_int(v)
        _check_number(v, rule)
    elif base is float:
        v = _to_float(v)
        _check_number(v, rule)
    elif base is str:
        if isinstance(v, (int, float)) and not isinstance(v, bool) and choices is not None:
            v = str(v)  # a choice that reads as a number on the command line
        if not isinstance(v, (str, os.PathLike)):
            raise _Bad
    if choices is not None and v not in choices:
        raise _Bad
    return v


# -- the one place options are checked ------------------------------------------------------------------
def option_fields(cls: type, *, settable: bool = False) -> dict[str, dataclasses.Field]:
    """The options of ``cls`` by name (``settable``: only those given as options, not ``set_by`` another way)."""
    return {f.name: f for f in dataclasses.fields(cls) if not (settable and rule_of(f).set_by)}


def parse_value(cls: type, name: str, value: Any, owner: str) -> Any:
    """One option's typed value; ConfigError when it is not allowed."""
    f = option_fields(cls)[name]
    rule = rule_of(f)
    tp = _hints(cls)[name]
    try:
        return _coerce(tp, value, rule)
    except _Bad:
        raise ConfigError(owner, name, f"is {value!r}", allowed(tp, rule)) from None


def parse_options(cls: type, raw: dict[str, Any], owner: str, *, internal: bool = False) -> dict[str, Any]:
    """Typed, checked values of the options ``raw`` (the keys given, nothing filled in).

    Strings from the command line are read as the field's type (``bool``, ``int``, ``float``, ``str``,
    choices, ``X | None``, lists of numbers as ``128,64``); NaN and infinities are rejected unless the
    field allows them; ranges and choices are checked. An unknown key names the options there are.
    ``internal``: the caller also sets the ``set_by`` fields (the registry building an env); otherwise
    such a field given as an option is an error that says how to set it.
    """
    known = option_fields(cls)
    settable = sorted(option_fields(cls, settable=True))
    out: dict[str, Any] = {}
    for key, value in raw.items():
        if key not in known:
            raise ConfigError(owner, key, "is not an option", settable if settable else "none")
        set_by = rule_of(known[key]).set_by
        if set_by and not internal:
            raise ConfigError(owner, key, f"is set by {set_by}, not as an option", settable if settable else "none")
        out[key] = parse_value(cls, key, value, owner)
    return out


def validate(cls: type, raw: dict[str, Any], owner: str) -> Any:
    """An instance of ``cls`` from the options ``raw`` (defaults for the rest); ConfigError on a bad one."""
    return cls(**parse_options(cls, raw, owner))


def describe(cls: type, defaults: dict[str, Any] | None = None) -> list[OptionInfo]:
    """Each option of ``cls``: name, type, default (``defaults`` override the class's), allowed values, help."""
    docs = field_docs(cls)
    hints = _hints(cls)
    out = []
    for f in dataclasses.fields(cls):
        rule = rule_of(f)
        if defaults and f.name in defaults:
            default = defaults[f.name]
        elif f.default is not dataclasses.MISSING:
            default = f.default
        elif f.default_factory is not dataclasses.MISSING:
            default = f.default_factory()
        else:
            default = "(required)"
        out.append(OptionInfo(f.name, _type_name(hints[f.name]), default, allowed(hints[f.name], rule),
                              rule.help or docs.get(f.name, ""), rule.set_by))
    return out


def format_options(cls: type | None, defaults: dict[str, Any] | None = None, flag: str = "--set") -> str:
    """:func:`describe` as text for a person: one option per line and its help under it."""
    if cls is None:
        return "  (no options)"
    lines = []
    for o in describe(cls, defaults):
        default = ("none" if o.default is None else ",".join(str(x) for x in o.default)
                   if isinstance(o.default, (tuple, list)) else o.default)
        how = o.allowed if not o.set_by else f"set by {o.set_by}" + (f" ({o.allowed})" if o.type != "any" else "")
        lines.append(f"  {o.name} ({o.type}, default {default}): {how}")
        if o.help:
            lines.append("      " + o.help.replace("``", ""))  # reST literals read as plain text on a terminal
    return "\n".join(lines) if lines else "  (no options)"


__all__ = ["OptionInfo", "Rule", "allowed", "describe", "field_docs", "format_options", "option", "option_fields",
           "parse_options", "parse_value", "validate"]
