"""Road layouts: a small JSON description -> a lane graph.

A layout is a set of nodes (junctions or road ends) and two-way roads
between them, straight or bent through a ``via`` point. Traffic drives on
the right. From that the layout builds:

* **lanes**: directed centre lines sampled every :data:`STEP_M` metres, with
  their road, their index from the road's centre (0 = next to the centre
  line) and the lanes beside them (for lane changes);
* **connectors**: short lanes through each junction from every incoming
  lane to the outgoing lanes of the other roads, each labelled with the
  navigation command that takes it (turn left / right, go straight);
* **stop lines** and **traffic lights** at the entry of signalled junctions.

The built-in layouts (``straight``, ``curve``, ``intersection``, ``town``)
are functions of this module; a user layout is a JSON file with the same
fields (see :func:`parse`).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import protocol as p

__all__ = [
    "LANE_WIDTH_M",
    "STEP_M",
    "Lane",
    "Layout",
    "LayoutError",
    "Light",
    "builtin",
    "load",
    "parse",
]

LANE_WIDTH_M = 3.5
STEP_M = 0.5
JUNCTION_CLEARANCE_M = 9.0
"""Roads stop this far from a junction's centre; connectors fill the gap."""


class LayoutError(ValueError):
    """A layout description that cannot be built, with the field at fault."""


@dataclass
class Lane:
    """One directed lane (or junction connector) of the graph."""

    id: int
    points: np.ndarray
    """Centre line, [n, 2] in the world frame, metres, every ``STEP_M``."""
    road: str
    index: int
    """0 next to the road's centre line, increasing outwards; -1 for connectors."""
    successors: list[int] = field(default_factory=list)
    left: int | None = None
    """The lane beside it to the left, same direction (for a lane change)."""
    right: int | None = None
    command: p.NavCommand = p.NavCommand.FOLLOW_LANE
    """The command that leads onto this lane (turns for connectors)."""
    light: int | None = None
    """The traffic light at the end of this lane, if any."""
    speed_limit_mps: float = 10.0

    @property
    def length_m(self) -> float:
        return float(np.sum(np.linalg.norm(np.diff(self.points, axis=0), axis=1)))

    @property
    def headings(self) -> np.ndarray:
        d = np.gradient(self.points, axis=0)
        return np.arctan2(d[:, 1], d[:, 0])


@dataclass
class Light:
    """A traffic light controlling the lanes that enter a junction from one road."""

    id: int
    junction: str
    group: int
    """Lights of one group are green together (0: one axis, 1: the other)."""
    stop_line: np.ndarray
    """[2, 2] segment across the controlled lanes at their ends."""
    position: np.ndarray
    """Where the signal head stands (right of the road), [2]."""
    heading: float
    """Direction of the traffic it controls, radians."""


@dataclass
class Layout:
    """A built road network."""

    name: str
    lanes: list[Lane]
    lights: list[Light]
    nodes: dict[str, np.ndarray]
    junctions: set[str]
    bounds: tuple[float, float, float, float]
    """min x, min y, max x, max y of everything, with a margin."""

    def lane(self, lane_id: int) -> Lane:
        return self.lanes[lane_id]

    def road_lanes(self) -> list[Lane]:
        return [lane for lane in self.lanes if lane.index >= 0]


def _bezier(a: np.ndarray, c: np.ndarray, b: np.ndarray) -> np.ndarray:
    """A quadratic Bezier from a to b through control c, resampled every STEP_M."""
    t = np.linspace(0.0, 1.0, 200)[:, None]
    dense = (1 - t) ** 2 * a + 2 * (1 - t) * t * c + t**2 * b
    return _resample(dense)


def _resample(points: np.ndarray) -> np.ndarray:
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.concatenate(([0.0], np.cumsum(seg)))
    n = max(2, round(float(s[-1]) / STEP_M) + 1)
    grid = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(grid, s, points[:, 0]), np.interp(grid, s, points[:, 1])], axis=1)


