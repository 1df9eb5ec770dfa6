"""Scenarios and suites: named routes with seeds, traffic density and
weather, split into train / validation / test.

The test split uses a layout (``town2``) and seeds that neither the
train nor the validation split contains, so a model is scored on roads it
has never seen. A scenario is plain data: the world builds everything from
it, so a scenario name and a seed reproduce an episode exactly.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

__all__ = [
    "NEAR_STEP_OUT_M",
    "STARTS",
    "SUITES",
    "VERSION",
    "EgoRoute",
    "PedestrianSpec",
    "Scenario",
    "repeated",
    "scenario",
    "suite",
]

VERSION = 2
"""The suites' version, written into every run's summary (``results.json``).
Figures are comparable only within a version. 2 (since 2026-12-24): every
sudden pedestrian also steps out for a car that comes within
``NEAR_STEP_OUT_M``, however slow. In 1 it stepped out only for a car that
would meet it in its lane, so a driver that yielded to it, standing or
creeping near it, waited for ever (blocked), and one that crept past
under 2.1 m/s was walked into where it sped up at the crossing. Also in 2:
two traffic cars that meet inside a junction, each in the other's path,
no longer wait for each other for ever (the one listed first goes)."""

NEAR_STEP_OUT_M = 8.0
"""A sudden pedestrian steps out when a car would reach the crossing as the
pedestrian reaches the lane's centre (3.55 m away at 2.56 m/s: 1.69 s with
its margin), which no car slower than 2.1 m/s ever would, and also when a car
comes this near it, however slow, as a pedestrian on the kerb takes the gap
a yielding car leaves. 8 m from the kerb is 7.2 m before the crossing, room
to stop from any creep."""


@dataclass(frozen=True)
class EgoRoute:
    """One ego vehicle's route: the nodes it passes, its start lane, lane changes."""

    nodes: tuple[str, ...]
    lane: int = 0
    changes: tuple[tuple[float, str], ...] = ()
    """(at_m, "left" | "right")."""
    start_m: float = 6.0


@dataclass(frozen=True)
class PedestrianSpec:
    """A pedestrian crossing ego route 0 at ``at_m`` metres along it."""

    at_m: float
    sudden: bool = False
    """Step out when the ego vehicle is ``trigger_m`` away (else walk on a timer)."""
    trigger_m: float = 30.0
    speed_mps: float = 1.6
    wait_s: float = 3.0
    step_out_m: float | None = NEAR_STEP_OUT_M
    """Sudden: also step out when a car comes this near, however slow
    (``None``: only for a car that would meet it in its lane)."""
    moved_m: float = 0.0
    """A repetition's move of the crossing along the route from where ``at_m``
    puts it (``repeated``; the world keeps it where a crossing fits)."""


@dataclass(frozen=True)
class Scenario:
    """Everything an episode is built from."""

    name: str
    layout: str
    routes: tuple[EgoRoute, ...]
    seed: int = 0
    weather: str = "noon"
    npcs: int = 0
    pedestrians: tuple[PedestrianSpec, ...] = ()
    split: str = "train"
    lights_offset_s: float = 0.0
    tags: tuple[str, ...] = field(default_factory=tuple)


TOWN_ROUTES = {
    "town-east-left": EgoRoute(("end0", "j00", "j10", "j11", "j12")),
    "town-loop": EgoRoute(("j01", "j11", "j21", "j20", "j10", "j00")),
    "town-north-right": EgoRoute(("j10", "j11", "j12", "j22", "end1")),
    "town-cross": EgoRoute(("end2", "j02", "j12", "j11", "j10", "j20", "end3")),
}

TJUNCTION_ROUTES = {
    "stem-left": ("s", "x", "w"),
    "stem-right": ("s", "x", "e"),
    "bar-left": ("e", "x", "s"),
    "bar-right": ("w", "x", "s"),
}


