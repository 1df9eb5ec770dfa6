"""The synthetic front camera of the SUMO adapter, in numpy.

SUMO has no renderer, so the adapter draws one: a pinhole perspective view
of the ground plane (road surface, junctions, lane markings, stop lines,
kerbs, grass), vehicles as shaded 3D boxes, and signal heads in their
current colour (one at the stop line, one over the lane across the
junction), under a sky with distance haze. Intrinsics and the camera mount
are the MuJoCo adapter's (60 degrees vertical field of view, 1.3 m ahead of
the car's centre, 1.7 m up, pitched 9.6 degrees down), so one model can be
trained on both.

The static map is rasterised once per network (:class:`GroundMap`); each
frame then costs one gather of the ground pixels through the ray table of
the camera (fixed relative to the car) and the boxes in view.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import protocol as p
from .network import Network

__all__ = ["PALETTES", "Box", "Camera", "GroundMap", "camera_spec"]

FOVY_DEG = 60.0
MOUNT_M = (1.3, 0.0, 1.7)
PITCH_DOWN = 0.17
"""The camera's up axis leans forward by this slope (MuJoCo's ``xyaxes``)."""
MAX_RANGE_M = 150.0
PX_PER_M = 8.0

# Ground classes of the static raster.
GRASS, ROAD, MARKING, CENTRE, KERB, STOP = range(6)


@dataclass(frozen=True)
class Palette:
    sky_top: tuple[int, int, int]
    sky_horizon: tuple[int, int, int]
    haze: tuple[int, int, int]
    haze_m: float
    ground: tuple[tuple[int, int, int], ...]
    """RGB of GRASS, ROAD, MARKING, CENTRE, KERB, STOP."""
    light: float
    """Overall brightness."""


PALETTES = {
    "noon": Palette(
        (90, 140, 215), (185, 210, 235), (200, 210, 220), 260.0,
        ((78, 120, 60), (70, 70, 74), (225, 225, 225), (220, 190, 60), (150, 148, 140), (235, 235, 235)),
        1.0,
    ),
    "overcast": Palette(
        (150, 155, 165), (195, 198, 202), (185, 188, 192), 140.0,
        ((85, 105, 75), (82, 82, 86), (200, 200, 200), (195, 170, 70), (140, 140, 136), (210, 210, 210)),
        0.85,
    ),
    "dusk": Palette(
        (40, 50, 95), (230, 140, 90), (150, 110, 100), 180.0,
        ((50, 70, 45), (52, 50, 55), (190, 185, 180), (190, 150, 60), (110, 100, 95), (200, 195, 190)),
        0.7,
    ),
}  # fmt: skip


def _rotation() -> np.ndarray:
    """ego_from_optical: columns are the optical x (right), y (down), z (forward) in the ego frame."""
    up = np.array([PITCH_DOWN, 0.0, 1.0])
    up /= np.linalg.norm(up)
    x = np.array([0.0, -1.0, 0.0])
    forward = np.cross(up, x)  # (1, 0, -PITCH_DOWN), normalised
    return np.stack([x, -up, forward], axis=1)


def _quaternion(r: np.ndarray) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation matrix."""
    w = math.sqrt(max(0.0, 1.0 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1.0 + r[0, 0] - r[1, 1] - r[2, 2])) / 2, r[2, 1] - r[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1.0 - r[0, 0] + r[1, 1] - r[2, 2])) / 2, r[0, 2] - r[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1.0 - r[0, 0] - r[1, 1] + r[2, 2])) / 2, r[1, 0] - r[0, 1])
    return (x, y, z, w)


def camera_spec(width: int, height: int) -> tuple[p.ImageFormat, p.Intrinsics, p.Pose3]:
    """Format, intrinsics and mount (optical frame), as the MuJoCo adapter gives them."""
    f = (height / 2) / math.tan(math.radians(FOVY_DEG) / 2)
    return (
        p.ImageFormat.packed(width, height, p.Encoding.RGB8),
        p.Intrinsics(f, f, width / 2, height / 2),
        p.Pose3(MOUNT_M, _quaternion(_rotation())),
    )


# --- the static map -------------------------------------------------------------


