"""Routes over a SUMO network: the edges of the shortest path, the lane to
drive on each (changing lanes where the next turn needs another one), the
junction lanes between them, and from those the dense path, the six
navigation commands, the target points and the stop lines.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import protocol as p
from ..paths import Route
from .network import Connection, Network, NetworkError

__all__ = ["STEP_M", "Plan", "RouteError", "plan"]

STEP_M = 0.5
LANE_CHANGE_M = 20.0
END_FRACTION = 0.7
"""The route ends this far along its last edge (clear of the map's edge)."""
START_M = 5.0
"""Where the ego starts on its first edge."""

_TURNS = {
    "s": p.NavCommand.GO_STRAIGHT,
    "l": p.NavCommand.TURN_LEFT,
    "L": p.NavCommand.TURN_LEFT,
    "r": p.NavCommand.TURN_RIGHT,
    "R": p.NavCommand.TURN_RIGHT,
}


class RouteError(NetworkError):
    """A route that the network cannot drive."""


@dataclass
class Plan:
    """A route and what the SUMO world needs besides it."""

    route: Route
    edges: list[str]
    """The SUMO edges, in order (the ego's route in SUMO)."""
    lane_ids: list[str]
    """``route.lanes`` values index this list."""
    stops: list[tuple[int, int]]
    """(route point of a stop line, light id), for the monitor."""
    start_lane: str
    changes: list[tuple[int, str]]
    """(route point where a lane change starts, the lane it moves into)."""


def _resample(shape: np.ndarray, step: float) -> np.ndarray:
    seg = np.linalg.norm(np.diff(shape, axis=0), axis=1)
    s = np.concatenate(([0.0], np.cumsum(seg)))
    n = max(2, int(np.ceil(s[-1] / step)) + 1)
    t = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(t, s, shape[:, 0]), np.interp(t, s, shape[:, 1])], axis=1)


def _resample_n(shape: np.ndarray, n: int) -> np.ndarray:
    seg = np.linalg.norm(np.diff(shape, axis=0), axis=1)
    s = np.concatenate(([0.0], np.cumsum(seg)))
    t = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(t, s, shape[:, 0]), np.interp(t, s, shape[:, 1])], axis=1)


def _exit_lanes(net: Network, edge: str, next_edge: str | None) -> list[str]:
    """The lanes of ``edge`` from which ``next_edge`` can be reached."""
    lanes = net.edges[edge]
    if next_edge is None:
        return lanes
    return [lane for lane in lanes if net.connections(lane, next_edge)]


