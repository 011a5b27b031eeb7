"""The coupling to SUMO, which owns the traffic (issue 24 item 1). One job per module:

* :mod:`~fleet.traffic.sumo`: libsumo started in-process, each agent's vehicle commanded
  and read back (:class:`~fleet.traffic.sumo.SumoTraffic`), and the run's options
  (:class:`~fleet.traffic.sumo.SumoRun`);
* :mod:`~fleet.traffic.lanes`: a fitted route's stretches as SUMO lanes, lane positions
  and route distances;
* :mod:`~fleet.traffic.lane_changes`: an agent's lane changes made with its vehicle's;
* :mod:`~fleet.traffic.coupled`: the coupled step as a recipe of named stages
  (:class:`~fleet.traffic.coupled.CoupledFleet`);
* :mod:`~fleet.traffic.contacts`: overlap episodes, SUMO's collisions, separation;
* :mod:`~fleet.traffic.bodies`: which vehicle bodies overlap;
* :mod:`~fleet.traffic.fcd`: floating car data in SUMO's format;
* :mod:`~fleet.traffic.alone`: SUMO alone on the same files, the peer to check against.

:class:`fleet.fleet.Fleet` runs the agents and knows nothing of SUMO; the coupled run is
composed here, above it.
"""
