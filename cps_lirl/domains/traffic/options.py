"""Options of the traffic env (``--env-opt``, ``--net``, ``--routes``, ``--horizon``, ``--begin``, ``--sumocfg``,
``--sumo-args``) and of the score-based signal policies (``--policy-opt``).

One dataclass per constructor, field for field (``tests/test_options.py`` keeps the names equal to the
parameters of :func:`~cps_lirl.domains.traffic.env.make_traffic` and ``TrafficEnv``); :mod:`cps_lirl.options`
checks type, range and allowed values before anything is built. Rules that relate two fields
(``min_green <= max_green``) stay the env's.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from cps_lirl.options import option

#: the env's ``signals`` values (``cps_lirl.domains.traffic.env.SIGNALS``)
SIGNALS = ("agent", "fixed-time", "actuated")
#: the env's ``phases`` values
PHASES = ("all", "program")
#: the env's ``reward`` names (``cps_lirl.domains.traffic.reward.REWARDS``)
REWARDS = ("queue", "delay", "pressure", "wait", "speed")
#: the env's ``observation`` names (``cps_lirl.domains.traffic.observe.OBSERVATIONS``)
OBSERVATIONS = ("default", "pressure", "wait", "portable")
#: the env's ``prior`` names (``cps_lirl.domains.traffic.spec.PRIORS``)
PRIORS = ("none", "greedy", "pressure")
#: the QP backends (``cps_lirl.projection.qp.BACKENDS``)
QP_BACKENDS = ("osqp", "piqp")


@dataclass
class TrafficEnvOptions:
    """``make_traffic``'s keyword arguments (and through it ``TrafficEnv``'s)."""

    #: the options that say which network and demand an env runs: evaluating a run on another scenario
    #: (``cps-lirl evaluate RUN --scenario OTHER``, :mod:`cps_lirl.experiments.transfer`) drops the run's, keeps the rest
    scenario_inputs: ClassVar[tuple[str, ...]] = ("sumocfg", "net", "routes", "additional", "additional_files", "begin")
    #: said when a run's observation does not fit another network
    transfer_hint: ClassVar[str] = ("train with --env-opt observation=portable for a policy that runs on any network "
                                    "(docs/traffic.md, 'On another network')")

    sumocfg: str | None = option(None)
    """SUMO configuration (also ``--sumocfg``; ``resco:<map>`` for a RESCO map): net, route and additional files,
    begin and end, paths relative to it; the options given explicitly override it."""
    net: str | None = option(None)
    """SUMO network ``.net.xml`` (also ``--net``)."""
    routes: str | None = option(None)
    """SUMO route files, comma-separated (also ``--routes a.rou.xml,b.rou.xml``)."""
    additional: str | None = option(None)
    """Actuated programs (``signals=actuated``; default ``<net stem>.actuated.add.xml``, else built from the net)."""
    additional_files: str | None = option(None)
    """SUMO additional files loaded in every mode, comma-separated (vehicle types, detectors; from the sumocfg)."""
    central: bool = option(False, set_by="the scenario name (traffic/grid3x5-central)")
    """The single-agent Gymnasium view (joint action) instead of one agent per signal."""
    horizon: float | None = option(None, low=1)
    """Episode length in simulated seconds from ``begin`` (also ``--horizon``; none: the sumocfg's end - begin, else
    3600)."""
    begin: float | None = option(None, low=0)
    """SUMO's begin time [s] (also ``--begin``; none: the sumocfg's begin, else 0)."""
    projection: str = option("lirl", choices=("lirl", "raw"))
    """``lirl``: latents projected onto the feasible set; ``raw``: raw actions executed or rejected, counted."""
    signals: str = option("agent", choices=SIGNALS)
    """Who sets the signals: the agent, SUMO's fixed-time or its actuated programs."""
    min_green: float = option(5.0, low=0, low_open=True)
    """Minimum green [s]."""
    max_green: float = option(60.0, low=0, low_open=True)
    """Maximum green [s]."""
    max_red: float = option(120.0, low=0, low_open=True)
    """Longest red [s] of any movement."""
    yellow: float | None = option(None, low=3)
    """Yellow time [s] (none: the network's)."""
    allred: float | None = option(None, low=0)
    """All-red time [s] (none: the network's)."""
    qp_backend: str = option("osqp", choices=QP_BACKENDS)
    """QP solver of the projection's continuous part."""
    decision_s: int = option(5, low=1)
    """Decision period [s]."""
    sumo_args: str | None = option(None)
    """Further SUMO options, one shell-quoted string (also ``--sumo-args "--time-to-teleport -1"``)."""
    tripinfo: bool = option(False)
    """Keep SUMO's ``tripinfo.xml`` of the exported episode in the export folder."""
    emissions: bool = option(False)
    """SUMO's emissions device on every vehicle: ``emissions.xml`` kept in the export, ``co2_kg`` in the metrics."""
    phases: str = option("all", choices=PHASES)
    """Candidate phases: ``all`` (program greens, splits, compositions) or ``program`` (the program's greens)."""
    reward: str = option("queue", choices=REWARDS)
    """Per-agent reward (``cps_lirl/domains/traffic/reward.py``, higher is better): ``queue`` -halting vehicles x
    step s / 1000 (default: the reward every earlier run used), ``delay`` the fall of the approaches' waiting time
    (sumo-rl's diff-waiting-time), ``pressure`` -|incoming - outgoing vehicles|, ``wait`` -waiting time, ``speed``
    mean speed / limit - 1."""
    observation: str = option("default", choices=OBSERVATIONS)
    """Per-agent observation (``cps_lirl/domains/traffic/observe.py``): ``default`` (queue, density, phase, elapsed,
    red_age); ``pressure`` adds per-link from-lane minus to-lane density; ``wait`` adds per-lane waiting time;
    ``portable`` 25 per-intersection summaries of the same size on every network (mean/max queue, density and red
    age, elapsed green, the current and the pooled candidate-phase features), for a policy that runs on another
    network (``cps-lirl evaluate RUN --scenario OTHER``)."""
    start_window: float = option(0, low=0)
    """Each reset begins SUMO at a random whole second in ``[begin, begin + start_window]``, drawn from the reset's
    seed (training on parts of a long demand with a short horizon; 0: at ``begin``)."""
    warmup: float = option(0, low=0)
    """Seconds SUMO runs with the net's programs before the agents take over (the episode's clock, metrics and
    rules start after it; ``begin_s`` is the take-over time)."""
    prior: str = option("none", choices=PRIORS)
    """The default latent every latent corrects (``cps_lirl/domains/traffic/spec.py`` ``PRIORS``): ``none``, ``greedy``
    (the zero latent is the greedy controller: longest queue at the minimum green), ``pressure`` (max-pressure's
    score at the minimum green). Controllers that give their own scores (greedy, max-pressure) are not affected."""
    scenario_name: str = option("traffic", set_by="the SCENARIO argument")
    """The scenario's name in results."""


@dataclass
class ScorePolicyOptions:
    """``max-pressure`` and ``greedy``: the phase they pick is served for a fixed green."""

    green_s: float | None = option(None, low=0, low_open=True)
    """Green time [s] of the phase picked (none: the minimum green)."""


__all__ = ["ScorePolicyOptions", "TrafficEnvOptions"]
