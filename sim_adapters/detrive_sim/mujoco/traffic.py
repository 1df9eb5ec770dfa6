"""Kinematic traffic: traffic-light phases, cars that follow lanes with the
intelligent driver model (IDM) and stop at red lights, and pedestrians
that cross the road, on a timer or suddenly when an ego vehicle comes
close (the paper's scenario). Everything is a pure function of its state
and the seed, stepped at the control rate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .. import protocol as p
from ..driving import Idm
from .layout import LANE_WIDTH_M, STEP_M, Layout

__all__ = ["Crossing", "Lights", "Pedestrian", "TrafficCar", "idm_acceleration"]

GREEN_S, YELLOW_S, ALL_RED_S = 9.0, 2.0, 1.5
CYCLE_S = 2 * (GREEN_S + YELLOW_S + ALL_RED_S)
"""A signal plan's cycle: each of its two groups' green, yellow and all-red in turn."""


class Lights:
    """Fixed-time signal plans, one per signalled junction: two groups alternate."""

    def __init__(self, layout: Layout, offset_s: float = 0.0) -> None:
        self.layout = layout
        self.offset_s = offset_s
        self.cycle_s = CYCLE_S

    def state(self, light_id: int, time_s: float) -> p.TrafficLightState:
        light = self.layout.lights[light_id]
        t = (time_s + self.offset_s) % self.cycle_s
        half = CYCLE_S / 2
        if light.group == 1:
            t = (t + half) % self.cycle_s
        if t < GREEN_S:
            return p.TrafficLightState.GREEN
        if t < GREEN_S + YELLOW_S:
            return p.TrafficLightState.YELLOW
        return p.TrafficLightState.RED

    def offset_for(self, light_id: int, phase_s: float) -> float:
        """The ``offset_s`` that puts light ``light_id`` ``phase_s`` into its
        cycle at time 0 (as :meth:`state` counts it: green from 0 s)."""
        half = CYCLE_S / 2
        behind = half if self.layout.lights[light_id].group == 1 else 0.0
        return (phase_s - behind) % self.cycle_s


TRAFFIC_IDM = Idm(a_max=1.5, b=2.5, s0=2.5, headway_s=1.3)
"""The MuJoCo traffic's (and expert's) car following."""


def idm_acceleration(v: float, v0: float, gap_m: float | None, v_lead: float) -> float:
    """:data:`TRAFFIC_IDM`'s acceleration, m/s^2."""
    return TRAFFIC_IDM.acceleration(v, v0, gap_m, v_lead)


@dataclass
class TrafficCar:
    """A car on a fixed chain of lanes."""

    id: int
    path: np.ndarray
    """[n, 2] centre line it follows."""
    lanes: np.ndarray
    """[n] lane id of each path point."""
    desired_mps: float
    s: float = 0.0
    v: float = 0.0
    length_m: float = 4.4

    def pose(self) -> tuple[np.ndarray, float]:
        i = min(int(self.s / STEP_M), len(self.path) - 2)
        t = self.s / STEP_M - i
        xy = self.path[i] * (1 - t) + self.path[i + 1] * t
        d = self.path[i + 1] - self.path[i]
        return xy, float(math.atan2(d[1], d[0]))

    @property
    def done(self) -> bool:
        return self.s >= (len(self.path) - 2) * STEP_M


def random_path(
    layout: Layout, rng: np.random.Generator, length_m: float = 1500.0
) -> tuple[np.ndarray, np.ndarray]:
    """A chain of lanes from a random road lane, following random successors."""
    lane = layout.road_lanes()[rng.integers(len(layout.road_lanes()))]
    points, lanes = [lane.points], [np.full(len(lane.points), lane.id)]
    total = lane.length_m
    while total < length_m and lane.successors:
        lane = layout.lane(int(rng.choice(lane.successors)))
        points.append(lane.points[1:])
        lanes.append(np.full(len(lane.points) - 1, lane.id))
        total += lane.length_m
    return np.concatenate(points), np.concatenate(lanes)


