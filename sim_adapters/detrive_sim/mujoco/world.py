"""One MuJoCo driving world: the compiled scene, its ego cars, traffic,
pedestrians and lights, stepped at the control rate (20 Hz, physics at
5 ms), with each ego's route, infraction monitor and camera.

Controls are applied as documented in :meth:`World.apply`: NaN becomes
full brake, out-of-range values are clamped, and both are counted.
"""

from __future__ import annotations

import copy
import functools
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from .. import protocol as p
from ..episodes import checked_controls
from ..monitor import Limits, Monitor
from ..plots import RoadMap
from . import layout as layout_mod
from . import scene as scene_mod
from .layout import JUNCTION_CLEARANCE_M, STEP_M
from .route import Route, plan, stops
from .suites import DRAWN_STARTS, STARTS, PedestrianSpec, Scenario
from .traffic import (
    CYCLE_S,
    GREEN_S,
    YELLOW_S,
    Lights,
    Pedestrian,
    TrafficCar,
    crossing_at,
    idm_acceleration,
    random_path,
)

__all__ = ["CONTROL_DT_S", "Actor", "Ego", "World", "WorldState"]

CONTROL_DT_S = 0.05
PHYSICS_STEPS = 10
CACHE = Path(os.environ.get("DETRIVE_CACHE", Path.home() / ".cache" / "detrive"))
CAMERA_FOVY_DEG = 60.0
RANDOM_START_ROOM_M = 60.0
"""A random start (RL training) leaves at least this much of the route ahead."""
TURN_START_M = (5.0, 35.0)
"""A start before a turn (RL training) lies this far before the turn's first point."""
LIGHT_START_M = (10.0, 40.0)
"""A start before a light (RL training) lies this far before the light's stop line."""
LIGHT_PHASE_S = (GREEN_S - 1.0, GREEN_S + YELLOW_S + 3.0)
"""At a start before a light, that light is this far into its cycle (green
from 0 s, yellow from ``GREEN_S``, red from ``GREEN_S + YELLOW_S`` for 14 s):
from its last second of green to the end of its third second of red, so
that it is yellow or red when the ego, starting from rest, arrives, and red
for seconds after."""
GREEN_START_M = (3.5, 8.0)
"""A start at a red light (RL training) stands this far before its stop line
(where the RL expert and the rule-based one come to rest)."""
GREEN_PHASE_S = (CYCLE_S - 3.0, CYCLE_S - 0.5)
"""At a start at a red light, that light is this far into its cycle: red
with 0.5-3 s left, so that the ego, standing, sees it turn green."""
LIGHT_STARTS = {"lights": (LIGHT_START_M, LIGHT_PHASE_S), "green": (GREEN_START_M, GREEN_PHASE_S)}
"""The starts at a signalled stop line: where before it, and the light's phase."""
PEDESTRIAN_AHEAD_M = (35.0, 80.0)
"""A drawn pedestrian (``mixed-pedestrians``) crosses route 0 this far past its
first ego's start: beyond the 30 m at which a sudden one watches for a car."""
PEDESTRIAN_SHARE = 0.5
"""The share of ``mixed-pedestrians`` worlds that get a drawn pedestrian."""


@dataclass
class Actor:
    """Ground truth of one thing an ego may see or hit, in the world frame."""

    id: int
    object_class: p.ObjectClass
    xy: np.ndarray
    yaw: float
    velocity: np.ndarray
    size_m: np.ndarray
    """Length, width, height."""
    z_m: float = 0.0
    """Height of the box's bottom."""
    geoms: list[int] = field(default_factory=list)
    light_state: p.TrafficLightState | None = None


@dataclass
class Ego:
    """One ego vehicle."""

    name: str
    route: Route
    monitor: Monitor
    body: int
    geom: int
    steer: list[int]
    drive: list[int]
    brake: list[int]
    camera: int
    applied: p.Controls = p.Controls.BRAKE
    clamped: int = 0
    invalid: int = 0


