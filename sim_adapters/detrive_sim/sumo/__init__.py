"""SUMO city traffic on the Detrive protocol (``python -m detrive_sim.sumo``).

Modules: ``network`` (generated or loaded ``.net.xml`` networks),
``route`` (routes over lanes: commands, target points, stop lines),
``camera`` (the synthetic front camera), ``world`` (SUMO through libsumo
or traci, with ego vehicles integrated by a kinematic bicycle model),
``expert`` (the privileged autopilot), ``suites`` (scenarios and splits).
Episodes (``detrive_sim.episodes``) and the leaderboard criteria
(``detrive_sim.monitor``) are shared with the MuJoCo adapter.
"""