def _base() -> list[Scenario]:
    s: list[Scenario] = []
    weathers = ("noon", "overcast", "sunset", "fog")
    # Train: every layout, many seeds and weathers.
    for k in range(8):
        w = weathers[k % 4]
        s.append(
            Scenario(
                f"straight-lanes-{k}",
                "straight",
                (EgoRoute(("a", "b"), lane=1, changes=((60.0, "left"), (170.0, "right"))),),
                seed=100 + k,
                weather=w,
                npcs=3,
                split="train",
            )
        )
        s.append(
            Scenario(
                f"curve-{k}",
                "curve",
                (EgoRoute(("a", "b", "c")),),
                seed=200 + k,
                weather=w,
                npcs=2,
                split="train",
            )
        )
        for nodes, turn in (
            (("s", "x", "n"), "straight"),
            (("s", "x", "w"), "left"),
            (("s", "x", "e"), "right"),
        ):
            s.append(
                Scenario(
                    f"intersection-{turn}-{k}",
                    "intersection",
                    (EgoRoute(nodes),),
                    seed=300 + k,
                    weather=w,
                    npcs=4,
                    lights_offset_s=3.0 * k,
                    split="train",
                    pedestrians=(PedestrianSpec(60.0, sudden=k % 2 == 1),),
                )
            )
        # The T-junction's four turns, two per seed: from the stem onto the
        # bar and from the bar into the stem (the test town's two junctions).
        for turn in (("stem-left", "bar-right"), ("stem-right", "bar-left"))[k % 2]:
            s.append(
                Scenario(
                    f"tjunction-{turn}-{k}",
                    "tjunction",
                    (EgoRoute(TJUNCTION_ROUTES[turn]),),
                    seed=500 + k,
                    weather=w,
                    npcs=4,
                    lights_offset_s=3.0 * k,
                    split="train",
                    pedestrians=(PedestrianSpec(60.0, sudden=k % 4 >= 2),),
                )
            )
        for name, route in TOWN_ROUTES.items():
            s.append(
                Scenario(
                    f"{name}-{k}",
                    "town",
                    (route,),
                    seed=400 + k,
                    weather=w,
                    npcs=6,
                    lights_offset_s=2.0 * k,
                    split="train",
                    pedestrians=(PedestrianSpec(45.0, sudden=True),),
                )
            )
    # Validation: the same layouts, other seeds, and the sudden-pedestrian scenario.
    for k in range(3):
        w = weathers[(k + 1) % 4]
        s.append(
            Scenario(
                f"val-straight-{k}",
                "straight",
                (EgoRoute(("a", "b"), lane=1, changes=((80.0, "left"),)),),
                seed=1100 + k,
                weather=w,
                npcs=3,
                split="validation",
            )
        )
        s.append(
            Scenario(
                f"val-intersection-left-{k}",
                "intersection",
                (EgoRoute(("e", "x", "s")),),
                seed=1200 + k,
                weather=w,
                npcs=4,
                lights_offset_s=5.0 * k,
                split="validation",
            )
        )
        s.append(
            Scenario(
                f"val-tjunction-{k}",
                "tjunction",
                (EgoRoute(TJUNCTION_ROUTES[("stem-right", "bar-right", "bar-left")[k]]),),
                seed=1500 + k,
                weather=w,
                npcs=4,
                lights_offset_s=6.0 * k,
                split="validation",
            )
        )
        s.append(
            Scenario(
                f"val-town-{k}",
                "town",
                (TOWN_ROUTES["town-cross"],),
                seed=1300 + k,
                weather=w,
                npcs=6,
                lights_offset_s=4.0 * k,
                split="validation",
                pedestrians=(PedestrianSpec(70.0, sudden=True),),
            )
        )
        s.append(
            Scenario(
                f"val-pedestrian-{k}",
                "straight",
                (EgoRoute(("a", "b"), lane=1),),
                seed=1400 + k,
                weather=w,
                split="validation",
                pedestrians=(PedestrianSpec(90.0 + 20 * k, sudden=True),),
                tags=("sudden-pedestrian",),
            )
        )
    # Test: a layout no other split uses, and seeds no other split uses.
    for k in range(3):
        w = weathers[k % 4]
        s.append(
            Scenario(
                f"test-town2-{k}",
                "town2",
                (EgoRoute(("t0", "t1", "t4", "t5")),),
                seed=9000 + k,
                weather=w,
                npcs=5,
                lights_offset_s=3.0 * k,
                split="test",
                pedestrians=(PedestrianSpec(40.0, sudden=True),),
            )
        )
        s.append(
            Scenario(
                f"test-town2-long-{k}",
                "town2",
                (EgoRoute(("t3", "t4", "t1", "t2", "t5")),),
                seed=9100 + k,
                weather=w,
                npcs=5,
                split="test",
            )
        )
        s.append(
            Scenario(
                f"test-pedestrian-{k}",
                "curve",
                (EgoRoute(("a", "b", "c")),),
                seed=9200 + k,
                weather=w,
                split="test",
                pedestrians=(PedestrianSpec(50.0 + 15 * k, sudden=True),),
                tags=("sudden-pedestrian",),
            )
        )
    return s


