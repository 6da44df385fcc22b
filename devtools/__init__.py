"""Developer tools: the ``demo``, ``fly_sim`` (the whole onboard loop on loopback) with its
simulated autopilot (``autopilot_sim``), sim camera (``sim_source``), ground station
(``ground_station``) and the flight ``rig`` the service tests drive.

Nothing onboard imports this package; it may import ``runtime``, ``sim`` and ``offline``."""
