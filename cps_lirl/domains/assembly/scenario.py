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

Every workcell may run every operation unless ``eligible_ops`` says otherwise. A file without the
``normalisation`` block gets it computed, by the same random rollouts, on first use and cached by the
file's content hash (:mod:`cps_lirl.domains.assembly.normalise`).

Generalisations (the elevator door-header lines use them; the reducer files use none):

* ``"operations_per_job"`` (1..20, default :data:`N_OPS` = 5, the reducer's) says how many
  operations each job has; ``operations`` must list exactly that many, in process order;
* a workcell with several arms lists them: ``"arms": [{"robot", "home", "velocity_scale"}, ...]``
  (instead of the single-arm ``robot``/``home``/``velocity_scale``), and then every operation
  eligible on it lists one motion per arm: ``"arms": [{"pick", "goal", "payload_kg"}, ...]``
  (instead of ``pick``/``goal``/``payload_kg``);
* an operation may end with a machine step: ``"machine_s"`` seconds (default 0) during which the
  workcell's machine draws ``"machine_power_w"`` (a workcell field, default 0 W);
* ``"routing": "same_workcell"`` binds a job to the workcell its first operation runs on (all of a
  workpiece's operations run on one line), and that workcell takes no other job until the job's
  last operation has finished (the workpiece sits in its fixture); the default ``"free"`` lets
  every operation go anywhere;
* ``"latent": "per_workcell"`` gives each workcell its own slice of the latent's continuous part
  (so operations assigned at the same decision point can get different speeds); the default
  ``"shared"`` decodes every assigned operation from the same entries.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cps_lirl.errors import ConfigError, check_alpha
from cps_lirl.io import read_json_file

N_OPS = 5  #: operations per job of the reducer scenario files
MAX_OPS = 20
ROBOTS = ("ur3", "ur5", "ur10")
ROUTINGS = ("free", "same_workcell")
LATENTS = ("shared", "per_workcell")


@dataclass(frozen=True)
class ArmMotion:
    """One arm's part of an operation: approach ``pick`` unloaded, carry ``payload_kg`` to ``goal``."""

    pick: tuple[float, ...]
    goal: tuple[float, ...]
    payload_kg: float


@dataclass(frozen=True)
class Arm:
    """One arm of a workcell."""

    robot: str
    home: tuple[float, ...]
    velocity_scale: float = 1.0


@dataclass(frozen=True)
class OperationType:
    """An operation: fetch its part at ``pick`` (unloaded approach), bring it to ``goal`` (loaded)."""

    name: str
    pick: tuple[float, ...]
    goal: tuple[float, ...]
    payload_kg: float
    arms: tuple[ArmMotion, ...] = ()  #: one motion per arm of the workcell (first = pick/goal/payload_kg)
    machine_s: float = 0.0  #: machine step after the arms' motions [s]

    @property
    def motions(self) -> tuple[ArmMotion, ...]:
        return self.arms or (ArmMotion(self.pick, self.goal, self.payload_kg),)


@dataclass(frozen=True)
class Workcell:
    robot: str
    home: tuple[float, ...]
    eligible_ops: tuple[int, ...]
    velocity_scale: float = 1.0
    arms: tuple[Arm, ...] = ()  #: every arm of the cell (first = robot/home/velocity_scale)
    machine_power_w: float = 0.0  #: machine power during an operation's machine step [W]
    name: str = ""

    @property
    def all_arms(self) -> tuple[Arm, ...]:
        return self.arms or (Arm(self.robot, self.home, self.velocity_scale),)

    @property
    def n_arms(self) -> int:
        return len(self.all_arms)


@dataclass(frozen=True)
class Normalisation:
    """Random-rollout statistics that put the objective on a standardised scale (see ``AssemblyEnv``)."""

    makespan_mean: float  #: mean makespan of the random feasible policy [s]
    makespan_std: float  #: its standard deviation [s]
    energy_mean: float  #: mean energy [J]
    energy_std: float  #: its standard deviation [J]
    episodes: int = 0  #: random episodes behind the statistics
    seed: int = 0  #: seed of the first one (then seed + 1, ...)
    policy: str = "random"
    #: where they come from: ``"file"`` (the scenario file's block), ``"computed"`` (rolled out on this use,
    #: :mod:`cps_lirl.domains.assembly.normalise`), ``"cached"`` (read from that module's cache)
    source: str = "file"
    cache: str = ""  #: the cache entry (computed or cached), "" when none was written

    def describe(self) -> str:
        """One line: which normalisation the objective uses."""
        made = (f"{self.episodes} {self.policy} episodes, seeds {self.seed}..{self.seed + self.episodes - 1}"
                if self.episodes > 0 else "as written")
        if self.source == "file":
            return f"the scenario file's normalisation block ({made})"
        if self.source == "cached":
            return f"cached at {self.cache} ({made})"
        return f"computed ({made}), " + (f"cached at {self.cache}" if self.cache else "not cached")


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
    routing: str = "free"
    latent: str = "shared"

    @property
    def n_workcells(self) -> int:
        return len(self.workcells)

    @property
    def n_ops(self) -> int:
        """Operations per job."""
        return len(self.operations)

    @property
    def multi_arm(self) -> bool:
        """Whether any workcell has more than one arm or any operation a machine step."""
        return any(c.n_arms > 1 for c in self.workcells) or any(o.machine_s > 0 for o in self.operations)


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
            raise ConfigError(where, key, "is missing", "see cps_lirl/domains/assembly/scenario.py")
    jobs = data["jobs"]
    if not isinstance(jobs, int) or isinstance(jobs, bool) or not (1 <= jobs <= 10_000):
        raise ConfigError(where, "jobs", f"is {jobs!r}", "an integer in [1, 10000]")
    n_ops = data.get("operations_per_job", N_OPS)
    if not isinstance(n_ops, int) or isinstance(n_ops, bool) or not (1 <= n_ops <= MAX_OPS):
        raise ConfigError(where, "operations_per_job", f"is {n_ops!r}", f"an integer in [1, {MAX_OPS}]")
    ops_raw = data["operations"]
    if not isinstance(ops_raw, list) or len(ops_raw) != n_ops:
        raise ConfigError(where, "operations", f"has {len(ops_raw) if isinstance(ops_raw, list) else 'no'} entries",
                          f"a list of exactly {n_ops} operations (operations_per_job, default {N_OPS})")
    ops = []
    for i, o in enumerate(ops_raw):
        w = f"{where}: operations[{i}]"
        if not isinstance(o, dict):
            raise ConfigError(w, "<entry>", "is not an object", "an object with name, pick, goal, payload_kg (or arms)")
        machine_s = _num(w, "machine_s", o.get("machine_s", 0.0), 0.0, 3600.0, "a duration in s")
        if "arms" in o:
            arms_raw = o["arms"]
            if not isinstance(arms_raw, list) or not (1 <= len(arms_raw) <= 8):
                raise ConfigError(w, "arms", f"is {arms_raw!r}", "a list of 1..8 arm motions {pick, goal, payload_kg}")
            motions = []
            for a_i, a in enumerate(arms_raw):
                wa = f"{w}: arms[{a_i}]"
                if not isinstance(a, dict):
                    raise ConfigError(wa, "<entry>", "is not an object", "an object with pick, goal, payload_kg")
                motions.append(ArmMotion(_vec(wa, "pick", a.get("pick")), _vec(wa, "goal", a.get("goal")),
                                         _num(wa, "payload_kg", a.get("payload_kg", 0.0), 0.0, 50.0, "a mass in kg")))
            m0 = motions[0]
            ops.append(OperationType(str(o.get("name", f"op{i}")), m0.pick, m0.goal, m0.payload_kg,
                                     tuple(motions) if len(motions) > 1 else (), machine_s))
        else:
            ops.append(OperationType(str(o.get("name", f"op{i}")), _vec(w, "pick", o.get("pick")),
                                     _vec(w, "goal", o.get("goal")),
                                     _num(w, "payload_kg", o.get("payload_kg", 0.0), 0.0, 50.0, "a mass in kg"),
                                     (), machine_s))
    wc_raw = data["workcells"]
    if not isinstance(wc_raw, list) or not (1 <= len(wc_raw) <= 64):
        raise ConfigError(where, "workcells", "is not a list of 1..64 workcells", "a non-empty list")
    cells = []
    for i, c in enumerate(wc_raw):
        w = f"{where}: workcells[{i}]"
        if not isinstance(c, dict):
            raise ConfigError(w, "<entry>", "is not an object", "an object with robot, home (or arms)")
        if "arms" in c:
            arms_raw = c["arms"]
            if not isinstance(arms_raw, list) or not (1 <= len(arms_raw) <= 8):
                raise ConfigError(w, "arms", f"is {arms_raw!r}", "a list of 1..8 arms {robot, home, velocity_scale}")
            arms = []
            for a_i, a in enumerate(arms_raw):
                wa = f"{w}: arms[{a_i}]"
                if not isinstance(a, dict):
                    raise ConfigError(wa, "<entry>", "is not an object", "an object with robot, home")
                robot = a.get("robot", "ur5")
                if robot not in ROBOTS:
                    raise ConfigError(wa, "robot", f"is {robot!r}", ROBOTS)
                arms.append(Arm(robot, _vec(wa, "home", a.get("home")),
                                _num(wa, "velocity_scale", a.get("velocity_scale", 1.0), 0.05, 1.0, "a factor")))
        else:
            robot = c.get("robot", "ur5")
            if robot not in ROBOTS:
                raise ConfigError(w, "robot", f"is {robot!r}", ROBOTS)
            arms = [Arm(robot, _vec(w, "home", c.get("home")),
                        _num(w, "velocity_scale", c.get("velocity_scale", 1.0), 0.05, 1.0, "a factor"))]
        elig = c.get("eligible_ops", list(range(n_ops)))
        if not isinstance(elig, list) or not all(isinstance(k, int) and 0 <= k < n_ops for k in elig) or not elig:
            raise ConfigError(w, "eligible_ops", f"is {elig!r}", f"a non-empty list of operation indices 0..{n_ops - 1}")
        for k in elig:
            if len(ops[k].motions) != len(arms):
                raise ConfigError(w, "arms", f"has {len(arms)} arm(s) but operations[{k}] ({ops[k].name}) gives "
                                  f"{len(ops[k].motions)} arm motion(s)", "one motion per arm of every eligible workcell")
        power = _num(w, "machine_power_w", c.get("machine_power_w", 0.0), 0.0, 1e6, "a power in W")
        a0 = arms[0]
        cells.append(Workcell(a0.robot, a0.home, tuple(sorted(set(elig))), a0.velocity_scale,
                              tuple(arms) if len(arms) > 1 else (), power, str(c.get("name", ""))))
    for k in range(n_ops):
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
    routing = data.get("routing", "free")
    if routing not in ROUTINGS:
        raise ConfigError(where, "routing", f"is {routing!r}", ROUTINGS)
    latent = data.get("latent", "shared")
    if latent not in LATENTS:
        raise ConfigError(where, "latent", f"is {latent!r}", LATENTS)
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
    return AssemblyScenario(str(data["name"]), jobs, ops, cells, acc_t, ratio, motor, alpha, norm, raw=data,
                            routing=routing, latent=latent)


def load_scenario(path: str | Path) -> AssemblyScenario:
    path = Path(path)
    sc = parse_scenario(read_json_file(path, "scenario"), where=str(path))
    sc.path = path
    return sc
