"""Runs scenarios on the protocol: every step, each ego's camera, speed and
route are published, the actions collected (lockstep or real time) or the
expert asked, the world stepped, and the events published; each episode
ends with its leaderboard score.
"""

from __future__ import annotations

import argparse
import json
import logging
import time
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from .. import protocol as p
from .. import scoring
from ..runtime import Simulator
from . import expert as expert_mod
from . import groundtruth
from .suites import Scenario
from .world import CONTROL_DT_S, World

__all__ = ["EpisodeResult", "RunOptions", "run_episode", "vehicle_specs"]

log = logging.getLogger("detrive_sim.mujoco")

PRIVILEGED = ("objects", "bev", "expert", "ego")


@dataclass
class RunOptions:
    """How episodes are driven and what is published."""

    world_id: str = "mujoco"
    vehicles: int = 1
    driver: str = "agent"
    """``agent`` (actions from Zenoh) or ``expert`` (the privileged autopilot drives)."""
    width: int = 256
    height: int = 256
    privileged: tuple[str, ...] = ()
    max_steps: int | None = None
    pace: bool = False
    """Real-time mode only: no faster than 20 Hz in wall time."""


@dataclass
class EpisodeResult:
    scenario: str
    episode: int
    steps: int
    elapsed_s: float
    scores: list[scoring.RouteScore]
    events: dict[str, list[str]] = field(default_factory=dict)
    invalid_actions: int = 0
    clamped_actions: int = 0
    fallbacks: int = 0

    def to_json(self) -> dict[str, Any]:
        out = asdict(self)
        out["steps_per_s"] = self.steps / self.elapsed_s if self.elapsed_s > 0 else 0.0
        return out


def vehicle_specs(world: World) -> list[p.VehicleSpec]:
    fmt, intr, mount = world.camera_spec()
    sensors = [p.CameraSensor(p.SensorId("front"), fmt, intr, mount), p.SpeedSensor(), p.RouteSensor()]
    return [p.VehicleSpec(p.VehicleId(e.name), sensors) for e in world.egos]


