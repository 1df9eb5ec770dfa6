"""The bird's-eye view both adapters render (Roach's layout): an
ego-centred raster, 192 x 192 at 5 px/m by default, the ego 40 px from the
bottom and facing up, with the channels of :data:`BEV_CHANNELS`. Each
adapter fills the planes from its own ground truth; the grid and its
drawing helpers are here.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["BEV_CHANNELS", "HISTORY_STEPS", "BevGrid"]

BEV_CHANNELS = [
    "road",
    "route",
    "lane_markings",
    *(f"vehicles_t{k}" for k in range(4)),
    *(f"pedestrians_t{k}" for k in range(4)),
    "traffic_lights",
]
HISTORY_STEPS = (0, 5, 10, 15)
"""Steps back (at 20 Hz) of the four history planes: now, 0.25, 0.5, 0.75 s."""


class BevGrid:
    """The pixel grid of an ego-centred bird's-eye view."""

    def __init__(self, size_px: int = 192, px_per_m: float = 5.0, ego_from_bottom_px: int = 40) -> None:
        self.size = size_px
        self.ppm = px_per_m
        self.ego_px = (size_px / 2, size_px - ego_from_bottom_px)
        rows, cols = np.mgrid[0:size_px, 0:size_px]
        # Ego frame coordinates of each pixel centre: x forward (up), y left.
        self.forward = (self.ego_px[1] - rows - 0.5) / px_per_m
        self.left = (self.ego_px[0] - cols - 0.5) / px_per_m

    def world_coords(self, xy: np.ndarray, yaw: float) -> tuple[np.ndarray, np.ndarray]:
        """World x and y of every pixel centre for an ego at ``xy``, ``yaw``."""
        c, s = math.cos(yaw), math.sin(yaw)
        return xy[0] + c * self.forward - s * self.left, xy[1] + s * self.forward + c * self.left

    def box(self, xy, yaw: float, size_m, wx: np.ndarray, wy: np.ndarray, grow_m: float = 0.0) -> np.ndarray:
        """A plane with the box (centre ``xy``, ``yaw``, length and width of ``size_m``) set."""
        ca, sa = math.cos(yaw), math.sin(yaw)
        dx, dy = wx - xy[0], wy - xy[1]
        along, across = ca * dx + sa * dy, -sa * dx + ca * dy
        half_l, half_w = size_m[0] / 2 + grow_m, size_m[1] / 2 + grow_m
        return ((np.abs(along) <= half_l) & (np.abs(across) <= half_w)).astype(np.uint8) * 255

    def polyline(self, points: np.ndarray, xy: np.ndarray, c: float, s: float, radius_m: float) -> np.ndarray:
        """A plane with the points (world frame) drawn as disks; ``c``, ``s``: the ego's heading."""
        plane = np.zeros((self.size, self.size), np.uint8)
        if len(points) == 0:
            return plane
        d = points - xy
        fwd, left = c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]
        col = self.ego_px[0] - left * self.ppm
        row = self.ego_px[1] - fwd * self.ppm
        r = radius_m * self.ppm
        k = math.ceil(r) + 1
        oy, ox = np.mgrid[-k : k + 1, -k : k + 1]
        # Pixels whose centres lie within the radius of each point (pixel i
        # spans [i, i + 1), its centre is i + 0.5): the disk is centred on the
        # point itself, not on the pixel the point falls in.
        base_r, base_c = np.floor(row)[:, None], np.floor(col)[:, None]
        rr = base_r + oy.ravel()[None, :]
        cc = base_c + ox.ravel()[None, :]
        inside = (rr + 0.5 - row[:, None]) ** 2 + (cc + 0.5 - col[:, None]) ** 2 <= r * r
        rr, cc = rr[inside].astype(int), cc[inside].astype(int)
        ok = (rr >= 0) & (rr < self.size) & (cc >= 0) & (cc < self.size)
        plane[rr[ok], cc[ok]] = 255
        return plane
