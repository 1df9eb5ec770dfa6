"""Routes over a layout's lane graph (the :class:`~detrive_sim.paths.Route`
every adapter uses), and the stop lines along them.

A route is written as the nodes it passes (``["end0", "j00", "j10"]``), the
lane it starts in, and optional lane changes (``{"at_m": 80, "to":
"left"}``), so scenario files stay readable and routes deterministic.
"""

from __future__ import annotations

import numpy as np

from .. import protocol as p
from ..paths import Route
from .layout import STEP_M, Layout

__all__ = ["Route", "RouteError", "plan", "stops"]

LANE_CHANGE_M = 20.0


class RouteError(ValueError):
    """A route that the layout cannot drive."""


def _lane_between(layout: Layout, a: str, b: str, index: int) -> int:
    """The lane of the road from node a to node b with that index."""
    candidates = [
        lane
        for lane in layout.road_lanes()
        if np.linalg.norm(lane.points[0] - layout.nodes[a]) < 15
        and np.linalg.norm(lane.points[-1] - layout.nodes[b]) < 15
    ]
    if not candidates:
        # Roads end short of junctions; match by direction and nearest ends instead.
        def score(lane):
            return np.linalg.norm(lane.points[0] - layout.nodes[a]) + np.linalg.norm(
                lane.points[-1] - layout.nodes[b]
            )

        road_lanes = sorted(layout.road_lanes(), key=score)
        best = [lane for lane in road_lanes if score(lane) < score(road_lanes[0]) + 1.0]
        if not best or score(best[0]) > 40:
            raise RouteError(f"no road from {a!r} to {b!r} in layout {layout.name!r}")
        candidates = best
    for lane in candidates:
        if lane.index == index:
            return lane.id
    raise RouteError(
        f"road {a} -> {b} has no lane {index} (lanes: {sorted(lane.index for lane in candidates)})"
    )


def plan(layout: Layout, nodes: list[str], *, lane: int = 0, changes: list[dict] | None = None) -> Route:
    """Plans a route through ``nodes`` starting in lane ``lane`` of the first road."""
    if len(nodes) < 2:
        raise RouteError("a route needs at least two nodes")
    for n in nodes:
        if n not in layout.nodes:
            raise RouteError(f"unknown node {n!r}; layout {layout.name!r} has {sorted(layout.nodes)}")
    changes = sorted(changes or [], key=lambda c: c["at_m"])
    points: list[np.ndarray] = []
    lanes: list[np.ndarray] = []
    commands: list[np.ndarray] = []
    index = lane
    for k in range(len(nodes) - 1):
        lane_id = _lane_between(layout, nodes[k], nodes[k + 1], index)
        road = layout.lane(lane_id)
        if points:
            # Through the junction (or bend) from the previous road's lane onto this one.
            prev = int(lanes[-1][-1])
            link = _link(layout, prev, lane_id)
            if link is None:
                raise RouteError(
                    f"no connection from {nodes[k - 1]}->{nodes[k]} onto {nodes[k]}->{nodes[k + 1]}"
                )
            if link != lane_id:
                conn = layout.lane(link)
                points.append(conn.points[1:-1])
                lanes.append(np.full(len(conn.points) - 2, link))
                commands.append(np.full(len(conn.points) - 2, int(conn.command)))
        points.append(road.points)
        lanes.append(np.full(len(road.points), lane_id))
        commands.append(np.full(len(road.points), int(p.NavCommand.FOLLOW_LANE)))
    route_points = np.concatenate(points)
    route_lanes = np.concatenate(lanes)
    route_commands = np.concatenate(commands)
    seg = np.linalg.norm(np.diff(route_points, axis=0), axis=1)
    s = np.concatenate(([0.0], np.cumsum(seg)))
    for change in changes:
        route_points, route_lanes, route_commands = _change_lane(
            layout, route_points, route_lanes, route_commands, s, change
        )
    return Route.build(route_points, route_lanes, route_commands, STEP_M)


def stops(layout: Layout, route: Route) -> list[tuple[int, int]]:
    """The stop line of each signalled lane on the route (its last route
    point) and the light that guards it."""
    out = []
    lanes = route.lanes
    for i in range(len(lanes) - 1):
        lane = layout.lane(int(lanes[i]))
        if lane.light is not None and lanes[i + 1] != lanes[i]:
            out.append((i, lane.light))
    return out


def _link(layout: Layout, from_lane: int, to_lane: int) -> int | None:
    """The connector from one lane onto another (or the lane itself if it follows directly)."""
    for succ in layout.lane(from_lane).successors:
        if succ == to_lane:
            return succ
        if to_lane in layout.lane(succ).successors:
            return succ
    return None


def _change_lane(layout, points, lanes, commands, s, change):
    at = float(change.get("at_m", -1))
    side = change.get("to")
    if side not in ("left", "right") or not 0 <= at < s[-1] - LANE_CHANGE_M:
        raise RouteError(f"lane change {change!r}: need 'to' left|right and 'at_m' within the route")
    i0 = int(np.searchsorted(s, at))
    lane = layout.lane(int(lanes[i0]))
    other_id = lane.left if side == "left" else lane.right
    if other_id is None:
        raise RouteError(f"lane change {side} at {at:.0f} m: lane {lane.id} has no lane to its {side}")
    other = layout.lane(other_id)
    # Lanes of one road share their point count: index i on one is beside index i on the other.
    start = i0
    while start > 0 and layout.lane(int(lanes[start - 1])).road == lane.road:
        start -= 1
    n = int(LANE_CHANGE_M / STEP_M)
    end_on_lane = start + len(lane.points)
    if i0 + n >= end_on_lane:
        raise RouteError(f"lane change at {at:.0f} m does not fit before the end of its road")
    points = points.copy()
    lanes = lanes.copy()
    commands = commands.copy()
    t = np.linspace(0.0, 1.0, n)[:, None]
    local = np.arange(i0 - start, i0 - start + n)
    points[i0 : i0 + n] = (1 - t) * lane.points[local] + t * other.points[local]
    points[i0 + n : end_on_lane] = other.points[i0 + n - start :]
    lanes[i0:end_on_lane] = other_id
    cmd = p.NavCommand.CHANGE_LANE_LEFT if side == "left" else p.NavCommand.CHANGE_LANE_RIGHT
    commands[max(0, i0 - int(10 / STEP_M)) : i0 + n] = int(cmd)
    # What follows on the old lane's successors must continue from the new one.
    rest = end_on_lane
    if rest < len(lanes) and layout.lane(int(lanes[rest])).index < 0:
        raise RouteError("a lane change right before a junction is not supported; change earlier")
    return points, lanes, commands
