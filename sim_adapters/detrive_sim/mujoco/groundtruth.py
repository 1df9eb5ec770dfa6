"""Privileged ground truth for one ego vehicle: object boxes (3D in the
ego frame, 2D in the front image with occlusion from a segmentation
render), the bird's-eye-view raster in Roach's channel layout, and the
ego's true state.
"""

from __future__ import annotations

import math
from collections import deque

import mujoco
import numpy as np

from .. import protocol as p
from ..bev import BEV_CHANNELS, HISTORY_STEPS, BevGrid
from .maps import rasterise
from .world import Actor, World

__all__ = ["BEV_CHANNELS", "BirdsEye", "ego_state", "objects"]

VISIBLE_PIXELS = 12
"""An actor with fewer pixels than this in the segmentation render is occluded."""
RANGE_M = 60.0


def _corners(world: World, geom: int) -> np.ndarray:
    """World-frame corners [8, 3] of a geom's bounding box (boxes exact)."""
    m, d = world.model, world.data
    size = m.geom_size[geom]
    kind = m.geom_type[geom]
    if kind == mujoco.mjtGeom.mjGEOM_BOX:
        half = size.copy()
    elif kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
        half = np.array([size[0], size[0], size[1] + size[0]])
    elif kind == mujoco.mjtGeom.mjGEOM_CYLINDER:
        half = np.array([size[0], size[0], size[1]])
    else:
        half = np.array([size[0]] * 3)
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
    local = signs * half
    return d.geom_xpos[geom] + local @ d.geom_xmat[geom].reshape(3, 3).T


def project(world: World, ego: int, points: np.ndarray) -> np.ndarray | None:
    """Pixel coordinates [n, 2] of world points in an ego's front camera; None if any is behind it."""
    d = world.data
    cam = world.egos[ego].camera
    r = d.cam_xmat[cam].reshape(3, 3)
    local = (points - d.cam_xpos[cam]) @ r  # MuJoCo camera: x right, y up, looking along -z
    depth = -local[:, 2]
    if np.any(depth < 0.1):
        return None
    _fmt, intr, _mount = world.camera_spec()
    u = intr.cx + intr.fx * local[:, 0] / depth
    v = intr.cy - intr.fy * local[:, 1] / depth
    return np.stack([u, v], axis=1)


def _segmentation(world: World, ego: int) -> np.ndarray:
    """Geom id per pixel of the ego's front camera (-1 for none)."""
    world.render(ego)  # creates the renderer
    r = world.renderer
    assert r is not None
    r.enable_segmentation_rendering()
    try:
        r.update_scene(world.data, camera=world.egos[ego].camera)
        seg = r.render()
    finally:
        r.disable_segmentation_rendering()
    ids = seg[:, :, 0].copy()
    ids[seg[:, :, 1] != int(mujoco.mjtObj.mjOBJ_GEOM)] = -1
    return ids


def objects(world: World, ego: int, header: p.Header, *, image_boxes: bool = True) -> p.GroundTruthObjects:
    """Every actor within :data:`RANGE_M` of the ego, boxes in its frame and image."""
    xy, yaw = world.ego_pose(ego)
    c, s = math.cos(yaw), math.sin(yaw)
    ego_z = float(world.data.xpos[world.egos[ego].body][2])
    seg = _segmentation(world, ego) if image_boxes else None
    counts = np.bincount(seg[seg >= 0].ravel(), minlength=world.model.ngeom) if seg is not None else None
    out = []
    for actor in world.actors(exclude_ego=ego):
        rel = actor.xy - xy
        if float(np.linalg.norm(rel)) > RANGE_M:
            continue
        fx, fy = c * rel[0] + s * rel[1], -s * rel[0] + c * rel[1]
        centre = (float(fx), float(fy), float(actor.z_m + actor.size_m[2] / 2 - ego_z))
        yaw_rel = (actor.yaw - yaw + math.pi) % (2 * math.pi) - math.pi
        v = actor.velocity
        velocity = (float(c * v[0] + s * v[1]), float(-s * v[0] + c * v[1]))
        box2 = None
        geoms = world.actor_geoms.get(actor.id, [])
        if counts is not None and geoms and sum(int(counts[g]) for g in geoms) >= VISIBLE_PIXELS:
            box2 = _image_box(world, ego, geoms)
        out.append(
            p.GroundTruthObject(
                actor.id,
                actor.object_class,
                p.Box3(centre, tuple(float(x) for x in actor.size_m), float(yaw_rel)),
                velocity,
                box2,
                actor.light_state,
            )
        )
    return p.GroundTruthObjects(header, p.SensorId("front"), out)


