"""Robotic assembly lines: which operation on which workcell, and each arm's trajectory.

* ``scenario``: the scenario file, its validation and normalisation block;
* ``robot``: arm kinematics and dynamics (Pinocchio on example-robot-data's URDFs), trajectories;
* ``modes``: the tabulated trajectory modes (time/energy trade-off per operation);
* ``motion``: an operation's arm motion(s) over the cached dynamics (:class:`OperationMotion`, :class:`CellMotion`);
* ``spec``: the logic (:class:`AssemblySpec`): state, candidates, trajectory blocks, constraints;
* ``env``: the Gymnasium env (:class:`AssemblyEnv`), the normalisation rollouts, the elevator orders, the export;
* ``planners``: the hierarchical baselines, the CP-SAT reference, dispatching rules;
* ``options``: the env's options, validated by the CLI.
"""
