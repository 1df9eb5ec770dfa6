"""Episodes on the protocol, for every adapter: every step, each ego's
camera, speed and route are published, the actions collected (lockstep or
real time) or the expert asked, the world stepped, and the events
published; each episode ends with its leaderboard score.

A world is anything with the shape of :class:`EpisodeWorld`: the MuJoCo and
the SUMO worlds both are.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import sys
import time
import zlib
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
import zenoh

from . import plots, scoring
from . import protocol as p
from .runtime import add_runtime_arg, open_session, open_world

if TYPE_CHECKING:
    from .runtime import AnySimulator

__all__ = [
    "PRIVILEGED",
    "EpisodeResult",
    "EpisodeWorld",
    "PrivilegedSource",
    "RunOptions",
    "add_bench_args",
    "add_render_args",
    "add_run_args",
    "add_seed_args",
    "bench",
    "checked_controls",
    "chosen_scenarios",
    "cli_main",
    "parse_privileged",
    "repeated",
    "repetition_of",
    "reseeded",
    "run_episode",
    "serve_scenarios",
    "summary",
    "vehicle_specs",
    "write_summary",
]

log = logging.getLogger("detrive_sim.episodes")

# ``expert-controls`` is the expert's label without its waypoints: the
# waypoints come from a rollout of the expert on a copy of the world (about
# 30 ms a step in MuJoCo), which an RL learner imitating the expert's
# controls does not need. It is published on the ``expert`` key.
PRIVILEGED = ("objects", "bev", "expert", "expert-controls", "ego")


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
    plots: str | None = None
    """Directory of each route's trajectory plot, timeline plot and
    step-by-step CSV (``<route>.png``, ``<route>-timeline.png``,
    ``<route>.csv``), or none."""
    deviation_m: float | None = None
    """End a route this far from it (default: the leaderboard's 30 m)."""
    blocked_s: float | None = None
    """End a route after standing still this long (default: the leaderboard's 180 s)."""
    end_on_infraction: bool = False
    """A collision or a red light ends the route (RL training, as in Roach;
    the leaderboard drives on)."""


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
    applied_by_agent: dict[str, int] = field(default_factory=dict)
    """Actions applied, by the agent that sent them."""
    step_mismatches: int = 0
    """Applied actions whose header named another step than the one they were applied to (must be 0)."""

    def to_json(self) -> dict[str, Any]:
        out = asdict(self)
        out["steps_per_s"] = self.steps / self.elapsed_s if self.elapsed_s > 0 else 0.0
        return out


class PrivilegedSource(Protocol):
    """A world's privileged messages (ground truth, bird's-eye view, expert
    labels) for the topics asked for; it may keep history between steps."""

    def record(self) -> None:
        """Called once per step before any :meth:`messages` (history)."""

    def messages(self, index: int, header: p.Header) -> list[Any]:
        """The privileged messages of ego ``index`` for this step."""


class EpisodeWorld(Protocol):
    """What :func:`run_episode` needs of a simulator's world."""

    scenario: Any
    """``name`` and ``seed``."""
    egos: list[Any]
    """``name``, ``route`` (a :class:`~detrive_sim.paths.Route`), ``monitor``
    (a :class:`~detrive_sim.monitor.Monitor`), ``invalid`` and ``clamped``."""
    time_s: float
    control_dt_s: float

    def camera_spec(self) -> tuple[p.ImageFormat, p.Intrinsics, p.Pose3]: ...
    def render(self, index: int) -> np.ndarray: ...
    def route_target(self, index: int) -> tuple[p.NavCommand, tuple[float, float]]: ...
    def speed(self, index: int) -> float: ...
    def ego_pose(self, index: int) -> tuple[np.ndarray, float]: ...
    def apply(self, index: int, controls: p.Controls) -> None: ...
    def expert_controls(self, index: int) -> p.Controls: ...
    def privileged(self, topics: tuple[str, ...]) -> PrivilegedSource: ...
    def step(self) -> dict[int, list[p.EventKind]]: ...
    def light_state(self, light: int) -> p.TrafficLightState: ...
    def road_map(self) -> plots.RoadMap: ...
    def close(self) -> None: ...


def vehicle_specs(world: EpisodeWorld) -> list[p.VehicleSpec]:
    """Each ego with its front camera, speed and route sensors."""
    fmt, intr, mount = world.camera_spec()
    sensors = [p.CameraSensor(p.SensorId("front"), fmt, intr, mount), p.SpeedSensor(), p.RouteSensor()]
    return [p.VehicleSpec(p.VehicleId(e.name), sensors) for e in world.egos]


def run_episode(
    sim: AnySimulator | None, world: EpisodeWorld, episode: int, opts: RunOptions
) -> EpisodeResult:
    """Drives one episode to its end; ``sim`` None drives without publishing (expert only)."""
    sc = world.scenario
    world_id = p.WorldId(opts.world_id)
    ids = [p.VehicleId(e.name) for e in world.egos]
    privileged = world.privileged(opts.privileged) if opts.privileged else None
    fmt, intr, mount = world.camera_spec()
    for ego in world.egos:
        changes = {"deviation_m": opts.deviation_m, "blocked_s": opts.blocked_s}
        changes = {k: v for k, v in changes.items() if v is not None}
        if changes:
            ego.monitor.limits = replace(ego.monitor.limits, **changes)
    events: list[list[p.EventKind]] = [[] for _ in world.egos]
    driven = [0.0 for _ in world.egos]
    last_xy = [world.ego_pose(i)[0] for i in range(len(world.egos))]
    fallbacks = 0
    by_agent: dict[str, int] = {}
    mismatches = 0
    ended_sent: set[int] = set()
    traces = [plots.Trace() for _ in world.egos] if opts.plots else None
    if sim is not None:
        for i, vid in enumerate(ids):
            h = p.Header(world_id, vid, episode, 0, 0.0, time.time_ns())
            sim.publish_episode(h, p.EpisodeStart(sc.name, world.egos[i].route.length_m, sc.seed))
    start = time.perf_counter()
    step = 0
    period = world.control_dt_s
    while not all(e.monitor.ended is not None for e in world.egos):
        if opts.max_steps is not None and step >= opts.max_steps:
            break
        tick = time.perf_counter()
        headers = [p.Header(world_id, vid, episode, step, world.time_s, time.time_ns()) for vid in ids]
        if privileged is not None:
            privileged.record()
        live = [i for i in range(len(world.egos)) if world.egos[i].monitor.ended is None]
        if sim is not None:
            # Render every camera first, then publish back to back: the agent's
            # batch window then sees all vehicles of the step together.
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
            if privileged is not None:
                for i in live:
                    for message in privileged.messages(i, headers[i]):
                        sim.publish_privileged(message)
        teacher: dict[int, p.Controls] = {}
        if opts.driver == "expert":
            if sim is not None:
                sim.collect()  # nobody claims in expert runs; keeps the counters honest
            for i in range(len(world.egos)):
                world.apply(i, world.expert_controls(i))
        else:
            assert sim is not None
            applied = sim.collect()
            # What the rule-based expert would do in each state, for the trace
            # (after the collection: a real-time agent's deadline is unchanged).
            teacher = {i: world.expert_controls(i) for i in live} if traces is not None else {}
            for i in live:  # an ego whose route ended gets no more observations nor actions
                a = applied[ids[i]]
                fallbacks += a.action is None
                if a.action is not None:
                    agent = str(a.action.agent)
                    by_agent[agent] = by_agent.get(agent, 0) + 1
                    if (a.action.header.step, a.action.header.episode) != (step, episode):
                        mismatches += 1
                world.apply(i, a.controls)
        step_events = world.step()
        step += 1
        for i, kinds in step_events.items():
            monitor = world.egos[i].monitor
            if (
                opts.end_on_infraction
                and monitor.ended is None
                and any(isinstance(k, p.Collision | p.RedLight) for k in kinds)
            ):
                monitor.ended = p.EndReason.ABORTED
            xy = world.ego_pose(i)[0]
            if world.egos[i].monitor.ended is None or kinds:
                driven[i] += float(np.linalg.norm(xy - last_xy[i]))
            last_xy[i] = xy
            events[i].extend(kinds)
            if traces is not None and (i in live or kinds):
                stop = monitor.next_stop()
                traces[i].add(
                    xy,
                    world.speed(i),
                    kinds,
                    time_s=world.time_s,
                    controls=world.egos[i].applied,
                    stop=None if stop is None else (stop[0], world.light_state(stop[1])),
                    teacher=teacher.get(i),
                )
            if sim is not None:
                for kind in kinds:
                    sim.publish_event(headers[i], kind)
                if i in live and world.egos[i].monitor.ended is not None:
                    # Its route is over: say so now, the others drive on.
                    _publish_end(sim, world, world_id, ids[i], i, episode, step)
                    ended_sent.add(i)
        if step % 200 == 0:
            progress = ", ".join(f"{e.name} {e.monitor.completion * 100:.0f}%" for e in world.egos)
            log.info("%s step %d (%.0f s simulated): %s", sc.name, step, world.time_s, progress)
        if opts.pace:
            time.sleep(max(0.0, period - (time.perf_counter() - tick)))
    elapsed = time.perf_counter() - start
    scores = []
    road: plots.RoadMap | None = None
    for i, ego in enumerate(world.egos):
        end = ego.monitor.ended if ego.monitor.ended is not None else p.EndReason.ABORTED
        name = sc.name if len(world.egos) == 1 else f"{sc.name}/{ego.name}"
        scores.append(
            scoring.score_route(
                name, events[i], route_length_m=ego.route.length_m, driven_m=driven[i], end=end
            )
        )
        if sim is not None and i not in ended_sent:
            _publish_end(sim, world, world_id, ids[i], i, episode, step)
        if traces is not None and opts.plots:
            road = road or world.road_map()  # once per episode
            stem = name.replace("/", "-")
            out = Path(opts.plots)
            plots.trajectory_png(out / f"{stem}.png", road, ego.route.points, traces[i], scores[-1])
            plots.timeline_png(out / f"{stem}-timeline.png", traces[i], scores[-1])
            traces[i].write_csv(out / f"{stem}.csv")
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
        by_agent,
        mismatches,
    )