def _offset(points: np.ndarray, distance: float) -> np.ndarray:
    """The polyline moved `distance` to its right."""
    d = np.gradient(points, axis=0)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    right = np.stack([d[:, 1], -d[:, 0]], axis=1)
    return points + right * distance


def _heading_change(a: float, b: float) -> float:
    return (b - a + math.pi) % (2 * math.pi) - math.pi


def _field(obj: dict, key: str, where: str, kind: type | tuple[type, ...]) -> Any:
    if key not in obj:
        raise LayoutError(f"{where}: missing field {key!r}")
    value = obj[key]
    if not isinstance(value, kind) or (isinstance(value, bool) and kind is not bool):
        raise LayoutError(f"{where}.{key}: expected {kind}, got {value!r}")
    return value


def _point(value: Any, where: str) -> np.ndarray:
    if (
        not isinstance(value, list)
        or len(value) != 2
        or not all(isinstance(v, int | float) and math.isfinite(v) for v in value)
    ):
        raise LayoutError(f"{where}: expected [x, y] in metres, got {value!r}")
    return np.array(value, dtype=float)


def parse(desc: dict[str, Any]) -> Layout:
    """Builds a layout from its description.

    ``{"name": str, "nodes": [{"id", "pos": [x, y], "signal": bool}],
    "roads": [{"from", "to", "lanes": int, "via": [x, y] (optional),
    "speed_limit_mps": float (optional)}]}``. A node with three or more
    roads is a junction; ``signal`` puts traffic lights on it.
    """
    if not isinstance(desc, dict):
        raise LayoutError("a layout is a JSON object with 'name', 'nodes' and 'roads'")
    name = _field(desc, "name", "layout", str)
    nodes: dict[str, np.ndarray] = {}
    signals: set[str] = set()
    for i, node in enumerate(_field(desc, "nodes", "layout", list)):
        where = f"nodes[{i}]"
        if not isinstance(node, dict):
            raise LayoutError(f"{where}: expected an object")
        node_id = _field(node, "id", where, str)
        if node_id in nodes:
            raise LayoutError(f"{where}: duplicate node id {node_id!r}")
        nodes[node_id] = _point(node.get("pos"), f"{where}.pos")
        if node.get("signal", False):
            signals.add(node_id)
    roads = _field(desc, "roads", "layout", list)
    if not roads:
        raise LayoutError("layout: no roads")
    degree: dict[str, int] = dict.fromkeys(nodes, 0)
    parsed_roads = []
    for i, road in enumerate(roads):
        where = f"roads[{i}]"
        if not isinstance(road, dict):
            raise LayoutError(f"{where}: expected an object")
        a, b = _field(road, "from", where, str), _field(road, "to", where, str)
        for end in (a, b):
            if end not in nodes:
                raise LayoutError(f"{where}: unknown node {end!r}; nodes are {sorted(nodes)}")
        if a == b:
            raise LayoutError(f"{where}: a road needs two different nodes")
        lanes = road.get("lanes", 1)
        if not isinstance(lanes, int) or not 1 <= lanes <= 3:
            raise LayoutError(f"{where}.lanes: 1 to 3 lanes per direction, got {lanes!r}")
        via = _point(road["via"], f"{where}.via") if "via" in road else None
        limit = road.get("speed_limit_mps", 10.0)
        if not isinstance(limit, int | float) or not 1.0 <= limit <= 30.0:
            raise LayoutError(f"{where}.speed_limit_mps: expected 1 to 30, got {limit!r}")
        degree[a] += 1
        degree[b] += 1
        parsed_roads.append((f"r{i}", a, b, lanes, via, float(limit)))
    junctions = {n for n, d in degree.items() if d >= 3}
    for n in signals - junctions:
        raise LayoutError(f"node {n!r} has a signal but is not a junction (it has {degree[n]} roads)")
    # A node where two roads meet at an angle is a corner: it gets a curved
    # connector like a junction, but driving through it is following the lane.
    leaving: dict[str, list[np.ndarray]] = {n: [] for n in nodes}
    for _, a, b, _, via, _ in parsed_roads:
        leaving[a].append((via if via is not None else nodes[b]) - nodes[a])
        leaving[b].append((via if via is not None else nodes[a]) - nodes[b])
    corners = set()
    for n, dirs in leaving.items():
        if len(dirs) == 2:
            cos = float(np.dot(dirs[0], dirs[1]) / (np.linalg.norm(dirs[0]) * np.linalg.norm(dirs[1])))
            if cos > -math.cos(math.radians(30)):
                corners.add(n)
    return _build(name, nodes, junctions, corners, signals, parsed_roads)


