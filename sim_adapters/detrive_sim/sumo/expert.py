"""The privileged autopilot of the SUMO adapter: pure pursuit on the
planned route, and a speed from the lanes' limits, the bends ahead, the
vehicles in its path (constant-velocity prediction, IDM following) and the
signals of the stop lines ahead; then the throttle or brake that the ego's
own kinematic model needs for that speed. Its waypoint labels are a
rollout of itself on that model from the state asked about.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import protocol as p
from ..driving import Idm
from ..paths import Route
from .route import STEP_M
from .world import CAR, CONTROL_DT_S, Other, SumoWorld, integrate

__all__ = ["EXPERT_IDM", "EXPERT_NAME", "Decision", "decide", "decide_for", "waypoint_labels"]

EXPERT_NAME = "sumo-rule-based-v1"
HORIZON_M = 40.0
CRUISE_MPS = 9.0
LATERAL_MPS2 = 2.0
"""Comfortable lateral acceleration through bends."""


@dataclass(frozen=True)
class Decision:
    controls: p.Controls
    target_speed_mps: float


EXPERT_IDM = Idm(a_max=2.0, b=3.0, s0=2.5, headway_s=1.2)


def decide(
    *,
    xy: np.ndarray,
    yaw: float,
    speed_mps: float,
    route: Route,
    index: int,
    stops: list[tuple[int, int]],
    changes: list[tuple[int, set[str]]],
    others: list[Other],
    light_state,
    speed_limit_mps: float,
) -> Decision:
    """The expert's controls for one ego state."""
    c, s = math.cos(yaw), math.sin(yaw)
    steer = route.pursuit_steer(
        xy, yaw, speed_mps, index, wheelbase_m=CAR.wheelbase_m, max_steer_rad=CAR.max_steer_rad
    )

    end = min(index + int(HORIZON_M / STEP_M), len(route.points))
    path = route.points[index:end]
    limit = min(speed_limit_mps, CRUISE_MPS)
    # Slow for bends: the sharpest heading change over the next stretch.
    headings = np.unwrap([route.heading(k) for k in range(index, min(end, index + int(25 / STEP_M)), 4)])
    if len(headings) > 2:
        kappa = float(np.max(np.abs(np.diff(headings)))) / (4 * STEP_M)
        limit = min(limit, max(3.5, math.sqrt(LATERAL_MPS2 / max(kappa, 1e-6))))
    gap: float | None = None
    v_lead = 0.0

    def leader(g: float, v: float) -> None:
        nonlocal gap, v_lead
        if gap is None or g < gap:
            gap, v_lead = g, v

    for o in others:
        rel = o.xy - xy
        if float(rel @ [c, s]) < -2.0 or float(np.hypot(*rel)) > HORIZON_M + 10:
            continue
        for t in (0.0, 0.75, 1.5):
            future = o.xy + o.velocity * t
            dist = np.linalg.norm(path - future, axis=1)
            k = int(np.argmin(dist))
            if dist[k] < (o.width_m + CAR.width_m) / 2 + 0.3 and k > 0:
                h = route.heading(index + k)
                along = float(np.dot(o.velocity, [math.cos(h), math.sin(h)]))
                leader(k * STEP_M - (CAR.length_m + o.length_m) / 2 - 1.0, max(0.0, along))
                break
    for stop, light in stops:
        if stop < index:
            continue
        if stop >= end:
            break
        state = light_state(light)
        stop_gap = (stop - index) * STEP_M - CAR.length_m / 2 - 0.3
        comfortable = speed_mps**2 / (2 * 3.0) < stop_gap
        if (state == p.TrafficLightState.RED or (state == p.TrafficLightState.YELLOW and comfortable)) and (
            stop_gap > -1.0
        ):
            leader(max(stop_gap, 0.05), 0.0)
        break
    # A lane change starts only into a gap: wait before it while a car is
    # beside or closing from behind in the target lane.
    for start, lane in changes:
        if start < index:
            continue
        to_start = (start - index) * STEP_M
        if to_start < 15.0 and not _gap_free(xy, yaw, speed_mps, lane, others):
            leader(max(to_start - CAR.length_m / 2, 0.05), 0.0)
        break
    a = EXPERT_IDM.acceleration(speed_mps, limit, gap, v_lead)
    target = float(np.clip(speed_mps + a, 0.0, limit))
    if gap is not None and gap < 0.5 and speed_mps < 0.5:
        return Decision(p.Controls(steer, 0.0, 1.0), 0.0)
    return Decision(_pedals(speed_mps, a, steer), target)


