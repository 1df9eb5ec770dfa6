"""SUMO road networks: generated with ``netgenerate`` (signalled grids,
multi-lane arterials) or loaded from any ``.net.xml``, read with sumolib
into what the adapter needs: lane shapes, the connections between lanes
(with the junction lanes they drive through and their signal), junction
outlines, and the traffic lights.

Generated networks are cached by their parameters under
``$XDG_CACHE_HOME/detrive/sumo`` (``~/.cache`` by default); writing is
atomic, so parallel runs share the cache safely.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["GENERATED", "Connection", "Lane", "Network", "NetworkError", "generate", "load"]


class NetworkError(ValueError):
    """A network that cannot be generated or read."""


GENERATED: dict[str, list[str]] = {
    # A 3x3 grid of signalled junctions, two lanes each way, 100 m blocks.
    "grid3": ["--grid", "--grid.number", "3", "--grid.length", "100", "--default.lanenumber", "2"],
    # A 4x4 grid with 120 m blocks: the held-out network of the test split.
    "grid4": ["--grid", "--grid.number", "4", "--grid.length", "120", "--default.lanenumber", "2"],
    # A corridor: five junctions along three-lane arterials, 150 m apart.
    "arterial": [
        "--grid",
        "--grid.x-number", "5",
        "--grid.y-number", "2",
        "--grid.x-length", "150",
        "--grid.y-length", "120",
        "--default.lanenumber", "3",
    ],
}  # fmt: skip
_COMMON = [
    "--default-junction-type", "traffic_light",
    # Every approach has its own green: no movement has to yield under green.
    "--tls.layout", "incoming",
    "--tls.green.time", "10",
    "--tls.yellow.time", "3",
    "--no-turnarounds", "true",
    "--grid.attach-length", "60",
    "--default.speed", "13.89",
    "--no-warnings",
]  # fmt: skip


@dataclass
class Connection:
    """From the end of one lane, through a junction, onto another lane."""

    to_lane: str
    direction: str
    """SUMO's: ``s`` straight, ``l`` left, ``r`` right, ``t`` turn around, ..."""
    via: list[str]
    """The junction's internal lanes driven through, in order."""
    tls: str | None
    link: int
    """Index into the traffic light's state string (-1 without one)."""


@dataclass
class Lane:
    id: str
    edge: str
    index: int
    """0 is the rightmost lane."""
    shape: np.ndarray
    """[n, 2] centre line, metres."""
    width_m: float
    speed_mps: float
    internal: bool
    connections: list[Connection] = field(default_factory=list)

    @property
    def length_m(self) -> float:
        return float(np.linalg.norm(np.diff(self.shape, axis=0), axis=1).sum())


@dataclass
class Network:
    name: str
    path: Path
    lanes: dict[str, Lane] = field(repr=False)
    edges: dict[str, list[str]] = field(repr=False)
    """Normal (not internal) edges and their lanes, index order."""
    edge_nodes: dict[str, tuple[str, str]] = field(repr=False)
    junctions: dict[str, np.ndarray] = field(repr=False)
    """Outline of each junction, [n, 2]."""
    lights: list[tuple[str, int]] = field(repr=False)
    """Every (traffic light, link index); a light id on the protocol is its position here."""
    bounds: tuple[float, float, float, float]
    """min x, min y, max x, max y."""
    _sumolib_net: object = field(default=None, repr=False)

    def light_id(self, tls: str, link: int) -> int:
        return self._light_index[(tls, link)]

    def __post_init__(self) -> None:
        self._light_index = {key: i for i, key in enumerate(self.lights)}
        self._feeds: dict[str, set[str]] = {}
        for lane in self.lanes.values():
            for c in lane.connections:
                self._feeds.setdefault(c.to_lane, set()).update(c.via)

    def feeds(self, lane: str) -> set[str]:
        """The junction lanes that lead into ``lane``."""
        return self._feeds.get(lane, set())

    def shortest_path(self, start: str, end: str) -> list[str]:
        net = self._sumolib_net
        for edge in (start, end):
            if not net.hasEdge(edge):  # type: ignore[attr-defined]
                raise NetworkError(f"unknown edge {edge!r} in {self.name}")
        path, _cost = net.getShortestPath(net.getEdge(start), net.getEdge(end))  # type: ignore[attr-defined]
        if not path:
            raise NetworkError(f"no route from edge {start!r} to edge {end!r} in {self.name}")
        return [e.getID() for e in path]

    def connections(self, lane: str, to_edge: str) -> list[Connection]:
        return [c for c in self.lanes[lane].connections if self.lanes[c.to_lane].edge == to_edge]

    def is_fringe(self, edge: str) -> bool:
        """An edge that enters from or leaves to a dead end of the map."""
        net = self._sumolib_net
        e = net.getEdge(edge)  # type: ignore[attr-defined]
        return not e.getIncoming() or not e.getOutgoing()


