"""A SUMO scenario as a stepped world: SUMO (libsumo in this process, or
a ``sumo`` process through traci) runs the city traffic and the signals;
each ego vehicle is integrated here with a kinematic bicycle model from its
steer, throttle and brake, and placed in SUMO with ``moveToXY`` so that
the traffic sees and follows it (the planned route is put back whenever
SUMO's free placement replaces it). The leaderboard monitor judges each
ego from this ground truth.

Egos are SUMO vehicles ``ego0`` ... of their own vehicle type; each is a
vehicle of its own on the protocol, so one agent or several can claim them.
"""

from __future__ import annotations

import functools
import logging
import math
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import protocol as p
from ..episodes import checked_controls
from ..monitor import Limits, Monitor
from ..plots import RoadMap
from . import camera as camera_mod
from . import network as network_mod
from . import route as route_mod
from .suites import Scenario

__all__ = ["CAR", "CONTROL_DT_S", "Car", "Ego", "Other", "SumoWorld"]

log = logging.getLogger("detrive_sim.sumo")

CONTROL_DT_S = 0.05
WARM_UP_S = 40.0
"""Background traffic runs this long before the egos start, so the city is busy."""
START_CLEARANCE_M = 12.0


@dataclass(frozen=True)
class Car:
    """The ego car's kinematic model (the MuJoCo sedan's dimensions)."""

    length_m: float = 4.4
    width_m: float = 1.8
    height_m: float = 1.45
    wheelbase_m: float = 2.8
    max_steer_rad: float = math.radians(35)
    max_accel_mps2: float = 3.5
    """At throttle 1 from standstill; falls linearly to 0 at ``top_speed_mps``."""
    top_speed_mps: float = 20.0
    max_brake_mps2: float = 8.0
    drag_mps2: float = 0.3
    mass_kg: float = 1300.0

    def acceleration(self, speed_mps: float, throttle: float, brake: float) -> float:
        """Positive steer is to the right; the drive is cut while braking."""
        drive = throttle if brake < 0.05 else 0.0
        a = drive * self.max_accel_mps2 * max(0.0, 1.0 - speed_mps / self.top_speed_mps)
        return a - brake * self.max_brake_mps2 - (self.drag_mps2 if speed_mps > 0 else 0.0)


CAR = Car()


@dataclass
class Ego:
    name: str
    plan: route_mod.Plan
    monitor: Monitor
    xy: np.ndarray
    yaw: float
    speed_mps: float = 0.0
    applied: p.Controls = p.Controls.BRAKE
    invalid: int = 0
    clamped: int = 0
    in_sumo: bool = True

    @property
    def route(self):
        return self.plan.route


@dataclass
class Other:
    """A background vehicle as the egos see it (centre, heading, size)."""

    id: str
    xy: np.ndarray
    yaw: float
    speed_mps: float
    length_m: float
    width_m: float
    height_m: float = 1.5
    uid: int = 0
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(2))
    lane: str = ""


def integrate(car: Car, xy: np.ndarray, yaw: float, speed: float, controls: p.Controls, dt: float):
    """One step of the kinematic bicycle (about the car's centre)."""
    a = car.acceleration(speed, controls.throttle, controls.brake)
    speed = max(0.0, speed + a * dt)
    delta = -controls.steer * car.max_steer_rad
    yaw = yaw + speed / car.wheelbase_m * math.tan(delta) * dt
    yaw = (yaw + math.pi) % (2 * math.pi) - math.pi
    xy = xy + speed * dt * np.array([math.cos(yaw), math.sin(yaw)])
    return xy, yaw, speed


def _sumo_angle(yaw: float) -> float:
    """SUMO's heading: degrees clockwise from north."""
    return (90.0 - math.degrees(yaw)) % 360.0


def _yaw(angle_deg: float) -> float:
    return math.radians(90.0 - angle_deg)