def _build(name, nodes, junctions, corners, signals, roads) -> Layout:
    lanes: list[Lane] = []
    # For each node: (lane id, direction at the node) of lanes ending / starting there.
    incoming: dict[str, list[tuple[int, float]]] = {n: [] for n in nodes}
    outgoing: dict[str, list[tuple[int, float]]] = {n: [] for n in nodes}
    for road_id, a, b, n_lanes, via, limit in roads:
        pa, pb = nodes[a], nodes[b]
        control = via if via is not None else (pa + pb) / 2
        centre = _bezier(pa, control, pb)
        # Trim at junctions so that connectors can turn.
        s = np.concatenate(([0.0], np.cumsum(np.linalg.norm(np.diff(centre, axis=0), axis=1))))
        lo = JUNCTION_CLEARANCE_M if a in junctions | corners else 0.0
        hi = s[-1] - (JUNCTION_CLEARANCE_M if b in junctions | corners else 0.0)
        if hi - lo < 4 * STEP_M:
            raise LayoutError(f"road {a} -> {b} is too short ({s[-1]:.1f} m) for its junctions")
        centre = _resample(centre[(s >= lo) & (s <= hi)])
        for direction, (start, end) in enumerate(((a, b), (b, a))):
            line = centre if direction == 0 else centre[::-1].copy()
            ids = []
            for k in range(n_lanes):
                lane = Lane(
                    len(lanes),
                    _offset(line, LANE_WIDTH_M * (k + 0.5)),
                    road_id,
                    k,
                    speed_limit_mps=limit,
                )
                lanes.append(lane)
                ids.append(lane.id)
            for k, lane_id in enumerate(ids):
                lanes[lane_id].left = ids[k - 1] if k > 0 else None
                lanes[lane_id].right = ids[k + 1] if k + 1 < n_lanes else None
            h = lanes[ids[0]].headings
            for lane_id in ids:
                incoming[end].append((lane_id, float(h[-1])))
                outgoing[start].append((lane_id, float(h[0])))
    lights: list[Light] = []
    for node in nodes:
        if node in junctions or node in corners:
            _connect_junction(node, node in signals, node in corners, lanes, incoming, outgoing, lights)
        else:
            # A bend or a road end: continue each lane onto the matching lane of the next road.
            for lane_id, _h in incoming[node]:
                lane = lanes[lane_id]
                for out_id, _ in outgoing[node]:
                    out = lanes[out_id]
                    if out.road != lane.road and out.index == lane.index:
                        bridge = _bezier(
                            lane.points[-1], (lane.points[-1] + out.points[0]) / 2, out.points[0]
                        )
                        if len(bridge) > 2:
                            conn = Lane(len(lanes), bridge, f"{node}:link", -1, [out_id])
                            lanes.append(conn)
                            lane.successors.append(conn.id)
                        else:
                            lane.successors.append(out_id)
    every = np.concatenate([lane.points for lane in lanes])
    margin = 40.0
    bounds = (
        float(every[:, 0].min() - margin),
        float(every[:, 1].min() - margin),
        float(every[:, 0].max() + margin),
        float(every[:, 1].max() + margin),
    )
    return Layout(name, lanes, lights, dict(nodes), set(junctions), bounds)


