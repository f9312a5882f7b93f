"""Robot motion of an assembly operation: one arm's approach + loaded transfer (:class:`OperationMotion`), or
both arms of a multi-arm workcell and its machine step (:class:`CellMotion`), over the Pinocchio dynamics of
:mod:`cps_lirl.domains.assembly.robot` (cached: one ``PathDynamics`` per arm, start pose, goal pose, payload)."""

from __future__ import annotations

import functools
from typing import Any

import numpy as np

# ------------------------------------------------------------------------------------------------
# physics cache: one PathDynamics per (arm, start pose, goal pose, payload)
# ------------------------------------------------------------------------------------------------
@functools.lru_cache(maxsize=32)
def _arm(robot: str, accel: tuple[float, ...], vscale: float, motor_items: tuple) -> Any:
    from cps_lirl.domains.assembly.arm import ArmModel, MotorModel  # lazy: Pinocchio (the robot extra) loads on first use

    motor = MotorModel(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in motor_items}) if motor_items else MotorModel()
    return ArmModel(robot, accel_limits=np.asarray(accel), motor=motor, velocity_scale=vscale)


@functools.lru_cache(maxsize=4096)
def _path(robot: str, accel: tuple[float, ...], vscale: float, motor_items: tuple, q0: tuple, q1: tuple,
          payload: float, ratio: float) -> Any:
    from cps_lirl.domains.assembly.robot import PathDynamics  # lazy: Pinocchio (the robot extra) loads on first use

    return PathDynamics(_arm(robot, accel, vscale, motor_items), np.asarray(q0), np.asarray(q1), payload,
                        duration_ratio=ratio)


def _motor_items(motor: dict[str, Any]) -> tuple:
    return tuple(sorted((k, tuple(v) if isinstance(v, list) else v) for k, v in motor.items()))


