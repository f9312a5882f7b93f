"""Signal control on SUMO networks through libsumo.

* ``network``: reading a ``.net.xml`` (signals, phases, links, foes), routes checks;
* ``spec``: the signal rules (conflicts, yellow, all-red, min/max green) as a :class:`TrafficSpec`;
* ``env``: the PettingZoo env (one agent per signal) and its single-agent view, the export;
* ``controllers``: fixed-time, actuated, max-pressure, greedy.
"""
