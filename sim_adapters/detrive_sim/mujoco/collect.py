"""Training data from the expert: drive scenarios, record the student's
inputs and the expert's waypoints, write safetensors shards.

Each sample holds what the model reads and what it must predict:
``images`` [3, h, w] uint8 (the 256x256 camera averaged down 2x2, which is
what the policy's bilinear resize makes of it), ``speed_mps``, ``command``
(``NavCommand`` index), ``target_point`` and ``waypoints`` [4, 2] in the
reference frame (x right, y backwards), and the expert's ``controls``
(steer, throttle, brake; the CILRS target), and the detection targets:
``boxes`` [MAX_BOXES, 4] (cx, cy, w, h relative to the image) with
``box_classes`` [MAX_BOXES] (``ObjectClass``, -1 where there is no box): the
visible actors' image boxes from the occlusion-aware ground truth, the
largest first.

Noise injection (as in the reference work): now and then the applied
steering is perturbed for about a second, so the data holds recovery
states. The label is always the expert's own plan: for clean stretches its
logged future positions, for perturbed ones a rollout of the expert from
the perturbed state on a copy of the simulation.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .. import protocol as p
from ..net import ZenohArgs, add_zenoh_args
from ..runtime import add_runtime_arg
from . import expert as expert_mod
from . import groundtruth, suites
from .world import World

if TYPE_CHECKING:
    from ..runtime import AnySimulator
    from .privileged import Privileged

__all__ = ["Sample", "collect_scenario", "main"]

log = logging.getLogger("detrive_sim.mujoco.collect")

LABEL_STEPS = (10, 20, 30, 40)
"""Future control steps of the 4 waypoints: 0.5 s apart at 20 Hz."""

MAX_BOXES = 16
"""Detection targets kept per sample (the compact model has 16 queries)."""


@dataclass
class Sample:
    image: np.ndarray
    speed_mps: float
    command: int
    target_point: tuple[float, float]
    controls: tuple[float, float, float]
    step: int
    pose: tuple[float, float, float]
    """x, y, yaw at the sample (for labels from the logged future)."""
    boxes: np.ndarray
    """[MAX_BOXES, 5]: class (-1 for none), cx, cy, w, h relative to the image."""
    waypoints: np.ndarray | None = None
    """[4, 2] reference frame, set at once for perturbed states."""


def reference_from_ego(forward: float, left: float) -> tuple[float, float]:
    return (-left, -forward)


def downsample(image: np.ndarray, factor: int) -> np.ndarray:
    """[h, w, 3] -> [3, h/f, w/f] by averaging f x f blocks (bilinear at an exact 1/f)."""
    if factor == 1:
        return np.ascontiguousarray(image.transpose(2, 0, 1))
    h, w, c = image.shape
    pooled = image.reshape(h // factor, factor, w // factor, factor, c).mean(axis=(1, 3))
    return np.ascontiguousarray(np.round(pooled).astype(np.uint8).transpose(2, 0, 1))


def detection_targets(objects: p.GroundTruthObjects, width: int, height: int) -> np.ndarray:
    """The visible objects' image boxes as [MAX_BOXES, 5] rows (class, cx, cy, w, h
    relative to the image), the largest first, padded with class -1."""
    rows = []
    for obj in objects.objects:
        if obj.box_in_image is None:
            continue
        (x0, y0), (x1, y1) = obj.box_in_image.min_px, obj.box_in_image.max_px
        rows.append(
            (
                int(obj.object_class),
                (x0 + x1) / 2 / width,
                (y0 + y1) / 2 / height,
                (x1 - x0) / width,
                (y1 - y0) / height,
            )
        )
    rows.sort(key=lambda r: -r[3] * r[4])
    out = np.zeros((MAX_BOXES, 5), np.float32)
    out[:, 0] = -1
    if rows:
        kept = np.array(rows[:MAX_BOXES], np.float32)
        out[: len(kept)] = kept
    return out


def _boxes(world: World, header: p.Header) -> np.ndarray:
    return detection_targets(groundtruth.objects(world, 0, header), world.width, world.height)


def logged_future_labels(
    samples: list[Sample], poses: list[tuple[float, float, float]], skip: set[int]
) -> list[Sample]:
    """Labels the samples that have none with the driver's own logged future
    positions (``poses[k]``: x, y, yaw at step k) in the sample's ego frame;
    drops those whose future is too short or passes a step of ``skip``."""
    kept = []
    for s in samples:
        if s.waypoints is None:
            horizon = range(s.step, s.step + LABEL_STEPS[-1] + 1)
            if s.step + LABEL_STEPS[-1] >= len(poses) or any(k in skip for k in horizon):
                continue
            x0, y0, yaw0 = s.pose
            c, sn = math.cos(yaw0), math.sin(yaw0)
            wps = []
            for k in LABEL_STEPS:
                x, y, _ = poses[s.step + k]
                dx, dy = x - x0, y - y0
                wps.append(reference_from_ego(c * dx + sn * dy, -sn * dx + c * dy))
            s.waypoints = np.array(wps, np.float32)
        kept.append(s)
    return kept


def collect_scenario(
    sc: suites.Scenario,
    *,
    every: int,
    factor: int,
    noise_rate: float,
    rng: np.random.Generator,
    max_steps: int = 4000,
) -> tuple[list[Sample], int]:
    """Drives one scenario with the (noisy) expert; returns its labelled samples
    and the number of control steps driven."""
    world = World(sc)
    header = p.Header(p.WorldId("collect"), p.VehicleId("ego0"), 0, 0, 0.0, 0)
    samples: list[Sample] = []
    poses: list[tuple[float, float, float]] = []
    noisy_until = -1
    noise = 0.0
    noisy_steps: set[int] = set()
    while world.egos[0].monitor.ended is None and world.step_index < max_steps:
        step = world.step_index
        xy, yaw = world.ego_pose(0)
        poses.append((float(xy[0]), float(xy[1]), yaw))
        decision = expert_mod.decide_for(world, 0)
        if step > noisy_until and rng.random() < noise_rate:
            noisy_until = step + int(rng.integers(10, 25))
            noise = float(rng.choice([-1, 1]) * rng.uniform(0.15, 0.4))
        perturbed = step <= noisy_until
        if perturbed:
            noisy_steps.add(step)
        if step % every == 0:
            command, target = world.route_target(0)
            sample = Sample(
                downsample(world.render(0), factor),
                world.speed(0),
                int(command),
                reference_from_ego(*target),
                (decision.controls.steer, decision.controls.throttle, decision.controls.brake),
                step,
                poses[-1],
                _boxes(world, header),
            )
            if perturbed:
                labels = expert_mod.waypoint_labels(world, 0)
                sample.waypoints = np.array([reference_from_ego(f, lft) for f, lft in labels], np.float32)
            samples.append(sample)
        controls = decision.controls
        if perturbed:
            controls = p.Controls(
                float(np.clip(controls.steer + noise, -1, 1)), controls.throttle, controls.brake
            )
        world.apply(0, controls)
        world.step()
    xy, yaw = world.ego_pose(0)
    poses.append((float(xy[0]), float(xy[1]), yaw))
    steps = world.step_index
    world.close()
    # Clean stretches: the expert's own logged future, in the sample's ego frame.
    kept = logged_future_labels(samples, poses, noisy_steps)
    return kept, steps


def route_outcome(world: World, name: str, collisions: int) -> dict:
    """A driven route's line of ``student_outcomes.json``: its steps,
    completion, collisions and how it ended (``aborted``: it had not when
    the collector stopped it)."""
    monitor = world.egos[0].monitor
    # ROUTE_COMPLETED is 0: test for None, not truth.
    end = monitor.ended if monitor.ended is not None else p.EndReason.ABORTED
    return {
        "scenario": name,
        "steps": world.step_index,
        "completion": monitor.completion,
        "collisions": collisions,
        "end": end.name.lower(),
    }


def collect_student(
    sim,
    sc: suites.Scenario,
    episode: int,
    *,
    world_id: str,
    every: int,
    factor: int,
    max_steps: int,
    teacher: bool = False,
    rollouts: AnySimulator | None = None,
    stop_at_collision: bool = False,
) -> tuple[list[Sample], dict]:
    """DAgger: the student (an agent over Zenoh) drives; every recorded state is
    labelled by the expert's rollout from that state: the rule-based
    expert's on a copy of the physics, or with ``rollouts`` (the world of
    an agent that is the expert, the RL expert) that agent's own, see
    :func:`teacher_rollout`. Returns the samples and the episode's outcome;
    a state whose rollout fell back has no sample.

    ``teacher``: the agent over Zenoh is the teacher instead (the RL expert,
    which reads the bird's-eye view and ego state published for it): its
    applied controls and its own logged future positions are the labels.

    ``stop_at_collision``: the drive ends at the step of its first
    collision (outcome ``end``: ``collision``), and with it the samples: a
    teacher pinned against what it hit stands on with the throttle on
    through green phases, and its logged future says "stand"; the samples
    of the last 2 s before the collision have no future to label them and
    are dropped with it."""
    world = World(sc)
    source = world.privileged(("bev", "ego")) if teacher else None
    seen_by_teacher = world.privileged(("bev", "ego")) if rollouts is not None else None
    poses: list[tuple[float, float, float]] = []
    fell_back: set[int] = set()
    fmt, intr, mount = world.camera_spec()
    vid = p.VehicleId("ego0")
    wid = p.WorldId(world_id)
    samples: list[Sample] = []
    collisions = rollouts_fell_back = 0
    while world.egos[0].monitor.ended is None and world.step_index < max_steps:
        step = world.step_index
        labels = None
        if seen_by_teacher is not None:
            seen_by_teacher.record()
            if step % every == 0:
                # One episode of the teacher's world per rollout, numbered in order.
                labels = teacher_rollout(world, seen_by_teacher, rollouts, episode * max_steps + step)
                rollouts_fell_back += labels is None
        header = p.Header(wid, vid, episode, step, world.time_s, time.time_ns())
        pixels = world.render(0)
        command, target = world.route_target(0)
        sim.publish_step(
            header=header,
            cameras=[p.CameraFrame(header, p.SensorId("front"), fmt, intr, mount, pixels)],
            speed=p.Speed(header, world.speed(0)),
            route=p.Route(header, command, target, None),
        )
        xy, yaw = world.ego_pose(0)
        poses.append((float(xy[0]), float(xy[1]), yaw))
        if source is not None:
            source.record()
            for message in source.messages(0, header):
                sim.publish_privileged(message)
        if step % every == 0 and (rollouts is None or labels is not None):
            if labels is not None:
                controls, waypoints = labels
            elif source is None:
                decision = expert_mod.decide_for(world, 0)
                c = decision.controls
                controls = (c.steer, c.throttle, c.brake)
                labels = expert_mod.waypoint_labels(world, 0)
                waypoints = np.array([reference_from_ego(f, lft) for f, lft in labels], np.float32)
            else:
                # The teacher's: its applied controls below, its logged future at the end.
                controls, waypoints = (0.0, 0.0, 0.0), None
            samples.append(
                Sample(
                    downsample(pixels, factor),
                    world.speed(0),
                    int(command),
                    reference_from_ego(*target),
                    controls,
                    step,
                    poses[-1],
                    _boxes(world, header),
                    waypoints,
                )
            )
        applied = sim.collect()[vid]
        if applied.action is None:
            fell_back.add(step)
        if source is not None and samples and samples[-1].step == step:
            c = applied.controls
            samples[-1].controls = (c.steer, c.throttle, c.brake)
        world.apply(0, applied.controls)
        events = world.step()[0]
        hits = sum(isinstance(e, p.Collision) for e in events)
        collisions += hits
        if stop_at_collision and hits:
            break
    outcome = route_outcome(world, sc.name, collisions)
    if stop_at_collision and collisions:
        outcome["end"] = "collision"
    if rollouts is not None:
        outcome["teacher_fell_back"] = rollouts_fell_back
    xy, yaw = world.ego_pose(0)
    poses.append((float(xy[0]), float(xy[1]), yaw))
    world.close()
    if source is not None:
        # A step that fell back was not the teacher's: no label through it.
        samples = logged_future_labels(samples, poses, fell_back)
    return samples, outcome


def teacher_rollout(
    world: World, seen: Privileged, teacher: AnySimulator, episode: int
) -> tuple[tuple[float, float, float], np.ndarray] | None:
    """DAgger with an agent as the expert: from the current state, the
    agent of ``teacher``'s world (the RL expert, which reads the bird's-eye
    view and ego state of ``seen``) drives the world itself for 2 s, as
    episode ``episode`` of its own world; then the world and ``seen``'s
    history are put back as they were. Traffic, pedestrians and lights move
    on as in the drive itself. Returns the teacher's first controls and its
    positions :data:`LABEL_STEPS` on, in the reference frame; None when a
    step fell back (no action in time): that label would not be the
    teacher's. The current step must be recorded in ``seen`` already; the
    ego state's acceleration is zero at the rollout's first step (the
    expert does not read it)."""
    saved, history = world.snapshot(), seen.history()
    seen.previous_velocity = [None] * len(seen.previous_velocity)
    vid = p.VehicleId("ego0")
    xy0, yaw0 = world.ego_pose(0)
    c0, s0 = math.cos(yaw0), math.sin(yaw0)
    first: p.Controls | None = None
    waypoints = []
    try:
        for k in range(LABEL_STEPS[-1]):
            if k > 0:
                seen.record()
            header = p.Header(teacher.world, vid, episode, k, world.time_s, time.time_ns())
            command, target = world.route_target(0)
            teacher.publish_step(
                header=header,
                cameras=[],
                speed=p.Speed(header, world.speed(0)),
                route=p.Route(header, command, target, None),
            )
            for message in seen.messages(0, header):
                teacher.publish_privileged(message)
            applied = teacher.collect()[vid]
            if applied.action is None:
                return None
            if first is None:
                first = applied.controls
            world.apply(0, applied.controls)
            world.step()
            if k + 1 in LABEL_STEPS:
                d = world.ego_pose(0)[0] - xy0
                waypoints.append(reference_from_ego(c0 * d[0] + s0 * d[1], -s0 * d[0] + c0 * d[1]))
    finally:
        world.restore(saved)
        seen.restore_history(history)
    assert first is not None
    return (first.steer, first.throttle, first.brake), np.array(waypoints, np.float32)


def write_shard(path: Path, samples: list[Sample], meta: dict) -> None:
    from safetensors.numpy import save_file

    tensors = {
        "images": np.stack([s.image for s in samples]),
        "speed_mps": np.array([s.speed_mps for s in samples], np.float32),
        "command": np.array([s.command for s in samples], np.int64),
        "target_point": np.array([s.target_point for s in samples], np.float32),
        "waypoints": np.stack([s.waypoints for s in samples]).astype(np.float32),
        "controls": np.array([s.controls for s in samples], np.float32),
        "boxes": np.stack([s.boxes[:, 1:] for s in samples]).astype(np.float32),
        "box_classes": np.stack([s.boxes[:, 0] for s in samples]).astype(np.int64),
    }
    tmp = path.with_suffix(".partial")
    save_file(tensors, str(tmp), metadata={"detrive.dataset": json.dumps(meta)})
    tmp.replace(path)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m detrive_sim.mujoco.collect",
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    which = ap.add_mutually_exclusive_group()
    which.add_argument("--suite", choices=suites.SUITES, default="train")
    which.add_argument("--scenario", action="append")
    ap.add_argument("--out", type=Path, required=True, help="directory of shards (one per scenario)")
    ap.add_argument("--every", type=int, default=2, help="record every N-th control step")
    ap.add_argument("--size", type=int, default=128, help="stored image size (the 256 camera averaged down)")
    ap.add_argument("--noise-rate", type=float, default=0.02, help="chance per step to start a perturbation")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument(
        "--part", default="0/1", help="K/N: take every N-th scenario starting at K (parallel runs)"
    )
    ap.add_argument(
        "--student",
        action="store_true",
        help="DAgger: an agent over Zenoh drives (connect it to --listen), the expert labels every state",
    )
    ap.add_argument(
        "--teacher",
        choices=["autopilot", "agent", "agent-rollout"],
        default="autopilot",
        help="with --student: who labels the states. autopilot: the rule-based expert's rollout "
        "(DAgger); agent: the agent over Zenoh is the teacher (the RL expert: it gets the "
        "bird's-eye view and ego state), its controls and its logged future are the labels; "
        "agent-rollout: DAgger with the agent of --teacher-world as the expert (the RL expert): "
        "at each recorded state of the student's drive it drives the world for 2 s, its first "
        "controls and its positions are the labels, then the world is put back",
    )
    ap.add_argument(
        "--keep-after-collision",
        action="store_true",
        help="with --teacher agent: drive and record on after the teacher's first collision of a "
        "route (by default its demonstration of the route ends there, and with it the samples of "
        "the 2 s before: a teacher pinned against what it hit teaches standing)",
    )
    ap.add_argument(
        "--teacher-world",
        default="dagger-teacher",
        help="with --teacher agent-rollout: the world id the teacher serves (a camera-less ego0)",
    )
    ap.add_argument("--world", default="dagger", help="with --student: the world id the agent serves")
    ap.add_argument("--max-steps", type=int, default=1500, help="with --student: end a route after N steps")
    ap.add_argument("--wait-agents-s", type=float, default=120.0)
    add_zenoh_args(ap)
    add_runtime_arg(ap)
    args = ap.parse_args(argv)
    if args.keep_after_collision and not (args.student and args.teacher == "agent"):
        ap.error("--keep-after-collision is for --student --teacher agent (the RL expert drives)")
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    scenarios = [suites.scenario(n) for n in args.scenario] if args.scenario else suites.suite(args.suite)
    k, n = (int(v) for v in args.part.split("/"))
    scenarios = scenarios[k::n]
    args.out.mkdir(parents=True, exist_ok=True)
    factor = 256 // args.size
    if args.student:
        return _main_student(args, scenarios, factor)
    total, steps, start = 0, 0, time.perf_counter()
    for i, sc in enumerate(scenarios):
        shard = args.out / f"{sc.name}.safetensors"
        if shard.is_file():
            log.info("%s: already collected, skipped", sc.name)
            continue
        rng = np.random.default_rng([args.seed, sc.seed])
        samples, driven = collect_scenario(
            sc, every=args.every, factor=factor, noise_rate=args.noise_rate, rng=rng
        )
        steps += driven
        if samples:
            write_shard(
                shard, samples, {"scenario": sc.name, "seed": sc.seed, "every": args.every, "size": args.size}
            )
        total += len(samples)
        elapsed = time.perf_counter() - start
        log.info(
            "[%d/%d] %s: %d samples (%d in all, %.0f s, %.1f steps/s)",
            i + 1,
            len(scenarios),
            sc.name,
            len(samples),
            total,
            elapsed,
            steps / max(elapsed, 1e-9),
        )
    elapsed = time.perf_counter() - start
    summary = {"scenarios": len(scenarios), "samples": total, "steps": steps, "seconds": elapsed}
    summary["steps_per_s"] = steps / elapsed if steps else None
    (args.out / f"collect_summary_part{k}of{n}.json").write_text(json.dumps(summary, indent=2))
    return 0


def _main_student(args: argparse.Namespace, scenarios: list[suites.Scenario], factor: int) -> int:
    from ..episodes import vehicle_specs
    from ..runtime import open_session, open_world

    session = open_session(ZenohArgs.from_namespace(args), args.runtime)
    outcomes = []
    total, start = 0, time.perf_counter()
    try:
        first = World(scenarios[0])
        specs = vehicle_specs(first)
        first.close()
        rollout = args.teacher == "agent-rollout"
        lockstep = p.Lockstep(10_000, p.Fallback.BRAKE)
        with contextlib.ExitStack() as stack:
            sim = stack.enter_context(
                open_world(
                    session,
                    world=args.world,
                    vehicles=specs,
                    mode=lockstep,
                    control_rate_hz=20.0,
                    simulator="detrive_sim.mujoco.collect --student",
                )
            )
            # The teacher's world: no camera, it reads the ground truth.
            teacher = (
                stack.enter_context(
                    open_world(
                        session,
                        world=args.teacher_world,
                        vehicles=[p.VehicleSpec(p.VehicleId("ego0"), [p.SpeedSensor(), p.RouteSensor()])],
                        mode=lockstep,
                        control_rate_hz=20.0,
                        simulator="detrive_sim.mujoco.collect --teacher agent-rollout",
                    )
                )
                if rollout
                else None
            )
            for world in (sim, teacher):
                if world is not None and not world.wait_for_claims(args.wait_agents_s):
                    log.error(
                        "no agent claimed the vehicle of %s within %.0f s", world.world, args.wait_agents_s
                    )
                    return 1
            for i, sc in enumerate(scenarios):
                samples, outcome = collect_student(
                    sim,
                    sc,
                    i,
                    world_id=args.world,
                    every=args.every,
                    factor=factor,
                    max_steps=args.max_steps,
                    teacher=args.teacher == "agent",
                    rollouts=teacher,
                    stop_at_collision=args.teacher == "agent" and not args.keep_after_collision,
                )
                outcomes.append(outcome)
                if samples:
                    meta = {
                        "scenario": sc.name,
                        "seed": sc.seed,
                        "every": args.every,
                        "student": args.teacher != "agent",
                        "teacher": "autopilot" if args.teacher == "autopilot" else "rl-expert",
                    }
                    write_shard(args.out / f"{sc.name}.safetensors", samples, meta)
                total += len(samples)
                log.info(
                    "[%d/%d] %s: student %.0f%%, %d collisions, %s; %d samples (%d in all, %.0f s)",
                    i + 1,
                    len(scenarios),
                    sc.name,
                    100 * outcome["completion"],
                    outcome["collisions"],
                    outcome["end"],
                    len(samples),
                    total,
                    time.perf_counter() - start,
                )
    finally:
        session.close()
    k, n = (int(v) for v in args.part.split("/"))
    name = "student_outcomes.json" if n == 1 else f"student_outcomes_part{k}of{n}.json"
    (args.out / name).write_text(json.dumps(outcomes, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
