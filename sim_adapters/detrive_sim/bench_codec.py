"""The Python codec's cost per message, against a copy of the frame's pixels.

What a simulator adapter pays each step in Python before anything reaches
Zenoh: encoding the step's camera frame (256x256 RGB8 by default), speed
and route, and decoding the agent's action; and what an agent written in
Python pays to decode a frame. The baseline is ``bytes(pixels)``, one copy
of the frame's pixels, which encoding a frame cannot avoid.

Each figure is the median over ``--repeats`` timings of ``--number`` calls
each, with the fastest and slowest timing. Figures, not gates.

    python -m detrive_sim.bench_codec --json ../bench/out/codec-python.json
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
import timeit
from collections.abc import Callable
from pathlib import Path

import numpy as np

from . import protocol as p


def _cases(width: int, height: int) -> dict[str, Callable[[], object]]:
    pixels = (np.arange(width * height * 3, dtype=np.uint32) % 251).astype(np.uint8).reshape(height, width, 3)
    world, vehicle = p.WorldId("bench"), p.VehicleId("ego0")
    header = p.Header(world, vehicle, 0, 5, 0.25, time.time_ns())
    fmt = p.ImageFormat.packed(width, height, p.Encoding.RGB8)
    intrinsics = p.Intrinsics.from_hfov(width, height, math.radians(100))
    frame = p.CameraFrame(header, p.SensorId("front"), fmt, intrinsics, p.Pose3.identity(), pixels)
    speed = p.Speed(header, 3.0)
    route = p.Route(header, p.NavCommand.FOLLOW_LANE, (10.0, 0.0))
    action = p.Action(header, p.AgentId("agent0"), p.Controls(0.1, 0.5, 0.0), [(2.0, 0.1)] * 4)
    frame_payload, action_payload = p.encode(frame), p.encode(action)

    def step() -> None:
        p.encode(speed)
        p.encode(route)
        p.encode(frame)

    return {
        "copy of the pixels": lambda: bytes(pixels),
        "encode camera frame": lambda: p.encode(frame),
        "encode speed": lambda: p.encode(speed),
        "encode route": lambda: p.encode(route),
        "encode the step (speed, route, frame)": step,
        "decode action": lambda: p.decode(action_payload, p.Action),
        "decode camera frame (pixels borrowed)": lambda: p.decode(frame_payload, p.CameraFrame),
    }


def measure(width: int, height: int, number: int, repeats: int) -> list[dict[str, object]]:
    rows = []
    for name, call in _cases(width, height).items():
        call()
        times_us = [t / number * 1e6 for t in timeit.repeat(call, number=number, repeat=repeats)]
        rows.append(
            {
                "case": name,
                "median_us": statistics.median(times_us),
                "spread_us": [min(times_us), max(times_us)],
            }
        )
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m detrive_sim.bench_codec",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ap.add_argument("--width", type=int, default=256)
    ap.add_argument("--height", type=int, default=256)
    ap.add_argument("--number", type=int, default=2000, help="calls per timing (default: %(default)s)")
    ap.add_argument("--repeats", type=int, default=7, help="timings per case (default: %(default)s)")
    ap.add_argument("--json", metavar="FILE", help="write the figures to FILE")
    args = ap.parse_args(argv)
    rows = measure(args.width, args.height, args.number, args.repeats)
    print(
        f"Python codec, {args.width}x{args.height} RGB8 frame, median [min, max] of "
        f"{args.repeats} timings of {args.number} calls"
    )
    for row in rows:
        lo, hi = row["spread_us"]  # type: ignore[misc]
        print(f"  {row['case']:40s} {row['median_us']:8.2f} us [{lo:.2f}, {hi:.2f}]")
    if args.json:
        Path(args.json).write_text(
            json.dumps({"width": args.width, "height": args.height, "rows": rows}, indent=2)
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
