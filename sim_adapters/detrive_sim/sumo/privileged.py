"""The SUMO world's privileged messages for :mod:`detrive_sim.episodes`:
ground-truth boxes (vehicles and signal heads, in the ego frame and the
camera image), the bird's-eye view, the ego state and the expert's label.
"""

from __future__ import annotations

import math
from collections import deque
from typing import Any

import numpy as np

from .. import protocol as p
from ..bev import BEV_CHANNELS, HISTORY_STEPS, BevGrid
from . import camera as camera_mod
from . import expert as expert_mod
from .world import CAR, SumoWorld

__all__ = ["BirdsEye", "Privileged", "objects"]

RANGE_M = 60.0
_LIGHT_INTENSITY = {
    p.TrafficLightState.RED: 255,
    p.TrafficLightState.YELLOW: 170,
    p.TrafficLightState.GREEN: 80,
}


def _image_box(world: SumoWorld, index: int, corners_ego: np.ndarray) -> p.Box2 | None:
    """The image box of 3D corners (ego frame), if all are in front of the camera and it shows."""
    cam = world.camera
    opt = (corners_ego - cam.mount) @ cam.rotation
    if np.any(opt[:, 2] < 0.3):
        return None
    u = cam.focal * opt[:, 0] / opt[:, 2] + cam.centre[0]
    v = cam.focal * opt[:, 1] / opt[:, 2] + cam.centre[1]
    lo = np.clip([u.min(), v.min()], 0, [world.width, world.height])
    hi = np.clip([u.max(), v.max()], 0, [world.width, world.height])
    if np.any(hi - lo < 1.0):
        return None
    return p.Box2((float(lo[0]), float(lo[1])), (float(hi[0]), float(hi[1])))


