"""A UR-class arm from example-robot-data (Pinocchio model, limits, inverse dynamics) and its motor losses.

:func:`find_urdf` locates the URDF, :class:`ArmModel` loads it (joint velocity and effort limits from the
file, acceleration limits given) and evaluates gravity torque, RNEA and the electrical power of joint
torques through :class:`MotorModel` (copper losses, friction, standby). The trajectory along one
operation is :mod:`cps_lirl.domains.assembly.robot`.

Units: rad, rad/s, rad/s^2, N m, kg, s, W.
"""

from __future__ import annotations

import importlib.metadata
import math
import pathlib
import sysconfig
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

_ERD_DIST = "example-robot-data"
_UR_URDF_DIR = "share/example-robot-data/robots/ur_description/urdf"
_TOOL_FRAME = "tool0"


# --------------------------------------------------------------------------------------------------
# URDF lookup
# --------------------------------------------------------------------------------------------------
def find_urdf(name: str = "ur5") -> pathlib.Path:
    """Return the path of the URDF of a Universal Robots arm shipped by ``example-robot-data``.

    ``name`` is ``"ur3"``, ``"ur5"`` or ``"ur10"`` (file ``<name>_robot.urdf``); any other file stem
    of that folder (e.g. ``"ur5_gripper"``) is accepted as well. The file is located through the
    installed distribution's file list (``importlib.metadata``), falling back to the ``sysconfig``
    site-packages folders, so no virtual-environment path is hard-coded.

    Raises:
        FileNotFoundError: the package ``example-robot-data`` is not installed, or it has no such URDF
            (the message lists the available ones).
    """
    candidates = (f"{name}_robot.urdf", f"{name}.urdf")
    folders: list[pathlib.Path] = []
    try:
        dist = importlib.metadata.distribution(_ERD_DIST)
    except importlib.metadata.PackageNotFoundError:
        dist = None
    if dist is not None:
        found: dict[str, pathlib.Path] = {}
        for f in dist.files or ():
            posix = f.as_posix()
            if _UR_URDF_DIR in posix and posix.endswith(".urdf"):
                path = pathlib.Path(str(dist.locate_file(f)))
                if path.name in candidates and path.is_file():
                    found[path.name] = path
                folders.append(path.parent)
        for cand in candidates:  # "<name>_robot.urdf" first ("ur3.urdf" is a xacro stub)
            if cand in found:
                return found[cand]
    for key in ("purelib", "platlib"):
        folder = pathlib.Path(sysconfig.get_paths()[key]) / "cmeel.prefix" / _UR_URDF_DIR
        for cand in candidates:
            if (folder / cand).is_file():
                return folder / cand
        if folder.is_dir():
            folders.append(folder)
    if dist is None and not folders:
        raise FileNotFoundError(
            f"URDF for robot {name!r} not found: the Python package {_ERD_DIST!r} "
            "(pip install example-robot-data) is not installed in this environment"
        )
    known = sorted({p.stem.removesuffix("_robot") for d in set(folders) for p in d.glob("*.urdf")})
    raise FileNotFoundError(
        f"no URDF for robot {name!r} in package {_ERD_DIST!r}; known UR models: {known}"
    )