def _fill_polygon(raster: np.ndarray, poly: np.ndarray, value: int) -> None:
    """Even-odd fill of a polygon given in pixel coordinates (col, row)."""
    h, w = raster.shape
    c0, r0 = np.floor(poly.min(axis=0)).astype(int)
    c1, r1 = np.ceil(poly.max(axis=0)).astype(int)
    c0, r0, c1, r1 = max(c0, 0), max(r0, 0), min(c1, w - 1), min(r1, h - 1)
    if c1 < c0 or r1 < r0:
        return
    cols, rows = np.meshgrid(np.arange(c0, c1 + 1) + 0.5, np.arange(r0, r1 + 1) + 0.5)
    inside = np.zeros(cols.shape, dtype=bool)
    a = poly
    b = np.roll(poly, -1, axis=0)
    for (ax, ay), (bx, by) in zip(a, b, strict=True):
        if ay == by:
            continue
        crosses = (ay > rows) != (by > rows)
        x_at = ax + (rows - ay) * (bx - ax) / (by - ay)
        inside ^= crosses & (cols < x_at)
    raster[r0 : r1 + 1, c0 : c1 + 1][inside] = value


def _offset(shape: np.ndarray, d: float) -> np.ndarray:
    """The polyline shifted ``d`` metres to its left."""
    tangent = np.gradient(shape, axis=0)
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-9)
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], axis=1)
    return shape + d * normal


class GroundMap:
    """The static ground of a network as classes on a raster (row 0 at max y)."""

    def __init__(self, net: Network, px_per_m: float = PX_PER_M, margin_m: float = 30.0) -> None:
        x0, y0, x1, y1 = net.bounds
        self.px_per_m = px_per_m
        self.origin = (x0 - margin_m, y1 + margin_m)
        w = int(np.ceil((x1 - x0 + 2 * margin_m) * px_per_m))
        h = int(np.ceil((y1 - y0 + 2 * margin_m) * px_per_m))
        self.classes = np.full((h, w), GRASS, dtype=np.uint8)
        normal = [lane for lane in net.lanes.values() if not lane.internal]
        # Kerbs first (a band outside each road), the road over them.
        for lane in normal:
            if lane.index == 0:
                outer = _offset(lane.shape, -lane.width_m / 2 - 2.0)
                self._band(lane.shape, outer, KERB)
        for lane in net.lanes.values():
            half = lane.width_m / 2
            self._band(_offset(lane.shape, half), _offset(lane.shape, -half), ROAD)
        for outline in net.junctions.values():
            _fill_polygon(self.classes, self._px(outline), ROAD)
        for lane in normal:
            half = lane.width_m / 2
            top = len(net.edges[lane.edge]) - 1
            if lane.index < top:
                self._line(_offset(lane.shape, half), MARKING, 0.12, dash=(3.0, 6.0))
            else:
                self._line(_offset(lane.shape, half - 0.1), CENTRE, 0.12)
            if lane.index == 0:
                self._line(_offset(lane.shape, -half + 0.15), MARKING, 0.12)
            if any(c.tls for c in lane.connections):
                end, before = lane.shape[-1], lane.shape[-2]
                d = (end - before) / max(float(np.linalg.norm(end - before)), 1e-9)
                n = np.array([-d[1], d[0]])
                mid = end - 0.4 * d
                self._line(np.stack([mid - half * n, mid + half * n]), STOP, 0.25)

    def _px(self, xy: np.ndarray) -> np.ndarray:
        return np.stack(
            [(xy[:, 0] - self.origin[0]) * self.px_per_m, (self.origin[1] - xy[:, 1]) * self.px_per_m], axis=1
        )

    def _band(self, left: np.ndarray, right: np.ndarray, value: int) -> None:
        for i in range(len(left) - 1):
            quad = np.stack([left[i], left[i + 1], right[i + 1], right[i]])
            # Long straight segments: split so each polygon's box stays small.
            length = float(np.linalg.norm(left[i + 1] - left[i]))
            pieces = max(1, int(length / 10.0))
            for k in range(pieces):
                a, b = k / pieces, (k + 1) / pieces
                q = np.stack(
                    [
                        quad[0] + a * (quad[1] - quad[0]),
                        quad[0] + b * (quad[1] - quad[0]),
                        quad[3] + b * (quad[2] - quad[3]),
                        quad[3] + a * (quad[2] - quad[3]),
                    ]
                )
                _fill_polygon(self.classes, self._px(q), value)

    def _line(
        self, line: np.ndarray, value: int, half_width_m: float, dash: tuple[float, float] | None = None
    ) -> None:
        seg = np.linalg.norm(np.diff(line, axis=0), axis=1)
        s = np.concatenate(([0.0], np.cumsum(seg)))
        step = 0.5 / self.px_per_m
        t = np.arange(0.0, s[-1], step)
        if dash is not None:
            on, period = dash
            t = t[(t % period) < on]
        if len(t) == 0:
            return
        pts = np.stack([np.interp(t, s, line[:, 0]), np.interp(t, s, line[:, 1])], axis=1)
        px = self._px(pts)
        r = max(0.5, half_width_m * self.px_per_m)
        k = int(np.ceil(r))
        dy, dx = np.mgrid[-k : k + 1, -k : k + 1]
        keep = dy**2 + dx**2 <= r * r
        rows = (np.floor(px[:, 1])[:, None] + dy[keep][None, :]).astype(int).ravel()
        cols = (np.floor(px[:, 0])[:, None] + dx[keep][None, :]).astype(int).ravel()
        h, w = self.classes.shape
        ok = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
        self.classes[rows[ok], cols[ok]] = value