class OperationMotion:
    """One operation's arm motion: an unloaded *approach* from where the arm stands to the part's
    pick pose, then a loaded *transfer* from the pick pose to the operation's goal pose.

    Decision ``x = (T_a, shape_a, T_t, shape_t)`` (2 x 5 numbers; see
    :class:`~cps_lirl.domains.assembly.robot.PathDynamics`). The segments are independent, so the polytope is
    block diagonal, the time- and energy-optimal decisions are those of each segment, and the
    duration is ``T_a + T_t``. The arm is at rest between segments (both time scalings start and
    end at rest), so the whole motion is continuous in position and velocity.
    """

    def __init__(self, approach: Any, transfer: Any) -> None:
        self.segments = (approach, transfer)
        self.approach, self.transfer = approach, transfer
        self.arm = transfer.arm
        self.scaling = transfer.scaling
        self.seg_dim = approach.dim
        self.dim = 2 * self.seg_dim
        self.payload_kg = transfer.payload_kg
        self.q_start, self.q_pick, self.q_goal = approach.q_start, transfer.q_start, transfer.q_goal
        self.T_min = approach.T_min + transfer.T_min
        self.T_max = approach.T_max + transfer.T_max
        A1, b1 = approach.polytope()
        A2, b2 = transfer.polytope()
        self._A = np.block([[A1, np.zeros((A1.shape[0], A2.shape[1]))], [np.zeros((A2.shape[0], A1.shape[1])), A2]])
        self._b = np.r_[b1, b2]
        (l1, u1), (l2, u2) = approach.bounds(), transfer.bounds()
        self._lb, self._ub = np.r_[l1, l2], np.r_[u1, u2]

    def split(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        x = np.asarray(x, dtype=np.float64)
        return x[: self.seg_dim], x[self.seg_dim:]

    def duration(self, x: np.ndarray) -> float:
        xa, xt = self.split(x)
        return float(xa[0] + xt[0])

    def polytope(self) -> tuple[np.ndarray, np.ndarray]:
        return self._A, self._b

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return self._lb, self._ub

    def anchor(self) -> np.ndarray:
        return np.r_[self.approach.anchor(), self.transfer.anchor()]

    def time_optimal(self) -> np.ndarray:
        return np.r_[self.approach.time_optimal(), self.transfer.time_optimal()]

    def energy_optimal(self) -> np.ndarray:
        return np.r_[self.approach.energy_optimal(), self.transfer.energy_optimal()]

    def energy(self, x: np.ndarray) -> float:
        xa, xt = self.split(x)
        return float(self.approach.energy(xa) + self.transfer.energy(xt))

    def executed_energy(self, x: np.ndarray) -> float:
        """:meth:`energy` of an executed motion, each segment's by its compiled kernel
        (:meth:`~cps_lirl.domains.assembly.robot.PathDynamics.energy_compiled`: equal to rounding)."""
        x = np.asarray(x, dtype=np.float64)
        d = self.seg_dim
        return float(self.approach.energy_compiled(x[:d]) + self.transfer.energy_compiled(x[d:]))

    def check(self, x: np.ndarray, n: int = 200) -> dict[str, float]:
        xa, xt = self.split(x)
        ca, ct = self.approach.check(xa, n=n), self.transfer.check(xt, n=n)
        return {"vel_ratio": max(ca["vel_ratio"], ct["vel_ratio"]), "acc_ratio": max(ca["acc_ratio"], ct["acc_ratio"]),
                "pos_ok": bool(ca["pos_ok"] and ct["pos_ok"]), "ok": bool(ca["ok"] and ct["ok"])}

    def samples(self, x: np.ndarray, n: int = 25) -> dict[str, np.ndarray]:
        """Samples of the whole motion in time from 0 to its duration (both ends, the junction twice)."""
        xa, xt = self.split(x)
        na = max(2, n // 2 + 1)
        sa, st = self.approach.samples(xa, n=na), self.transfer.samples(xt, n=max(2, n - na + 1))
        return {"t": np.r_[sa["t"], xa[0] + st["t"]], "q": np.vstack([sa["q"], st["q"]]),
                "qd": np.vstack([sa["qd"], st["qd"]]), "qdd": np.vstack([sa["qdd"], st["qdd"]])}

    def energy_curve(self, n: int = 25) -> tuple[np.ndarray, np.ndarray]:
        """Energy vs total duration: the approach at its energy optimum, the transfer's curve on top."""
        xa = self.approach.energy_optimal()
        Ts, E = self.transfer.energy_curve(n)
        return Ts + xa[0], E + self.approach.energy(xa)


class CellMotion:
    """One operation of a multi-arm workcell: every arm makes its own :class:`OperationMotion`
    (approach unloaded, transfer loaded, from where that arm stands), all starting together; then
    the workcell's machine runs its step of ``machine_s`` seconds. The operation ends when the last
    arm has arrived and the machine step is done::

        duration(x) = max_i d_i(x_i) + machine_s

    Decision ``x``: the arms' decisions one after the other (``10 * n_arms`` numbers); the polytope
    is block diagonal (each arm's own joint limits). Energy [J]: every arm's motion energy, plus
    each arm's holding power at its goal while it waits (for the slower arm, then for the machine
    step), plus ``machine_power_w * machine_s``; so an arm that needlessly races the other, or a
    slow arm that keeps the other waiting, costs energy. The arms move in disjoint workspaces of
    the cell (the scenario's poses), so they are not coupled kinematically.
    """

    def __init__(self, motions: list[OperationMotion], machine_s: float, machine_w: float,
                 hold_goal_w: list[float]) -> None:
        self.motions = tuple(motions)
        self.n_arms = len(self.motions)
        self.machine_s, self.machine_w = float(machine_s), float(machine_w)
        self.hold_goal_w = np.asarray(hold_goal_w, dtype=np.float64)
        self.segments = tuple(seg for m in self.motions for seg in m.segments)
        self.arm = self.motions[0].arm
        self.scaling = self.motions[0].scaling
        self.seg_dim = self.motions[0].seg_dim
        self.arm_dim = self.motions[0].dim
        self.dim = sum(m.dim for m in self.motions)
        self.payload_kg = self.motions[0].payload_kg
        self.q_start, self.q_pick, self.q_goal = self.motions[0].q_start, self.motions[0].q_pick, self.motions[0].q_goal
        self.T_min = max(m.T_min for m in self.motions) + self.machine_s
        self.T_max = max(m.T_max for m in self.motions) + self.machine_s
        As = [m.polytope() for m in self.motions]
        n_rows = sum(A.shape[0] for A, _ in As)
        A = np.zeros((n_rows, self.dim))
        i = j = 0
        for Ai, _ in As:
            A[i:i + Ai.shape[0], j:j + Ai.shape[1]] = Ai
            i, j = i + Ai.shape[0], j + Ai.shape[1]
        self._A, self._b = A, np.concatenate([b for _, b in As])
        self._lb = np.concatenate([m.bounds()[0] for m in self.motions])
        self._ub = np.concatenate([m.bounds()[1] for m in self.motions])

    def per_arm(self, x: np.ndarray) -> list[np.ndarray]:
        x = np.asarray(x, dtype=np.float64)
        out, j = [], 0
        for m in self.motions:
            out.append(x[j:j + m.dim])
            j += m.dim
        return out

    def split(self, x: np.ndarray) -> list[np.ndarray]:
        """Every segment's decision (arm 0 approach, arm 0 transfer, arm 1 approach, ...)."""
        return [p for m, xi in zip(self.motions, self.per_arm(x)) for p in m.split(xi)]

    def arm_durations(self, x: np.ndarray) -> np.ndarray:
        return np.array([m.duration(xi) for m, xi in zip(self.motions, self.per_arm(x))])

    def duration(self, x: np.ndarray) -> float:
        return float(np.max(self.arm_durations(x)) + self.machine_s)

    def polytope(self) -> tuple[np.ndarray, np.ndarray]:
        return self._A, self._b

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return self._lb, self._ub

    def anchor(self) -> np.ndarray:
        return np.concatenate([m.anchor() for m in self.motions])

    def time_optimal(self) -> np.ndarray:
        return np.concatenate([m.time_optimal() for m in self.motions])

    def energy_optimal(self) -> np.ndarray:
        """Each arm's motion at its own energy optimum (the waiting terms are not optimised)."""
        return np.concatenate([m.energy_optimal() for m in self.motions])

    def energy_parts(self, x: np.ndarray) -> dict[str, float]:
        """``arms`` (motions), ``wait`` (arms holding at their goals), ``machine`` [J]."""
        xs = self.per_arm(x)
        d = np.array([m.duration(xi) for m, xi in zip(self.motions, xs)])
        total = float(np.max(d) + self.machine_s)
        return {"arms": float(sum(m.energy(xi) for m, xi in zip(self.motions, xs))),
                "wait": float(np.sum(self.hold_goal_w * (total - d))),
                "machine": self.machine_w * self.machine_s}

    def energy(self, x: np.ndarray) -> float:
        p = self.energy_parts(x)
        return p["arms"] + p["wait"] + p["machine"]

    def executed_energy(self, x: np.ndarray) -> float:
        """The energy of an executed operation: :meth:`energy` itself (numpy; its parts are recorded with it, and a
        multi-arm operation is rare enough per step that the numpy calls do not count)."""
        return self.energy(x)

    def check(self, x: np.ndarray, n: int = 200) -> dict[str, float]:
        cs = [m.check(xi, n=n) for m, xi in zip(self.motions, self.per_arm(x))]
        return {"vel_ratio": max(c["vel_ratio"] for c in cs), "acc_ratio": max(c["acc_ratio"] for c in cs),
                "pos_ok": all(c["pos_ok"] for c in cs), "ok": all(c["ok"] for c in cs)}
