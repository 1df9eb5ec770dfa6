"""Bridge step overhead against a raw Zenoh ping-pong, same process layout.

Both runs: this Python process listens on loopback, a Rust process connects.

* **raw**: ``detrive raw-echo`` answers each put of the frame's bytes (a
  256x256 RGB frame plus the size of a speed and a route message) with an
  action-sized reply. No protocol, no encoding, no assembly.
* **bridge**: the simulator runtime publishes a real camera frame, speed and
  route for one vehicle in lockstep and waits for the action of
  ``detrive serve --policy echo-step``.
  The echo policy is instant, so the Zenoh callback that completes the
  step answers it, as ``raw-echo`` does (``detrive serve``'s default).
* **bridge_native**: the bridge row with the native simulator runtime
  (``detrive_sim.native``: the same Python calls, the step's Zenoh side
  in Rust with the interpreter lock released).
* **bridge_thread**: the bridge row with ``detrive serve --policy-thread``: the
  policy runs on the policy thread, where a network runs, and each step
  pays that thread's wake-up.
* **bridge_spin** (with ``--spin-us US``): bridge_thread with ``--spin-us
  US``, the policy thread spinning for the step's last part instead of
  sleeping.
* **bridge_against** (with ``--against DETRIVE``): the bridge as served by
  another build of ``detrive``, timed in the same repeats against the same
  raw loop: an A/B of two builds that the machine's drift does not skew.

Each figure is the median (and p99) of the per-step round trip over
``--steps`` steps after ``--warmup``, timed in this process's main thread
from the start of the step's puts until it holds the answer (raw: the
reply's callback has woken it; bridge: ``collect`` has returned the
action, decoded and checked), repeated ``--repeats`` times on the
same processes; the table gives the median of the repeats and their
spread. Figures, not gates.

Within a repeat the loops take turns, ``--block`` steps each (after
``--rewarm`` untimed steps, as the switch from the other loop leaves the
caches cold), until each has timed ``--steps``: every loop's figure is
then drawn from the same stretch of the machine's time, and a spell of
the shared machine running slower or faster (they last seconds here, and
move a figure by up to 2x) weighs on all loops alike instead of on the
one whose window it fell in. Each repeat's ratio of a bridge to the raw
loop is of steps timed within the same second or so.

Both runs are made with Zenoh's shared memory off and on (``--shm``): on,
payloads over 3 KiB travel through a shared-memory pool between the two
processes instead of the loopback socket (Zenoh's transport optimisation;
both sides must have it: the Python wheel does, and ``detrive`` is built
with zenoh's ``shared-memory`` feature; a build without it falls back to the
socket, and ``--shm on`` then measures the socket again).

    python -m detrive_sim.bench_bridge --detrive ../target/release/detrive

Fleets (many vehicles in lockstep, echo-step or a model) are timed by
``detrive bench``.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import itertools
import json
import math
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import zenoh

from . import protocol as p
from .fake import percentiles
from .net import ZenohArgs
from .runtime import open_session, open_world

REQUEST, REPLY = "detrive-bench/request", "detrive-bench/reply"
_FRONT = p.SensorId("front")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _frame(width: int, height: int, header: p.Header, pixels: np.ndarray) -> p.CameraFrame:
    """A frame of a camera whose format, intrinsics and mount are made once
    (as the MuJoCo and SUMO adapters make theirs)."""
    fmt, intrinsics, mount = _camera(width, height)
    return p.CameraFrame(header, _FRONT, fmt, intrinsics, mount, pixels)


@functools.cache
def _camera(width: int, height: int) -> tuple[p.ImageFormat, p.Intrinsics, p.Pose3]:
    return (
        p.ImageFormat.packed(width, height, p.Encoding.RGB8),
        p.Intrinsics.from_hfov(width, height, math.radians(100)),
        p.Pose3.identity(),
    )


def _ratio_prefix(variant: str) -> str:
    """The prefix of a bridge row's ratio keys: bridge -> "", bridge_thread
    -> "thread_" (thread_ratio_p50, ...)."""
    rest = variant.removeprefix("bridge").removeprefix("_")
    return f"{rest}_" if rest else ""


def shm_config(directory: Path, enabled: bool) -> Path:
    """A Zenoh config file with shared memory on or off (and scouting off)."""
    path = directory / f"zenoh-shm-{'on' if enabled else 'off'}.json5"
    config = {
        # No gossip either, as a precaution: the loops of one run are up at
        # once, each a session of this process with its one Rust peer, and
        # none should learn of another's.
        "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
        "transport": {"shared_memory": {"enabled": enabled}},
    }
    path.write_text(json.dumps(config))
    return path


def _stop(proc: subprocess.Popen, timeout_s: float) -> None:
    """Waits for ``proc`` to exit, killing it after ``timeout_s``."""
    try:
        proc.wait(timeout_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def _serve(detrive: str, world: str, port: int, metrics: Path, *extra: str) -> subprocess.Popen:
    """``detrive serve`` for ``world``, connected to this process on ``port``,
    leaving with the world and writing its final metrics to ``metrics``."""
    return subprocess.Popen(
        [
            detrive,
            "serve",
            "--world",
            world,
            "--exit-with-world",
            "--report-every-s",
            "0",
            "--metrics-json",
            str(metrics),
            "--connect",
            f"tcp/127.0.0.1:{port}",
            *extra,
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )


class RawLoop:
    """``detrive raw-echo`` connected to a session of this process: each
    :meth:`measure` times a window of round trips on the same processes."""

    def __init__(self, detrive: str, payload_bytes: int, config: Path) -> None:
        port = _free_port()
        with contextlib.ExitStack() as undo:  # what is up so far, taken down if set-up fails
            self._session = ZenohArgs(listen=[f"tcp/127.0.0.1:{port}"], zenoh_config=str(config)).open()
            undo.callback(self._session.close)
            self._echo = subprocess.Popen(
                [
                    detrive,
                    "raw-echo",
                    "--zenoh-config",
                    str(config),
                    "--connect",
                    f"tcp/127.0.0.1:{port}",
                    "--reply-bytes",
                    "96",
                ],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
            undo.callback(_stop, self._echo, 0)
            self._got = threading.Event()
            ready = threading.Event()
            self._sub = self._session.declare_subscriber(REPLY, lambda _s: self._got.set())
            self._live = self._session.liveliness().declare_subscriber(
                f"{REPLY}/ready", lambda _s: ready.set(), history=True
            )
            if not ready.wait(30):
                raise RuntimeError("detrive raw-echo did not come up")
            self._pub = self._session.declare_publisher(
                REQUEST, congestion_control=zenoh.CongestionControl.BLOCK
            )
            self._data = bytes(np.arange(payload_bytes, dtype=np.uint32).astype(np.uint8))
            undo.pop_all()

    def run(self, steps: int, warmup: int) -> dict[str, list[float]]:
        """``steps`` timed steps after ``warmup`` untimed ones: each one's
        round trip (``trip_ms``) and put (``put_ms``, to set against the
        bridge's puts)."""
        samples, puts = [], []
        for i in range(warmup + steps):
            self._got.clear()
            t0 = time.perf_counter()
            self._pub.put(self._data)
            t1 = time.perf_counter()
            if not self._got.wait(5):
                raise RuntimeError("raw echo reply lost")
            if i >= warmup:
                samples.append((time.perf_counter() - t0) * 1e3)
                puts.append((t1 - t0) * 1e3)
        return {"trip_ms": samples, "put_ms": puts}

    def close(self) -> None:
        try:
            self._echo.terminate()
            _stop(self._echo, 10)
        finally:
            self._session.close()


class BridgeLoop:
    """The simulator runtime and ``detrive serve --policy echo-step`` for one
    vehicle of world ``world`` in lockstep: each :meth:`run` times a
    block of steps on the same processes.

    :meth:`run` gives each step's round trip (``trip_ms``), and its parts:
    ``publish_ms`` (this process: make the three messages, encode them and
    put them; of which ``encode_ms`` encoding and ``put_ms`` the puts, from
    the runtime's counters) and ``delivery_ms`` (the action's callback to
    ``collect``'s return). :meth:`close` stops the agent and
    gives, from its final metrics, ``steps_served`` and the medians of its
    part over its last 8,192 steps (every turn's, warm-ups included, as
    ``make bench`` runs it): ``agent_ms`` (first part received to action
    put, its ``end_to_end``) and ``assembly_ms`` (first part to last part,
    in there). The first parts arrive while the frame is still being
    encoded, so only the agent's last part to action put (``agent_ms -
    assembly_ms``) adds to the publishing; the rest of the round trip is the
    frame's transport, the action's way back and its delivery."""

    def __init__(
        self,
        detrive: str,
        width: int,
        height: int,
        config: Path,
        world: str,
        serve_args: tuple[str, ...] = (),
        runtime: str = "python",
    ) -> None:
        self._width, self._height = width, height
        self._world = p.WorldId(world)
        fmt, intrinsics, mount = _camera(width, height)
        self._spec = p.VehicleSpec(
            p.VehicleId("ego0"),
            [
                # The camera of the frames _frame makes.
                p.CameraSensor(_FRONT, fmt, intrinsics, mount),
                p.SpeedSensor(),
                p.RouteSensor(),
            ],
        )
        pixels = np.arange(width * height * 3, dtype=np.uint32) % 251
        self._pixels = pixels.astype(np.uint8).reshape(height, width, 3)
        self._step = 0
        port = _free_port()
        with contextlib.ExitStack() as undo:  # what is up so far, taken down if set-up fails
            zenoh_args = ZenohArgs(listen=[f"tcp/127.0.0.1:{port}"], zenoh_config=str(config))
            self._session = open_session(zenoh_args, runtime)
            undo.callback(self._session.close)
            self._tmp = tempfile.TemporaryDirectory()
            undo.callback(self._tmp.cleanup)
            self._metrics = Path(self._tmp.name) / "agent.json"  # the agent's final metrics
            self._agent = _serve(
                detrive,
                world,
                port,
                self._metrics,
                "--policy",
                "echo-step",
                "--zenoh-config",
                str(config),
                *serve_args,
            )
            undo.callback(_stop, self._agent, 0)
            self._sim = open_world(
                self._session,
                world=self._world,
                vehicles=[self._spec],
                mode=p.Lockstep(5000, p.Fallback.BRAKE),
                control_rate_hz=20.0,
                simulator="bench",
            )
            undo.callback(self._sim.close)
            if not self._sim.wait_for_claims(30):
                raise RuntimeError("detrive serve did not claim the vehicle")
            undo.pop_all()

    def run(self, steps: int, warmup: int) -> dict[str, list[float]]:
        """``steps`` timed steps after ``warmup`` untimed ones: each one's
        round trip, from the start of ``publish_step`` to the return of
        ``collect`` with the step's action (the raw loop's equivalent: from
        its put to its main thread holding the reply), and its parts."""
        sim, vehicle = self._sim, self._spec.vehicle
        publish_ms, trips = [], []
        for i in range(warmup + steps):
            step = self._step
            self._step += 1
            h = p.Header(self._world, vehicle, 0, step, step * 0.05, time.time_ns())
            t0 = time.perf_counter()
            sim.publish_step(
                header=h,
                cameras=[_frame(self._width, self._height, h, self._pixels)],
                speed=p.Speed(h, 3.0),
                route=p.Route(h, p.NavCommand.FOLLOW_LANE, (10.0, 0.0)),
            )
            t1 = time.perf_counter()
            applied = sim.collect()[vehicle]
            t2 = time.perf_counter()
            if applied.action is None:
                raise RuntimeError(f"step {step} got no action")
            if i >= warmup:
                publish_ms.append((t1 - t0) * 1e3)
                trips.append((t2 - t0) * 1e3)
        # The counters keep the last 8,192 steps (main refuses longer
        # blocks): this block's are the last. The runtime's round trip
        # ends where the action's callback starts: what comes after (the
        # action's decoding, the wake-up of this thread, collect's
        # bookkeeping) is the delivery.
        counters = sim.counters()[vehicle]
        to_callback = list(counters.round_trip_ms)[-steps:]
        return {
            "trip_ms": trips,
            "publish_ms": publish_ms,
            "encode_ms": list(counters.encode_ms)[-steps:],
            "put_ms": list(counters.put_ms)[-steps:],
            "delivery_ms": [t - c for t, c in zip(trips, to_callback, strict=True)],
        }

    def close(self) -> dict[str, float]:
        try:
            try:
                self._sim.close()  # the world's exit: the agent exits with it
            finally:
                self._session.close()
                _stop(self._agent, 30)
            report = json.loads(self._metrics.read_text())
            vehicle = report["vehicles"][self._spec.vehicle]
        finally:
            self._tmp.cleanup()
        return {
            "steps_served": vehicle["steps_served"],
            "batches_on_callbacks": report["batches_on_callbacks"],
            "agent_ms": vehicle["end_to_end_ms"]["p50_ms"],
            "assembly_ms": vehicle["assembly_wait_ms"]["p50_ms"],
        }


def _take_turns(
    loops: dict[str, RawLoop | BridgeLoop], steps: int, warmup: int, block: int, rewarm: int
) -> dict[str, dict[str, list[float]]]:
    """One repeat: ``steps`` timed steps of each loop, the loops taking
    turns ``block`` steps at a time (each turn after ``rewarm`` untimed
    steps, the first after ``warmup``); each loop's samples, joined."""
    timed: dict[str, dict[str, list[float]]] = {name: {} for name in loops}
    for start in range(0, steps, block):
        for name, loop in loops.items():
            turn = loop.run(min(block, steps - start), warmup if start == 0 else rewarm)
            for key, values in turn.items():
                timed[name].setdefault(key, []).extend(values)
    return timed


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m detrive_sim.bench_bridge",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ap.add_argument("--detrive", default=str(Path(__file__).resolve().parents[2] / "target/release/detrive"))
    ap.add_argument("--width", type=int, default=256)
    ap.add_argument("--height", type=int, default=256)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--warmup", type=int, default=100)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument(
        "--block",
        type=int,
        default=100,
        metavar="STEPS",
        help="steps each loop times in its turn within a repeat (default: %(default)s; see above)",
    )
    ap.add_argument(
        "--rewarm",
        type=int,
        default=5,
        metavar="STEPS",
        help="untimed steps at the start of each turn (default: %(default)s)",
    )
    ap.add_argument(
        "--spin-us",
        type=int,
        metavar="US",
        help="also run the bridge with detrive serve --policy-thread --spin-us US (row bridge_spin)",
    )
    ap.add_argument(
        "--against",
        metavar="DETRIVE",
        help="also run the bridge served by this other detrive binary (row bridge_against)",
    )
    ap.add_argument("--json", metavar="FILE", help="write the figures to FILE")
    ap.add_argument(
        "--shm",
        choices=["off", "on", "both"],
        default="both",
        help="Zenoh shared memory for the raw and bridge runs (default: %(default)s; see above)",
    )
    args = ap.parse_args(argv)
    for binary in (args.detrive, args.against):
        if binary is not None and not Path(binary).is_file():
            ap.error(f"{binary}: no such binary (build it with `cargo build --release --workspace`)")
    if not 1 <= args.steps <= 8192:
        ap.error("--steps must be 1 to 8192 (the runtime keeps the last 8,192 round trips)")
    if args.block < 1 or args.rewarm < 0:
        ap.error("--block must be at least 1 and --rewarm at least 0")

    # The raw payload: the frame's pixels plus what the three protocol messages add.
    h = p.Header("bench", "ego0", 0, 0, 0.0, 0)
    pixels = np.zeros((args.height, args.width, 3), np.uint8)
    protocol_bytes = (
        len(p.encode(_frame(args.width, args.height, h, pixels)))
        + len(p.encode(p.Speed(h, 3.0)))
        + len(p.encode(p.Route(h, p.NavCommand.FOLLOW_LANE, (10.0, 0.0))))
    )
    modes = {"off": [False], "on": [True], "both": [False, True]}[args.shm]
    # (row, detrive binary, serve's flags, simulator runtime)
    variants = [
        ("bridge", args.detrive, (), "python"),
        ("bridge_native", args.detrive, (), "native"),
        ("bridge_thread", args.detrive, ("--policy-thread",), "python"),
    ]
    if args.spin_us is not None:
        spin = ("--policy-thread", "--spin-us", str(args.spin_us))
        variants.append(("bridge_spin", args.detrive, spin, "python"))
    if args.against is not None:
        variants.append(("bridge_against", args.against, (), "python"))
    runs: dict[str, list[dict[str, float]]] = {}
    samples_ms: dict[str, list[float]] = {}  # every repeat's round trips, for the quantiles
    parts: dict[str, list[dict[str, float]]] = {}
    agent_parts: dict[str, dict[str, float]] = {}  # from each agent's metrics, at its exit

    def close_bridge(name: str, loop: BridgeLoop) -> None:
        agent_parts[name] = loop.close()

    with tempfile.TemporaryDirectory() as tmp:
        for shm in modes:
            config = shm_config(Path(tmp), shm)
            suffix = "_shm" if shm else ""
            # Each loop's processes start once per mode and serve every repeat
            # (a start takes about a second, 1,000 steps about half of one);
            # within a repeat the loops take turns, a block at a time.
            with contextlib.ExitStack() as stack:
                raw = RawLoop(args.detrive, protocol_bytes, config)
                stack.callback(raw.close)
                bridges = {}
                for variant, detrive, serve_args, runtime in variants:
                    world = f"bench-{variant}"
                    loop = BridgeLoop(detrive, args.width, args.height, config, world, serve_args, runtime)
                    bridges[variant] = loop
                    stack.callback(close_bridge, f"{variant}{suffix}", loop)
                loops: dict[str, RawLoop | BridgeLoop] = {f"raw{suffix}": raw}
                loops |= {f"{variant}{suffix}": loop for variant, loop in bridges.items()}
                for _ in range(args.repeats):
                    timed = _take_turns(loops, args.steps, args.warmup, args.block, args.rewarm)
                    for name, samples in timed.items():
                        trips = samples.pop("trip_ms")
                        runs.setdefault(name, []).append(percentiles(trips))
                        samples_ms.setdefault(name, []).extend(trips)
                        medians = {k: statistics.median(v) for k, v in samples.items()}
                        if name.startswith("raw"):
                            runs[name][-1]["put_ms"] = medians["put_ms"]
                        else:
                            parts.setdefault(name, []).append(medians)
    summary: dict[str, object] = {
        "payload_bytes": protocol_bytes,
        "steps": args.steps,
        "repeats": args.repeats,
        "block": args.block,
        "rewarm": args.rewarm,
    }
    for name, rs in runs.items():
        for q in ("p50_ms", "p99_ms"):
            values = [r[q] for r in rs]
            summary[f"{name}_{q}"] = statistics.median(values)
            summary[f"{name}_{q}_spread"] = [min(values), max(values)]
        if "put_ms" in rs[0]:  # the raw loops
            summary[f"{name}_put_ms"] = statistics.median(r["put_ms"] for r in rs)
        # Percentiles 0 to 100 of every repeat's steps, for bench/report.py's plot.
        summary[f"{name}_quantiles_ms"] = np.percentile(samples_ms[name], np.arange(101)).tolist()
    for name, ps in parts.items():
        agent = dict(agent_parts[name])
        summary[f"{name}_steps_served"] = agent.pop("steps_served")
        summary[f"{name}_batches_on_callbacks"] = agent.pop("batches_on_callbacks")
        where = {k: statistics.median(p_[k] for p_ in ps) for k in ps[0]} | agent
        # What the round trip's median leaves to the agent after its last
        # part arrived (the first parts arrive while the frame is encoded),
        # and to the transport: the rest once this process's and the
        # agent's parts are taken off (bench/report.py draws both).
        where["after_last_ms"] = where["agent_ms"] - where["assembly_ms"]
        where["transport_ms"] = (
            summary[f"{name}_p50_ms"] - where["publish_ms"] - where["after_last_ms"] - where["delivery_ms"]  # type: ignore[operator]
        )
        summary[f"{name}_parts_p50_ms"] = where
    # Keys: ratio_p50 (bridge / raw), ratio_shm_p50 (with shared memory),
    # thread_ratio_p50 (bridge_thread / raw), spin_ratio_p50 (bridge_spin /
    # raw), ...; paired_* the same per repeat.
    names = [variant for variant, *_ in variants]
    for suffix, variant in itertools.product(("", "_shm"), names):
        if f"raw{suffix}" not in runs or f"{variant}{suffix}" not in runs:
            continue
        prefix = _ratio_prefix(variant)
        for q in ("p50", "p99"):
            raw, bridge = summary[f"raw{suffix}_{q}_ms"], summary[f"{variant}{suffix}_{q}_ms"]
            summary[f"{prefix}ratio{suffix}_{q}"] = bridge / raw  # type: ignore[operator]
            # Within a repeat the raw loop and the bridge take turns: their
            # ratio is of steps timed within the same second or so, so the
            # machine's drift cancels; the median of those is the figure to judge.
            pairs = zip(runs[f"raw{suffix}"], runs[f"{variant}{suffix}"], strict=True)
            paired = [b[f"{q}_ms"] / r[f"{q}_ms"] for r, b in pairs]
            summary[f"{prefix}paired_ratio{suffix}_{q}"] = statistics.median(paired)
            summary[f"{prefix}paired_ratio{suffix}_{q}_each"] = paired
    print(
        f"step round trip, {args.width}x{args.height} RGB8 ({protocol_bytes} bytes), "
        f"{args.steps} steps x {args.repeats} repeats, median [min, max] of the repeats"
    )
    print(f"{'':18} {'p50 ms':>22} {'p99 ms':>22}")
    for name in runs:
        cells = []
        for q in ("p50_ms", "p99_ms"):
            lo, hi = summary[f"{name}_{q}_spread"]  # type: ignore[misc]
            cells.append(f"{summary[f'{name}_{q}']:.3f} [{lo:.3f}, {hi:.3f}]")
        print(f"{name:18} {cells[0]:>22} {cells[1]:>22}")
    for name in runs:
        if f"{name}_put_ms" in summary:
            put, trip = summary[f"{name}_put_ms"], summary[f"{name}_p50_ms"]
            print(
                f"{name}, median: the put {put:.3f} ms; the rest (transport, the reply) {trip - put:.3f} ms"  # type: ignore[operator]
            )
    for name in parts:
        where = summary[f"{name}_parts_p50_ms"]
        print(
            f"{name}, median: simulator makes, encodes and puts {where['publish_ms']:.3f} ms "  # type: ignore[index]
            f"(encoding {where['encode_ms']:.3f}, the puts {where['put_ms']:.3f}); "  # type: ignore[index]
            f"agent, last part to action put {where['after_last_ms']:.3f} ms "  # type: ignore[index]
            f"(first to last part {where['assembly_ms']:.3f}); "  # type: ignore[index]
            f"transport {where['transport_ms']:.3f} ms; "  # type: ignore[index]
            f"the action's callback to collect's return {where['delivery_ms']:.3f} ms"  # type: ignore[index]
        )
    for (suffix, label), variant in itertools.product(
        (("", "shared memory off"), ("_shm", "shared memory on")), names
    ):
        key = f"{_ratio_prefix(variant)}paired_ratio{suffix}"
        medians = f"{_ratio_prefix(variant)}ratio{suffix}"
        if f"{key}_p50" in summary:
            each = ", ".join(f"{r:.2f}" for r in summary[f"{key}_p50_each"])  # type: ignore[union-attr]
            print(
                f"ratio {variant} / raw, {label}: p50 {summary[f'{key}_p50']:.2f} "
                f"(median of each repeat's ratio: {each}), p99 {summary[f'{key}_p99']:.2f}; "
                f"of the medians: p50 {summary[f'{medians}_p50']:.2f}, p99 {summary[f'{medians}_p99']:.2f}"
            )
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(summary, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