def run_episode(sim: Simulator | None, world: World, episode: int, opts: RunOptions) -> EpisodeResult:
    """Drives one episode to its end; ``sim`` None drives without publishing (expert only)."""
    sc: Scenario = world.scenario
    world_id = p.WorldId(opts.world_id)
    ids = [p.VehicleId(e.name) for e in world.egos]
    bev = groundtruth.BirdsEye(world) if "bev" in opts.privileged else None
    fmt, intr, mount = world.camera_spec()
    events: list[list[p.EventKind]] = [[] for _ in world.egos]
    driven = [0.0 for _ in world.egos]
    last_xy = [world.ego_pose(i)[0] for i in range(len(world.egos))]
    previous_velocity: list[np.ndarray | None] = [None] * len(world.egos)
    fallbacks = 0
    if sim is not None:
        for i, vid in enumerate(ids):
            h = p.Header(world_id, vid, episode, 0, 0.0, time.time_ns())
            sim.publish_episode(h, p.EpisodeStart(sc.name, world.egos[i].route.length_m, sc.seed))
    start = time.perf_counter()
    step = 0
    period = CONTROL_DT_S
    while not all(e.monitor.ended is not None for e in world.egos):
        if opts.max_steps is not None and step >= opts.max_steps:
            break
        tick = time.perf_counter()
        headers = [p.Header(world_id, vid, episode, step, world.time_s, time.time_ns()) for vid in ids]
        if bev is not None:
            bev.record()
        if sim is not None:
            # Render every camera first, then publish back to back: the agent's
            # batch window then sees all vehicles of the step together.
            live = [i for i in range(len(world.egos)) if world.egos[i].monitor.ended is None]
            frames = {i: world.render(i) for i in live}  # a new array per call
            for i in live:
                h = headers[i]
                command, target = world.route_target(i)
                sim.publish_step(
                    header=h,
                    cameras=[p.CameraFrame(h, p.SensorId("front"), fmt, intr, mount, frames[i])],
                    speed=p.Speed(h, world.speed(i)),
                    route=p.Route(h, command, target, None),
                )
            for i in live:
                _publish_privileged(sim, world, i, headers[i], opts, bev, previous_velocity)
        if opts.driver == "expert":
            if sim is not None:
                sim.collect()  # nobody claims in expert runs; keeps the counters honest
            for i in range(len(world.egos)):
                world.apply(i, expert_mod.decide_for(world, i).controls)
        else:
            assert sim is not None
            applied = sim.collect()
            for i, vid in enumerate(ids):
                a = applied[vid]
                fallbacks += a.action is None
                world.apply(i, a.controls)
        step_events = world.step()
        step += 1
        for i, kinds in step_events.items():
            xy = world.ego_pose(i)[0]
            if world.egos[i].monitor.ended is None or kinds:
                driven[i] += float(np.linalg.norm(xy - last_xy[i]))
            last_xy[i] = xy
            events[i].extend(kinds)
            if sim is not None:
                for kind in kinds:
                    sim.publish_event(headers[i], kind)
        if step % 200 == 0:
            progress = ", ".join(f"{e.name} {e.monitor.completion * 100:.0f}%" for e in world.egos)
            log.info("%s step %d (%.0f s simulated): %s", sc.name, step, world.time_s, progress)
        if opts.pace:
            time.sleep(max(0.0, period - (time.perf_counter() - tick)))
    elapsed = time.perf_counter() - start
    scores = []
    for i, ego in enumerate(world.egos):
        end = ego.monitor.ended if ego.monitor.ended is not None else p.EndReason.ABORTED
        name = sc.name if len(world.egos) == 1 else f"{sc.name}/{ego.name}"
        scores.append(
            scoring.score_route(
                name, events[i], route_length_m=ego.route.length_m, driven_m=driven[i], end=end
            )
        )
        if sim is not None:
            h = p.Header(world_id, ids[i], episode, step, world.time_s, time.time_ns())
            sim.publish_episode(h, p.EpisodeEnd(end, float(min(1.0, max(0.0, ego.monitor.completion)))))
    notable = {
        e.name: [repr(k) for k in events[i] if not isinstance(k, p.RouteProgress | p.OutsideRouteLanes)][:50]
        for i, e in enumerate(world.egos)
    }
    return EpisodeResult(
        sc.name,
        episode,
        step,
        elapsed,
        scores,
        notable,
        sum(e.invalid for e in world.egos),
        sum(e.clamped for e in world.egos),
        fallbacks,
    )


def _publish_privileged(sim, world, i, header, opts, bev, previous_velocity) -> None:
    if "objects" in opts.privileged:
        sim.publish_privileged(groundtruth.objects(world, i, header))
    if bev is not None:
        sim.publish_privileged(bev.render(i, header))
    if "ego" in opts.privileged:
        state = groundtruth.ego_state(world, i, header, previous_velocity[i])
        previous_velocity[i] = np.array(state.velocity_in_ego_mps)
        sim.publish_privileged(state)
    if "expert" in opts.privileged:
        decision = expert_mod.decide_for(world, i)
        waypoints = expert_mod.waypoint_labels(world, i)
        sim.publish_privileged(
            p.ExpertLabel(
                header, expert_mod.EXPERT_NAME, decision.controls, waypoints, 0.5, decision.target_speed_mps
            )
        )


def summary(results: list[EpisodeResult]) -> dict[str, Any]:
    scores = [s for r in results for s in r.scores]
    steps = sum(r.steps for r in results)
    elapsed = sum(r.elapsed_s for r in results)
    return {
        **scoring.results(scores),
        "episodes": [r.to_json() for r in results],
        "steps": steps,
        "steps_per_s": steps / elapsed if elapsed > 0 else 0.0,
        "invalid_actions": sum(r.invalid_actions for r in results),
        "clamped_actions": sum(r.clamped_actions for r in results),
        "fallbacks": sum(r.fallbacks for r in results),
    }


def write_summary(path: str | None, data: dict[str, Any]) -> None:
    text = json.dumps(data, indent=2, default=str)
    if path:
        with open(path, "w") as f:
            f.write(text)
    print(text)


def parse_privileged(value: str) -> tuple[str, ...]:
    chosen = tuple(v for v in value.split(",") if v)
    for v in chosen:
        if v not in PRIVILEGED:
            raise argparse.ArgumentTypeError(
                f"unknown privileged topic {v!r}; choose from {', '.join(PRIVILEGED)}"
            )
    return chosen