def _gap_free(xy: np.ndarray, yaw: float, speed: float, lanes: set[str], others: list[Other]) -> bool:
    """No car in ``lanes`` (the target lane and the junction lanes into it)
    beside the ego or closing from behind."""
    c, s = math.cos(yaw), math.sin(yaw)
    for o in others:
        if o.lane not in lanes:
            continue
        along = float((o.xy - xy) @ [c, s])
        behind = max(8.0, 2.5 * max(0.0, o.speed_mps - speed) + 6.0)
        if -behind < along < 8.0:
            return False
    return True


def _pedals(speed: float, a: float, steer: float) -> p.Controls:
    """Throttle or brake for acceleration ``a`` on the ego's model."""
    drive = CAR.max_accel_mps2 * max(0.05, 1.0 - speed / CAR.top_speed_mps)
    if a >= -CAR.drag_mps2:
        return p.Controls(steer, float(np.clip((a + CAR.drag_mps2) / drive, 0.0, 1.0)), 0.0)
    return p.Controls(steer, 0.0, float(np.clip(-(a + CAR.drag_mps2) / CAR.max_brake_mps2, 0.0, 1.0)))


def _state(world: SumoWorld, index: int) -> dict:
    ego = world.egos[index]
    lane = world.net.lanes[ego.plan.lane_ids[int(ego.route.lanes[ego.monitor.index])]]
    near = world.vehicles_near(index, HORIZON_M + 15)
    return {
        "route": ego.route,
        "stops": ego.plan.stops,
        "changes": [(start, {lane} | world.net.feeds(lane)) for start, lane in ego.plan.changes],
        "others": near,
        "light_state": world.light_state,
        "speed_limit_mps": lane.speed_mps,
    }


def decide_for(world: SumoWorld, index: int) -> Decision:
    ego = world.egos[index]
    return decide(
        xy=ego.xy, yaw=ego.yaw, speed_mps=ego.speed_mps, index=ego.monitor.index, **_state(world, index)
    )


def waypoint_labels(
    world: SumoWorld, index: int, *, count: int = 4, spacing_s: float = 0.5
) -> list[tuple[float, float]]:
    """The expert's own future positions from the ego's current state, in
    its frame (x forward, y left): a rollout on the ego's model, the other
    vehicles moving at constant velocity, the signals held."""
    ego = world.egos[index]
    state = _state(world, index)
    xy, yaw, speed, at = ego.xy.copy(), ego.yaw, ego.speed_mps, ego.monitor.index
    steps = round(spacing_s / CONTROL_DT_S)
    out = []
    others = state.pop("others")
    route = state["route"]
    for k in range(1, count * steps + 1):
        moved = [
            Other(
                o.id,
                o.xy + o.velocity * k * CONTROL_DT_S,
                o.yaw,
                o.speed_mps,
                o.length_m,
                o.width_m,
                o.height_m,
                o.uid,
                o.velocity,
            )
            for o in others
        ]
        decision = decide(xy=xy, yaw=yaw, speed_mps=speed, index=at, others=moved, **state)
        xy, yaw, speed = integrate(CAR, xy, yaw, speed, decision.controls, CONTROL_DT_S)
        at, _ = route.project(xy, at)
        if k % steps == 0:
            d = xy - ego.xy
            c, s = math.cos(ego.yaw), math.sin(ego.yaw)
            out.append((float(c * d[0] + s * d[1]), float(-s * d[0] + c * d[1])))
    return out