def _connect_junction(node, signal, corner, lanes, incoming, outgoing, lights) -> None:
    arms: dict[str, list[int]] = {}
    for lane_id, _ in incoming[node]:
        arms.setdefault(lanes[lane_id].road, []).append(lane_id)
    # Signal groups: arms whose direction is closer to the first arm's axis share a phase.
    axis = None
    for road, lane_ids in arms.items():
        ordered = sorted(lane_ids, key=lambda i: lanes[i].index)
        heading_in = float(lanes[ordered[0]].headings[-1])
        if axis is None:
            axis = heading_in
        light_id = None
        if signal:
            group = 0 if abs(math.cos(heading_in - axis)) > 0.5 else 1
            ends = np.array([lanes[i].points[-1] for i in ordered])
            d = np.array([math.cos(heading_in), math.sin(heading_in)])
            right = np.array([d[1], -d[0]])
            half = LANE_WIDTH_M / 2
            stop_line = np.stack([ends[0] - right * half, ends[-1] + right * half])
            light_id = len(lights)
            lights.append(
                Light(light_id, node, group, stop_line, ends[-1] + right * (half + 1.2) + d * 1.0, heading_in)
            )
        for lane_id in ordered:
            lane = lanes[lane_id]
            lane.light = light_id
            for out_id, heading_out in outgoing[node]:
                out = lanes[out_id]
                if out.road == road or out.index != lane.index:
                    continue
                turn = _heading_change(heading_in, heading_out)
                if corner:
                    command = p.NavCommand.FOLLOW_LANE
                elif abs(turn) < math.radians(30):
                    command = p.NavCommand.GO_STRAIGHT
                elif turn > 0:
                    command = p.NavCommand.TURN_LEFT
                else:
                    command = p.NavCommand.TURN_RIGHT
                # Turns only from the outermost lane (right) or innermost (left).
                n_lanes = sum(1 for i in arms[road])
                if abs(turn) > math.radians(150):
                    continue  # no U-turns
                if command == p.NavCommand.TURN_RIGHT and lane.index != n_lanes - 1:
                    continue
                if command == p.NavCommand.TURN_LEFT and lane.index != 0:
                    continue
                a, b = lane.points[-1], out.points[0]
                da = np.array([math.cos(heading_in), math.sin(heading_in)])
                db = np.array([math.cos(heading_out), math.sin(heading_out)])
                control = _intersect(a, da, b, db)
                if control is None:
                    control = (a + b) / 2
                conn = Lane(
                    len(lanes),
                    _bezier(a, control, b),
                    f"{node}:corner" if corner else f"{node}:junction",
                    -1,
                    [out_id],
                    command=command,
                    speed_limit_mps=min(
                        lane.speed_limit_mps, 10.0 if command == p.NavCommand.GO_STRAIGHT else 6.0
                    ),
                )
                lanes.append(conn)
                lane.successors.append(conn.id)


def _intersect(a: np.ndarray, da: np.ndarray, b: np.ndarray, db: np.ndarray) -> np.ndarray | None:
    m = np.array([[da[0], -db[0]], [da[1], -db[1]]])
    if abs(np.linalg.det(m)) < 1e-6:
        return None
    t = np.linalg.solve(m, b - a)
    return a + da * t[0]


# --- built-in layouts ---------------------------------------------------------


def _straight() -> dict[str, Any]:
    return {
        "name": "straight",
        "nodes": [{"id": "a", "pos": [0, 0]}, {"id": "b", "pos": [300, 0]}],
        "roads": [{"from": "a", "to": "b", "lanes": 2}],
    }


def _curve() -> dict[str, Any]:
    return {
        "name": "curve",
        "nodes": [{"id": "a", "pos": [0, 0]}, {"id": "b", "pos": [80, 0]}, {"id": "c", "pos": [150, 90]}],
        "roads": [
            {"from": "a", "to": "b", "lanes": 1},
            {"from": "b", "to": "c", "lanes": 1, "via": [150, 0]},
        ],
    }


