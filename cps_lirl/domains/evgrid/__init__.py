"""An EV charging station on a feeder: which waiting car on which charger, and every car's power.

* ``feeder``: the feeder's power flow (LinDistFlow inside the projection, the backward/forward sweep to check);
* ``spec``: the station's logic (:class:`EVSpec`) and the grid margins;
* ``env``: the station file, sessions and the Gymnasium env (:class:`EVGridEnv`), the export;
* ``parallel``: one PettingZoo agent per charger, one joint projection;
* ``controllers``: EDF, LLF, equal share, uncontrolled, the offline plan;
* ``bounds``: the session bound of the offline plan.
"""
