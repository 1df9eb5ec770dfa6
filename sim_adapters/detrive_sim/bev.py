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
        """A plane with the box (centre ``xy``, ``yaw``, length and width of
        ``size_m``) set; ``wx``, ``wy``: this grid's :meth:`world_coords`.

        Only the pixels near the box are tested (a box covers a few hundred of
        the grid's 36,864; testing all of them was most of a view's time)."""
        ca, sa = math.cos(yaw), math.sin(yaw)
        half_l, half_w = size_m[0] / 2 + grow_m, size_m[1] / 2 + grow_m
        plane = np.zeros((self.size, self.size), np.uint8)
        # The box's centre in pixel units: rows and columns of the grid are
        # orthogonal steps of 1 / ppm metres, so a dot product finds it.
        d = (xy[0] - wx[0, 0], xy[1] - wy[0, 0])
        per_row = (wx[1, 0] - wx[0, 0], wy[1, 0] - wy[0, 0])
        per_col = (wx[0, 1] - wx[0, 0], wy[0, 1] - wy[0, 0])
        ppm2 = self.ppm * self.ppm
        row = (d[0] * per_row[0] + d[1] * per_row[1]) * ppm2
        col = (d[0] * per_col[0] + d[1] * per_col[1]) * ppm2
        reach = math.hypot(half_l, half_w) * self.ppm + 2  # every pixel centre inside, and a margin
        r0, r1 = max(0, math.floor(row - reach)), min(self.size, math.ceil(row + reach) + 1)
        c0, c1 = max(0, math.floor(col - reach)), min(self.size, math.ceil(col + reach) + 1)
        if r0 >= r1 or c0 >= c1:
            return plane
        dx, dy = wx[r0:r1, c0:c1] - xy[0], wy[r0:r1, c0:c1] - xy[1]
        along, across = ca * dx + sa * dy, -sa * dx + ca * dy
        plane[r0:r1, c0:c1] = ((np.abs(along) <= half_l) & (np.abs(across) <= half_w)) * np.uint8(255)
        return plane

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