def plan(net: Network, edges: list[str], *, end_fraction: float = END_FRACTION) -> Plan:
    """The route along ``edges`` (consecutive SUMO edges)."""
    if not edges:
        raise RouteError("a route needs at least one edge")
    for e in edges:
        if e not in net.edges:
            raise RouteError(f"unknown edge {e!r} in network {net.name}")
    exits = [_exit_lanes(net, e, edges[k + 1] if k + 1 < len(edges) else None) for k, e in enumerate(edges)]
    for k, allowed in enumerate(exits):
        if not allowed:
            raise RouteError(f"edge {edges[k]} does not connect to {edges[k + 1]}")
    lane_ids: list[str] = []
    index_of: dict[str, int] = {}

    def idx(lane: str) -> int:
        if lane not in index_of:
            index_of[lane] = len(lane_ids)
            lane_ids.append(lane)
        return index_of[lane]

    points: list[np.ndarray] = []
    lanes: list[np.ndarray] = []
    commands: list[np.ndarray] = []
    stops: list[tuple[int, int]] = []
    changes: list[tuple[int, str]] = []
    count = 0
    # Start in a lane that already reaches the next edge (rightmost of those).
    entry = exits[0][0]
    start_lane = entry
    for k in range(len(edges)):
        allowed = exits[k]
        shape_pts, shape_lanes, shape_cmds = _drive_edge(net, entry, allowed, idx)
        if k == 0:
            keep = _index_at(shape_pts, START_M)
            shape_pts, shape_lanes, shape_cmds = shape_pts[keep:], shape_lanes[keep:], shape_cmds[keep:]
        if k == len(edges) - 1:
            end = _index_at(shape_pts, end_fraction * net.lanes[entry].length_m)
            shape_pts, shape_lanes, shape_cmds = (
                shape_pts[: end + 1],
                shape_lanes[: end + 1],
                shape_cmds[: end + 1],
            )
        if points:
            shape_pts, shape_lanes, shape_cmds = shape_pts[1:], shape_lanes[1:], shape_cmds[1:]
        for at in np.flatnonzero(np.diff(shape_lanes) != 0) + 1:
            changes.append((count + int(at), lane_ids[int(shape_lanes[at])]))
        points.append(shape_pts)
        lanes.append(shape_lanes)
        commands.append(shape_cmds)
        count += len(shape_pts)
        if k + 1 == len(edges):
            break
        exit_lane = lane_ids[int(shape_lanes[-1])]
        conn = _pick_connection(net.connections(exit_lane, edges[k + 1]), exits[k + 1], net)
        if conn.tls is not None:
            stops.append((count - 1, net.light_id(conn.tls, conn.link)))
        via_shape = np.concatenate([net.lanes[v].shape for v in conn.via]) if conn.via else None
        if via_shape is not None and len(via_shape) >= 2:
            via_pts = _resample(via_shape, STEP_M)[1:-1]
            points.append(via_pts)
            lanes.append(np.full(len(via_pts), idx(conn.via[0])))
            command = _TURNS.get(conn.direction, p.NavCommand.GO_STRAIGHT)
            commands.append(np.full(len(via_pts), int(command)))
            count += len(via_pts)
        entry = conn.to_lane
    route = Route.build(np.concatenate(points), np.concatenate(lanes), np.concatenate(commands), STEP_M)
    return Plan(route, list(edges), lane_ids, stops, start_lane, changes)


def _index_at(points: np.ndarray, at_m: float) -> int:
    s = np.concatenate(([0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))))
    return int(min(len(points) - 1, np.searchsorted(s, at_m)))


def _pick_connection(options: list[Connection], wanted: list[str], net: Network) -> Connection:
    """A connection onto a lane that needs no change afterwards, else the nearest one."""
    for c in options:
        if c.to_lane in wanted:
            return c
    wanted_index = [net.lanes[w].index for w in wanted]
    return min(options, key=lambda c: min(abs(net.lanes[c.to_lane].index - w) for w in wanted_index))


def _drive_edge(
    net: Network, entry: str, allowed: list[str], idx
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points along one edge from lane ``entry``, changing lanes one at a
    time until in one of ``allowed``."""
    lane = net.lanes[entry]
    base = _resample(lane.shape, STEP_M)
    n = len(base)
    pts = base.copy()
    lane_idx = np.full(n, idx(entry))
    cmds = np.full(n, int(p.NavCommand.FOLLOW_LANE))
    allowed_index = sorted(net.lanes[a].index for a in allowed)
    target = min(allowed_index, key=lambda i: abs(i - lane.index))
    changes = abs(target - lane.index)
    if changes == 0:
        return pts, lane_idx, cmds
    span = int(LANE_CHANGE_M / STEP_M)
    lanes_of_edge = net.edges[lane.edge]
    start = int(0.15 * n)
    if start + changes * span >= n - 2:
        raise RouteError(
            f"edge {lane.edge} is too short for {changes} lane change(s) of {LANE_CHANGE_M:.0f} m"
        )
    current = lane
    step = 1 if target > lane.index else -1
    for c in range(changes):
        nxt = net.lanes[lanes_of_edge[current.index + step]]
        a = _resample_n(current.shape, n)
        b = _resample_n(nxt.shape, n)
        i0 = start + c * span
        t = np.linspace(0.0, 1.0, span)[:, None]
        pts[i0 : i0 + span] = (1 - t) * a[i0 : i0 + span] + t * b[i0 : i0 + span]
        pts[i0 + span :] = b[i0 + span :]
        lane_idx[i0:] = idx(nxt.id)
        cmd = p.NavCommand.CHANGE_LANE_LEFT if step > 0 else p.NavCommand.CHANGE_LANE_RIGHT
        cmds[max(0, i0 - int(10 / STEP_M)) : i0 + span] = int(cmd)
        current = nxt
    return pts, lane_idx, cmds