# --- dynamic boxes --------------------------------------------------------------


@dataclass(frozen=True)
class Box:
    """A box standing on the ground (or raised by ``z_m``), world frame."""

    xy: tuple[float, float]
    yaw: float
    size_m: tuple[float, float, float]
    """Length, width, height."""
    rgb: tuple[int, int, int]
    z_m: float = 0.0
    back_rgb: tuple[int, int, int] | None = None
    """Colour of the face looking backwards (-x): a signal's lamp, seen
    only by the traffic it faces."""


# Corners: 0-3 go round the footprint (-x-y, +x-y, +x+y, -x+y), 4-7 are
# the same at the top.
_FACES = (
    (0, 1, 2, 3),  # bottom
    (4, 7, 6, 5),  # top
    (0, 4, 5, 1),  # right (-y)
    (2, 6, 7, 3),  # left (+y)
    (1, 5, 6, 2),  # front (+x)
    (0, 3, 7, 4),  # back (-x)
)
_BACK = 5
_NORMALS = np.array([[0, 0, -1], [0, 0, 1], [0, -1, 0], [0, 1, 0], [1, 0, 0], [-1, 0, 0]], dtype=np.float64)
"""Outward normal of each face, box frame."""
_UNIT_X = np.array([-1, 1, 1, -1, -1, 1, 1, -1], dtype=np.float64)
_UNIT_Y = np.array([-1, -1, 1, 1, -1, -1, 1, 1], dtype=np.float64)
_UNIT_Z = np.array([0, 0, 0, 0, 1, 1, 1, 1], dtype=np.float64)
_SUN = np.array([0.4, 0.3, 0.85]) / np.linalg.norm([0.4, 0.3, 0.85])