def _publish_end(
    sim: AnySimulator, world: EpisodeWorld, world_id, vid, i: int, episode: int, step: int
) -> None:
    ego = world.egos[i]
    end = ego.monitor.ended if ego.monitor.ended is not None else p.EndReason.ABORTED
    h = p.Header(world_id, vid, episode, step, world.time_s, time.time_ns())
    sim.publish_episode(h, p.EpisodeEnd(end, float(min(1.0, max(0.0, ego.monitor.completion)))))


def summary(results: list[EpisodeResult]) -> dict[str, Any]:
    scores = [s for r in results for s in r.scores]
    steps = sum(r.steps for r in results)
    applied_by_agent: dict[str, int] = {}
    for r in results:
        for agent, n in r.applied_by_agent.items():
            applied_by_agent[agent] = applied_by_agent.get(agent, 0) + n
    elapsed = sum(r.elapsed_s for r in results)
    repetitions: dict[int, list[scoring.RouteScore]] = {}
    for s in scores:
        repetitions.setdefault(repetition_of(s.name), []).append(s)
    by_repetition = (
        {
            "repetitions": [
                {"repetition": k, **scoring.results(repetitions[k])["global"]} for k in sorted(repetitions)
            ]
        }
        if len(repetitions) > 1
        else {}
    )
    return {
        **scoring.results(scores),
        **by_repetition,
        "episodes": [r.to_json() for r in results],
        "steps": steps,
        "steps_per_s": steps / elapsed if elapsed > 0 else 0.0,
        "invalid_actions": sum(r.invalid_actions for r in results),
        "clamped_actions": sum(r.clamped_actions for r in results),
        "fallbacks": sum(r.fallbacks for r in results),
        "applied_by_agent": applied_by_agent,
        "step_mismatches": sum(r.step_mismatches for r in results),
    }


