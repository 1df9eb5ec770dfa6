"""SUMO scenarios and their splits.

A scenario is a network, a seed, the egos' routes (start and end edges),
the density of the background traffic and a light palette. Routes are
picked deterministically from the seed among those of a useful length with
at least one turn (no two scenarios of a split drive the same one);
``list`` shows them. The test split drives a network that neither
training nor validation uses (``grid4``).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np

from .network import Network, load

__all__ = ["SUITES", "VERSION", "Scenario", "pick_routes", "scenario", "suite", "with_seed"]

SUITES = ("train", "validation", "test")
VERSION = 1
"""The suites' version, written into every run's summary (``results.json``);
figures are comparable only within a version."""


@dataclass(frozen=True)
class Scenario:
    name: str
    network: str
    """A generated network's name or a ``.net.xml`` path."""
    routes: tuple[tuple[str, str], ...]
    """(start edge, end edge) of each ego, driven along the shortest path."""
    seed: int = 0
    traffic_per_s: float = 0.5
    """Background vehicles inserted per second (randomTrips' period is its inverse)."""
    palette: str = "noon"
    route_file: str | None = None
    """Background traffic from this SUMO route file instead of randomTrips."""


def pick_routes(
    net: Network,
    count: int,
    *,
    seed: int,
    avoid: list[str] | None = None,
    min_m: float = 250.0,
    max_m: float = 700.0,
) -> list[tuple[str, str]]:
    """``count`` routes with distinct start edges, each of ``min_m`` to
    ``max_m`` with at least one turn, none starting or ending on the map's fringe."""
    from .route import RouteError, plan

    rng = np.random.default_rng(seed)
    inner = sorted(e for e in net.edges if not net.is_fringe(e))
    used = set(avoid or [])
    out: list[tuple[str, str]] = []
    for _ in range(2000):
        if len(out) == count:
            break
        start, end = (str(x) for x in rng.choice(inner, size=2, replace=False))
        if start in used or net.edge_nodes[start][0] == net.edge_nodes[end][1]:
            continue
        try:
            edges = net.shortest_path(start, end)
            route = plan(net, edges).route
        except (RouteError, ValueError):
            continue
        turns = {int(c) for c in route.commands} & {3, 4}
        if not (min_m <= route.length_m <= max_m) or not turns:
            continue
        out.append((start, end))
        used.add(start)
    if len(out) < count:
        raise ValueError(f"network {net.name}: found only {len(out)} of {count} routes")
    return out


@functools.cache
def _network(name: str) -> Network:
    return load(name)


def _scenarios(
    prefix: str, network: str, seeds: range, *, egos: int = 1, traffic: float = 0.5
) -> list[Scenario]:
    palettes = ("noon", "overcast", "dusk")
    out: list[Scenario] = []
    for k, seed in enumerate(seeds):
        taken = [r[0] for sc in out for r in sc.routes]
        routes = tuple(pick_routes(_network(network), egos, seed=seed, avoid=taken))
        out.append(Scenario(f"{prefix}-{k}", network, routes, seed, traffic, palettes[k % len(palettes)]))
    return out


@functools.cache
def _suites() -> dict[str, list[Scenario]]:
    return {
        "train": _scenarios("sumo-train-grid3", "grid3", range(100, 124))
        + _scenarios("sumo-train-arterial", "arterial", range(200, 212)),
        "validation": _scenarios("sumo-val-grid3", "grid3", range(300, 306))
        + _scenarios("sumo-val-arterial", "arterial", range(400, 404)),
        "test": _scenarios("sumo-test-grid4", "grid4", range(500, 508), traffic=0.7),
    }


def suite(name: str) -> list[Scenario]:
    if name not in SUITES:
        raise KeyError(f"unknown suite {name!r}; choose from {', '.join(SUITES)}")
    return list(_suites()[name])


def scenario(name: str) -> Scenario:
    for split in SUITES:
        for sc in _suites()[split]:
            if sc.name == name:
                return sc
    raise KeyError(f"unknown scenario {name!r}; `python -m detrive_sim.sumo list` shows them")


def with_seed(sc: Scenario, seed: int) -> Scenario:
    return replace(sc, seed=seed)


def repeated(sc: Scenario, name: str, seed: int) -> Scenario:
    """A further repetition of ``sc`` (``--repetitions``), named ``name`` and
    seeded ``seed``: other traffic on the same network and route."""
    return replace(sc, name=name, seed=seed)