# --------------------------------------------------------------------------------------------------
# Motor / arm models
# --------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class MotorModel:
    """Electrical loss model of the joint drives.

    Electrical power drawn by the arm [W]::

        P = sum_i pos(tau_i * qd_i) + sum_i copper_coeff_i * tau_i^2 + standby_w

    with ``pos(p) = max(p, 0)`` when ``regen`` is False (braking energy is burnt in the drives' dump
    resistor, as in UR control boxes) and ``pos(p) = p`` when it is True.

    Defaults (UR5-class: size-3 joints for base/shoulder/elbow, size-1 joints for the wrists):

    * ``copper_coeff`` = R / (k_t G)^2 seen at the joint output. With a ~101:1 harmonic drive,
      k_t ~ 0.12 N m/A and R ~ 0.3 ohm (size 3) this is ~0.002 W/(N m)^2, i.e. ~45 W of copper loss at
      the 150 N m peak torque; the smaller wrist drives (k_t G ~ 4 N m/A, R ~ 0.3 ohm) give
      ~0.02 W/(N m)^2, i.e. ~16 W at their 28 N m peak.
    * ``standby_w`` = 1 W: the *incremental* drive-electronics power attributable to an operation.
      The control cabinet and the joints' idle electronics (tens of W) draw the same whether the arm
      moves or waits, so they belong to the workcell's idle baseline, not to the operation.
    * ``rotor_inertia`` = 0.1 kg m^2 per joint, the armature of the MuJoCo Menagerie UR5e model.

    How they were chosen: within these plausible ranges, copper coefficients and standby power were
    set at the low end so that for typical workcell operations (home pose to pick/place poses
    0.5-2 rad away, 0.5-3 kg payload, the default 6 rad/s^2 acceleration limit) the energy-versus-
    duration curve is U-shaped inside ``[T_min, 4 T_min]``: near ``T_min`` the kinetic energy that is
    not recovered (no regeneration) and the copper loss of the acceleration torques dominate (they
    fall like 1/T^2 and 1/T^3); at long durations the copper loss of the gravity holding torque plus
    ``standby_w`` (both proportional to T) dominate. With the UR5's URDF inertias the fast-side terms
    are modest, so the curve stays U-shaped only while the slow-side power is a few watts: with
    ``standby_w`` >~ 6 W, or for operations in stretched poses with large holding torques, it is
    monotone increasing (the fastest motion is the cheapest), as measurements on UR arms often show.
    Pass your own values for other accounting conventions.
    """

    copper_coeff: tuple[float, ...] = (0.002, 0.002, 0.002, 0.02, 0.02, 0.02)
    """Copper-loss coefficient per joint [W / (N m)^2] at the joint output, ``R / (k_t G)^2``."""
    standby_w: float = 1.0
    """Incremental drive-electronics power while the arm executes the operation [W], whole arm."""
    regen: bool = False
    """Whether negative mechanical power is recovered (False: it is dissipated)."""
    rotor_inertia: tuple[float, ...] = (0.1,) * 6
    """Reflected rotor inertia ``J_m G^2`` per joint [kg m^2], added to M(q) as Pinocchio armature."""

    def coeffs(self, nq: int) -> FloatArray:
        """Copper coefficients as an array of length ``nq`` [W/(N m)^2] (a single value broadcasts)."""
        if self.standby_w < 0:
            raise ValueError("standby_w must be non-negative")
        return self._per_joint(self.copper_coeff, nq, "copper_coeff")

    def armature(self, nq: int) -> FloatArray:
        """Reflected rotor inertias as an array of length ``nq`` [kg m^2]."""
        return self._per_joint(self.rotor_inertia, nq, "rotor_inertia")

    @staticmethod
    def _per_joint(values: tuple[float, ...], nq: int, name: str) -> FloatArray:
        k = np.asarray(values, dtype=float).reshape(-1)
        if k.size == 1:
            k = np.full(nq, float(k[0]))
        if k.shape != (nq,):
            raise ValueError(f"{name} has {k.size} entries, the arm has {nq} joints")
        if np.any(k < 0) or not np.all(np.isfinite(k)):
            raise ValueError(f"{name} must be finite and non-negative")
        return k