@dataclass
class Crossing:
    """Where and how a pedestrian crosses: from ``start`` to ``end`` (world, m)."""

    start: np.ndarray
    end: np.ndarray
    speed_mps: float = 1.4
    trigger_m: float | None = None
    """Sudden crossing: step out when an ego vehicle within this distance would reach the
    crossing just as the pedestrian reaches its lane (else walk on a timer)."""
    step_out_m: float | None = None
    """Sudden crossing: also step out when an ego vehicle comes this near, however
    slow (the suites': ``suites.NEAR_STEP_OUT_M``); ``None``: a car too slow to
    meet the pedestrian in its lane never makes it step out."""
    reach_m: float = LANE_WIDTH_M / 2 + 1.8
    """Walk from the start to the centre of the nearest lane."""
    wait_s: float = 4.0


@dataclass
class Pedestrian:
    """A pedestrian walking back and forth on one crossing."""

    id: int
    crossing: Crossing
    t: float = 0.0
    """0 at start, 1 at end."""
    direction: int = 1
    waiting_s: float = 0.0
    walking: bool = False
    triggered: bool = False
    heading: float = field(default=0.0)

    def position(self) -> np.ndarray:
        c = self.crossing
        return c.start + (c.end - c.start) * self.t

    def _would_meet(self, ego_xy: np.ndarray, ego_speed: float) -> bool:
        c = self.crossing
        assert c.trigger_m is not None
        distance = float(np.linalg.norm(ego_xy - self.position()))
        if c.step_out_m is not None and distance <= c.step_out_m:
            return True
        if distance > c.trigger_m:
            return False
        return distance / max(ego_speed, 1.0) <= c.reach_m / c.speed_mps + 0.3

    def velocity(self) -> np.ndarray:
        if not self.walking:
            return np.zeros(2)
        c = self.crossing
        d = c.end - c.start
        return d / np.linalg.norm(d) * c.speed_mps * self.direction

    def step(self, dt: float, egos: list[tuple[np.ndarray, float]]) -> None:
        """Advances by dt; ``egos`` are (position, speed) of the ego vehicles."""
        c = self.crossing
        length = float(np.linalg.norm(c.end - c.start))
        if not self.walking:
            if c.trigger_m is not None:
                if not self.triggered and any(self._would_meet(xy, v) for xy, v in egos):
                    self.triggered = self.walking = True
                return
            self.waiting_s += dt
            if self.waiting_s >= c.wait_s:
                self.walking, self.waiting_s = True, 0.0
            return
        self.t += self.direction * c.speed_mps * dt / length
        if self.t >= 1.0 or self.t <= 0.0:
            self.t = min(1.0, max(0.0, self.t))
            self.walking = False
            self.direction = -self.direction
        d = (c.end - c.start) * self.direction
        self.heading = math.atan2(d[1], d[0])


def crossing_at(layout: Layout, lane_id: int, s_m: float, **kwargs) -> Crossing:
    """A crossing across the road of a lane at arc length ``s_m``, sidewalk to sidewalk."""
    lane = layout.lane(lane_id)
    i = min(int(s_m / STEP_M), len(lane.points) - 1)
    h = lane.headings[i]
    right = np.array([math.sin(h), -math.cos(h)])
    n_right = 1 + sum(1 for _ in _walk(layout, lane_id, "right"))
    n_left = lane.index + 1 + _opposite_lanes(layout, lane)
    start = lane.points[i] + right * (LANE_WIDTH_M * (n_right - 0.5) + 1.8)
    end = lane.points[i] - right * (LANE_WIDTH_M * (n_left - 0.5) + 1.8)
    return Crossing(start, end, **kwargs)


def _walk(layout: Layout, lane_id: int, side: str):
    lane = layout.lane(lane_id)
    nxt = lane.right if side == "right" else lane.left
    while nxt is not None:
        yield nxt
        lane = layout.lane(nxt)
        nxt = lane.right if side == "right" else lane.left


def _opposite_lanes(layout: Layout, lane) -> int:
    return (
        sum(1 for other in layout.road_lanes() if other.road == lane.road and other.id != lane.id)
        - sum(1 for _ in _walk(layout, lane.id, "left"))
        - sum(1 for _ in _walk(layout, lane.id, "right"))
    )
