"""Observation and action spaces, and the conversions between protocol
messages and Gymnasium values, shared by both environments."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from .. import protocol as p
from ..agent import Observation

__all__ = ["END_TERMINATES", "action_space", "controls", "observation", "observation_space", "progress"]

END_TERMINATES = {p.EndReason.ROUTE_COMPLETED, p.EndReason.ROUTE_DEVIATION, p.EndReason.AGENT_BLOCKED}
"""The leaderboard's ends that finish the task; a timeout or an abort truncates it."""


def observation_space(width: int, height: int) -> spaces.Dict:
    return spaces.Dict(
        {
            "image": spaces.Box(0, 255, (height, width, 3), np.uint8),
            "speed": spaces.Box(-100.0, 100.0, (1,), np.float32),
            "command": spaces.Discrete(6),
            "target_point": spaces.Box(-1e4, 1e4, (2,), np.float32),
        }
    )


def action_space() -> spaces.Box:
    """Steer (-1 left .. 1 right), throttle and brake (0 .. 1)."""
    return spaces.Box(np.array([-1.0, 0.0, 0.0], np.float32), np.array([1.0, 1.0, 1.0], np.float32))


def observation(obs: Observation) -> dict:
    return {
        "image": obs.image,
        "speed": np.array([obs.speed_mps], np.float32),
        "command": int(obs.command),
        "target_point": np.array(obs.target_in_ego_m, np.float32),
    }


def controls(action) -> p.Controls:
    a = np.asarray(action, dtype=np.float64).reshape(3)
    return p.Controls(float(a[0]), float(a[1]), float(a[2]))


def progress(events: list[p.EventKind]) -> float | None:
    """The route progress the step's events report (metres), if any."""
    done = [e.completed_m for e in events if isinstance(e, p.RouteProgress)]
    return max(done) if done else None