class Camera:
    """Renders a front camera of one size (the ray table depends on it)."""

    def __init__(self, ground: GroundMap, width: int, height: int, palette: str = "noon") -> None:
        self.ground = ground
        self.width, self.height = width, height
        self.palette = PALETTES[palette]
        _fmt, intr, _mount = camera_spec(width, height)
        self.rotation = _rotation()
        self.mount = np.array(MOUNT_M)
        u, v = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
        rays = np.stack([(u - intr.cx) / intr.fx, (v - intr.cy) / intr.fy, np.ones_like(u)], axis=-1)
        d = rays @ self.rotation.T  # ego frame
        down = d[..., 2] < -1e-6
        t = np.where(down, -self.mount[2] / np.where(down, d[..., 2], -1.0), np.inf)
        rng = t * np.linalg.norm(d, axis=-1)
        self.hit = down & (rng < MAX_RANGE_M)
        self.gx = (self.mount[0] + t * d[..., 0])[self.hit]
        self.gy = (self.mount[1] + t * d[..., 1])[self.hit]
        pal = self.palette
        self.haze = (1.0 - np.exp(-rng[self.hit] / pal.haze_m))[:, None].astype(np.float32)
        elevation = np.clip(d[..., 2] / np.linalg.norm(d, axis=-1), 0.0, 1.0)[..., None] ** 0.6
        sky = (1 - elevation) * np.array(pal.sky_horizon) + elevation * np.array(pal.sky_top)
        self.sky = (sky * pal.light).clip(0, 255).astype(np.uint8)
        self.lut = (np.array(pal.ground, dtype=np.float32) * pal.light).clip(0, 255)
        self.haze_rgb = np.array(pal.haze, dtype=np.float32) * pal.light
        self.focal = intr.fx
        self.centre = (intr.cx, intr.cy)

    def render(self, xy: np.ndarray, yaw: float, boxes: list[Box]) -> np.ndarray:
        """The view from a car at ``xy``, ``yaw`` (its centre), [h, w, 3] RGB8."""
        g = self.ground
        c, s = math.cos(yaw), math.sin(yaw)
        wx = xy[0] + c * self.gx - s * self.gy
        wy = xy[1] + s * self.gx + c * self.gy
        col = ((wx - g.origin[0]) * g.px_per_m).astype(np.int64)
        row = ((g.origin[1] - wy) * g.px_per_m).astype(np.int64)
        h, w = g.classes.shape
        inside = (row >= 0) & (row < h) & (col >= 0) & (col < w)
        classes = np.full(len(col), GRASS, dtype=np.uint8)
        classes[inside] = g.classes[row[inside], col[inside]]
        rgb = self.lut[classes] * (1 - self.haze) + self.haze_rgb * self.haze
        img = self.sky.copy()
        img[self.hit] = rgb.astype(np.uint8)
        self._boxes(img, xy, yaw, boxes)
        return img

    def _boxes(self, img: np.ndarray, xy: np.ndarray, yaw: float, boxes: list[Box]) -> None:
        if not boxes:
            return
        c, s = math.cos(yaw), math.sin(yaw)
        to_ego = np.array([[c, s], [-s, c]])
        centres = (np.array([b.xy for b in boxes]) - xy) @ to_ego.T
        radius = np.array([math.hypot(b.size_m[0], b.size_m[1]) / 2 + b.size_m[2] for b in boxes])
        dist = np.hypot(centres[:, 0], centres[:, 1])
        # Cull: behind the camera, outside the horizontal field of view, or under 1.5 px.
        half_fov = math.atan(self.centre[0] / self.focal)
        bearing = np.abs(np.arctan2(centres[:, 1], centres[:, 0] - self.mount[0]))
        margin = np.arcsin(np.clip(radius / np.maximum(dist, 1e-3), 0.0, 1.0))
        keep = (
            (centres[:, 0] + radius > self.mount[0])
            & ((bearing < half_fov + margin) | (dist < radius + 2.0))
            & (radius * self.focal / np.maximum(dist, 1e-3) > 1.5)
            & (dist < MAX_RANGE_M * 0.6)
        )
        for k in np.argsort(-dist):  # far first: nearer boxes paint over
            if keep[k]:
                self._box(img, boxes[k], centres[k], yaw)

    def _box(self, img: np.ndarray, box: Box, centre_ego: np.ndarray, yaw: float) -> None:
        length, width, height = box.size_m
        rel_yaw = box.yaw - yaw
        cb, sb = math.cos(rel_yaw), math.sin(rel_yaw)
        lx = _UNIT_X * (length / 2)
        ly = _UNIT_Y * (width / 2)
        corners = np.empty((8, 3))
        corners[:, 0] = centre_ego[0] + cb * lx - sb * ly
        corners[:, 1] = centre_ego[1] + sb * lx + cb * ly
        corners[:, 2] = _UNIT_Z * height + box.z_m
        cam = (corners - self.mount) @ self.rotation  # optical frame
        # Outward normals in the box frame, turned into the optical frame.
        turn = self.rotation.T @ np.array([[cb, -sb, 0.0], [sb, cb, 0.0], [0.0, 0.0, 1.0]])
        for k, face in enumerate(_FACES):
            q = cam[list(face)]
            normal = turn @ _NORMALS[k]
            # Visible when the camera is on the outer side of the face's plane.
            if float(normal @ (-q[0])) <= 0.0:
                continue
            if k == _BACK and box.back_rgb is not None:
                rgb, shade = box.back_rgb, 1.0  # a lamp: it shines, unshaded
            else:
                rgb = box.rgb
                n_ego = self.rotation @ normal
                shade = 0.55 + 0.45 * max(0.0, float(n_ego @ _SUN))
            colour = np.array(rgb, dtype=np.float32) * shade * self.palette.light
            self._fill(img, q, colour.clip(0, 255).astype(np.uint8))

    def _fill(self, img: np.ndarray, poly: np.ndarray, colour: np.ndarray) -> None:
        if poly[:, 2].min() < 0.05:
            poly = _clip_near(poly, 0.05)
        if len(poly) < 3:
            return
        u = self.focal * poly[:, 0] / poly[:, 2] + self.centre[0]
        v = self.focal * poly[:, 1] / poly[:, 2] + self.centre[1]
        u0, u1 = max(int(np.floor(u.min())), 0), min(int(np.ceil(u.max())), self.width - 1)
        v0, v1 = max(int(np.floor(v.min())), 0), min(int(np.ceil(v.max())), self.height - 1)
        if u1 < u0 or v1 < v0:
            return
        uu, vv = np.meshgrid(np.arange(u0, u1 + 1) + 0.5, np.arange(v0, v1 + 1) + 0.5)
        inside = np.ones(uu.shape, dtype=bool)
        un, vn = np.append(u[1:], u[0]), np.append(v[1:], v[0])
        area = float(np.sum(u * vn - un * v))
        sign = 1.0 if area > 0 else -1.0
        for i in range(len(u)):
            inside &= sign * ((un[i] - u[i]) * (vv - v[i]) - (vn[i] - v[i]) * (uu - u[i])) >= 0
        img[v0 : v1 + 1, u0 : u1 + 1][inside] = colour


