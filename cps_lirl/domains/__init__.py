"""The domains, one package each: a spec (the logic, read by the projector and the checker) plus a
simulator, behind the env contract of :mod:`cps_lirl.domains.base`.

* :mod:`cps_lirl.domains.assembly`: robotic reducer assembly and the elevator door-header lines;
* :mod:`cps_lirl.domains.evgrid`: an EV charging station on a feeder;
* :mod:`cps_lirl.domains.traffic`: signal control on SUMO networks (libsumo).

A domain imports the core (logic, projection, agents' policy base, io), never another domain.
"""