def _boxes_overlap(a: tuple, b: tuple) -> bool:
    """Separating axes of two oriented rectangles (xy, yaw, length, width)."""

    def corners(xy, yaw, length, width):
        c, s = math.cos(yaw), math.sin(yaw)
        hx, hy = length / 2, width / 2
        return np.array(
            [
                xy + np.array([c * sx * hx - s * sy * hy, s * sx * hx + c * sy * hy])
                for sx, sy in ((1, 1), (1, -1), (-1, -1), (-1, 1))
            ]
        )

    ca, cb = corners(*a), corners(*b)
    for yaw in (a[1], a[1] + math.pi / 2, b[1], b[1] + math.pi / 2):
        axis = np.array([math.cos(yaw), math.sin(yaw)])
        pa, pb = ca @ axis, cb @ axis
        if pa.max() < pb.min() or pb.max() < pa.min():
            return False
    return True


def _colour(name: str) -> tuple[int, int, int]:
    palette = [
        (180, 30, 30),
        (30, 60, 170),
        (220, 220, 220),
        (30, 30, 30),
        (200, 170, 40),
        (90, 90, 100),
        (40, 120, 60),
    ]
    return palette[sum(map(ord, name)) % len(palette)]


class SumoWorld:
    """One scenario in SUMO with ``vehicles`` egos (default: the scenario's routes)."""

    control_dt_s = CONTROL_DT_S

    def __init__(
        self,
        sc: Scenario,
        *,
        vehicles: int | None = None,
        width: int = 256,
        height: int = 256,
        backend: str = "libsumo",
        limits: Limits | None = None,
        net: network_mod.Network | None = None,
        ground: camera_mod.GroundMap | None = None,
    ) -> None:
        self.scenario = sc
        self.width, self.height = width, height
        self.net = net or network_mod.load(sc.network)
        self.ground = ground or camera_mod.GroundMap(self.net)
        self.camera = camera_mod.Camera(self.ground, width, height, sc.palette)
        self.time_s = 0.0
        routes = list(sc.routes)
        n = len(routes) if vehicles is None else vehicles
        if n > len(routes):
            from .suites import pick_routes

            routes += pick_routes(self.net, n - len(routes), seed=sc.seed + 1, avoid=[r[0] for r in routes])
        limits = limits or Limits(outside_lane_m=3.2 / 2 + 0.15)
        # Plans only read the network: a bad route is refused before SUMO starts.
        self.egos: list[Ego] = []
        for i, (start, end) in enumerate(routes[:n]):
            plan = route_mod.plan(self.net, self.net.shortest_path(start, end))
            xy, yaw = plan.route.points[0].copy(), plan.route.heading(0)
            self.egos.append(Ego(f"ego{i}", plan, Monitor(plan.route, plan.stops, limits), xy, yaw))
        self._tls_state: dict[str, str] = {}
        self._ids: dict[str, int] = {}
        self._sizes: dict[str, tuple[float, float]] = {}
        self._backend = backend
        self._placed_since_step = False
        self._closed = False
        self._tmp = tempfile.TemporaryDirectory(prefix="detrive-sumo-")
        try:
            self.sumo = _start(backend, self._sumo_args(sc), label=f"detrive-{id(self)}")
        except BaseException:
            self._tmp.cleanup()
            raise
        try:
            self._warm_up()
            for ego in self.egos:
                self._add_ego(ego.name, ego.plan, ego.xy, ego.yaw)
            self.sumo.simulationStep()
            for ego in self.egos:
                self._place(ego)
            self._read_traffic()
        except BaseException:
            self.close()  # libsumo runs one simulation per process: never leave it started
            raise

    # --- set-up -------------------------------------------------------------------

    def _sumo_args(self, sc: Scenario) -> list[str]:
        trips = Path(self._tmp.name) / "trips.xml"
        if sc.route_file is not None:
            if not Path(sc.route_file).is_file():
                raise network_mod.NetworkError(f"{sc.route_file}: no such route file")
            trips = Path(sc.route_file).resolve()
        elif sc.traffic_per_s > 0:
            import sumo

            tools = Path(sumo.SUMO_HOME) / "tools" / "randomTrips.py"
            done = subprocess.run(
                [
                    sys.executable, str(tools), "-n", str(self.net.path), "-o", str(trips),
                    "--seed", str(sc.seed), "--period", f"{1.0 / sc.traffic_per_s:.3f}",
                    "--end", "3600", "--fringe-factor", "5", "--min-distance", "120",
                    "--trip-attributes", 'departLane="best" departSpeed="max"',
                ],
                # randomTrips 1.28 also writes routes.rou.xml into its working directory.
                capture_output=True, text=True, check=False, cwd=self._tmp.name,
            )  # fmt: skip
            if done.returncode != 0:
                raise network_mod.NetworkError(f"randomTrips failed: {done.stderr.strip()[-500:]}")
        args = [
            "-n", str(self.net.path),
            "--step-length", str(CONTROL_DT_S),
            "--seed", str(sc.seed),
            "--no-step-log", "true",
            "--no-warnings", "true",
            "--collision.action", "warn",
            "--collision.check-junctions", "true",
            "--time-to-teleport", "-1",
            "--default.action-step-length", str(CONTROL_DT_S),
        ]  # fmt: skip
        if sc.route_file is not None or sc.traffic_per_s > 0:
            args += ["-r", str(trips)]
        return args

    def _warm_up(self) -> None:
        ts = self.sumo
        ts.vehicletype.copy("DEFAULT_VEHTYPE", "ego")
        ts.vehicletype.setLength("ego", CAR.length_m)
        ts.vehicletype.setWidth("ego", CAR.width_m)
        ts.vehicletype.setColor("ego", (255, 255, 255, 255))
        if self.scenario.route_file is not None or self.scenario.traffic_per_s > 0:
            for _ in range(int(WARM_UP_S / CONTROL_DT_S)):
                ts.simulationStep()
        self._sumo_t0 = ts.simulation.getTime()

    def _add_ego(self, name: str, plan: route_mod.Plan, xy: np.ndarray, yaw: float) -> None:
        ts = self.sumo
        # Room to start: background cars near the start are taken out.
        for vid in ts.vehicle.getIDList():
            if vid.startswith("ego"):
                continue
            if np.linalg.norm(np.array(ts.vehicle.getPosition(vid)) - xy) < START_CLEARANCE_M:
                ts.vehicle.remove(vid)
        ts.route.add(f"{name}-route", plan.edges)
        lane = self.net.lanes[plan.start_lane]
        ts.vehicle.add(
            name,
            f"{name}-route",
            typeID="ego",
            departLane=str(lane.index),
            departPos=str(route_mod.START_M + CAR.length_m / 2),
            departSpeed="0",
        )
        ts.vehicle.setSpeedMode(name, 0)
        ts.vehicle.setLaneChangeMode(name, 0)

    # --- stepping -----------------------------------------------------------------

    def apply(self, index: int, controls: p.Controls) -> None:
        """Sets an ego's controls for the next step: NaN -> brake, others clamped (both counted)."""
        ego = self.egos[index]
        controls = checked_controls(ego, controls)
        ego.applied = controls

    def step(self) -> dict[int, list[p.EventKind]]:
        """Advances one control step; each ego's events."""
        for ego in self.egos:
            if ego.monitor.ended is None:
                ego.xy, ego.yaw, ego.speed_mps = integrate(
                    CAR, ego.xy, ego.yaw, ego.speed_mps, ego.applied, CONTROL_DT_S
                )
                self._place(ego)
        self.sumo.simulationStep()
        self._placed_since_step = False
        self.time_s += CONTROL_DT_S
        self._read_traffic()
        sumo_hits = self._sumo_collisions()
        out: dict[int, list[p.EventKind]] = {}
        for i, ego in enumerate(self.egos):
            if ego.monitor.ended is not None:
                out[i] = []
                continue
            contacts = self._contacts(i, sumo_hits.get(ego.name, set()))
            out[i] = ego.monitor.update(
                time_s=self.time_s,
                dt=CONTROL_DT_S,
                xy=ego.xy,
                speed_mps=ego.speed_mps,
                contacts=contacts,
                light_state=self.light_state,
            )
            if ego.monitor.ended is not None and ego.in_sumo:
                self.sumo.vehicle.remove(ego.name)
                ego.in_sumo = False
        return out

    def _place(self, ego: Ego) -> None:
        if not ego.in_sumo:
            return
        ts = self.sumo
        front = ego.xy + CAR.length_m / 2 * np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
        ts.vehicle.moveToXY(
            ego.name, "", -1, float(front[0]), float(front[1]), _sumo_angle(ego.yaw), keepRoute=2
        )
        self._placed_since_step = True
        # Free placement may replace the planned route: put it back from the current edge on.
        road = ts.vehicle.getRoadID(ego.name)
        edges = ego.plan.edges
        if road in edges and tuple(ts.vehicle.getRoute(ego.name)) != tuple(edges):
            ts.vehicle.setRoute(ego.name, edges[edges.index(road) :])

    def _read_traffic(self) -> None:
        ts = self.sumo
        self._tls_state = {
            tls: ts.trafficlight.getRedYellowGreenState(tls) for tls in ts.trafficlight.getIDList()
        }
        others = []
        for vid in ts.vehicle.getIDList():
            if vid.startswith("ego"):
                continue
            yaw = _yaw(ts.vehicle.getAngle(vid))
            if vid not in self._sizes:  # a vehicle's size does not change: ask once
                self._sizes[vid] = (ts.vehicle.getLength(vid), ts.vehicle.getWidth(vid))
            length, width = self._sizes[vid]
            front = np.array(ts.vehicle.getPosition(vid))
            heading = np.array([math.cos(yaw), math.sin(yaw)])
            speed = ts.vehicle.getSpeed(vid)
            uid = self._ids.setdefault(vid, 1 + len(self._ids))
            others.append(
                Other(
                    vid,
                    front - length / 2 * heading,
                    yaw,
                    speed,
                    length,
                    width,
                    1.5,
                    uid,
                    speed * heading,
                    ts.vehicle.getLaneID(vid),
                )
            )
        self.others = others

    def _sumo_collisions(self) -> dict[str, set[str]]:
        hits: dict[str, set[str]] = {}
        for c in self.sumo.simulation.getCollisions():
            for a, b in ((c.collider, c.victim), (c.victim, c.collider)):
                if a.startswith("ego"):
                    hits.setdefault(a, set()).add(b)
        return hits

    def _contacts(self, index: int, sumo_hits: set[str]) -> list[tuple[p.CollisionTarget, int | None, float]]:
        ego = self.egos[index]
        mine = (ego.xy, ego.yaw, CAR.length_m, CAR.width_m)
        heading = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
        contacts = []
        for o in self.vehicles_near(index, 8.0):
            if o.id in sumo_hits or _boxes_overlap(mine, (o.xy, o.yaw, o.length_m, o.width_m)):
                closing = float(np.linalg.norm(ego.speed_mps * heading - o.velocity))
                contacts.append((p.CollisionTarget.VEHICLE, o.uid, CAR.mass_kg * closing))
        return contacts

    def vehicles_near(self, index: int, radius_m: float) -> list[Other]:
        ego = self.egos[index]
        near = [o for o in self.others if np.linalg.norm(o.xy - ego.xy) < radius_m]
        for j, other in enumerate(self.egos):
            if j != index and other.monitor.ended is None and np.linalg.norm(other.xy - ego.xy) < radius_m:
                v = other.speed_mps * np.array([math.cos(other.yaw), math.sin(other.yaw)])
                near.append(
                    Other(
                        other.name,
                        other.xy,
                        other.yaw,
                        other.speed_mps,
                        CAR.length_m,
                        CAR.width_m,
                        CAR.height_m,
                        100_000 + j,
                        v,
                    )
                )
        return near

    # --- what agents and the expert see ------------------------------------------------

    def light_state(self, light: int) -> p.TrafficLightState:
        tls, link = self.net.lights[light]
        state = self._tls_state.get(tls, "")
        ch = state[link] if 0 <= link < len(state) else "o"
        if ch in "rR":
            return p.TrafficLightState.RED
        if ch in "yY":
            return p.TrafficLightState.YELLOW
        if ch in "gG":
            return p.TrafficLightState.GREEN
        return p.TrafficLightState.OFF

    def ego_pose(self, index: int) -> tuple[np.ndarray, float]:
        ego = self.egos[index]
        return ego.xy.copy(), ego.yaw

    def speed(self, index: int) -> float:
        return self.egos[index].speed_mps

    def route_target(self, index: int) -> tuple[p.NavCommand, tuple[float, float]]:
        """The command and the target point in the ego frame (x forward, y left)."""
        ego = self.egos[index]
        t, command = ego.route.target(ego.monitor.index)
        d = ego.route.points[t] - ego.xy
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        return command, (float(c * d[0] + s * d[1]), float(-s * d[0] + c * d[1]))

    def camera_spec(self) -> tuple[p.ImageFormat, p.Intrinsics, p.Pose3]:
        return camera_mod.camera_spec(self.width, self.height)

    def boxes(self, exclude: int | None = None) -> list[camera_mod.Box]:
        """Everything the camera draws besides the ground: cars and signal heads."""
        out = [
            camera_mod.Box(tuple(o.xy), o.yaw, (o.length_m, o.width_m, o.height_m), _colour(o.id))
            for o in self.others
        ]
        for j, e in enumerate(self.egos):
            if j != exclude and e.monitor.ended is None:
                out.append(
                    camera_mod.Box(
                        tuple(e.xy), e.yaw, (CAR.length_m, CAR.width_m, CAR.height_m), (235, 235, 235)
                    )
                )
        for head in self.signal_heads:
            out.extend(head.boxes(self.light_state(head.light)))
        return out

    def render(self, index: int) -> np.ndarray:
        ego = self.egos[index]
        return self.camera.render(ego.xy, ego.yaw, self.boxes(exclude=index))

    def expert_controls(self, index: int) -> p.Controls:
        from .expert import decide_for

        return decide_for(self, index).controls

    def privileged(self, topics: tuple[str, ...]):
        from .privileged import Privileged

        return Privileged(self, topics)

    def road_map(self) -> RoadMap:
        """The network's ground raster from above (2 px/m), in the noon palette."""
        step = max(1, round(self.ground.px_per_m / 2.0))
        colours = np.array(camera_mod.PALETTES["noon"].ground, np.uint8)
        return RoadMap(
            colours[self.ground.classes[::step, ::step]], self.ground.origin, self.ground.px_per_m / step
        )

    def close(self) -> None:
        if self._closed:  # libsumo's simulation is the process's: never close another world's
            return
        self._closed = True
        if self._backend == "libsumo" and self._placed_since_step:
            # libsumo keeps each vehicle moveToXY placed in a process-wide map
            # until the next step, and its close() leaves the map as it is.
            # When the next simulation has a vehicle of the same name (ego0
            # always), its first step follows the stale pointer into this
            # freed one: a segfault once the heap is reused (otherwise SUMO
            # only warns). A world that placed its egos and has not stepped
            # since steps once.
            self._placed_since_step = False
            try:
                self.sumo.simulationStep()
            except Exception as e:
                log.warning("stepping SUMO before closing it: %s", e)
        try:
            self.sumo.close()
        except Exception as e:  # a traci connection that already died
            log.debug("closing SUMO: %s", e)
        self._tmp.cleanup()

    @functools.cached_property
    def signal_heads(self) -> list[camera_mod.SignalHead]:
        """Every signal head of the network (static: built once)."""
        return camera_mod.signal_heads(self.net)


def _start(backend: str, args: list[str], label: str):
    """libsumo (in this process; one simulation at a time) or traci (a sumo process)."""
    if backend == "libsumo":
        import libsumo

        libsumo.start(["sumo", *args])
        return libsumo
    if backend == "traci":
        import sumo
        import traci

        binary = str(Path(sumo.SUMO_HOME) / "bin" / "sumo")
        traci.start([binary, *args], label=label)
        return traci.getConnection(label)
    raise ValueError(f"unknown SUMO backend {backend!r}: libsumo or traci")