def _clip_near(poly: np.ndarray, near: float) -> np.ndarray:
    """Sutherland-Hodgman against the plane z = near (optical frame)."""
    out = []
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        a_in, b_in = a[2] >= near, b[2] >= near
        if a_in:
            out.append(a)
        if a_in != b_in:
            t = (near - a[2]) / (b[2] - a[2])
            out.append(a + t * (b - a))
    return np.array(out) if out else np.zeros((0, 3))


# --- signal heads -----------------------------------------------------------------

_LAMP = {
    p.TrafficLightState.RED: (255, 40, 30),
    p.TrafficLightState.YELLOW: (255, 200, 30),
    p.TrafficLightState.GREEN: (40, 230, 80),
    p.TrafficLightState.OFF: (40, 40, 40),
}
_HOUSING = (25, 25, 28)


@dataclass(frozen=True)
class SignalHead:
    """The heads that show one signalled lane its light: a pole and head
    beside the stop line, and a head over the lane across the junction."""

    light: int
    near_xy: tuple[float, float]
    far_xy: tuple[float, float]
    yaw: float

    def boxes(self, state: p.TrafficLightState) -> list[Box]:
        lamp = _LAMP[state]
        return [
            Box(self.near_xy, self.yaw, (0.15, 0.15, 2.4), _HOUSING),
            Box(self.near_xy, self.yaw, (0.35, 0.35, 0.9), _HOUSING, z_m=2.4, back_rgb=lamp),
            Box(self.far_xy, self.yaw, (0.4, 0.4, 1.0), _HOUSING, z_m=4.6, back_rgb=lamp),
        ]


def signal_heads(net: Network) -> list[SignalHead]:
    heads = []
    for lane in net.lanes.values():
        if lane.internal:
            continue
        signalled = [c for c in lane.connections if c.tls is not None]
        if not signalled:
            continue
        straight = [c for c in signalled if c.direction == "s"] or signalled
        conn = straight[0]
        end, before = lane.shape[-1], lane.shape[-2]
        d = (end - before) / max(float(np.linalg.norm(end - before)), 1e-9)
        right = np.array([d[1], -d[0]])
        across = sum(net.lanes[v].length_m for v in conn.via) if conn.via else 15.0
        near = end + right * (lane.width_m / 2 + 0.6)
        far = end + d * (across + 1.5)
        heads.append(
            SignalHead(
                net.light_id(conn.tls, conn.link),  # type: ignore[arg-type]
                (float(near[0]), float(near[1])),
                (float(far[0]), float(far[1])),
                float(math.atan2(d[1], d[0])),
            )
        )
    return heads