def write_summary(path: str | None, data: dict[str, Any]) -> None:
    text = json.dumps(data, indent=2, default=str)
    if path:
        with open(path, "w") as f:
            f.write(text)
    print(text)


def add_run_args(run: argparse.ArgumentParser, *, world: str) -> None:
    """The flags every adapter's ``run`` command shares: driver, protocol,
    camera, stepping, privileged topics, outputs and Zenoh."""
    from .net import add_zenoh_args

    run.add_argument(
        "--driver",
        choices=["agent", "expert"],
        default="agent",
        help="agent: actions from Zenoh; expert: the privileged autopilot drives",
    )
    run.add_argument("--world", default=world, help="world id on the protocol")
    run.add_argument("--vehicles", type=int, default=1, help="ego vehicles in the world")
    run.add_argument("--width", type=int, default=256, help="camera width")
    run.add_argument("--height", type=int, default=256, help="camera height")
    run.add_argument("--step-mode", choices=["lockstep", "realtime"], default="lockstep")
    run.add_argument("--deadline-ms", type=int, default=1000, help="lockstep deadline")
    run.add_argument("--fallback", choices=["brake", "hold", "zero"], default="brake")
    run.add_argument("--pace", action="store_true", help="real time: no faster than 20 Hz")
    run.add_argument(
        "--privileged",
        type=parse_privileged,
        default=(),
        help="comma-separated: objects, bev, expert (controls and waypoints from a rollout), "
        "expert-controls (the same label without the waypoints: no rollout), ego",
    )
    run.add_argument("--wait-agents-s", type=float, default=60.0, help="how long to wait for agents' claims")
    run.add_argument("--max-steps", type=int, help="end each episode after N steps")
    run.add_argument(
        "--deviation-m",
        type=float,
        help="end a route this far from it (default: the leaderboard's 30 m; RL training uses less)",
    )
    run.add_argument(
        "--blocked-s",
        type=float,
        help="end a route after standing still this long (default: the leaderboard's 180 s)",
    )
    run.add_argument(
        "--end-on-infraction",
        action="store_true",
        help="a collision or a red light ends the route (RL training, as in Roach; "
        "the leaderboard drives on and counts them)",
    )
    run.add_argument("--first-episode", type=int, default=0, help="episode number of the first scenario")
    run.add_argument("--summary-json", metavar="FILE", help="also write the summary to FILE")
    run.add_argument(
        "--plots",
        metavar="DIR",
        help="write each route's driven trajectory over the map, with its infractions, to DIR/<route>.png",
    )
    add_zenoh_args(run)
    add_runtime_arg(run)


