"""Rasters of a layout's static map: road surface, lane markings, stop
lines, at any resolution. The same rasters are the ground texture of the
MuJoCo scene (at :data:`TEXTURE_PX_PER_M`) and the static channels of the
bird's-eye view (at 5 px/m).
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .layout import LANE_WIDTH_M, Layout

__all__ = ["StaticMap", "rasterise", "write_png"]

TEXTURE_PX_PER_M = 8.0


@dataclass
class StaticMap:
    """Boolean masks over the layout's bounds, row 0 at max y (image order)."""

    px_per_m: float
    origin: tuple[float, float]
    """World (x, y) of pixel (row 0, col 0)'s corner: (min x, max y)."""
    road: np.ndarray
    sidewalk: np.ndarray
    solid: np.ndarray
    """Solid lines: road centre and edges."""
    dashed: np.ndarray
    """Dashed lines between lanes of one direction."""
    stop: np.ndarray

    @property
    def markings(self) -> np.ndarray:
        return self.solid | self.dashed | self.stop

    def pixel(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(rows, cols) of world points [..., 2] (may be out of range)."""
        col = np.floor((xy[..., 0] - self.origin[0]) * self.px_per_m).astype(np.int64)
        row = np.floor((self.origin[1] - xy[..., 1]) * self.px_per_m).astype(np.int64)
        return row, col


def _stamp(mask: np.ndarray, m: StaticMap, points: np.ndarray, radius_m: float) -> None:
    """Sets every pixel within radius_m of any of the points."""
    r = max(0.5, radius_m * m.px_per_m)
    k = int(np.ceil(r))
    dy, dx = np.mgrid[-k : k + 1, -k : k + 1]
    keep = dy**2 + dx**2 <= r * r
    dy, dx = dy[keep], dx[keep]
    rows, cols = m.pixel(points)
    h, w = mask.shape
    for start in range(0, len(rows), 4096):
        rr = (rows[start : start + 4096, None] + dy[None, :]).ravel()
        cc = (cols[start : start + 4096, None] + dx[None, :]).ravel()
        ok = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
        mask[rr[ok], cc[ok]] = True


def _densify(points: np.ndarray, step_m: float) -> np.ndarray:
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.concatenate(([0.0], np.cumsum(seg)))
    grid = np.arange(0.0, s[-1] + 1e-9, step_m)
    return np.stack([np.interp(grid, s, points[:, 0]), np.interp(grid, s, points[:, 1])], axis=1)


def _side(points: np.ndarray, distance: float) -> np.ndarray:
    d = np.gradient(points, axis=0)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return points + np.stack([d[:, 1], -d[:, 0]], axis=1) * distance


def rasterise(layout: Layout, px_per_m: float) -> StaticMap:
    """The static map of a layout."""
    x0, y0, x1, y1 = layout.bounds
    w, h = int(np.ceil((x1 - x0) * px_per_m)), int(np.ceil((y1 - y0) * px_per_m))
    blank = lambda: np.zeros((h, w), dtype=bool)  # noqa: E731
    m = StaticMap(px_per_m, (x0, y1), blank(), blank(), blank(), blank(), blank())
    fine = 0.5 / px_per_m
    half = LANE_WIDTH_M / 2
    for lane in layout.lanes:
        centre = _densify(lane.points, fine * 2)
        _stamp(m.road, m, centre, half + 0.05)
        if lane.index < 0:
            continue
        outer = lane.right is None
        if outer:
            _stamp(m.sidewalk, m, _densify(_side(lane.points, half + 1.75), fine * 2), 1.6)
            _stamp(m.solid, m, _densify(_side(lane.points, half - 0.3), fine), 0.08)
        if lane.index == 0:
            _stamp(m.solid, m, _densify(_side(lane.points, -half + 0.1), fine), 0.08)
        if lane.left is not None:
            line = _densify(_side(lane.points, -half), fine)
            s = np.arange(len(line)) * fine
            _stamp(m.dashed, m, line[(s % 6.0) < 3.0], 0.07)
    for light in layout.lights:
        _stamp(m.stop, m, _densify(light.stop_line, fine), 0.2)
    m.sidewalk &= ~m.road
    return m


def write_png(path: Path, rgb: np.ndarray) -> None:
    """A minimal PNG writer (8-bit RGB), so the scene needs no imaging library."""
    h, w, _ = rgb.shape
    raw = np.concatenate([np.zeros((h, 1), np.uint8), rgb.reshape(h, w * 3)], axis=1).tobytes()

    def chunk(tag: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 1)) + chunk(b"IEND", b"")
    tmp = path.with_suffix(".partial")
    tmp.write_bytes(png)
    tmp.replace(path)
