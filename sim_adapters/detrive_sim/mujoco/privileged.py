"""The MuJoCo world's privileged messages for :mod:`detrive_sim.episodes`:
ground-truth boxes, the bird's-eye view, the ego state and the expert's
label, for the topics asked for.
"""

from __future__ import annotations

from collections import deque
from typing import Any

import numpy as np

from .. import protocol as p
from . import expert as expert_mod
from . import groundtruth
from .world import World

__all__ = ["Privileged"]


class Privileged:
    """Privileged messages of one world; keeps the history the BEV and the
    ego state's acceleration need."""

    def __init__(self, world: World, topics: tuple[str, ...]) -> None:
        self.world = world
        self.topics = topics
        self.bev = groundtruth.BirdsEye(world) if "bev" in topics else None
        self.previous_velocity: list[np.ndarray | None] = [None] * len(world.egos)

    def record(self) -> None:
        if self.bev is not None:
            self.bev.record()

    def history(self) -> tuple[deque | None, list[np.ndarray | None]]:
        """What :meth:`record` and :meth:`messages` keep between steps, for
        :meth:`restore_history` after a detour of the world (a rollout)."""
        bev = None if self.bev is None else deque(self.bev.history, self.bev.history.maxlen)
        return bev, list(self.previous_velocity)

    def restore_history(self, saved: tuple[deque | None, list[np.ndarray | None]]) -> None:
        bev, velocities = saved
        if self.bev is not None and bev is not None:
            self.bev.history = bev
        self.previous_velocity = velocities

    def messages(self, i: int, header: p.Header) -> list[Any]:
        world, out = self.world, []
        if "objects" in self.topics:
            out.append(groundtruth.objects(world, i, header))
        if self.bev is not None:
            out.append(self.bev.render(i, header))
        if "ego" in self.topics:
            state = groundtruth.ego_state(world, i, header, self.previous_velocity[i])
            self.previous_velocity[i] = np.array(state.velocity_in_ego_mps)
            out.append(state)
        if "expert" in self.topics or "expert-controls" in self.topics:
            decision = expert_mod.decide_for(world, i)
            rollout = "expert" in self.topics
            waypoints = expert_mod.waypoint_labels(world, i) if rollout else []
            out.append(
                p.ExpertLabel(
                    header,
                    expert_mod.EXPERT_NAME,
                    decision.controls,
                    waypoints,
                    0.5,
                    decision.target_speed_mps,
                )
            )
        return out
