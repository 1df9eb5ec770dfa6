"""The leaderboard's criteria for one ego vehicle, evaluated every step
from ground truth: collisions, red lights, driving outside the route's
lanes, route deviation, being blocked, timeout, and route progress. Every
simulator adapter feeds the same monitor, so a route is judged alike in
MuJoCo and in SUMO.

Thresholds follow CARLA leaderboard 1.0 as DESIGN.md states them: route
deviation 30 m, blocked 180 s below 0.1 m/s, timeout 0.8 s per metre of
route plus 5 s. A collision with the same object counts again only after
:data:`COLLISION_REARM_S` without contact.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from . import protocol as p
from .paths import Route

__all__ = ["Limits", "Monitor"]

COLLISION_REARM_S = 1.0


@dataclass(frozen=True)
class Limits:
    """When a route ends early."""

    deviation_m: float = 30.0
    blocked_s: float = 180.0
    blocked_speed_mps: float = 0.1
    timeout_s_per_m: float = 0.8
    timeout_base_s: float = 5.0
    outside_lane_m: float = 3.5 / 2 + 0.15
    """The car's centre this far from the route's centre line is outside its
    lanes: half a lane (3.5 m by default) and a margin."""


@dataclass
class Monitor:
    """Evaluates one ego vehicle's route."""

    route: Route
    stops: list[tuple[int, int]]
    """(route point of a stop line, its traffic light id), in route order:
    passing that point while the light is red is running it."""
    limits: Limits = field(default_factory=Limits)
    index: int = 0
    """The route point reached (progress never goes back)."""
    still_s: float = 0.0
    last_contact: dict = field(default_factory=dict)
    outside_m: float = 0.0
    red_lights: int = 0
    ended: p.EndReason | None = None
    _xy: np.ndarray | None = None

    @property
    def allowed_s(self) -> float:
        return self.limits.timeout_s_per_m * self.route.length_m + self.limits.timeout_base_s

    def update(
        self,
        *,
        time_s: float,
        dt: float,
        xy: np.ndarray,
        speed_mps: float,
        contacts: list[tuple[p.CollisionTarget, int | None, float]],
        light_state: Callable[[int], p.TrafficLightState],
    ) -> list[p.EventKind]:
        """This step's events; sets :attr:`ended` when the route is over."""
        events: list[p.EventKind] = []
        if self.ended is not None:
            return events
        for target, other, impulse in contacts:
            key = (target, other)
            last = self.last_contact.get(key)
            if last is None or time_s - last > COLLISION_REARM_S:
                events.append(p.Collision(target, other, impulse))
            self.last_contact[key] = time_s
        previous = self.index
        index, distance = self.route.project(xy, self.index)
        if distance <= self.limits.deviation_m:
            self.index = max(self.index, index)
        for stop, light in self.stops:
            if previous < stop <= self.index and light_state(light) == p.TrafficLightState.RED:
                self.red_lights += 1
                events.append(p.RedLight(light))
        moved = 0.0 if self._xy is None else float(np.linalg.norm(xy - self._xy))
        self._xy = xy.copy()
        if distance > self.limits.outside_lane_m and moved > 0.0:
            self.outside_m += moved
            events.append(p.OutsideRouteLanes(moved))
        events.append(p.RouteProgress(float(self.route.s[self.index]), self.route.length_m))
        self.still_s = self.still_s + dt if abs(speed_mps) < self.limits.blocked_speed_mps else 0.0
        if self.route.s[self.index] >= self.route.length_m - 2.0:
            self.ended = p.EndReason.ROUTE_COMPLETED
        elif distance > self.limits.deviation_m:
            events.append(p.RouteDeviation(distance))
            self.ended = p.EndReason.ROUTE_DEVIATION
        elif self.still_s >= self.limits.blocked_s:
            events.append(p.AgentBlocked(self.still_s))
            self.ended = p.EndReason.AGENT_BLOCKED
        elif time_s >= self.allowed_s:
            events.append(p.RouteTimeout(time_s, self.allowed_s))
            self.ended = p.EndReason.ROUTE_TIMEOUT
        return events

    def next_stop(self) -> tuple[float, int] | None:
        """The first stop line ahead of the route point reached: its distance
        along the route (m) and its light; ``None`` past the last one."""
        for stop, light in self.stops:
            if stop > self.index:
                return float(self.route.s[stop] - self.route.s[self.index]), light
        return None

    @property
    def completion(self) -> float:
        if self.ended == p.EndReason.ROUTE_COMPLETED:
            return 1.0
        return float(self.route.s[self.index] / max(self.route.length_m, 1e-9))