class ArmModel:
    """A fixed-base arm loaded from an example-robot-data URDF with Pinocchio.

    Args:
        robot: UR model name passed to :func:`find_urdf` (``"ur5"``, ``"ur3"``, ``"ur10"``).
        accel_limits: joint acceleration limits [rad/s^2], scalar or one per joint (the URDF has none).
        motor: electrical loss model.
        velocity_scale: factor on the URDF velocity limits (e.g. a speed override), > 0.

    The payload is a point mass [kg] at the tool frame (``tool0``) added to the inertia of the last
    link on a copy of the model; models are cached per payload value.
    """

    def __init__(
        self,
        robot: str = "ur5",
        accel_limits: ArrayLike = 6.0,
        motor: MotorModel | None = None,
        velocity_scale: float = 1.0,
    ) -> None:
        self.urdf_path: pathlib.Path = find_urdf(robot)
        self.model: pin.Model = pin.buildModelFromUrdf(str(self.urdf_path))
        self.model_name: str = str(self.model.name)
        self.nq: int = int(self.model.nq)
        if self.model.nv != self.nq:
            raise ValueError("only arms with revolute/prismatic joints (nq == nv) are supported")
        if velocity_scale <= 0:
            raise ValueError(f"velocity_scale must be > 0, got {velocity_scale}")
        self.motor: MotorModel = motor if motor is not None else MotorModel()
        self.copper_coeff: FloatArray = self.motor.coeffs(self.nq)
        self.model.armature = self.motor.armature(self.nq)
        self.velocity_limits: FloatArray = np.array(self.model.velocityLimit, dtype=float) * float(
            velocity_scale
        )
        acc = np.broadcast_to(np.asarray(accel_limits, dtype=float), (self.nq,)).copy()
        if np.any(acc <= 0) or np.any(self.velocity_limits <= 0):
            raise ValueError("velocity and acceleration limits must be positive")
        self.accel_limits: FloatArray = acc
        self.effort_limits: FloatArray = np.array(self.model.effortLimit, dtype=float)
        self.position_lower: FloatArray = np.array(self.model.lowerPositionLimit, dtype=float)
        self.position_upper: FloatArray = np.array(self.model.upperPositionLimit, dtype=float)
        self.joint_names: list[str] = [str(n) for n in self.model.names[1:]]
        self._tool_frame = (
            self.model.getFrameId(_TOOL_FRAME) if self.model.existFrame(_TOOL_FRAME) else None
        )
        self._cache: dict[float, tuple[pin.Model, Any]] = {}

    def __repr__(self) -> str:
        return f"ArmModel({self.model_name!r}, nq={self.nq}, urdf={self.urdf_path.name!r})"

    # -- payload models ----------------------------------------------------------------------------
    def model_for(self, payload_kg: float = 0.0) -> tuple[pin.Model, Any]:
        """Return ``(model, data)`` with a point-mass payload [kg] at the tool frame (cached)."""
        key = float(payload_kg)
        if not math.isfinite(key) or key < 0:
            raise ValueError(f"payload_kg must be a finite non-negative mass, got {payload_kg}")
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        model = self.model.copy()
        if key > 0:
            if self._tool_frame is not None:
                frame = model.frames[self._tool_frame]
                joint, lever = frame.parentJoint, np.array(frame.placement.translation)
            else:
                joint, lever = model.njoints - 1, np.zeros(3)
            model.inertias[joint] = model.inertias[joint] + pin.Inertia(
                key, lever, np.zeros((3, 3))
            )
        entry = (model, model.createData())
        self._cache[key] = entry
        return entry

    # -- dynamics ----------------------------------------------------------------------------------
    def _q(self, v: ArrayLike) -> FloatArray:
        arr = np.asarray(v, dtype=float).reshape(-1)
        if arr.shape != (self.nq,):
            raise ValueError(f"expected a vector of {self.nq} joint values, got shape {arr.shape}")
        return arr

    def gravity_torque(self, q: ArrayLike, payload_kg: float = 0.0) -> FloatArray:
        """Static gravity torque g(q) [N m] with the payload [kg] at the tool."""
        model, data = self.model_for(payload_kg)
        return np.array(pin.computeGeneralizedGravity(model, data, self._q(q)))

    def holding_power(self, q: ArrayLike, payload_kg: float = 0.0) -> float:
        """Electrical power [W] to hold pose ``q``: copper loss of g(q) plus standby power."""
        g = self.gravity_torque(q, payload_kg)
        return float(self.copper_coeff @ (g * g) + self.motor.standby_w)

    def rnea(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, payload_kg: float = 0.0
    ) -> FloatArray:
        """Inverse dynamics tau = M(q) qdd + C(q, qd) qd + g(q) [N m] (Pinocchio RNEA)."""
        model, data = self.model_for(payload_kg)
        return np.array(pin.rnea(model, data, self._q(q), self._q(qd), self._q(qdd)))

    def electrical_power(self, tau: ArrayLike, qd: ArrayLike) -> FloatArray:
        """Electrical power [W] for torques and velocities of shape ``(..., nq)``."""
        tau = np.asarray(tau, dtype=float)
        mech = tau * np.asarray(qd, dtype=float)
        if not self.motor.regen:
            mech = np.maximum(mech, 0.0)
        return mech.sum(-1) + (tau * tau) @ self.copper_coeff + self.motor.standby_w

