"""Robotic assembly lines: which operation on which workcell, and each arm's trajectory.

* ``scenario``: the scenario file, its validation and normalisation block;
* ``arm``: the arm and motor models (Pinocchio on example-robot-data's URDFs);
* ``timescaling``: the B-spline time scaling of a segment;
* ``robot``: a segment's path dynamics (limits polytope, dense check, energy);
* ``modes``: the tabulated trajectory modes (time/energy trade-off per operation);
* ``motion``: an operation's arm motion(s) over the cached dynamics (:class:`OperationMotion`, :class:`CellMotion`);
* ``spec``: the logic (:class:`AssemblySpec`): state, candidates, trajectory blocks, constraints;
* ``records``: the executed operations and the episode's totals;
* ``env``: the Gymnasium env (:class:`AssemblyEnv`), the normalisation rollouts, the elevator orders, the export;
* ``schedule``: the CP-SAT schedule model (plans, setups, routing, hints);
* ``planners``: the hierarchical baselines, the CP-SAT reference, dispatching rules;
* ``options``: the env's options, validated by the CLI.
"""
