"""An EV charging station on a feeder: which waiting car on which charger, and every car's power.

* ``feeder``: the feeder's power flow (LinDistFlow inside the projection, the backward/forward sweep to check);
* ``grid``: the linearised grid (charger data, grid model, margins, the exact check);
* ``kernels``: the compiled kernels (candidates, block numbers, margins), beside their numpy references' tests;
* ``spec``: the station's logic (:class:`EVSpec`): state, constraints;
* ``station``: the station file (validated field by field) and the day's sessions (sampled or read from CSV);
* ``env``: the Gymnasium env (:class:`EVGridEnv`) and its export;
* ``parallel``: one PettingZoo agent per charger, one joint projection;
* ``controllers``: EDF, LLF, equal share, uncontrolled;
* ``offline``: the offline MILP plan of a day (HiGHS), replayed;
* ``bounds``: the session bound of the offline plan;
* ``groups``: the central env the controllers read and the chargers grouped by what makes them interchangeable;
* ``options``: the env's options, validated by the CLI.
"""
