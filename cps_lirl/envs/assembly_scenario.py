"""Assembly scenario files: loading and validation (errors name the field and the allowed values).

A scenario is a JSON file under ``scenarios/assembly/``::

    {
      "name": "assembly/J10R3",
      "jobs": 10,
      "operations": [ {"name": "place bottom shell", "pick": [6 rad], "goal": [6 rad],
                       "payload_kg": 1.2}, ... 5 ],
      "workcells": [ {"robot": "ur5", "home": [6 rad], "eligible_ops": [0, 1, 2, 3, 4],
                      "velocity_scale": 1.0}, ... ],
      "robot": {"accel_limits": [6 rad/s^2], "duration_ratio": 4.0},
      "motor": {"copper_coeff": [6], "standby_w": 40.0},          (optional; MotorModel defaults)
      "alpha": 0.5,
      "normalisation": {"makespan_mean": s, "makespan_std": s, "energy_mean": J, "energy_std": J,
                        "episodes": N, "seed": S, "policy": "random"}
    }

Every workcell may run every operation unless ``eligible_ops`` says otherwise.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cps_lirl.errors import ConfigError, UserError, check_alpha

N_OPS = 5
ROBOTS = ("ur3", "ur5", "ur10")


@dataclass(frozen=True)
class OperationType:
    """An operation: fetch its part at ``pick`` (unloaded approach), bring it to ``goal`` (loaded)."""

    name: str
    pick: tuple[float, ...]
    goal: tuple[float, ...]
    payload_kg: float


@dataclass(frozen=True)
class Workcell:
    robot: str
    home: tuple[float, ...]
    eligible_ops: tuple[int, ...]
    velocity_scale: float = 1.0


@dataclass(frozen=True)
class Normalisation:
    makespan_mean: float
    makespan_std: float
    energy_mean: float
    energy_std: float
    episodes: int = 0
    seed: int = 0
    policy: str = "random"


@dataclass
class AssemblyScenario:
    name: str
    jobs: int
    operations: list[OperationType]
    workcells: list[Workcell]
    accel_limits: tuple[float, ...]
    duration_ratio: float
    motor: dict[str, Any]
    alpha: float
    normalisation: Normalisation | None
    path: Path | None = None
    raw: dict[str, Any] = field(default_factory=dict)

    @property
    def n_workcells(self) -> int:
        return len(self.workcells)


def _vec(where: str, name: str, value: Any, n: int = 6) -> tuple[float, ...]:
    try:
        arr = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise ConfigError(where, name, f"is {value!r}", f"a list of {n} numbers") from None
    if arr.shape[0] != n or not np.all(np.isfinite(arr)):
        raise ConfigError(where, name, f"has {arr.shape[0]} entries or non-finite values", f"a list of {n} finite numbers")
    return tuple(float(v) for v in arr)


def _num(where: str, name: str, value: Any, lo: float | None = None, hi: float | None = None, kind: str = "number") -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ConfigError(where, name, f"is {value!r}", kind) from None
    if not np.isfinite(v) or (lo is not None and v < lo) or (hi is not None and v > hi):
        rng = f"{kind} in [{lo if lo is not None else '-inf'}, {hi if hi is not None else 'inf'}]"
        raise ConfigError(where, name, f"is {v}", rng)
    return v


def parse_scenario(data: Any, where: str = "scenario") -> AssemblyScenario:
    """Validate a scenario dict; raises :class:`ConfigError` naming the first bad field."""
    if not isinstance(data, dict):
        raise ConfigError(where, "<root>", "is not a JSON object", "an object with jobs, operations, workcells")
    for key in ("name", "jobs", "operations", "workcells"):
        if key not in data:
            raise ConfigError(where, key, "is missing", "see cps_lirl/envs/assembly_scenario.py")
    jobs = data["jobs"]
    if not isinstance(jobs, int) or isinstance(jobs, bool) or not (1 <= jobs <= 10_000):
        raise ConfigError(where, "jobs", f"is {jobs!r}", "an integer in [1, 10000]")
    ops_raw = data["operations"]
    if not isinstance(ops_raw, list) or len(ops_raw) != N_OPS:
        raise ConfigError(where, "operations", f"has {len(ops_raw) if isinstance(ops_raw, list) else 'no'} entries",
                          f"a list of exactly {N_OPS} operations")
    ops = []
    for i, o in enumerate(ops_raw):
        w = f"{where}: operations[{i}]"
        if not isinstance(o, dict):
            raise ConfigError(w, "<entry>", "is not an object", "an object with name, pick, goal, payload_kg")
        ops.append(OperationType(str(o.get("name", f"op{i}")), _vec(w, "pick", o.get("pick")), _vec(w, "goal", o.get("goal")),
                                 _num(w, "payload_kg", o.get("payload_kg", 0.0), 0.0, 50.0, "a mass in kg")))
    wc_raw = data["workcells"]
    if not isinstance(wc_raw, list) or not (1 <= len(wc_raw) <= 64):
        raise ConfigError(where, "workcells", "is not a list of 1..64 workcells", "a non-empty list")
    cells = []
    for i, c in enumerate(wc_raw):
        w = f"{where}: workcells[{i}]"
        if not isinstance(c, dict):
            raise ConfigError(w, "<entry>", "is not an object", "an object with robot, home")
        robot = c.get("robot", "ur5")
        if robot not in ROBOTS:
            raise ConfigError(w, "robot", f"is {robot!r}", ROBOTS)
        elig = c.get("eligible_ops", list(range(N_OPS)))
        if not isinstance(elig, list) or not all(isinstance(k, int) and 0 <= k < N_OPS for k in elig) or not elig:
            raise ConfigError(w, "eligible_ops", f"is {elig!r}", f"a non-empty list of operation indices 0..{N_OPS - 1}")
        cells.append(Workcell(robot, _vec(w, "home", c.get("home")), tuple(sorted(set(elig))),
                              _num(w, "velocity_scale", c.get("velocity_scale", 1.0), 0.05, 1.0, "a factor")))
    for k in range(N_OPS):
        if not any(k in c.eligible_ops for c in cells):
            raise ConfigError(where, "workcells", f"leave operation {k} ({ops[k].name}) without an eligible workcell",
                              "every operation eligible on at least one workcell")
    robot = data.get("robot", {})
    if not isinstance(robot, dict):
        raise ConfigError(where, "robot", "is not an object", "an object with accel_limits, duration_ratio")
    acc = robot.get("accel_limits", 6.0)
    acc_t = _vec(f"{where}: robot", "accel_limits", [acc] * 6 if np.isscalar(acc) else acc)
    if min(acc_t) <= 0:
        raise ConfigError(f"{where}: robot", "accel_limits", "has a non-positive entry", "positive rad/s^2")
    ratio = _num(f"{where}: robot", "duration_ratio", robot.get("duration_ratio", 4.0), 1.05, 100.0, "a factor")
    motor = data.get("motor", {})
    if not isinstance(motor, dict):
        raise ConfigError(where, "motor", "is not an object", "an object with copper_coeff, standby_w")
    alpha = check_alpha(data.get("alpha", 0.5), where)
    norm = None
    if "normalisation" in data and data["normalisation"] is not None:
        n = data["normalisation"]
        w = f"{where}: normalisation"
        if not isinstance(n, dict):
            raise ConfigError(where, "normalisation", "is not an object", "makespan_mean/std, energy_mean/std")
        norm = Normalisation(_num(w, "makespan_mean", n.get("makespan_mean"), 0.0),
                             _num(w, "makespan_std", n.get("makespan_std"), 1e-9),
                             _num(w, "energy_mean", n.get("energy_mean"), 0.0),
                             _num(w, "energy_std", n.get("energy_std"), 1e-9),
                             int(n.get("episodes", 0)), int(n.get("seed", 0)), str(n.get("policy", "random")))
    return AssemblyScenario(str(data["name"]), jobs, ops, cells, acc_t, ratio, motor, alpha, norm, raw=data)


def load_scenario(path: str | Path) -> AssemblyScenario:
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise UserError(f"scenario file {path} not found") from None
    except json.JSONDecodeError as e:
        raise UserError(f"{path}: malformed JSON at line {e.lineno} column {e.colno}: {e.msg}") from None
    sc = parse_scenario(data, where=str(path))
    sc.path = path
    return sc
