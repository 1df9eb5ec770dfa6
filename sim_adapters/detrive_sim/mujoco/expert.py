"""The privileged expert: a rule-based autopilot that reads ground truth.

Lateral: pure pursuit on the route. Longitudinal: the intelligent driver
model towards the lane's speed limit (lower in turns), with every hazard
on the path ahead as its leader: vehicles, pedestrians (predicted 2 s
ahead), and the stop line of a red or yellow light.

Its waypoint labels come from rolling it forward on a copy of the MuJoCo
state (:func:`waypoint_labels`): 4 positions 0.5 s apart in the ego frame,
for any state the student visits, which is what DAgger needs.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import mujoco
import numpy as np

from .. import protocol as p
from .layout import STEP_M
from .route import Route
from .scene import CAR
from .traffic import Lights, idm_acceleration
from .world import CONTROL_DT_S, PHYSICS_STEPS, Actor, World, set_actuators

__all__ = ["EXPERT_NAME", "Decision", "decide", "waypoint_labels"]

EXPERT_NAME = "rule-based-v1"
HORIZON_M = 35.0


@dataclass(frozen=True)
class Decision:
    controls: p.Controls
    target_speed_mps: float


def decide(
    *,
    xy: np.ndarray,
    yaw: float,
    speed_mps: float,
    route: Route,
    index: int,
    actors: list[Actor],
    lights: Lights,
    time_s: float,
    layout,
) -> Decision:
    """The expert's controls for one ego state."""
    steer = route.pursuit_steer(
        xy, yaw, speed_mps, index, wheelbase_m=CAR.wheelbase_m, max_steer_rad=CAR.max_steer_rad
    )
    # Longitudinal: speed limit of the lanes ahead, lower where the route bends.
    ahead = slice(index, min(index + int(HORIZON_M / STEP_M), len(route.points)))
    lanes_ahead = route.lanes[ahead]
    limit = min(layout.lane(int(lane)).speed_limit_mps for lane in lanes_ahead[: int(12 / STEP_M)])
    limit = min(limit, 8.0)
    gap: float | None = None
    v_lead = 0.0
    path = route.points[ahead]

    def leader(g: float, v: float) -> None:
        nonlocal gap, v_lead
        if gap is None or g < gap:
            gap, v_lead = g, v

    for actor in actors:
        if actor.object_class == p.ObjectClass.TRAFFIC_LIGHT:
            continue
        pedestrian = actor.object_class == p.ObjectClass.PEDESTRIAN
        width = 2.6 if pedestrian else 2.0
        # Where the actor will be over the next seconds (constant velocity).
        for t in (0.0, 0.75, 1.5, 2.25):
            future = actor.xy + actor.velocity * t
            dist = np.linalg.norm(path - future, axis=1)
            k = int(np.argmin(dist))
            if dist[k] < width and k > 0:
                along = float(
                    np.dot(
                        actor.velocity,
                        [math.cos(route.heading(index + k)), math.sin(route.heading(index + k))],
                    )
                )
                margin = 3.5 if pedestrian else 2.0
                leader(k * STEP_M - CAR.length_m / 2 - margin, 0.0 if pedestrian else max(0.0, along))
                break
    for k in range(len(lanes_ahead) - 1):
        lane = layout.lane(int(lanes_ahead[k]))
        if lanes_ahead[k + 1] != lanes_ahead[k] and lane.light is not None:
            state = lights.state(lane.light, time_s)
            stop_gap = k * STEP_M - CAR.length_m / 2 - 0.5
            comfortable = speed_mps**2 / (2 * 3.0) < stop_gap
            stopping = state == p.TrafficLightState.RED or (
                state == p.TrafficLightState.YELLOW and comfortable
            )
            if stopping and stop_gap > -1.0:
                leader(max(stop_gap, 0.05), 0.0)
            break
    a = idm_acceleration(speed_mps, limit, gap, v_lead)
    target = float(np.clip(speed_mps + a * 1.0, 0.0, limit))
    if gap is not None and gap < 1.0 and speed_mps < 0.5:
        return Decision(p.Controls(steer, 0.0, 1.0), 0.0)
    if a >= 0.0:
        throttle = float(np.clip(0.35 + 0.3 * a + 0.04 * speed_mps, 0.0, 0.75))
        return Decision(p.Controls(steer, throttle, 0.0), target)
    if a > -0.4:
        return Decision(p.Controls(steer, 0.0, 0.0), target)
    return Decision(p.Controls(steer, 0.0, float(np.clip(-a / 5.0, 0.15, 1.0))), target)


def decide_for(world: World, index: int) -> Decision:
    """The expert's decision for an ego of a live world."""
    xy, yaw = world.ego_pose(index)
    ego = world.egos[index]
    return decide(
        xy=xy,
        yaw=yaw,
        speed_mps=world.speed(index),
        route=ego.route,
        index=ego.monitor.index,
        actors=world.actors(exclude_ego=index),
        lights=world.lights,
        time_s=world.time_s,
        layout=world.layout,
    )


def waypoint_labels(
    world: World, index: int, *, count: int = 4, spacing_s: float = 0.5
) -> list[tuple[float, float]]:
    """The expert's future positions in the current ego frame, from a rollout on a copy of the state.

    The ego is driven by the expert on a copy of the MuJoCo data; the other
    actors move on at constant velocity; lights follow their plan.
    """
    m = world.model
    data = copy.copy(world.data)
    ego = world.egos[index]
    body = ego.body
    actors = world.actors(exclude_ego=index)
    xy0, yaw0 = world.ego_pose(index)
    c0, s0 = math.cos(yaw0), math.sin(yaw0)
    steps_per_label = round(spacing_s / CONTROL_DT_S)
    progress = ego.monitor.index
    labels: list[tuple[float, float]] = []
    velocity = np.zeros(6)
    for k in range(1, count * steps_per_label + 1):
        t = world.time_s + (k - 1) * CONTROL_DT_S
        xy = data.xpos[body][:2].copy()
        r = data.xmat[body].reshape(3, 3)
        yaw = math.atan2(r[1, 0], r[0, 0])
        mujoco.mj_objectVelocity(m, data, mujoco.mjtObj.mjOBJ_XBODY, body, velocity, 1)
        progress = max(progress, ego.route.project(xy, progress)[0])
        moved = [
            Actor(
                a.id,
                a.object_class,
                a.xy + a.velocity * (k - 1) * CONTROL_DT_S,
                a.yaw,
                a.velocity,
                a.size_m,
                a.z_m,
            )
            for a in actors
        ]
        decision = decide(
            xy=xy,
            yaw=yaw,
            speed_mps=float(velocity[3]),
            route=ego.route,
            index=progress,
            actors=moved,
            lights=world.lights,
            time_s=t,
            layout=world.layout,
        )
        controls = decision.controls
        set_actuators(data, ego, controls)
        mujoco.mj_step(m, data, nstep=PHYSICS_STEPS)
        if k % steps_per_label == 0:
            d = data.xpos[body][:2] - xy0
            labels.append((float(c0 * d[0] + s0 * d[1]), float(-s0 * d[0] + c0 * d[1])))
    return labels
