"""Options of the assembly env (``--env-opt``) and of the assembly planners (``--policy-opt``).

One dataclass per constructor, field for field (``tests/test_options.py`` keeps the names equal to the
constructor's parameters); :mod:`cps_lirl.options` checks type, range and allowed values before anything
is built. The constructors keep their own checks (a Python caller may skip these classes).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

from cps_lirl.options import option

#: the env's ``trajectory_decode`` values (``cps_lirl.domains.assembly.env.TRAJECTORY_DECODES``)
TRAJECTORY_DECODES = ("pareto", "tradeoff", "box")
#: the env's ``observation`` values (``cps_lirl.domains.assembly.observe.OBSERVATIONS``)
OBSERVATIONS = ("default", "portable", "repair")
#: the QP backends (``cps_lirl.projection.qp.BACKENDS``)
QP_BACKENDS = ("osqp", "piqp")
#: the planners' ``setup`` values (``cps_lirl.domains.assembly.schedule.SETUPS``)
SETUPS = ("auto", "exact", "max")
#: ``line0-first``'s ``speed`` values (``cps_lirl.domains.assembly.planners.SPEEDS``)
SPEEDS = ("nominal", "energy", "time")


@dataclass
class AssemblyEnvOptions:
    """:class:`~cps_lirl.domains.assembly.env.AssemblyEnv`'s keyword arguments."""

    scenario: Any = option("assembly/J10R3", set_by="the SCENARIO argument")
    """Scenario name (``assembly/J10R3``) or path of a scenario file."""
    alpha: float | None = option(None, low=0, high=1, set_by="the --alpha flag")
    """Makespan weight in [0, 1] (none: the scenario's)."""
    projection: str = option("lirl", choices=("lirl", "raw"))
    """``lirl``: latents projected onto the feasible set; ``raw``: raw actions executed or rejected, counted."""
    qp_backend: str = option("osqp", choices=QP_BACKENDS)
    """QP solver of the projection's continuous part."""
    physical_check: bool = option(False)
    """The checker also samples every executed trajectory densely against the URDF limits."""
    max_steps: int | None = option(None, low=1)
    """Step cap of an episode (none: 20 x jobs x operations per job)."""
    allow_idle: bool = option(False)
    """An idle workcell may stay idle (planners executing a schedule); off: decisions are non-delay."""
    time_noise: float = option(0.0, low=0, high=10)
    """Process-time noise factor s (0: off): each operation dwells max(eps, 0), eps ~ N(0, (s mu)^2)."""
    breakdown_p: float = option(0.0, low=0, high=1, high_open=True)
    """Breakdown probability per workcell per operation start (0: off)."""
    max_breakdowns: int = option(10, low=0)
    """Most breakdowns per episode."""
    trajectory_decode: str = option("pareto", choices=TRAJECTORY_DECODES)
    """How the latent's continuous entries map to trajectory parameters (pareto, tradeoff, box)."""
    observation: str = option("default", choices=OBSERVATIONS)
    """default: one entry per job and workcell; repair: default plus each workcell's time to the end of its repair;
    portable: 21 pooled summaries, the same on every instance."""

    transfer_hint: ClassVar[str] = ("train with --env-opt observation=portable (or on assembly/family) for a policy "
                                    "that runs on any instance")


@dataclass
class AssemblyFamilyOptions(AssemblyEnvOptions):
    """:class:`~cps_lirl.domains.assembly.family.AssemblyFamilyEnv`'s keyword arguments: the env's, the family's
    size and first seed, the portable observation."""

    observation: str = option("portable", choices=("portable",))
    """portable (the only one: the spaces must be the same on every instance of the family)."""
    family_size: int = option(16, low=1)
    """Training instances N (generator seeds family_seed .. family_seed + N - 1); episode seed s plays s mod N."""
    family_seed: int = option(0, low=0)
    """Generator seed of the first training instance."""

    scenario_inputs: ClassVar[tuple[str, ...]] = ("family_size", "family_seed")


@dataclass
class PlanPolicyOptions:
    """The hierarchical and CP-SAT planners' options (``energy-opt``, ``time-opt``)."""

    time_limit: float = option(60.0, low=0, low_open=True)
    """Solver time limit [s] (also ``--time-limit``)."""
    setup: str = option("auto", choices=SETUPS)
    """Setup (approach) times in the model: exact per predecessor, their maximum, or auto by size."""
    exact_max_tasks: int = option(100, low=0)
    """``setup=auto``: exact setups up to this many tasks, the maximum above."""
    time_unit: float = option(0.01, low=0, low_open=True)
    """Seconds per integer time unit of the CP-SAT model."""
    workers: int = option(2, low=1)
    """CP-SAT search workers."""
    n_modes: int = option(8, low=1)
    """Trajectory modes per operation (CP-SAT reference: at least 8)."""
    use_cache: bool = option(True)
    """Reuse the mode table cached on disk."""
    plan_file: str | None = option(None)
    """Read the plan from this file if it is there, else solve and write it (makespan planners only)."""


@dataclass
class CPSatRefOptions(PlanPolicyOptions):
    """``cpsat-ref``: the planners' options and the warm start's share of the time limit."""

    warm_fraction: float = option(0.5, low=0, high=1, high_open=True)
    """Share of the time limit spent on the two hierarchical models that warm-start CP-SAT."""


@dataclass
class DispatchOptions:
    """``dispatch``: non-delay FIFO dispatching at energy-optimal trajectories."""

    use_cache: bool = option(True)
    """Reuse the mode table cached on disk."""
    time_limit: float | None = option(None, low=0, low_open=True)
    """Accepted for a uniform command line; a dispatching rule solves nothing."""


@dataclass
class LineFirstOptions(DispatchOptions):
    """``line0-first``: the elevator plant's rule, at a fixed speed."""

    speed: str = option("nominal", choices=SPEEDS)
    """Trajectories: the nominal speed, energy-optimal or time-optimal."""


__all__ = ["AssemblyEnvOptions", "AssemblyFamilyOptions", "CPSatRefOptions", "DispatchOptions", "LineFirstOptions",
           "PlanPolicyOptions"]