def _image_box(world: World, ego: int, geoms: list[int]) -> p.Box2 | None:
    corners = np.concatenate([_corners(world, g) for g in geoms])
    uv = project(world, ego, corners)
    if uv is None:
        return None
    lo = np.clip(uv.min(axis=0), 0, [world.width, world.height])
    hi = np.clip(uv.max(axis=0), 0, [world.width, world.height])
    if np.any(hi - lo < 1.0):
        return None
    return p.Box2((float(lo[0]), float(lo[1])), (float(hi[0]), float(hi[1])))


class BirdsEye(BevGrid):
    """Renders an ego's bird's-eye view; keeps the actor history it needs."""

    def __init__(
        self, world: World, *, size_px: int = 192, px_per_m: float = 5.0, ego_from_bottom_px: int = 40
    ):
        super().__init__(size_px, px_per_m, ego_from_bottom_px)
        self.world = world
        self.static = rasterise(world.layout, px_per_m)
        self.history: deque[list[Actor]] = deque(maxlen=max(HISTORY_STEPS) + 1)

    def record(self) -> None:
        """Remembers this step's actors (call once per step)."""
        self.history.appendleft(self.world.actors())

    def render(self, ego: int, header: p.Header) -> p.BirdsEyeView:
        w = self.world
        xy, yaw = w.ego_pose(ego)
        c, s = math.cos(yaw), math.sin(yaw)
        wx, wy = self.world_coords(xy, yaw)
        planes = np.zeros((len(BEV_CHANNELS), self.size, self.size), np.uint8)
        rows, cols = self.static.pixel(np.stack([wx, wy], axis=-1))
        h, wd = self.static.road.shape
        inside = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < wd)
        rr, cc = np.clip(rows, 0, h - 1), np.clip(cols, 0, wd - 1)
        planes[0] = (self.static.road[rr, cc] & inside) * 255
        planes[2] = ((self.static.solid | self.static.dashed)[rr, cc] & inside) * 255
        route = w.egos[ego].route
        i = w.egos[ego].monitor.index
        ahead = route.points[i : i + int(80 / 0.5)]
        planes[1] = self.polyline(ahead, xy, c, s, radius_m=1.2)
        for k, back in enumerate(HISTORY_STEPS):
            actors = self.history[min(back, len(self.history) - 1)] if self.history else w.actors()
            for actor in actors:
                if actor.id == ego and actor.object_class == p.ObjectClass.VEHICLE and actor.id < 1000:
                    continue
                if actor.object_class == p.ObjectClass.VEHICLE:
                    planes[3 + k] |= self.box(actor.xy, actor.yaw, actor.size_m, wx, wy)
                elif actor.object_class == p.ObjectClass.PEDESTRIAN:
                    planes[7 + k] |= self.box(actor.xy, actor.yaw, actor.size_m, wx, wy, grow_m=0.3)
        intensity = {
            p.TrafficLightState.RED: 255,
            p.TrafficLightState.YELLOW: 170,
            p.TrafficLightState.GREEN: 80,
        }
        for light in w.layout.lights:
            value = intensity.get(w.lights.state(light.id, w.time_s), 0)
            line = np.linspace(light.stop_line[0], light.stop_line[1], 20)
            plane = self.polyline(line, xy, c, s, radius_m=0.6)
            planes[11] = np.maximum(planes[11], (plane > 0) * np.uint8(value))
        return p.BirdsEyeView(
            header, self.size, self.size, self.ppm, self.ego_px, list(BEV_CHANNELS), planes.tobytes()
        )


def ego_state(world: World, ego: int, header: p.Header, previous_velocity: np.ndarray | None) -> p.EgoState:
    """The ego's true pose, velocity, acceleration, yaw rate and applied controls."""
    m, d = world.model, world.data
    body = world.egos[ego].body
    velocity = np.zeros(6)
    mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_XBODY, body, velocity, 1)
    linear = velocity[3:]
    accel = (linear - previous_velocity) / 0.05 if previous_velocity is not None else np.zeros(3)
    pos = d.xpos[body]
    w, x, y, z = d.xquat[body]
    return p.EgoState(
        header,
        p.Pose3((float(pos[0]), float(pos[1]), float(pos[2])), (float(x), float(y), float(z), float(w))),
        tuple(float(v) for v in linear),
        tuple(float(v) for v in accel),
        float(velocity[2]),
        world.egos[ego].applied,
    )