def _intersection() -> dict[str, Any]:
    arms = {"n": [0, 110], "s": [0, -110], "e": [110, 0], "w": [-110, 0]}
    return {
        "name": "intersection",
        "nodes": [{"id": "x", "pos": [0, 0], "signal": True}]
        + [{"id": k, "pos": v} for k, v in arms.items()],
        "roads": [{"from": k, "to": "x", "lanes": 1} for k in arms],
    }


def _tjunction() -> dict[str, Any]:
    """A signalled T-junction: the bar runs west-east, the stem comes from the
    south; the bar's two arms share a phase, the stem has the other (the
    test town's two junctions are T-junctions of this kind)."""
    arms = {"w": [-110, 0], "e": [110, 0], "s": [0, -110]}
    return {
        "name": "tjunction",
        "nodes": [{"id": "x", "pos": [0, 0], "signal": True}]
        + [{"id": k, "pos": v} for k, v in arms.items()],
        "roads": [{"from": k, "to": "x", "lanes": 1} for k in arms],
    }


def _town() -> dict[str, Any]:
    spacing = 90
    nodes, roads = [], []
    for i in range(3):
        for j in range(3):
            nodes.append({"id": f"j{i}{j}", "pos": [i * spacing, j * spacing], "signal": (i, j) == (1, 1)})
    for i in range(3):
        for j in range(3):
            if i + 1 < 3:
                roads.append({"from": f"j{i}{j}", "to": f"j{i + 1}{j}", "lanes": 1})
            if j + 1 < 3:
                roads.append({"from": f"j{i}{j}", "to": f"j{i}{j + 1}", "lanes": 1})
    # Arms out of the grid so that the corners are junctions too.
    for k, (pos, to) in enumerate(
        (
            ([-70, 0], "j00"),
            ([2 * spacing + 70, 2 * spacing], "j22"),
            ([0, 2 * spacing + 70], "j02"),
            ([2 * spacing, -70], "j20"),
        )
    ):
        nodes.append({"id": f"end{k}", "pos": pos})
        roads.append({"from": f"end{k}", "to": to, "lanes": 1})
    return {"name": "town", "nodes": nodes, "roads": roads}


def _town2() -> dict[str, Any]:
    """The test split's layout: a 3x2 grid with two curved sides, used by no other split."""
    pos = {"t0": [0, 0], "t1": [110, 0], "t2": [220, 0], "t3": [0, 85], "t4": [110, 85], "t5": [220, 85]}
    roads = [
        ("t0", "t1", None),
        ("t1", "t2", None),
        ("t3", "t4", None),
        ("t4", "t5", None),
        ("t1", "t4", None),
    ]
    roads += [("t0", "t3", [-30, 42]), ("t2", "t5", [250, 42])]
    return {
        "name": "town2",
        "nodes": [{"id": k, "pos": v, "signal": k in ("t1", "t4")} for k, v in pos.items()],
        "roads": [{"from": a, "to": b, **({"via": v} if v else {})} for a, b, v in roads],
    }


BUILTIN = {
    "straight": _straight,
    "curve": _curve,
    "intersection": _intersection,
    "tjunction": _tjunction,
    "town": _town,
    "town2": _town2,
}


def builtin(name: str) -> dict[str, Any]:
    """The description of a built-in layout."""
    if name not in BUILTIN:
        raise LayoutError(f"no built-in layout {name!r}; built-in: {', '.join(sorted(BUILTIN))}")
    return BUILTIN[name]()


def load(name_or_path: str) -> Layout:
    """A built-in layout by name, or a JSON file."""
    if name_or_path in BUILTIN:
        return parse(builtin(name_or_path))
    path = Path(name_or_path)
    if not path.is_file():
        raise LayoutError(
            f"{name_or_path!r} is neither a built-in layout ({', '.join(sorted(BUILTIN))}) nor a file"
        )
    try:
        desc = json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise LayoutError(f"{path}: not JSON: {err}") from err
    return parse(desc)