def _cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "detrive" / "sumo"


def _tool(name: str) -> str:
    found = shutil.which(name)
    if found:
        return found
    import sumo  # the eclipse-sumo wheel ships the binaries

    path = Path(sumo.SUMO_HOME) / "bin" / name
    if not path.exists():
        raise NetworkError(f"{name} not found (install eclipse-sumo)")
    return str(path)


def generate(name: str) -> Path:
    """The ``.net.xml`` of a generated network, from the cache or built now."""
    if name not in GENERATED:
        raise NetworkError(f"unknown network {name!r}; generated ones: {', '.join(GENERATED)}, or a .net.xml")
    args = GENERATED[name] + _COMMON
    digest = hashlib.sha256(" ".join(args).encode()).hexdigest()[:12]
    out = _cache_dir() / f"{name}-{digest}.net.xml"
    if out.exists():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out.parent) as tmp:
        tmp_net = Path(tmp) / out.name
        done = subprocess.run(
            [_tool("netgenerate"), *args, "-o", str(tmp_net)], capture_output=True, text=True, check=False
        )
        if done.returncode != 0:
            raise NetworkError(f"netgenerate failed for {name}: {done.stderr.strip()}")
        os.replace(tmp_net, out)
    return out


def load(spec: str) -> Network:
    """A generated network by name, or a ``.net.xml`` path."""
    import sumolib

    path = generate(spec) if spec in GENERATED else Path(spec)
    if not path.exists():
        raise NetworkError(f"{spec}: no such network file, and not one of {', '.join(GENERATED)}")
    try:
        net = sumolib.net.readNet(str(path), withInternal=True)
    except Exception as e:  # sumolib raises whatever its XML parser raises
        raise NetworkError(f"{path}: not a SUMO network: {e}") from None
    lanes: dict[str, Lane] = {}
    edges: dict[str, list[str]] = {}
    edge_nodes: dict[str, tuple[str, str]] = {}
    for edge in net.getEdges(withInternal=True):
        internal = edge.getFunction() == "internal"
        ids = []
        for lane in edge.getLanes():
            lanes[lane.getID()] = Lane(
                lane.getID(),
                edge.getID(),
                lane.getIndex(),
                np.asarray(lane.getShape(), dtype=np.float64)[:, :2],
                float(lane.getWidth()),
                float(lane.getSpeed()),
                internal,
            )
            ids.append(lane.getID())
        if not internal and edge.getFunction() == "":
            edges[edge.getID()] = ids
            edge_nodes[edge.getID()] = (edge.getFromNode().getID(), edge.getToNode().getID())
    lights: list[tuple[str, int]] = []
    for lane_id in list(lanes):
        if lanes[lane_id].internal:
            continue
        for c in net.getLane(lane_id).getOutgoing():
            via: list[str] = []
            v = c.getViaLaneID()
            while v:
                via.append(v)
                nxt = [o for o in net.getLane(v).getOutgoing()]
                v = nxt[0].getViaLaneID() if nxt and nxt[0].getViaLaneID() else ""
            tls = c.getTLSID() or None
            link = c.getTLLinkIndex() if tls else -1
            if tls is not None and (tls, link) not in lights:
                lights.append((tls, link))
            lanes[lane_id].connections.append(
                Connection(c.getToLane().getID(), c.getDirection(), via, tls, link)
            )
    junctions = {
        n.getID(): np.asarray(n.getShape(), dtype=np.float64)[:, :2]
        for n in net.getNodes()
        if len(n.getShape()) >= 3
    }
    (x0, y0), (x1, y1) = net.getBBoxXY()
    return Network(
        spec if spec in GENERATED else path.stem,
        path,
        lanes,
        edges,
        edge_nodes,
        junctions,
        sorted(lights),
        (float(x0), float(y0), float(x1), float(y1)),
        net,
    )