def serve_scenarios(
    args: argparse.Namespace,
    scenarios: list[Any],
    make_world: Callable[[Any], EpisodeWorld],
    *,
    simulator: str,
    describe: Callable[[Any], str],
    suites_version: int,
    errors: tuple[type[Exception], ...] = (),
) -> int:
    """The ``run`` command of an adapter: one world on the protocol, the
    scenarios driven one episode each, the leaderboard table on stderr and
    the summary as JSON, with the adapter's ``suites_version`` (its
    ``suites.VERSION``). Returns the exit status (2: a scenario that cannot
    be built, reported with the reason)."""
    from .net import ZenohArgs

    worlds = iter(make_world(sc) for sc in scenarios)
    try:
        first = next(worlds)
    except errors as err:
        print(f"error: {err.args[0] if err.args else err}", file=sys.stderr)
        return 2
    opts = RunOptions(
        world_id=args.world,
        vehicles=args.vehicles,
        driver=args.driver,
        width=args.width,
        height=args.height,
        privileged=args.privileged,
        max_steps=args.max_steps,
        pace=args.pace,
        plots=args.plots,
        deviation_m=args.deviation_m,
        blocked_s=args.blocked_s,
        end_on_infraction=args.end_on_infraction,
    )
    mode: p.StepMode = (
        p.Lockstep(args.deadline_ms, p.Fallback[args.fallback.upper()])
        if args.step_mode == "lockstep"
        else p.RealTime()
    )
    results = []
    driving = False  # from then on the episode loop closes each world, the first too
    try:
        session = open_session(ZenohArgs.from_namespace(args), args.runtime)
        try:
            with open_world(
                session,
                world=args.world,
                vehicles=vehicle_specs(first),
                mode=mode,
                control_rate_hz=1.0 / first.control_dt_s,
                simulator=simulator,
            ) as sim:
                if args.driver == "agent" and not sim.wait_for_claims(args.wait_agents_s):
                    log.warning(
                        "not every vehicle was claimed within %.0f s; unclaimed ones get the fallback",
                        args.wait_agents_s,
                    )
                world = first
                driving = True
                for episode, sc in enumerate(scenarios):
                    if episode > 0:
                        world = next(worlds)
                    log.info("episode %d of %d: %s", episode + 1, len(scenarios), describe(sc))
                    try:
                        results.append(run_episode(sim, world, episode + args.first_episode, opts))
                    finally:
                        world.close()
            rejected = {
                str(vid): c.stale + c.wrong_episode + c.not_claimed + c.decode_errors
                for vid, c in sim.counters().items()
            }
        finally:
            session.close()
    finally:
        if not driving:
            first.close()  # the simulator never started
    print(scoring.table([s for r in results for s in r.scores]), file=sys.stderr)
    write_summary(
        args.summary_json,
        {**summary(results), "suites_version": suites_version, "rejected_actions": rejected},
    )
    return 0


