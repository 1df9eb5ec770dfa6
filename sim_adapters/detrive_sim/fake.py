"""A scripted fake simulator: the conformance kit's stand-in for a real one.

It announces a world of N vehicles, publishes a synthetic camera frame,
speed and route for each vehicle every step, collects the actions through
the real step protocol, and checks them. Use it to test an agent (yours or
``detrive serve``) without a simulator:

    python -m detrive_sim.fake --vehicles 8 --steps 200 --listen tcp/127.0.0.1:7447
    detrive serve --policy echo-step --connect tcp/127.0.0.1:7447

With ``--expect echo-step`` every applied action must carry the step it
answers and the controls that ``detrive serve --policy echo-step`` computes
for that step. It prints a JSON summary and exits non-zero if a check fails.

With ``--digest-actions`` the summary's ``actions_sha256`` digests the
applied action stream, byte for byte, step by step and vehicle by vehicle:
two runs with the same inputs and a deterministic policy give the same
digest wherever the processes run. With ``--zero-wall-time`` the headers
carry no wall-clock time (0, "unknown"), so the actions, which echo the
observation's header, are comparable too.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import logging
import math
import sys
import time
from typing import Any

import numpy as np

from . import protocol as p
from .net import ZenohArgs, add_zenoh_args
from .protocol.wire import to_f32
from .runtime import add_runtime_arg, open_session, open_world

__all__ = ["echo_step_controls", "main", "parser", "percentiles", "run", "step_ranges"]


def echo_step_controls(step: int) -> p.Controls:
    """What the echo-step policy answers to ``step`` (mirror of the Rust function)."""
    return p.Controls(to_f32((step % 199 - 99) / 100), to_f32((step % 100) / 100), 0.0)


def percentiles(values: list[float]) -> dict[str, float]:
    if not values:
        return {"count": 0, "p50_ms": 0.0, "p99_ms": 0.0, "max_ms": 0.0}
    a = np.sort(np.asarray(values))
    at = lambda q: float(a[round((len(a) - 1) * q)])  # noqa: E731
    return {"count": len(a), "p50_ms": at(0.5), "p99_ms": at(0.99), "max_ms": float(a[-1])}


def step_ranges(steps: list[int]) -> list[list[int]]:
    """Sorted steps as inclusive ``[first, last]`` runs: [1, 2, 3, 7] -> [[1, 3], [7, 7]]."""
    ranges: list[list[int]] = []
    for step in steps:
        if ranges and step == ranges[-1][1] + 1:
            ranges[-1][1] = step
        else:
            ranges.append([step, step])
    return ranges


def _vehicle_specs(n: int, width: int, height: int) -> list[p.VehicleSpec]:
    fmt = p.ImageFormat.packed(width, height, p.Encoding.RGB8)
    intr = p.Intrinsics.from_hfov(width, height, math.radians(100))
    mount = p.Pose3((1.3, 0.0, 1.5), (-0.5, 0.5, -0.5, 0.5))
    sensors = [p.CameraSensor(p.SensorId("front"), fmt, intr, mount), p.SpeedSensor(), p.RouteSensor()]
    return [p.VehicleSpec(p.VehicleId(f"ego{i}"), sensors) for i in range(n)]


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Runs the fake world and returns the summary."""
    mode: p.StepMode = (
        p.Lockstep(args.deadline_ms, p.Fallback[args.fallback.upper()])
        if args.step_mode == "lockstep"
        else p.RealTime()
    )
    specs = _vehicle_specs(args.vehicles, args.width, args.height)
    base = (np.add.outer(np.arange(args.height), np.arange(args.width)) % 256).astype(np.uint8)
    session = open_session(ZenohArgs.from_namespace(args), args.runtime)
    mismatches: list[str] = []
    by_agent: dict[str, int] = {}
    garbage = [b"definitely not a Detrive payload", b"DT\x09\x00\x04\x00" + bytes(40)]
    digest = hashlib.sha256() if args.digest_actions else None
    fallback_steps: list[int] = []
    try:
        with open_world(
            session,
            world=args.world,
            vehicles=specs,
            mode=mode,
            control_rate_hz=args.rate_hz,
            simulator=f"detrive_sim.fake {args.vehicles}x{args.width}x{args.height}",
        ) as sim:
            claimed = sim.wait_for_claims(args.wait_agents_s)
            if not claimed:
                logging.warning(
                    "not every vehicle was claimed within %.1f s; stepping anyway", args.wait_agents_s
                )
            period = 1.0 / args.rate_hz
            start = time.perf_counter()
            applied_total = 0
            total_steps = args.warmup_steps + args.steps
            progress_every = max(1, total_steps // 10)
            for step in range(total_steps):
                tick = time.perf_counter()
                if step == args.warmup_steps:
                    start = tick  # the timed steps start here
                if step % progress_every == 0:
                    logging.getLogger("detrive_sim.fake").info("step %d of %d", step, total_steps)
                sim_time = step * period
                pixels = np.repeat((base + np.uint8(step % 256))[:, :, None], 3, axis=2)
                for spec in specs:
                    wall = 0 if args.zero_wall_time else time.time_ns()
                    h = p.Header(args.world, spec.vehicle, args.episode, step, sim_time, wall)
                    frame = p.CameraFrame(
                        h,
                        p.SensorId("front"),
                        spec.sensors[0].format,
                        spec.sensors[0].intrinsics,
                        spec.sensors[0].ego_from_camera,
                        pixels,
                    )
                    speed = p.Speed(h, 5.0 + 0.01 * step)
                    route = p.Route(h, p.NavCommand.FOLLOW_LANE, (12.5, 0.25), None)
                    sim.publish_step(header=h, cameras=[frame], speed=speed, route=route)
                    if args.inject_garbage_every and step % args.inject_garbage_every == 0:
                        # Garbage and a wrong-version payload on a sensor key: the agent must
                        # count and drop them, and still serve the step from the real messages.
                        for junk in garbage:
                            session.put(p.keys.speed(args.world, spec.vehicle), junk)
                for vid, a in sim.collect().items():
                    if digest is not None:
                        digest.update(f"{vid}:".encode())
                        digest.update(b"-" if a.action is None else p.encode(a.action))
                    if a.action is None:
                        if not fallback_steps or fallback_steps[-1] != step:
                            fallback_steps.append(step)
                        continue
                    applied_total += 1
                    by_agent[a.action.agent] = by_agent.get(a.action.agent, 0) + 1
                    if a.action.header.step != step and isinstance(mode, p.Lockstep):
                        mismatches.append(f"{vid} step {step}: action answers step {a.action.header.step}")
                    if args.expect == "echo-step" and a.action.controls != echo_step_controls(
                        a.action.header.step
                    ):
                        mismatches.append(
                            f"{vid} step {step}: controls {a.action.controls} do not echo the step"
                        )
                    if args.expect == "brake" and a.action.controls != p.Controls.BRAKE:
                        mismatches.append(
                            f"{vid} step {step}: controls {a.action.controls} are not full brake"
                        )
                if isinstance(mode, p.RealTime) or args.pace:
                    time.sleep(max(0.0, period - (time.perf_counter() - tick)))
            elapsed = time.perf_counter() - start
            counters = sim.counters()
    finally:
        session.close()
    per_vehicle = {
        str(vid): {
            "applied": c.applied,
            "fallbacks": c.fallbacks,
            "missed_deadlines": c.missed_deadlines,
            "stale": c.stale,
            "wrong_episode": c.wrong_episode,
            "not_claimed": c.not_claimed,
            "decode_errors": c.decode_errors,
        }
        for vid, c in counters.items()
    }
    # Each vehicle's last --steps round trips: the timed steps', when every
    # step was answered (a vehicle has at most one a step).
    round_trips = [ms for c in counters.values() for ms in list(c.round_trip_ms)[-args.steps :]]
    totals = {k: sum(v[k] for v in per_vehicle.values()) for k in next(iter(per_vehicle.values()))}
    return {
        "world": args.world,
        "mode": args.step_mode,
        "vehicles": args.vehicles,
        "steps": args.steps,
        "warmup_steps": args.warmup_steps,
        "all_claimed": claimed,
        "elapsed_s": elapsed,
        "steps_per_s": args.steps / elapsed if elapsed > 0 else 0.0,
        "applied": applied_total,
        "applied_by_agent": by_agent,
        **{k: v for k, v in totals.items() if k != "applied"},
        "mismatches": len(mismatches),
        "actions_sha256": digest.hexdigest() if digest is not None else None,
        "fallback_steps": step_ranges(fallback_steps),
        "first_mismatches": mismatches[:5],
        "round_trip_ms": percentiles(round_trips),
        "per_vehicle": per_vehicle,
    }


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m detrive_sim.fake",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ap.add_argument("--world", default="default", help="world id (default: %(default)s)")
    ap.add_argument(
        "--vehicles", type=int, default=1, help="number of vehicles ego0..egoN-1 (default: %(default)s)"
    )
    ap.add_argument("--steps", type=int, default=100, help="steps to run (default: %(default)s)")
    ap.add_argument(
        "--warmup-steps",
        type=int,
        default=0,
        metavar="N",
        help="steps run before the timed ones, served and checked like them but left out of "
        "steps_per_s and round_trip_ms (a model's first forward passes are slow; default: %(default)s)",
    )
    ap.add_argument("--episode", type=int, default=0, help="episode number (default: %(default)s)")
    ap.add_argument(
        "--step-mode",
        choices=["lockstep", "realtime"],
        default="lockstep",
        help="lockstep (default) or real time",
    )
    ap.add_argument("--deadline-ms", type=int, default=1000, help="lockstep deadline (default: %(default)s)")
    ap.add_argument("--fallback", choices=["brake", "hold", "zero"], default="brake")
    ap.add_argument("--rate-hz", type=float, default=20.0, help="control rate (default: %(default)s)")
    ap.add_argument("--width", type=int, default=64, help="camera width (default: %(default)s)")
    ap.add_argument("--height", type=int, default=64, help="camera height (default: %(default)s)")
    ap.add_argument(
        "--wait-agents-s", type=float, default=30.0, help="how long to wait for claims (default: %(default)s)"
    )
    ap.add_argument(
        "--expect",
        choices=["none", "echo-step", "brake"],
        default="none",
        help="check every applied action against a scripted policy (brake: the failing policy's fallback)",
    )
    ap.add_argument("--pace", action="store_true", help="lockstep too: no faster than --rate-hz in wall time")
    ap.add_argument(
        "--inject-garbage-every",
        type=int,
        default=0,
        metavar="N",
        help="every N steps, also publish a garbage and a wrong-version payload on each speed key",
    )
    ap.add_argument(
        "--require-all", action="store_true", help="fail unless every step of every vehicle got its action"
    )
    ap.add_argument(
        "--digest-actions",
        action="store_true",
        help="digest the applied action stream (actions_sha256 in the summary)",
    )
    ap.add_argument(
        "--zero-wall-time",
        action="store_true",
        help="headers carry wall time 0 (unknown), so that runs' action streams compare byte for byte",
    )
    ap.add_argument("--summary-json", metavar="FILE", help="also write the summary to FILE")
    add_zenoh_args(ap)
    add_runtime_arg(ap)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    if args.vehicles < 1 or args.steps < 1:
        print("error: --vehicles and --steps must be at least 1", file=sys.stderr)
        return 2
    if args.warmup_steps < 0:
        print("error: --warmup-steps must be 0 or more", file=sys.stderr)
        return 2
    summary = run(args)
    rt = summary["round_trip_ms"]
    logging.getLogger("detrive_sim.fake").info(
        "%d vehicles x %d steps in %.1f s (%.0f steps/s): %d actions applied, %d fallbacks, "
        "%d missed deadlines, %d stale, %d mismatches; round trip p50 %.2f ms, p99 %.2f ms",
        args.vehicles,
        args.steps,
        summary["elapsed_s"],
        summary["steps_per_s"],
        summary["applied"],
        summary["fallbacks"],
        summary["missed_deadlines"],
        summary["stale"],
        summary["mismatches"],
        rt["p50_ms"],
        rt["p99_ms"],
    )
    text = json.dumps(summary, indent=2)
    print(text)
    if args.summary_json:
        with open(args.summary_json, "w") as f:
            f.write(text + "\n")
    failed = summary["mismatches"] > 0
    expected = args.vehicles * (args.warmup_steps + args.steps)
    if args.require_all and summary["applied"] != expected:
        print(f"error: {summary['applied']} of {expected} steps got their action", file=sys.stderr)
        failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
