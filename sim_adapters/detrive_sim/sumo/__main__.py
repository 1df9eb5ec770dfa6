"""python -m detrive_sim.sumo: SUMO city traffic on the Detrive protocol.

Commands:
  run     drive a scenario or a whole suite, with agents over Zenoh or the expert
  list    the scenarios of each suite and the generated networks
  bench   steps per second (SUMO + egos + camera + publish) for 1 and 8 egos, render alone
  render  write one front-camera frame of a scenario to PNG

Your own network: --net city.net.xml (any SUMO network; routes are picked
from its edges by --seed unless --route FROM,TO names them), with background
traffic from randomTrips at --traffic vehicles per second, or from your own
--route-file city.rou.xml.

Examples:
  python -m detrive_sim.sumo run --suite validation --driver expert
  python -m detrive_sim.sumo run --scenario sumo-val-grid3-0 --vehicles 8 --listen tcp/127.0.0.1:7447
      ./target/release/detrive serve --vehicles 'ego[0-3]' ...   (see README: two agents, four egos each)
  python -m detrive_sim.sumo run --net my.net.xml --route E1,E7 --driver expert --backend traci
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from .. import episodes
from . import network as network_mod
from . import suites

log = logging.getLogger("detrive_sim.sumo")

ERRORS = (KeyError, ValueError, network_mod.NetworkError)


def _scenarios(args: argparse.Namespace) -> list[suites.Scenario]:
    if args.net:
        net = network_mod.load(args.net)  # refuses a missing or malformed file before anything starts
        if args.route:
            start, _, end = args.route.partition(",")
            net.shortest_path(start, end)
            routes = ((start, end),)
        else:
            routes = tuple(suites.pick_routes(net, 1, seed=args.seed or 0))
        return [
            suites.Scenario(
                f"custom-{net.name}",
                args.net,
                routes,
                args.seed or 0,
                args.traffic,
                args.palette,
                args.route_file,
            )
        ]
    return episodes.chosen_scenarios(args, suites)


def cmd_run(args: argparse.Namespace) -> int:
    from .world import SumoWorld

    try:
        scenarios = _scenarios(args)
    except ERRORS as err:
        print(f"error: {err.args[0] if err.args else err}", file=sys.stderr)
        return 2

    def make(sc: suites.Scenario) -> SumoWorld:
        return SumoWorld(
            sc, vehicles=args.vehicles, width=args.width, height=args.height, backend=args.backend
        )

    def describe(sc: suites.Scenario) -> str:
        return f"{sc.name} ({sc.network}, seed {sc.seed}, {sc.traffic_per_s:g} cars/s, {sc.palette})"

    return episodes.serve_scenarios(
        args,
        scenarios,
        make,
        simulator=f"detrive_sim.sumo {args.backend} {args.width}x{args.height}",
        describe=describe,
        suites_version=suites.VERSION,
        errors=ERRORS,
    )


def cmd_list(args: argparse.Namespace) -> int:
    del args
    print(f"suites version {suites.VERSION}")
    for split in suites.SUITES:
        print(f"{split}:")
        for sc in suites.suite(split):
            routes = " ".join(f"{a}->{b}" for a, b in sc.routes)
            print(
                f"  {sc.name:<24} {sc.network:<9} seed {sc.seed:<4} {sc.traffic_per_s:g} cars/s"
                f" {sc.palette:<9} {routes}"
            )
    print(f"networks: {', '.join(network_mod.GENERATED)} (or --net FILE.net.xml)")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from .world import SumoWorld

    sc = suites.scenario(args.scenario)
    return episodes.bench(
        args,
        lambda n: SumoWorld(sc, vehicles=n, width=args.width, height=args.height, backend=args.backend),
        simulator="detrive_sim.sumo",
        extra={"backend": args.backend},
    )


def cmd_render(args: argparse.Namespace) -> int:
    from ..mujoco.maps import write_png
    from .world import SumoWorld

    world = SumoWorld(suites.scenario(args.scenario), width=args.width, height=args.height)
    try:
        for _ in range(args.steps):
            world.apply(0, world.expert_controls(0))
            world.step()
        write_png(Path(args.out), world.render(0))
    finally:
        world.close()
    print(f"wrote {args.out}")
    return 0


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m detrive_sim.sumo",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = ap.add_subparsers(dest="command", required=True)
    backend = {
        "choices": ["libsumo", "traci"],
        "default": "libsumo",
        "help": "libsumo (in-process, faster) or traci",
    }
    run = sub.add_parser(
        "run", help="drive scenarios", formatter_class=argparse.ArgumentDefaultsHelpFormatter
    )
    which = run.add_mutually_exclusive_group()
    which.add_argument("--scenario", action="append", help="scenario name (repeatable; see `list`)")
    which.add_argument(
        "--suite", choices=suites.SUITES, default="validation", help="every scenario of a split"
    )
    which.add_argument("--net", help="your own network: a .net.xml file or a generated network's name")
    run.add_argument("--route", help="with --net: FROM,TO edges (default: picked by --seed)")
    run.add_argument(
        "--traffic", type=float, default=0.5, help="with --net: background cars inserted per second"
    )
    run.add_argument(
        "--route-file",
        metavar="ROU_XML",
        help="with --net: background traffic from this route file, not --traffic",
    )
    run.add_argument("--palette", choices=["noon", "overcast", "dusk"], default="noon", help="with --net")
    episodes.add_seed_args(run)
    run.add_argument("--limit", type=int, help="only the first N scenarios")
    run.add_argument("--backend", **backend)
    episodes.add_run_args(run, world="sumo")
    run.set_defaults(func=cmd_run)
    lst = sub.add_parser("list", help="scenarios and networks")
    lst.set_defaults(func=cmd_list)
    bench = sub.add_parser(
        "bench", help="steps per second", formatter_class=argparse.ArgumentDefaultsHelpFormatter
    )
    episodes.add_bench_args(bench, scenario="sumo-val-grid3-0", vehicles=[1, 8])
    bench.add_argument("--backend", **backend)
    bench.set_defaults(func=cmd_bench)
    render = sub.add_parser("render", help="one frame to PNG")
    episodes.add_render_args(render, scenario="sumo-val-grid3-0", steps_help="steps to drive (expert) first")
    render.set_defaults(func=cmd_render)
    return ap


def main(argv: list[str] | None = None) -> int:
    return episodes.cli_main(parser(), argv)


if __name__ == "__main__":
    sys.exit(main())