def add_bench_args(bench: argparse.ArgumentParser, *, scenario: str, vehicles: list[int]) -> None:
    """The flags of every adapter's ``bench`` command."""
    from .net import add_zenoh_args

    bench.add_argument("--scenario", default=scenario)
    bench.add_argument("--vehicles", type=lambda s: [int(v) for v in s.split(",")], default=vehicles)
    bench.add_argument("--steps", type=int, default=200)
    bench.add_argument("--width", type=int, default=256)
    bench.add_argument("--height", type=int, default=256)
    bench.add_argument("--summary-json", metavar="FILE")
    add_zenoh_args(bench)
    add_runtime_arg(bench)


def bench(
    args: argparse.Namespace, make_world: Callable[[int], EpisodeWorld], *, simulator: str, extra: dict
) -> int:
    """Steps per second with 1, N egos (the expert driving, everything
    published), and the camera alone; a table on stdout and the summary."""
    from .net import ZenohArgs

    rows = []
    for n in args.vehicles:
        world = make_world(n)
        try:
            for i in range(n):
                world.render(i)  # warm up
            t0 = time.perf_counter()
            for _ in range(args.steps):
                for i in range(n):
                    world.render(i)
            render_ms = (time.perf_counter() - t0) / (args.steps * n) * 1e3
            session = open_session(ZenohArgs.from_namespace(args), args.runtime)
            try:
                with open_world(
                    session,
                    world=f"bench{n}",
                    vehicles=vehicle_specs(world),
                    mode=p.RealTime(),
                    control_rate_hz=1.0 / world.control_dt_s,
                    simulator=f"{simulator} bench",
                ) as sim:
                    opts = RunOptions(world_id=f"bench{n}", vehicles=n, driver="expert", max_steps=args.steps)
                    result = run_episode(sim, world, 0, opts)
            finally:
                session.close()
        finally:
            world.close()
        rows.append(
            {
                "vehicles": n,
                "steps_per_s": result.steps / result.elapsed_s,
                "render_ms": render_ms,
                "steps": result.steps,
            }
        )
    print(f"{'egos':>5} {'steps/s':>9} {'vehicle-steps/s':>16} {'render ms':>10}")
    for r in rows:
        print(
            f"{r['vehicles']:>5} {r['steps_per_s']:>9.1f} {r['steps_per_s'] * r['vehicles']:>16.1f}"
            f" {r['render_ms']:>10.2f}"
        )
    write_summary(
        args.summary_json,
        {"scenario": args.scenario, "width": args.width, "height": args.height, **extra, "rows": rows},
    )
    return 0


def chosen_scenarios(args: argparse.Namespace, suites: Any) -> list[Any]:
    """The scenarios ``--scenario`` (repeatable) or ``--suite`` name, with
    ``--seed`` (or ``--reseed``) and ``--limit`` applied; ``suites`` is the adapter's module
    (``scenario``, ``suite``, ``with_seed``)."""
    chosen = [suites.scenario(n) for n in args.scenario] if args.scenario else suites.suite(args.suite)
    if args.seed is not None:
        chosen = [suites.with_seed(sc, args.seed) for sc in chosen]
    if args.reseed is not None:
        chosen = [suites.with_seed(sc, reseeded(sc, args.reseed)) for sc in chosen]
    chosen = chosen[: args.limit] if args.limit else chosen
    return [repeated(sc, k, suites) for k in range(1, args.repetitions + 1) for sc in chosen]


REPETITION = "-rep"
"""What names a repetition of a scenario (``--repetitions``): ``<name>-rep<k>``."""
_REPETITION_ROUND = 1 << 20
"""Repetition k's seed is ``reseeded(sc, _REPETITION_ROUND + k)``: never a training round's."""


def repeated(sc: Any, k: int, suites: Any) -> Any:
    """Repetition ``k`` (from 1) of scenario ``sc`` (``--repetitions``): the
    first is ``sc`` itself, each further one the adapter's
    ``suites.repeated`` of it, named ``<name>-rep<k>`` and seeded with a
    draw from its own seed and ``k``: other traffic on the same route,
    lights and weather (in MuJoCo also other buildings and colours, and
    every pedestrian crossing at another point and pace)."""
    if k == 1:
        return sc
    return suites.repeated(sc, f"{sc.name}{REPETITION}{k}", reseeded(sc, _REPETITION_ROUND + k))


