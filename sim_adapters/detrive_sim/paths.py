"""A route as every adapter gives it to the agent and the monitor: the dense
path an ego vehicle should drive, the navigation command at each point, the
sparse target points (CARLA's global plan, one every
:data:`TARGET_SPACING_M` and at every junction entry and exit), and
progress along the path. Adapters plan over their own road networks and
hand the dense path to :meth:`Route.build`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import protocol as p

__all__ = ["TARGET_SPACING_M", "Route"]

TARGET_SPACING_M = 25.0


@dataclass
class Route:
    """A planned route."""

    points: np.ndarray
    """[n, 2] world frame, every ~STEP_M metres."""
    lanes: np.ndarray
    """[n] the lane each point lies on (the target lane during a change)."""
    commands: np.ndarray
    """[n] ``NavCommand`` values: what to do at that point."""
    s: np.ndarray
    """[n] arc length from the start, metres."""
    targets: np.ndarray
    """Indices of the sparse target points into ``points``."""

    @property
    def length_m(self) -> float:
        return float(self.s[-1])

    def heading(self, i: int) -> float:
        j = min(i + 1, len(self.points) - 1)
        k = max(j - 1, 0)
        d = self.points[j] - self.points[k]
        return float(np.arctan2(d[1], d[0]))

    def project(self, xy: np.ndarray, hint: int, window: int = 120) -> tuple[int, float]:
        """(index of the nearest point, distance) searching from ``hint`` on."""
        lo = max(0, hint - 10)
        hi = min(len(self.points), hint + window)
        d = np.linalg.norm(self.points[lo:hi] - xy, axis=1)
        k = int(np.argmin(d))
        return lo + k, float(d[k])

    def target(self, index: int, min_ahead_m: float = 4.0) -> tuple[int, p.NavCommand]:
        """The next sparse target beyond ``min_ahead_m`` of point ``index``, and its command."""
        s_now = self.s[index]
        for t in self.targets:
            if self.s[t] > s_now + min_ahead_m:
                return int(t), p.NavCommand(int(self.commands[t]))
        last = len(self.points) - 1
        return last, p.NavCommand(int(self.commands[last]))

    def pursuit_steer(
        self,
        xy: np.ndarray,
        yaw: float,
        speed_mps: float,
        index: int,
        *,
        wheelbase_m: float,
        max_steer_rad: float,
    ) -> float:
        """Pure pursuit: the steer (-1 left .. 1 right) that puts a car with
        this wheelbase on an arc through the route point a speed-dependent
        distance ahead of point ``index``."""
        lookahead = float(np.clip(3.0 + 0.55 * speed_mps, 4.5, 12.0))
        j = min(int(np.searchsorted(self.s, self.s[index] + lookahead)), len(self.points) - 1)
        d = self.points[j] - xy
        c, s = math.cos(yaw), math.sin(yaw)
        fx, fy = c * d[0] + s * d[1], -s * d[0] + c * d[1]
        curvature = 2.0 * fy / max(fx * fx + fy * fy, 1e-3)
        return float(np.clip(-math.atan(curvature * wheelbase_m) / max_steer_rad, -1.0, 1.0))

    @classmethod
    def build(cls, points: np.ndarray, lanes: np.ndarray, commands: np.ndarray, step_m: float) -> Route:
        """A route from its dense path (points every ~``step_m``), the lane of
        each point and the command of each point (``FOLLOW_LANE`` on roads,
        the junction's command on the points through a junction, a lane
        change's command where it happens). A junction's command is also
        announced at its entry, the last road point before it."""
        commands = commands.copy()
        seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
        s = np.concatenate(([0.0], np.cumsum(seg)))
        entries = np.flatnonzero(np.diff(commands) != 0) + 1
        follow = int(p.NavCommand.FOLLOW_LANE)
        for e in entries:
            if commands[e] != follow and commands[e - 1] == follow:
                commands[e - 1] = commands[e]
        targets = set(np.arange(0, len(points), max(1, int(TARGET_SPACING_M / step_m))).tolist())
        targets.update((entries - 1).tolist())
        targets.update(entries.tolist())
        targets.add(len(points) - 1)
        return cls(points, lanes, commands, s, np.array(sorted(targets)))
