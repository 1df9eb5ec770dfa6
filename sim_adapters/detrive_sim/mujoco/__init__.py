"""MuJoCo driving scenes on the Detrive protocol (``python -m detrive_sim.mujoco``).

Modules: ``layout`` (road descriptions -> lane graph), ``maps`` (static map
rasters), ``scene`` (MJCF), ``route`` (routes, commands, target points),
``traffic`` (lights, IDM cars, pedestrians), ``world`` (the stepped world),
``expert`` (the privileged
autopilot and its waypoint labels), ``groundtruth`` (boxes, bird's-eye
view, ego state), ``suites`` (scenarios and splits), ``run`` (episodes on
the protocol). The leaderboard criteria are the shared
``detrive_sim.monitor``.

Offscreen rendering needs an OpenGL platform chosen before MuJoCo is
imported: EGL unless ``MUJOCO_GL`` says otherwise (``osmesa`` works too).
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
