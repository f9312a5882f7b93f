"""Robotic assembly lines: which operation on which workcell, and each arm's trajectory.

* ``scenario``: the scenario file, its validation and normalisation block;
* ``robot``: arm kinematics and dynamics (Pinocchio on example-robot-data's URDFs), trajectories;
* ``modes``: the tabulated trajectory modes (time/energy trade-off per operation);
* ``env``: the spec (:class:`AssemblySpec`) and the Gymnasium env (:class:`AssemblyEnv`), the export;
* ``planners``: the hierarchical baselines, the CP-SAT reference, dispatching rules.
"""