SCENARIOS = {sc.name: sc for sc in _base()}
SUITES = ("train", "validation", "test")
MIXED_STARTS = ("route", "anywhere", "turns")
"""The starts ``mixed`` draws from, one per route and seed."""
DRAWN_STARTS = {
    "mixed": MIXED_STARTS,
    "mixed-lights": (*MIXED_STARTS, "lights"),
    "mixed-signals": (*MIXED_STARTS, "lights", "green"),
    "mixed-pedestrians": (*MIXED_STARTS, "lights", "green"),
}
"""The starts that draw one of others per route and seed, and what they draw from."""
STARTS = (*MIXED_STARTS, "lights", "green", *DRAWN_STARTS)
"""Where a world starts its routes (``World(start=...)``, ``run --start``)."""


def scenario(name: str) -> Scenario:
    """A scenario by name, with a clear error listing close names."""
    if name not in SCENARIOS:
        close = [n for n in SCENARIOS if name.split("-")[0] in n][:8]
        examples = ", ".join(close or list(SCENARIOS)[:8])
        raise KeyError(f"no scenario {name!r}; e.g. {examples} (see `python -m detrive_sim.mujoco list`)")
    return SCENARIOS[name]


def suite(split: str) -> list[Scenario]:
    """Every scenario of a split."""
    if split not in SUITES:
        raise KeyError(f"no suite {split!r}; suites: {', '.join(SUITES)}")
    return [sc for sc in SCENARIOS.values() if sc.split == split]


def with_seed(sc: Scenario, seed: int) -> Scenario:
    return replace(sc, seed=seed)


REPEATED_CROSSING_MOVE_M = (-10.0, 10.0)
"""A repetition moves each pedestrian's crossing this far along the route (``repeated``)."""
REPEATED_PACE = (0.8, 1.2)
"""A repetition scales each pedestrian's walking speed and its timer's wait by a draw from this."""


def repeated(sc: Scenario, name: str, seed: int) -> Scenario:
    """A further repetition of ``sc`` (``--repetitions``), named ``name``:
    seeded ``seed`` (other traffic, buildings and colours) and with every
    pedestrian crossing elsewhere and at another pace, drawn from ``seed``:
    its crossing moved by a draw from ``REPEATED_CROSSING_MOVE_M`` along the
    route (``PedestrianSpec.moved_m``; where the road has no room that way,
    the other way), its speed and a timed pedestrian's wait each scaled by a
    draw from ``REPEATED_PACE``. A
    sudden pedestrian therefore steps out at another point and another
    moment, so a hit in one repetition says nothing of the next. The route,
    lights and weather stay."""
    rng = np.random.default_rng([seed, 13])
    pedestrians = tuple(
        replace(
            ped,
            moved_m=float(rng.uniform(*REPEATED_CROSSING_MOVE_M)),
            speed_mps=ped.speed_mps * float(rng.uniform(*REPEATED_PACE)),
            wait_s=ped.wait_s * float(rng.uniform(*REPEATED_PACE)),
        )
        for ped in sc.pedestrians
    )
    return replace(sc, name=name, seed=seed, pedestrians=pedestrians)