def set_actuators(data: mujoco.MjData, ego: Ego, controls: p.Controls) -> None:
    """Writes valid controls to an ego's actuators (positive steer is to the right;
    the drive is cut while braking). The one mapping for the world and the expert's rollouts."""
    data.ctrl[ego.steer] = -controls.steer * scene_mod.CAR.max_steer_rad
    data.ctrl[ego.drive] = controls.throttle if controls.brake < 0.05 else 0.0
    data.ctrl[ego.brake] = controls.brake


@dataclass
class WorldState:
    """What :meth:`World.snapshot` saves: the physics and everything a step changes."""

    data: mujoco.MjData
    python: dict


_STEPPED = ("time_s", "step_index", "rng", "cars", "pedestrians", "egos")
"""The world's attributes a step changes (beside the MuJoCo data)."""


def _start_shift(
    layout: layout_mod.Layout, route: Route, start_m: float, ahead_m: float, start: str, seed: list[int]
) -> tuple[float, float | None]:
    """How far past ``start_m`` a route's first ego starts (``World``'s
    ``start``), drawn from a generator of its own (the scenario's draws the
    traffic), and for a start before a light the signal offset that puts
    that light at its drawn phase (else ``None``). ``ahead_m``: the queue of
    egos behind it on the route."""
    rng = np.random.default_rng(seed)
    if start in DRAWN_STARTS:
        kinds = DRAWN_STARTS[start]
        start = kinds[int(rng.integers(len(kinds)))]
    if start == "route":
        return 0.0, None
    room = max(0.0, route.length_m - RANDOM_START_ROOM_M - start_m - ahead_m)
    if start in LIGHT_STARTS:
        span_m, phase_s = LIGHT_STARTS[start]
        lines = [
            (float(route.s[k]), light)
            for k, light in stops(layout, route)
            if route.s[k] - span_m[0] >= start_m + ahead_m
        ]
        if lines:
            s_line, light = lines[int(rng.integers(len(lines)))]
            before = float(rng.uniform(*span_m))
            offset_s = Lights(layout).offset_for(light, float(rng.uniform(*phase_s)))
            return float(np.clip(s_line - before - start_m - ahead_m, 0.0, None)), offset_s
        start = "anywhere"  # no signalled stop line ahead
    turning = np.isin(route.commands, [int(p.NavCommand.TURN_LEFT), int(p.NavCommand.TURN_RIGHT)])
    # The first point of each turn the ego could reach from the route's start.
    first = np.flatnonzero(turning & ~np.concatenate([[False], turning[:-1]]))
    turns = [float(route.s[k]) for k in first if route.s[k] - TURN_START_M[0] >= start_m + ahead_m]
    if start == "anywhere" or not turns:
        return float(rng.uniform(0.0, room)), None
    turn = turns[int(rng.integers(len(turns)))]
    before = float(rng.uniform(*TURN_START_M))
    return float(np.clip(turn - before - start_m - ahead_m, 0.0, None)), None


def _drawn_pedestrians(route: Route, start_s: float, seed: list[int]) -> tuple[PedestrianSpec, ...]:
    """``mixed-pedestrians``: in ``PEDESTRIAN_SHARE`` of the worlds, a sudden
    pedestrian crossing ``PEDESTRIAN_AHEAD_M`` past ``start_s`` (route 0's
    first ego), drawn from a generator of its own so that the starts are
    those of ``mixed-signals``; it comes beside the scenario's own."""
    rng = np.random.default_rng(seed)
    if rng.random() >= PEDESTRIAN_SHARE:
        return ()
    at_m = min(start_s + float(rng.uniform(*PEDESTRIAN_AHEAD_M)), route.length_m - 20.0)
    return (PedestrianSpec(at_m, sudden=True),)


