"""The env contract in code: what every domain's environment shares.

A domain's env (Gymnasium ``Env`` or PettingZoo ``ParallelEnv``) mixes in :class:`ProjectedEnv` and
implements only its own part: the state, the candidates and blocks (in its spec), the simulation step
and the export. The mixin owns the rest, written once:

* the projection mode (``lirl``: actions are latents, projected onto the feasible set; ``raw``: actions
  are raw hybrid actions, executed or rejected by the plant and counted) and its validation;
* the dispatch of an action: a latent in ``lirl`` mode, a :class:`~cps_lirl.projection.Preference`
  (a controller's scores and set-points, projected the same way) in either mode, a raw action otherwise;
* ``last_projection``: the full :class:`~cps_lirl.projection.ProjectionResult` of the last projected
  decision (``None`` before the first and after a raw one), for tools and the projected critic; ``info``
  stays deterministic (no timings);
* the violation accounting by constraint name (:class:`ViolationLedger`) and the ``info`` keys every
  domain reports: ``cost`` (violations this step), ``violations`` (per constraint), ``projection``
  (status and residual of a projected decision).

Every domain also offers ``decision_state()``, ``episode_metrics()`` and ``export_record(directory)``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cps_lirl.errors import ConfigError
from cps_lirl.logic.spec import Checker, HybridSpec
from cps_lirl.projection.projector import Preference, ProjectionResult, Projector

#: the projection modes of every env
PROJECTION_MODES = ("lirl", "raw")


def check_projection_mode(projection: Any) -> str:
    """``projection`` if it is one of :data:`PROJECTION_MODES`, else a one-line :class:`ConfigError`."""
    if projection not in PROJECTION_MODES:
        raise ConfigError("env", "projection", f"is {projection!r}", PROJECTION_MODES)
    return projection


def is_multiagent(env: Any) -> bool:
    """A PettingZoo ``ParallelEnv`` (per-agent spaces) rather than a Gymnasium ``Env``."""
    return hasattr(env, "possible_agents") and callable(getattr(env, "observation_space", None))


@dataclass
class ViolationLedger:
    """Violations counted by the independent checker over an episode, by constraint name.

    ``rejected`` counts raw actions (or parts of them) the plant refused to execute.
    """

    by_name: dict[str, int] = field(default_factory=dict)
    rejected: int = 0

    def add(self, violations: dict[str, int]) -> int:
        """Add one step's counts; returns the step's cost (their sum)."""
        for k, v in violations.items():
            self.by_name[k] = self.by_name.get(k, 0) + int(v)
        return int(sum(violations.values()))

    @property
    def total(self) -> int:
        return int(sum(self.by_name.values()))


def projection_info(res: ProjectionResult) -> dict[str, Any]:
    """The deterministic summary of a projection that goes into ``info["projection"]``."""
    return {"status": res.status, "residual": res.residual, "qp_status": [q.status for q in res.qp]}


class ProjectedEnv:
    """Mixin of every domain env: projection mode, action dispatch, ``last_projection``, the checker."""

    mode: str
    spec_logic: HybridSpec
    checker: Checker
    projector: Projector
    last_projection: ProjectionResult | None

    def _init_projection(self, spec: HybridSpec, projection: str, qp_backend: str = "osqp") -> None:
        """Validate the mode and build the checker and the projector of ``spec`` (call from ``__init__``)."""
        self.mode = check_projection_mode(projection)
        self.spec_logic = spec
        self.checker = Checker(spec)
        self.projector = Projector(spec, backend=qp_backend)
        self.last_projection = None

    def projects(self, action: Any) -> bool:
        """Whether ``action`` goes through the projection: a latent in ``lirl`` mode, a Preference always."""
        return self.mode == "lirl" or isinstance(action, Preference)

    def project(self, state: Any, action: Any, candidates: Any = None, feasible: Any = None) -> ProjectionResult:
        """Project a latent or a :class:`Preference` at ``state``; the result becomes ``last_projection``."""
        pref = action if isinstance(action, Preference) else None
        res = self.projector.project(state, None if pref is not None else action, candidates, feasible,
                                     preference=pref)
        self.last_projection = res
        return res

    # -- what each domain implements ------------------------------------------------------------------
    def decision_state(self, *args: Any) -> Any:
        """The state the spec reads at the current decision point."""
        raise NotImplementedError

    def episode_metrics(self) -> dict[str, float]:
        """The domain metrics of the episode so far (complete once it has ended)."""
        raise NotImplementedError

    def export_record(self, directory: str | Path) -> list[Path]:
        """Write the episode's checkable record (schedules, signal states, charging logs) into ``directory``."""
        raise NotImplementedError