def _corners(centre: np.ndarray, yaw: float, size: tuple[float, float, float], z0: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    out = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            for z in (z0, z0 + size[2]):
                dx, dy = sx * size[0] / 2, sy * size[1] / 2
                out.append((centre[0] + c * dx - s * dy, centre[1] + s * dx + c * dy, z))
    return np.array(out)


def objects(world: SumoWorld, index: int, header: p.Header) -> p.GroundTruthObjects:
    """Every vehicle and signal head within :data:`RANGE_M` of the ego."""
    xy, yaw = world.ego_pose(index)
    c, s = math.cos(yaw), math.sin(yaw)
    to_ego = np.array([[c, s], [-s, c]])
    out = []
    for o in world.vehicles_near(index, RANGE_M):
        rel = to_ego @ (o.xy - xy)
        size = (o.length_m, o.width_m, o.height_m)
        yaw_rel = (o.yaw - yaw + math.pi) % (2 * math.pi) - math.pi
        box2 = _image_box(world, index, _corners(rel, yaw_rel, size, 0.0))
        v = to_ego @ o.velocity
        out.append(
            p.GroundTruthObject(
                o.uid,
                p.ObjectClass.VEHICLE,
                p.Box3((float(rel[0]), float(rel[1]), o.height_m / 2), size, float(yaw_rel)),
                (float(v[0]), float(v[1])),
                box2,
                None,
            )
        )
    for k, head in enumerate(world.signal_heads):
        rel = to_ego @ (np.asarray(head.far_xy) - xy)
        if float(np.hypot(*rel)) > RANGE_M:
            continue
        size = (0.4, 0.4, 1.0)
        yaw_rel = (head.yaw - yaw + math.pi) % (2 * math.pi) - math.pi
        out.append(
            p.GroundTruthObject(
                1_000_000 + k,
                p.ObjectClass.TRAFFIC_LIGHT,
                p.Box3((float(rel[0]), float(rel[1]), 5.1), size, float(yaw_rel)),
                (0.0, 0.0),
                _image_box(world, index, _corners(rel, yaw_rel, size, 4.6)),
                world.light_state(head.light),
            )
        )
    return p.GroundTruthObjects(header, p.SensorId("front"), out)


class BirdsEye(BevGrid):
    """The SUMO world's bird's-eye view; keeps the vehicle history it needs."""

    def __init__(self, world: SumoWorld, **grid: Any) -> None:
        super().__init__(**grid)
        self.world = world
        # The static planes at the BEV's resolution, from the camera's ground raster.
        self.ground = world.ground
        self.history: deque[list[tuple[np.ndarray, float, tuple[float, float, float], str]]] = deque(
            maxlen=max(HISTORY_STEPS) + 1
        )

    def _snapshot(self):
        w = self.world
        cars = [(o.xy.copy(), o.yaw, (o.length_m, o.width_m, o.height_m), o.id) for o in w.others]
        cars += [
            (e.xy.copy(), e.yaw, (CAR.length_m, CAR.width_m, CAR.height_m), e.name)
            for e in w.egos
            if e.in_sumo
        ]
        return cars

    def record(self) -> None:
        self.history.appendleft(self._snapshot())

    def render(self, index: int, header: p.Header) -> p.BirdsEyeView:
        w = self.world
        xy, yaw = w.ego_pose(index)
        c, s = math.cos(yaw), math.sin(yaw)
        wx, wy = self.world_coords(xy, yaw)
        g = self.ground
        col = ((wx - g.origin[0]) * g.px_per_m).astype(np.int64)
        row = ((g.origin[1] - wy) * g.px_per_m).astype(np.int64)
        h, wd = g.classes.shape
        inside = (row >= 0) & (row < h) & (col >= 0) & (col < wd)
        classes = np.full(row.shape, camera_mod.GRASS, np.uint8)
        classes[inside] = g.classes[row[inside], col[inside]]
        planes = np.zeros((len(BEV_CHANNELS), self.size, self.size), np.uint8)
        planes[0] = (
            np.isin(classes, (camera_mod.ROAD, camera_mod.MARKING, camera_mod.CENTRE, camera_mod.STOP)) * 255
        )
        planes[2] = np.isin(classes, (camera_mod.MARKING, camera_mod.CENTRE)) * 255
        ego = w.egos[index]
        planes[1] = self.polyline(
            ego.route.points[ego.monitor.index : ego.monitor.index + 160], xy, c, s, 1.2
        )
        name = ego.name
        for k, back in enumerate(HISTORY_STEPS):
            cars = self.history[min(back, len(self.history) - 1)] if self.history else self._snapshot()
            for car_xy, car_yaw, size, car_id in cars:
                if car_id != name:
                    planes[3 + k] |= self.box(car_xy, car_yaw, size, wx, wy)
        for lane in w.net.lanes.values():
            if lane.internal or not any(cn.tls for cn in lane.connections):
                continue
            end = lane.shape[-1]
            if float(np.hypot(*(end - xy))) > 60.0:
                continue
            conn = next(cn for cn in lane.connections if cn.tls)
            value = _LIGHT_INTENSITY.get(w.light_state(w.net.light_id(conn.tls, conn.link)), 0)
            if value == 0:
                continue
            d = end - lane.shape[-2]
            d = d / max(float(np.linalg.norm(d)), 1e-9)
            n = np.array([-d[1], d[0]]) * lane.width_m / 2
            line = np.linspace(end - n, end + n, 12)
            planes[11] = np.maximum(planes[11], (self.polyline(line, xy, c, s, 0.6) > 0) * np.uint8(value))
        return p.BirdsEyeView(
            header, self.size, self.size, self.ppm, self.ego_px, list(BEV_CHANNELS), planes.tobytes()
        )


class Privileged:
    """Privileged messages of one SUMO world for the topics asked for."""

    def __init__(self, world: SumoWorld, topics: tuple[str, ...]) -> None:
        self.world = world
        self.topics = topics
        self.bev = BirdsEye(world) if "bev" in topics else None
        self.previous: list[tuple[float, float] | None] = [None] * len(world.egos)

    def record(self) -> None:
        if self.bev is not None:
            self.bev.record()

    def messages(self, i: int, header: p.Header) -> list[Any]:
        world, out = self.world, []
        if "objects" in self.topics:
            out.append(objects(world, i, header))
        if self.bev is not None:
            out.append(self.bev.render(i, header))
        if "ego" in self.topics:
            ego = world.egos[i]
            x, y, w = ego.xy[0], ego.xy[1], ego.yaw
            prev = self.previous[i]
            accel = 0.0 if prev is None else (ego.speed_mps - prev[0]) / world.control_dt_s
            yaw_rate = (
                0.0
                if prev is None
                else ((w - prev[1] + math.pi) % (2 * math.pi) - math.pi) / world.control_dt_s
            )
            self.previous[i] = (ego.speed_mps, w)
            out.append(
                p.EgoState(
                    header,
                    p.Pose3((float(x), float(y), 0.0), (0.0, 0.0, math.sin(w / 2), math.cos(w / 2))),
                    (float(ego.speed_mps), 0.0, 0.0),
                    (float(accel), float(ego.speed_mps * yaw_rate), 0.0),
                    float(yaw_rate),
                    ego.applied,
                )
            )
        if "expert" in self.topics or "expert-controls" in self.topics:
            decision = expert_mod.decide_for(world, i)
            rollout = "expert" in self.topics
            out.append(
                p.ExpertLabel(
                    header,
                    expert_mod.EXPERT_NAME,
                    decision.controls,
                    expert_mod.waypoint_labels(world, i) if rollout else [],
                    0.5,
                    decision.target_speed_mps,
                )
            )
        return out
