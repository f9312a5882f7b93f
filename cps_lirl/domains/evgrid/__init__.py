"""An EV charging station on a feeder: which waiting car on which charger, and every car's power.

* ``feeder``: the feeder's power flow (LinDistFlow inside the projection, the backward/forward sweep to check);
* ``spec``: the station's logic (:class:`EVSpec`) and the grid margins;
* ``station``: the station file (validated field by field) and the day's sessions (sampled or read from CSV);
* ``env``: the Gymnasium env (:class:`EVGridEnv`) and its export;
* ``parallel``: one PettingZoo agent per charger, one joint projection;
* ``controllers``: EDF, LLF, equal share, uncontrolled, the offline plan;
* ``bounds``: the session bound of the offline plan;
* ``groups``: the central env the controllers read and the chargers grouped by what makes them interchangeable;
* ``options``: the env's options, validated by the CLI.
"""
