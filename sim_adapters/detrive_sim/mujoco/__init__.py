"""MuJoCo driving scenes on the Detrive protocol (``python -m detrive_sim.mujoco``).

Modules: ``layout`` (road descriptions -> lane graph), ``maps`` (static map
rasters), ``scene`` (MJCF), ``route`` (routes, commands, target points),
``traffic`` (lights, IDM cars, pedestrians), ``world`` (the stepped world),
``expert`` (the privileged autopilot and its waypoint labels),
``groundtruth`` (boxes, bird's-eye view, ego state), ``privileged`` (the
privileged messages of an episode), ``suites`` (scenarios and splits).
Episodes (``detrive_sim.episodes``) and the leaderboard criteria
(``detrive_sim.monitor``) are shared with the other adapters.

Offscreen rendering needs an OpenGL platform chosen before MuJoCo is
imported: EGL unless ``MUJOCO_GL`` says otherwise (``osmesa`` works too).
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