def repetition_of(route: str) -> int:
    """The repetition a route's name says it is (``repeated``): 1 without the suffix.
    A vehicle's route (``<scenario>/<ego>``) is its scenario's."""
    scenario = route.split("/")[0]
    head, sep, k = scenario.rpartition(REPETITION)
    return int(k) if sep and head and k.isdigit() else 1


def reseeded(sc: Any, k: int) -> int:
    """Scenario ``sc``'s seed in round ``k`` of a training (``--reseed``): a
    draw from its name, its own seed and ``k``, so that every scenario of a
    round gets a seed of its own (``--seed`` gives them all one, and with it
    one traffic and one start draw; some scenarios share their own seed). In
    0 .. 2^31 - 1, which SUMO's ``--seed`` takes."""
    words = [zlib.crc32(sc.name.encode()), sc.seed, k]
    return int(np.random.SeedSequence(words).generate_state(1)[0] >> 1)


def _positive(text: str) -> int:
    """An argparse type: an integer of at least 1."""
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of at least 1, got {text!r}")
    return n


def add_seed_args(run: argparse.ArgumentParser) -> None:
    """``--seed``, ``--reseed`` and ``--repetitions`` of every adapter's ``run`` command."""
    seeds = run.add_mutually_exclusive_group()
    seeds.add_argument("--seed", type=int, help="override every scenario's seed")
    seeds.add_argument(
        "--reseed",
        type=int,
        metavar="K",
        help="give every scenario a seed drawn from its own and K (RL training: each round "
        "of a world drives other traffic and other starts, and no two scenarios share a seed)",
    )
    run.add_argument(
        "--repetitions",
        type=_positive,
        default=1,
        metavar="N",
        help="drive the chosen scenarios N times (the leaderboard's repetitions): the first "
        "as they are, each further one with every scenario reseeded from its seed and the "
        "repetition (other traffic; in MuJoCo also every pedestrian crossing at another point "
        "and pace) and named <name>-rep<k>; the summary adds each repetition's global figures",
    )


def add_render_args(render: argparse.ArgumentParser, *, scenario: str, steps_help: str) -> None:
    """The flags of every adapter's ``render`` command."""
    render.add_argument("--scenario", default=scenario)
    render.add_argument("--steps", type=int, default=0, help=steps_help)
    render.add_argument("--width", type=int, default=256)
    render.add_argument("--height", type=int, default=256)
    render.add_argument("--out", default="frame.png")


def cli_main(parser: argparse.ArgumentParser, argv: list[str] | None = None) -> int:
    """Runs an adapter's command line: logging set up, the chosen command's
    function called; a Zenoh session that cannot open, or the native
    runtime failing, is an error (status 2)."""
    from .native import NativeError

    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except zenoh.ZError as e:  # a malformed endpoint or configuration, no session
        print(f"error: Zenoh: {e}", file=sys.stderr)
        return 2
    except NativeError as e:  # the same through the native runtime, or its library missing
        print(f"error: {e}", file=sys.stderr)
        return 2


def checked_controls(ego: Any, controls: p.Controls) -> p.Controls:
    """Controls an ego can apply: any NaN or infinity -> full brake (counted
    in ``ego.invalid``), out-of-range values clamped (``ego.clamped``)."""
    values = (controls.steer, controls.throttle, controls.brake)
    if not all(math.isfinite(v) for v in values):
        ego.invalid += 1
        return p.Controls.BRAKE
    clamped = (min(1.0, max(-1.0, values[0])), min(1.0, max(0.0, values[1])), min(1.0, max(0.0, values[2])))
    if clamped != values:
        ego.clamped += 1
    return p.Controls(*clamped)


def parse_privileged(value: str) -> tuple[str, ...]:
    chosen = tuple(v for v in value.split(",") if v)
    for v in chosen:
        if v not in PRIVILEGED:
            raise argparse.ArgumentTypeError(
                f"unknown privileged topic {v!r}; choose from {', '.join(PRIVILEGED)}"
            )
    if "expert" in chosen and "expert-controls" in chosen:
        raise argparse.ArgumentTypeError("expert and expert-controls share the expert key: choose one")
    return chosen
