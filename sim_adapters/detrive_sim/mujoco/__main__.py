"""python -m detrive_sim.mujoco: MuJoCo driving scenes on the Detrive protocol.

Commands:
  run     drive a scenario or a whole suite, with agents over Zenoh or the expert
  list    the scenarios of each suite, the layouts and the weathers
  bench   steps per second (physics + render + publish), 1 and 4 egos, render alone
  render  write one front-camera frame (and a top view) of a scenario to PNG

Examples:
  python -m detrive_sim.mujoco run --suite validation --driver expert
  python -m detrive_sim.mujoco run --scenario town-cross-0 --listen tcp/127.0.0.1:7447
      ./target/release/detrive serve --checkpoint compact.safetensors --connect tcp/127.0.0.1:7447
  python -m detrive_sim.mujoco run --scenario val-town-0 --vehicles 4 --privileged objects,bev,expert
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from .. import episodes as run_mod
from . import layout as layout_mod
from . import route as route_mod
from . import scene as scene_mod
from . import suites

log = logging.getLogger("detrive_sim.mujoco")


def _scenarios(args: argparse.Namespace) -> list[suites.Scenario]:
    if args.layout:
        if not args.route:
            raise ValueError("--layout needs --route: the nodes to drive through, comma-separated")
        lay = layout_mod.load(args.layout)  # refuses a malformed file before anything starts
        nodes = tuple(args.route.split(","))
        route_mod.plan(lay, list(nodes))  # and a route the layout cannot drive
        return [
            suites.Scenario(
                f"custom-{lay.name}",
                args.layout,
                (suites.EgoRoute(nodes),),
                seed=args.seed or 0,
                weather=args.weather,
                npcs=args.npcs,
            )
        ]
    return run_mod.chosen_scenarios(args, suites)


def cmd_run(args: argparse.Namespace) -> int:
    from .world import World

    try:
        scenarios = _scenarios(args)
    except (KeyError, ValueError, layout_mod.LayoutError, route_mod.RouteError) as err:
        print(f"error: {err.args[0] if err.args else err}", file=sys.stderr)
        return 2

    def make(sc: suites.Scenario) -> World:
        return World(sc, vehicles=args.vehicles, width=args.width, height=args.height, start=args.start)

    def describe(sc: suites.Scenario) -> str:
        return f"{sc.name} ({sc.layout}, seed {sc.seed}, {sc.weather})"

    return run_mod.serve_scenarios(
        args,
        scenarios,
        make,
        simulator=f"detrive_sim.mujoco {args.width}x{args.height}",
        describe=describe,
        suites_version=suites.VERSION,
        errors=(KeyError, ValueError, layout_mod.LayoutError, route_mod.RouteError),
    )


def cmd_list(args: argparse.Namespace) -> int:
    del args
    print(f"suites version {suites.VERSION}")
    for split in suites.SUITES:
        print(f"{split}:")
        for sc in suites.suite(split):
            peds = f", {len(sc.pedestrians)} pedestrian(s)" if sc.pedestrians else ""
            print(f"  {sc.name:<28} {sc.layout:<13} seed {sc.seed:<5} {sc.weather:<9} {sc.npcs} cars{peds}")
    print(f"layouts: {', '.join(sorted(layout_mod.BUILTIN))} (or a JSON file)")
    print(f"weathers: {', '.join(scene_mod.WEATHERS)}")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from .world import World

    sc = suites.scenario(args.scenario)
    return run_mod.bench(
        args,
        lambda n: World(sc, vehicles=n, width=args.width, height=args.height),
        simulator="detrive_sim.mujoco",
        extra={},
    )


def cmd_render(args: argparse.Namespace) -> int:
    import mujoco

    from .maps import write_png
    from .world import World

    world = World(suites.scenario(args.scenario), width=args.width, height=args.height)
    for _ in range(args.steps):
        world.step()
    write_png(Path(args.out), world.render(0).copy())
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:2] = world.ego_pose(0)[0]
    cam.distance, cam.elevation, cam.azimuth = 70.0, -90.0, 90.0
    assert world.renderer is not None
    world.renderer.update_scene(world.data, camera=cam)
    top = Path(args.out).with_name(Path(args.out).stem + "-top.png")
    write_png(top, world.renderer.render().copy())
    print(f"wrote {args.out} and {top}")
    return 0


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m detrive_sim.mujoco",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = ap.add_subparsers(dest="command", required=True)
    run = sub.add_parser(
        "run", help="drive scenarios", formatter_class=argparse.ArgumentDefaultsHelpFormatter
    )
    which = run.add_mutually_exclusive_group()
    which.add_argument("--scenario", action="append", help="scenario name (repeatable; see `list`)")
    which.add_argument(
        "--suite", choices=suites.SUITES, default="validation", help="every scenario of a split"
    )
    run.add_argument("--layout", help="your own layout (JSON file or built-in name), with --route")
    run.add_argument("--route", help="with --layout: the nodes to drive through, e.g. a,x,n")
    run.add_argument("--npcs", type=int, default=4, help="with --layout: traffic cars")
    run.add_argument("--weather", choices=list(scene_mod.WEATHERS), default="noon", help="with --layout")
    run_mod.add_seed_args(run)
    run.add_argument("--limit", type=int, help="only the first N scenarios")
    run.add_argument(
        "--start",
        choices=suites.STARTS,
        default="route",
        help="where each route starts: its own start (the suites' episodes), or, for RL "
        "training, a point drawn from the scenario's seed: anywhere up to 60 m before its end "
        "(as Roach spawns anywhere), 5-35 m before one of its turns, or 10-40 m before one of "
        "its signalled stop lines with that light turning red (lights; a route without a turn "
        "or a light: anywhere), or standing 3.5-8 m before one with that light red for 0.5-3 s "
        "more (green: to go when it turns); mixed: route, anywhere or turns drawn per route, "
        "each a third of the time; mixed-lights: one of those or lights, each a quarter; "
        "mixed-signals: one of those, lights or green, each a fifth; mixed-pedestrians: the "
        "starts of mixed-signals and, in half the worlds, a sudden pedestrian crossing 35-80 m "
        "ahead of the start",
    )
    run_mod.add_run_args(run, world="mujoco")
    run.set_defaults(func=cmd_run)
    lst = sub.add_parser("list", help="scenarios, layouts, weathers")
    lst.set_defaults(func=cmd_list)
    bench = sub.add_parser(
        "bench", help="steps per second", formatter_class=argparse.ArgumentDefaultsHelpFormatter
    )
    run_mod.add_bench_args(bench, scenario="val-town-0", vehicles=[1, 4])
    bench.set_defaults(func=cmd_bench)
    render = sub.add_parser("render", help="one frame to PNG")
    run_mod.add_render_args(render, scenario="val-town-0", steps_help="steps to simulate first")
    render.set_defaults(func=cmd_render)
    return ap


def main(argv: list[str] | None = None) -> int:
    return run_mod.cli_main(parser(), argv)


if __name__ == "__main__":
    sys.exit(main())