class World:
    """A scenario's world. ``vehicles`` egos; more than the scenario's routes
    start one behind the other on them. ``start`` (RL training, ``STARTS``)
    moves each route's start to a point drawn from the scenario's seed:
    ``anywhere`` at least ``RANDOM_START_ROOM_M`` before its end, ``turns``
    ``TURN_START_M`` before one of its turns (a route without one: anywhere);
    ``lights`` ``LIGHT_START_M`` before one of its signalled stop lines,
    with the signals set so that this light is at a phase drawn from
    ``LIGHT_PHASE_S`` (turning red; a route without one: anywhere; the
    first route to draw one sets the world's signals); ``green`` standing
    ``GREEN_START_M`` before one of them, its light red with
    ``GREEN_PHASE_S`` of its cycle gone (about to turn green; the same
    rules); ``route`` keeps the route's own start; ``mixed`` draws one of
    route, anywhere and turns for the route, each a third of the time,
    ``mixed-lights`` one of those and lights, each a quarter,
    ``mixed-signals`` one of those, lights and green, each a fifth, and
    ``mixed-pedestrians`` the starts of ``mixed-signals`` with, in half the
    worlds, a sudden pedestrian crossing 35-80 m ahead of route 0's start
    (``PEDESTRIAN_AHEAD_M``) besides the scenario's own."""

    def __init__(
        self,
        sc: Scenario,
        *,
        vehicles: int = 1,
        width: int = 256,
        height: int = 256,
        limits: Limits | None = None,
        start: str = "route",
    ) -> None:
        if start not in STARTS:
            raise ValueError(f"start: expected one of {', '.join(STARTS)}, got {start!r}")
        self.scenario = sc
        self.layout = layout_mod.load(sc.layout)
        self.rng = np.random.default_rng(sc.seed)
        self.width, self.height = width, height
        routes, starts = [], []
        n = len(sc.routes)
        shifts: list[float] = []
        lights_offset_s: float | None = None  # set by the first route that starts before a light
        for i in range(vehicles):
            spec = sc.routes[i % n]
            route = plan(
                self.layout,
                list(spec.nodes),
                lane=spec.lane,
                changes=[{"at_m": a, "to": t} for a, t in spec.changes],
            )
            ahead_m = 14.0 * (vehicles // n - 1 - i // n)  # egos of one route start one behind the other
            if i < n:  # the first ego of each route is the one furthest ahead
                draws = [sc.seed, 7, i]
                shift, offset_s = _start_shift(self.layout, route, spec.start_m, ahead_m, start, draws)
                shifts.append(shift)
                if lights_offset_s is None:
                    lights_offset_s = offset_s
            start_m = spec.start_m + shifts[i % n] + ahead_m
            k = int(np.searchsorted(route.s, start_m))
            routes.append(route)
            starts.append((k, *route.points[k], route.heading(k)))
        pedestrians = sc.pedestrians
        if start == "mixed-pedestrians":
            pedestrians += _drawn_pedestrians(routes[0], float(routes[0].s[starts[0][0]]), [sc.seed, 11])
        self.scene = scene_mod.build(
            self.layout,
            egos=[(x, y, yaw) for _, x, y, yaw in starts],
            npcs=sc.npcs,
            pedestrians=len(pedestrians),
            weather=scene_mod.WEATHERS[sc.weather],
            seed=sc.seed,
            cache=CACHE,
            width=width,
            height=height,
        )
        self.model = mujoco.MjModel.from_xml_string(self.scene.xml)
        self.data = mujoco.MjData(self.model)
        self.lights = Lights(self.layout, sc.lights_offset_s if lights_offset_s is None else lights_offset_s)
        self.time_s = 0.0
        self.step_index = 0
        m = self.model
        name = lambda kind, n: mujoco.mj_name2id(m, kind, n)  # noqa: E731
        act = lambda n: name(mujoco.mjtObj.mjOBJ_ACTUATOR, n)  # noqa: E731
        self.egos: list[Ego] = []
        for i, (route, (k, *_)) in enumerate(zip(routes, starts, strict=True)):
            ego = f"ego{i}"
            monitor = Monitor(route, stops(self.layout, route), limits or Limits())
            monitor.index = k
            self.egos.append(
                Ego(
                    ego,
                    route,
                    monitor,
                    name(mujoco.mjtObj.mjOBJ_BODY, ego),
                    name(mujoco.mjtObj.mjOBJ_GEOM, f"{ego}_body"),
                    [act(f"{ego}_fl_steer"), act(f"{ego}_fr_steer")],
                    [act(f"{ego}_rl_drive"), act(f"{ego}_rr_drive")],
                    [act(f"{ego}_{t}_brake") for t in ("fl", "fr", "rl", "rr")],
                    name(mujoco.mjtObj.mjOBJ_CAMERA, f"{ego}_front"),
                )
            )
        # Traffic cars start spread over random lane chains, clear of the egos.
        self.cars: list[TrafficCar] = []
        for k in range(sc.npcs):
            for _ in range(50):
                path, lanes = random_path(self.layout, self.rng)
                car = TrafficCar(k, path, lanes, desired_mps=float(self.rng.uniform(5.0, 8.0)))
                car.s = float(self.rng.uniform(0, min(60.0, (len(path) - 2) * STEP_M)))
                xy, _ = car.pose()
                clear = all(np.linalg.norm(xy - e[1:3]) > 25 for e in starts) and all(
                    np.linalg.norm(xy - c.pose()[0]) > 12 for c in self.cars
                )
                if clear:
                    break
            self.cars.append(car)
        self.pedestrians = []
        for k, spec in enumerate(pedestrians):
            route = routes[0]
            i = self._crossing_index(route, spec.at_m)
            if spec.moved_m:
                i = self._moved_crossing(route, i, spec.moved_m)
            lane = int(route.lanes[i])
            lane_s = float(
                np.argmin(np.linalg.norm(self.layout.lane(lane).points - route.points[i], axis=1)) * STEP_M
            )
            crossing = crossing_at(
                self.layout,
                lane,
                lane_s,
                speed_mps=spec.speed_mps * (1.6 if spec.sudden else 1.0),
                trigger_m=spec.trigger_m if spec.sudden else None,
                step_out_m=spec.step_out_m if spec.sudden else None,
                wait_s=spec.wait_s,
            )
            self.pedestrians.append(Pedestrian(k, crossing))
        self._geom_owner: dict[int, tuple[p.CollisionTarget, int | None]] = {}
        self._index_geoms()
        self._light_geoms = {
            light.id: [
                name(mujoco.mjtObj.mjOBJ_GEOM, f"light{light.id}_{c}") for c in ("red", "yellow", "green")
            ]
            for light in self.layout.lights
        }
        self.renderer: mujoco.Renderer | None = None
        self._place_actors()
        mujoco.mj_forward(self.model, self.data)

    # --- set-up ---------------------------------------------------------------

    def _crossing_index(self, route: Route, at_m: float) -> int:
        """The route point nearest ``at_m`` where a crossing fits: on a road lane,
        clear of junctions (a crossing inside a junction would end on another road)."""
        order = np.argsort(np.abs(route.s - at_m))
        for i in order:
            lane = self.layout.lane(int(route.lanes[i]))
            if lane.index < 0:
                continue
            k = int(np.argmin(np.linalg.norm(lane.points - route.points[i], axis=1)))
            if 12.0 / STEP_M < k < len(lane.points) - 16.0 / STEP_M:
                return int(i)
        raise ValueError(f"route of {self.scenario.name} has no room for a pedestrian crossing")

    def _moved_crossing(self, route: Route, i: int, moved_m: float) -> int:
        """Crossing point ``i`` moved ``moved_m`` along the route (a repetition's
        draw) to the nearest point where a crossing fits; where that is ``i``
        itself or further than the move (no room that way: ``i`` lies at an
        end of the road's room for crossings), the same distance the other
        way; where neither has room, ``i``."""
        for move in (moved_m, -moved_m):
            j = self._crossing_index(route, float(route.s[i]) + move)
            if j != i and abs(float(route.s[j] - route.s[i])) <= abs(move) + 2 * STEP_M:
                return j
        return i

    def _index_geoms(self) -> None:
        """What each geom belongs to: for collisions, and the geoms of each actor for image boxes."""
        m = self.model
        self.actor_geoms: dict[int, list[int]] = {}
        for g in range(m.ngeom):
            geom_name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
            head = geom_name.split("_")[0]
            for prefix, base in (("npc", 1000), ("ped", 2000), ("light", 3000), ("ego", 0)):
                if head.startswith(prefix) and head[len(prefix) :].isdigit():
                    if prefix == "ego" and not geom_name.endswith(("_body", "_cabin")):
                        break
                    self.actor_geoms.setdefault(base + int(head[len(prefix) :]), []).append(g)
                    break
            if geom_name.startswith("npc"):
                self._geom_owner[g] = (p.CollisionTarget.VEHICLE, 1000 + int(geom_name[3:].split("_")[0]))
            elif geom_name.startswith("ped"):
                self._geom_owner[g] = (p.CollisionTarget.PEDESTRIAN, 2000 + int(geom_name[3:].split("_")[0]))
            elif geom_name.startswith("ego") and geom_name.endswith("_body"):
                self._geom_owner[g] = (p.CollisionTarget.VEHICLE, int(geom_name[3:].split("_")[0]))
            elif geom_name.startswith(("building", "light")):
                self._geom_owner[g] = (p.CollisionTarget.STATIC, None)

    # --- stepping ---------------------------------------------------------------

    def apply(self, index: int, controls: p.Controls) -> None:
        """Sets an ego's controls for the next step: NaN -> brake, others clamped (both counted)."""
        ego = self.egos[index]
        controls = checked_controls(ego, controls)
        ego.applied = controls
        set_actuators(self.data, ego, controls)

    def step(self) -> dict[int, list[p.EventKind]]:
        """Advances the world by one control step; returns each ego's events."""
        egos_xy = [self.ego_pose(i)[0] for i in range(len(self.egos))]
        self._step_traffic(egos_xy)
        self._place_actors()
        mujoco.mj_step(self.model, self.data, nstep=PHYSICS_STEPS)
        self.time_s += CONTROL_DT_S
        self.step_index += 1
        contacts = self._contacts()
        events = {}
        for i, ego in enumerate(self.egos):
            xy, _ = self.ego_pose(i)
            events[i] = ego.monitor.update(
                time_s=self.time_s,
                dt=CONTROL_DT_S,
                xy=xy,
                speed_mps=self.speed(i),
                contacts=contacts.get(i, []),
                light_state=self.light_state,
            )
        return events

    def light_state(self, light: int) -> p.TrafficLightState:
        """A traffic light's state now."""
        return self.lights.state(light, self.time_s)

    def _step_traffic(self, egos_xy: list[np.ndarray]) -> None:
        dt = CONTROL_DT_S
        egos = [(xy, self.speed(i)) for i, xy in enumerate(egos_xy)]
        for ped in self.pedestrians:
            ped.step(dt, egos)
        movers = [(c.pose()[0], c.v) for c in self.cars] + [
            (xy, self.speed(i)) for i, xy in enumerate(egos_xy)
        ]
        leads = [self._leader_gap(car, movers) for car in self.cars]
        for k, car in enumerate(self.cars):
            if car.s > (len(car.path) - 1) * STEP_M - 15.0:
                self._respawn(car, egos_xy)
                continue
            gap, v_lead, j = leads[k]
            if j is not None and j < len(self.cars) and leads[j][2] == k and k < j:
                # Each in the other's path (two cars that entered a junction at
                # once): each would wait for the other for ever. The first listed goes.
                gap, v_lead, _ = self._leader_gap(car, movers, ignore=j)
            a = idm_acceleration(car.v, car.desired_mps, gap, v_lead)
            car.v = max(0.0, car.v + a * dt)
            car.s += car.v * dt

    def _respawn(self, car: TrafficCar, egos_xy: list[np.ndarray]) -> None:
        """A car at the end of its lanes starts again elsewhere, out of the egos' sight."""
        for _ in range(30):
            path, lanes = random_path(self.layout, self.rng)
            candidate = TrafficCar(car.id, path, lanes, car.desired_mps)
            xy, _ = candidate.pose()
            if all(np.linalg.norm(xy - e) > 40 for e in egos_xy) and all(
                np.linalg.norm(xy - c.pose()[0]) > 12 for c in self.cars if c is not car
            ):
                car.path, car.lanes, car.s, car.v = path, lanes, 0.0, 0.0
                return
        car.v = 0.0

    def _junction_busy(self, car: TrafficCar, movers, k_entry: int) -> bool:
        """Whether another vehicle is inside the junction the car is about to enter."""
        entry = car.path[min(int(car.s / STEP_M) + k_entry, len(car.path) - 1)]
        own = car.pose()[0]
        for node in self.layout.junctions:
            centre = self.layout.nodes[node]
            if np.linalg.norm(entry - centre) > JUNCTION_CLEARANCE_M + 2.0:
                continue
            for xy, _v in movers:
                if np.linalg.norm(xy - own) > 0.5 and np.linalg.norm(xy - centre) < JUNCTION_CLEARANCE_M:
                    return True
        return False

    def _leader_gap(
        self, car: TrafficCar, movers, ignore: int | None = None
    ) -> tuple[float | None, float, int | None]:
        """Distance to what is ahead on the car's path (vehicles, pedestrians, a
        red light), its speed, and which of ``movers`` it is (``None``: no
        vehicle); the mover ``ignore`` is not looked at."""
        i = int(car.s / STEP_M)
        ahead = car.path[i : i + int(40 / STEP_M)]
        if len(ahead) < 2:
            return None, 0.0, None
        best: tuple[float | None, float, int | None] = (None, 0.0, None)

        def consider(gap: float, v: float, who: int | None = None) -> None:
            nonlocal best
            if best[0] is None or gap < best[0]:
                best = (gap, v, who)

        own = car.pose()[0]
        for j, (xy, v) in enumerate(movers):
            if j == ignore or np.linalg.norm(xy - own) < 0.5:
                continue  # itself
            d = np.linalg.norm(ahead - xy, axis=1)
            k = int(np.argmin(d))
            if d[k] < 2.0 and k > 0:
                consider(k * STEP_M - car.length_m, v, j)
        for ped in self.pedestrians:
            d = np.linalg.norm(ahead - ped.position(), axis=1)
            k = int(np.argmin(d))
            if d[k] < 2.5:
                consider(k * STEP_M - car.length_m / 2 - 1.5, 0.0)
        lanes = car.lanes[i : i + len(ahead)]
        for k in range(len(lanes) - 1):
            lane = self.layout.lane(int(lanes[k]))
            nxt = self.layout.lane(int(lanes[k + 1]))
            if lanes[k + 1] != lanes[k] and nxt.road.endswith(":junction"):
                red = (
                    lane.light is not None
                    and self.lights.state(lane.light, self.time_s) != p.TrafficLightState.GREEN
                )
                if k * STEP_M > 1.0 and (red or self._junction_busy(car, movers, k + 1)):
                    consider(k * STEP_M - car.length_m / 2, 0.0)
                break
        return best

    def _place_actors(self) -> None:
        m, d = self.model, self.data
        for car in self.cars:
            body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"npc{car.id}")
            mocap = m.body_mocapid[body]
            if car.done:
                d.mocap_pos[mocap] = (0, 0, -50)
                continue
            xy, yaw = car.pose()
            d.mocap_pos[mocap] = (xy[0], xy[1], 0.0)
            d.mocap_quat[mocap] = (math.cos(yaw / 2), 0, 0, math.sin(yaw / 2))
        for ped in self.pedestrians:
            body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"ped{ped.id}")
            mocap = m.body_mocapid[body]
            xy = ped.position()
            d.mocap_pos[mocap] = (xy[0], xy[1], 0.0)
            d.mocap_quat[mocap] = (math.cos(ped.heading / 2), 0, 0, math.sin(ped.heading / 2))
        on = {
            p.TrafficLightState.RED: (1, 0.1, 0.1, 1),
            p.TrafficLightState.YELLOW: (1, 0.8, 0.1, 1),
            p.TrafficLightState.GREEN: (0.1, 1, 0.3, 1),
        }
        order = (p.TrafficLightState.RED, p.TrafficLightState.YELLOW, p.TrafficLightState.GREEN)
        for light_id, geoms in self._light_geoms.items():
            state = self.lights.state(light_id, self.time_s)
            for colour, g in zip(order, geoms, strict=True):
                m.geom_rgba[g] = on[colour] if colour == state else (0.15, 0.15, 0.15, 1)

    def _contacts(self) -> dict[int, list[tuple[p.CollisionTarget, int | None, float]]]:
        d, m = self.data, self.model
        by_geom = {ego.geom: i for i, ego in enumerate(self.egos)}
        out: dict[int, list] = {}
        force = np.zeros(6)
        for c in range(d.ncon):
            con = d.contact[c]
            for mine, other in ((con.geom1, con.geom2), (con.geom2, con.geom1)):
                if mine in by_geom and other in self._geom_owner:
                    target, other_id = self._geom_owner[other]
                    mujoco.mj_contactForce(m, d, c, force)
                    out.setdefault(by_geom[mine], []).append(
                        (target, other_id, float(abs(force[0]) * CONTROL_DT_S))
                    )
        return out

    def _fixed(self) -> dict:
        """A deepcopy memo that keeps what no step changes: the routes and the layout."""
        keep = {id(ego.route): ego.route for ego in self.egos}
        keep[id(self.layout)] = self.layout
        return keep

    def snapshot(self) -> WorldState:
        """Saves the world now: :meth:`restore` puts it back, so that a
        detour (a teacher's rollout from this state, DAgger) leaves no trace
        on the drive. The renderer is not state and is kept."""
        stepped = copy.deepcopy({k: getattr(self, k) for k in _STEPPED}, self._fixed())
        return WorldState(copy.copy(self.data), stepped)

    def restore(self, state: WorldState) -> None:
        """Puts back the world of a :meth:`snapshot` (which stays valid for another restore)."""
        mujoco.mj_copyData(self.data, self.model, state.data)
        for k, v in copy.deepcopy(state.python, self._fixed()).items():
            setattr(self, k, v)

    # --- observations ---------------------------------------------------------

    control_dt_s = CONTROL_DT_S

    def expert_controls(self, index: int) -> p.Controls:
        """What the privileged autopilot does now."""
        from .expert import decide_for

        return decide_for(self, index).controls

    def privileged(self, topics: tuple[str, ...]):
        """The privileged messages of the topics asked for (``episodes.PrivilegedSource``)."""
        from .privileged import Privileged

        return Privileged(self, topics)

    def ego_pose(self, index: int) -> tuple[np.ndarray, float]:
        """(x, y) and yaw of an ego's body."""
        body = self.egos[index].body
        xy = self.data.xpos[body][:2].copy()
        r = self.data.xmat[body].reshape(3, 3)
        return xy, float(math.atan2(r[1, 0], r[0, 0]))

    def speed(self, index: int) -> float:
        """Signed speed along the ego's heading, m/s."""
        velocity = np.zeros(6)  # [angular, linear] in the body's own frame
        mujoco.mj_objectVelocity(
            self.model, self.data, mujoco.mjtObj.mjOBJ_XBODY, self.egos[index].body, velocity, 1
        )
        return float(velocity[3])

    def route_target(self, index: int) -> tuple[p.NavCommand, tuple[float, float]]:
        """The command and the target point in the ego frame (x forward, y left)."""
        ego = self.egos[index]
        xy, yaw = self.ego_pose(index)
        t, command = ego.route.target(ego.monitor.index)
        d = ego.route.points[t] - xy
        c, s = math.cos(yaw), math.sin(yaw)
        return command, (float(c * d[0] + s * d[1]), float(-s * d[0] + c * d[1]))

    def render(self, index: int) -> np.ndarray:
        """The ego's front camera, [h, w, 3] RGB8 (a view: copy to keep it)."""
        if self.renderer is None:
            self.renderer = mujoco.Renderer(self.model, self.height, self.width)
            if scene_mod.WEATHERS[self.scenario.weather].fog_m is not None:
                self.renderer.scene.flags[mujoco.mjtRndFlag.mjRND_FOG] = True
        self.renderer.update_scene(self.data, camera=self.egos[index].camera)
        return self.renderer.render()

    @functools.cached_property
    def _camera_spec(self) -> tuple[p.ImageFormat, p.Intrinsics, p.Pose3]:
        return self._compute_camera_spec()

    def camera_spec(self) -> tuple[p.ImageFormat, p.Intrinsics, p.Pose3]:
        """Format, intrinsics and mount (optical frame: x right, y down, z forward); fixed per world."""
        return self._camera_spec

    def _compute_camera_spec(self) -> tuple[p.ImageFormat, p.Intrinsics, p.Pose3]:
        fmt = p.ImageFormat.packed(self.width, self.height, p.Encoding.RGB8)
        f = (self.height / 2) / math.tan(math.radians(CAMERA_FOVY_DEG) / 2)
        intr = p.Intrinsics(f, f, self.width / 2, self.height / 2)
        cam = self.egos[0].camera
        pos = self.model.cam_pos[cam]
        # MuJoCo's camera looks down its -z with y up; the optical frame has y down, z forward.
        q = self.model.cam_quat[cam]
        r = np.zeros(9)
        mujoco.mju_quat2Mat(r, q)
        r = r.reshape(3, 3) @ np.diag([1.0, -1.0, -1.0])
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, r.ravel())
        w, x, y, z = quat
        return (
            fmt,
            intr,
            p.Pose3((float(pos[0]), float(pos[1]), float(pos[2])), (float(x), float(y), float(z), float(w))),
        )

    def actors(self, exclude_ego: int | None = None) -> list[Actor]:
        """Every dynamic actor and traffic light, world frame."""
        out: list[Actor] = []
        for car in self.cars:
            if car.done:
                continue
            xy, yaw = car.pose()
            v = np.array([math.cos(yaw), math.sin(yaw)]) * car.v
            out.append(
                Actor(1000 + car.id, p.ObjectClass.VEHICLE, xy, yaw, v, np.array([4.4, 1.8, 1.45]), 0.2)
            )
        for ped in self.pedestrians:
            out.append(
                Actor(
                    2000 + ped.id,
                    p.ObjectClass.PEDESTRIAN,
                    ped.position(),
                    ped.heading,
                    ped.velocity(),
                    np.array([0.5, 0.5, 1.75]),
                    0.05,
                )
            )
        for i in range(len(self.egos)):
            if i == exclude_ego:
                continue
            xy, yaw = self.ego_pose(i)
            v = np.array([math.cos(yaw), math.sin(yaw)]) * self.speed(i)
            out.append(Actor(i, p.ObjectClass.VEHICLE, xy, yaw, v, np.array([4.4, 1.8, 1.45]), 0.0))
        for light in self.layout.lights:
            out.append(
                Actor(
                    3000 + light.id,
                    p.ObjectClass.TRAFFIC_LIGHT,
                    light.position.copy(),
                    light.heading,
                    np.zeros(2),
                    np.array([0.4, 0.6, 1.5]),
                    4.35,
                    light_state=self.lights.state(light.id, self.time_s),
                )
            )
        return out

    def road_map(self) -> RoadMap:
        """The layout's map from above (2 px/m): grass, sidewalk, road, markings."""
        from .maps import rasterise

        m = rasterise(self.layout, 2.0)
        rgb = np.empty((*m.road.shape, 3), np.uint8)
        rgb[:] = (78, 120, 60)
        rgb[m.sidewalk] = (170, 168, 160)
        rgb[m.road] = (70, 70, 74)
        rgb[m.markings] = (225, 225, 225)
        return RoadMap(rgb, m.origin, m.px_per_m)

    def close(self) -> None:
        if self.renderer is not None:
            self.renderer.close()
            self.renderer = None
