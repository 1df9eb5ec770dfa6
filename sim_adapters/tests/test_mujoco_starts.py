"""Where RL training's MuJoCo worlds start their routes (``World(start=...)``,
the simulator's ``--start``) and the seed each scenario gets per round
(``--reseed``)."""

from __future__ import annotations

import argparse
import contextlib
import dataclasses

import numpy as np
import pytest

from detrive_sim import episodes, scoring
from detrive_sim import protocol as p
from detrive_sim.mujoco import suites
from detrive_sim.mujoco.route import stops
from detrive_sim.mujoco.suites import NEAR_STEP_OUT_M, PedestrianSpec, Scenario
from detrive_sim.mujoco.traffic import Crossing, Pedestrian
from detrive_sim.mujoco.world import (
    GREEN_START_M,
    LIGHT_START_M,
    PEDESTRIAN_AHEAD_M,
    TURN_START_M,
    World,
)


def test_a_random_start_is_seeded_leaves_room_ahead_and_keeps_the_queue() -> None:
    town = suites.scenario("town-cross-0")  # a long route through five junctions
    assert World(town).egos[0].monitor.index == World(town, start="route").egos[0].monitor.index

    def starts(sc: Scenario, vehicles: int = 1) -> list[float]:
        world = World(sc, vehicles=vehicles, start="anywhere")
        return [float(e.route.s[e.monitor.index]) for e in world.egos]

    spec = town.routes[0]
    drawn = [starts(suites.with_seed(town, seed))[0] for seed in range(8)]
    length = World(town).egos[0].route.length_m
    assert drawn == [starts(suites.with_seed(town, seed))[0] for seed in range(8)]  # seeded
    assert len(set(drawn)) == 8
    assert all(spec.start_m - 1.0 <= s <= length - 60.0 + 1.0 for s in drawn), (drawn, length)
    assert max(drawn) > length / 2  # deep into the route, past junctions the route start never reaches
    # Two egos on the one route: one draw for the route, the queue 14 m apart, room ahead of the first.
    front, behind = starts(suites.with_seed(town, 3), vehicles=2)
    assert front - behind == pytest.approx(14.0, abs=1.0)
    assert front <= length - 60.0 + 1.0


def test_a_start_before_turns_lies_just_before_one_of_the_routes_turns() -> None:
    def start_s(sc: Scenario) -> float:
        ego = World(sc, start="turns").egos[0]
        return float(ego.route.s[ego.monitor.index])

    town = suites.scenario("town-cross-0")  # four turns
    route = World(town).egos[0].route
    turning = np.isin(route.commands, [int(p.NavCommand.TURN_LEFT), int(p.NavCommand.TURN_RIGHT)])
    firsts = [float(route.s[k]) for k in np.flatnonzero(turning & ~np.r_[False, turning[:-1]])]
    assert len(firsts) == 4
    drawn = [start_s(suites.with_seed(town, seed)) for seed in range(16)]
    assert drawn == [start_s(suites.with_seed(town, seed)) for seed in range(16)]  # seeded
    before = [min(t - s for t in firsts if t >= s) for s in drawn]
    assert all(TURN_START_M[0] - 1.0 <= b <= TURN_START_M[1] + 1.0 for b in before), before
    # Each turn gets its starts, not only the first.
    assert len({min(t for t in firsts if t >= s) for s in drawn}) == 4
    # A route without a turn starts anywhere, as with start="anywhere".
    straight = suites.with_seed(suites.scenario("straight-lanes-0"), 5)
    anywhere = World(straight, start="anywhere").egos[0]
    assert start_s(straight) == float(anywhere.route.s[anywhere.monitor.index]) > 6.0
    expected = (
        "start: expected one of route, anywhere, turns, lights, green, mixed, mixed-lights, mixed-signals, "
        "mixed-pedestrians, got 'junction'$"
    )
    with pytest.raises(ValueError, match=expected):
        World(town, start="junction")


def test_a_mixed_start_draws_each_kind_a_third_of_the_time() -> None:
    def start_s(sc: Scenario) -> float:
        ego = World(sc, start="mixed").egos[0]
        return float(ego.route.s[ego.monitor.index])

    town = suites.scenario("town-cross-0")
    route = World(town).egos[0].route
    own = float(route.s[World(town).egos[0].monitor.index])
    turning = np.isin(route.commands, [int(p.NavCommand.TURN_LEFT), int(p.NavCommand.TURN_RIGHT)])
    firsts = [float(route.s[k]) for k in np.flatnonzero(turning & ~np.r_[False, turning[:-1]])]
    seeds = range(60)
    drawn = [start_s(suites.with_seed(town, seed)) for seed in seeds]
    assert drawn == [start_s(suites.with_seed(town, seed)) for seed in seeds]  # seeded
    at_start = sum(s == own for s in drawn)
    lo, hi = TURN_START_M[0] - 1.0, TURN_START_M[1] + 1.0
    before_turn = sum(any(lo <= t - s <= hi for t in firsts) for s in drawn if s != own)
    # A third at the route's own start (18 of 60); the turns' third lies before a turn, and by
    # chance about a sixth of the anywhere third does too (28 in all), the rest elsewhere.
    assert 12 <= at_start <= 28, at_start
    assert 12 <= before_turn <= 60 - at_start - 5, (at_start, before_turn)


def test_reseeding_gives_every_scenario_of_a_round_a_seed_of_its_own() -> None:
    train = suites.suite("train")
    args = argparse.Namespace(scenario=None, suite="train", seed=None, reseed=3, limit=None, repetitions=1)
    seeds = [sc.seed for sc in episodes.chosen_scenarios(args, suites)]
    assert len(set(seeds)) == len(train)  # --seed 3 gives all 72 one seed; their own: 32 seeds
    assert seeds == [episodes.reseeded(sc, 3) for sc in train]
    assert seeds != [
        sc.seed for sc in episodes.chosen_scenarios(argparse.Namespace(**{**vars(args), "reseed": 4}), suites)
    ]
    assert all(0 <= s < 2**31 for s in seeds)


def test_repetitions_drive_the_suite_again_reseeded_and_named_apart() -> None:
    validation = suites.suite("validation")
    args = argparse.Namespace(
        scenario=None, suite="validation", seed=None, reseed=None, limit=2, repetitions=3
    )
    chosen = episodes.chosen_scenarios(args, suites)
    first, second = validation[:2]
    assert [sc.name for sc in chosen] == [
        first.name,
        second.name,
        f"{first.name}-rep2",
        f"{second.name}-rep2",
        f"{first.name}-rep3",
        f"{second.name}-rep3",
    ]
    assert chosen[:2] == [first, second]  # the first repetition is the suite as it is
    assert len({sc.seed for sc in chosen}) == 6
    # The route, lights and weather stay; the seed (the traffic) changes.
    assert chosen[2] == dataclasses.replace(
        first, name=f"{first.name}-rep2", seed=chosen[2].seed, pedestrians=chosen[2].pedestrians
    )
    again = episodes.chosen_scenarios(args, suites)
    assert [sc.seed for sc in again] == [sc.seed for sc in chosen]  # seeded
    assert [episodes.repetition_of(sc.name) for sc in chosen] == [1, 1, 2, 2, 3, 3]
    assert episodes.repetition_of(f"{first.name}-rep12/ego1") == 12
    assert episodes.repetition_of("-rep2") == 1
    assert episodes.repetition_of("val-rep") == 1
    parser = argparse.ArgumentParser()
    episodes.add_seed_args(parser)
    assert parser.parse_args([]).repetitions == 1
    for bad in ("0", "-1", "two"):
        with pytest.raises(SystemExit):
            parser.parse_args(["--repetitions", bad])


def test_a_repetition_moves_every_pedestrian_crossing_and_its_pace() -> None:
    from detrive_sim.mujoco.suites import REPEATED_CROSSING_MOVE_M, REPEATED_PACE

    routes = [sc for split in ("validation", "test") for sc in suites.suite(split) if sc.pedestrians]
    assert len(routes) == 12  # six pedestrian routes in each split
    moved = []
    for sc in routes:
        first = World(sc)
        at_first = [_crossing_along(first, q) for q in first.pedestrians]
        first.close()
        for k in (2, 3):
            rep = episodes.repeated(sc, k, suites)
            assert rep == episodes.repeated(sc, k, suites)  # seeded
            assert (rep.layout, rep.routes, rep.weather, rep.lights_offset_s) == (
                sc.layout,
                sc.routes,
                sc.weather,
                sc.lights_offset_s,
            )
            for ped, own in zip(rep.pedestrians, sc.pedestrians, strict=True):
                assert ped.at_m == own.at_m
                assert REPEATED_CROSSING_MOVE_M[0] <= ped.moved_m <= REPEATED_CROSSING_MOVE_M[1]
                assert REPEATED_PACE[0] <= ped.speed_mps / own.speed_mps <= REPEATED_PACE[1]
                assert REPEATED_PACE[0] <= ped.wait_s / own.wait_s <= REPEATED_PACE[1]
                assert (ped.sudden, ped.trigger_m) == (own.sudden, own.trigger_m)
            world = World(rep)  # every repetition's crossing fits its route
            for q, at, ped in zip(world.pedestrians, at_first, rep.pedestrians, strict=True):
                moved.append((_crossing_along(world, q) - at, ped.moved_m))
            world.close()
    # Every crossing moves by its draw, one way or the other (where the road has no
    # room one way), within the route's point spacing and the crossing's snap to the road.
    for d, draw in moved:
        assert abs(abs(d) - abs(draw)) <= 2.0, moved


def _crossing_along(world: World, ped) -> float:
    """How far along ego 0's route a pedestrian's crossing lies (m)."""
    route = world.egos[0].route
    middle = (ped.crossing.start + ped.crossing.end) / 2
    return float(route.s[np.argmin(np.linalg.norm(route.points - middle, axis=1))])


def test_the_summary_scores_each_repetition_apart() -> None:
    def score(name: str, ds: float) -> scoring.RouteScore:
        return scoring.RouteScore(name, 100.0, 1.0, ds / 100.0, ds, 100.0, 0.0, "route_completed")

    def result(*scores: scoring.RouteScore) -> episodes.EpisodeResult:
        return episodes.EpisodeResult(scores[0].name, 0, 100, 1.0, list(scores))

    once = episodes.summary([result(score("a", 100.0)), result(score("b", 50.0))])  # one repetition
    assert "repetitions" not in once
    first = [result(score("a", 100.0)), result(score("b", 50.0))]
    twice = episodes.summary([*first, result(score("a-rep2", 60.0), score("b-rep2", 60.0))])
    assert twice["global"]["driving_score"] == pytest.approx(67.5)
    assert [(r["repetition"], r["driving_score"]) for r in twice["repetitions"]] == [(1, 75.0), (2, 60.0)]


def _next_stop_line(world: World) -> tuple[float, int]:
    """How far ahead of the first ego the next signalled stop line lies, and its light."""
    ego = world.egos[0]
    s = float(ego.route.s[ego.monitor.index])
    lines = stops(world.layout, ego.route)
    return min((float(ego.route.s[k]) - s, light) for k, light in lines if ego.route.s[k] >= s)


@contextlib.contextmanager
def _starts_at_lines(name: str, start: str, seeds: int, group: int):
    """Worlds of scenario ``name`` started with ``start`` for seeds 0 to
    ``seeds - 1``: the distances to their next signalled stop lines and
    (world, light) pairs of those lines, checked seeded (seed 5 again gives
    the same line and signals) and of phase group ``group`` (group 1 runs
    half a cycle behind group 0); closed afterwards."""
    town = suites.scenario(name)
    worlds = [World(suites.with_seed(town, seed), start=start) for seed in range(seeds)]
    try:
        lines = [_next_stop_line(w) for w in worlds]
        again = World(suites.with_seed(town, 5), start=start)
        assert _next_stop_line(again) == lines[5]  # seeded
        assert again.lights.offset_s == worlds[5].lights.offset_s
        again.close()
        pairs = [(w, light) for w, (_, light) in zip(worlds, lines, strict=True)]
        assert {w.layout.lights[light].group for w, light in pairs} == {group}
        yield [d for d, _ in lines], pairs
    finally:
        for w in worlds:
            w.close()


@pytest.mark.parametrize(("name", "group"), [("town-cross-0", 1), ("intersection-straight-0", 0)])
def test_a_start_before_lights_lies_before_a_stop_line_whose_light_turns_red(name: str, group: int) -> None:
    with _starts_at_lines(name, "lights", 20, group) as (distances, pairs):
        assert all(LIGHT_START_M[0] - 1.0 <= d <= LIGHT_START_M[1] + 1.0 for d in distances), distances
        # Its light is red from 3 s on (a car from rest is still short of the line) to 11 s;
        # at the start it is drawn late in its green, yellow or red.
        red = p.TrafficLightState.RED
        assert all(w.lights.state(light, t) == red for w, light in pairs for t in (3.0, 11.0))
        assert {w.lights.state(light, 0.0) for w, light in pairs} == {
            p.TrafficLightState.GREEN,
            p.TrafficLightState.YELLOW,
            red,
        }
    # A route without a signalled junction starts anywhere, with the scenario's signals.
    curve = suites.with_seed(suites.scenario("curve-0"), 5)
    lights, anywhere = World(curve, start="lights"), World(curve, start="anywhere")
    assert lights.egos[0].monitor.index == anywhere.egos[0].monitor.index
    assert lights.lights.offset_s == curve.lights_offset_s
    lights.close()
    anywhere.close()


@pytest.mark.parametrize(("name", "group"), [("town-cross-0", 1), ("intersection-straight-0", 0)])
def test_a_green_start_stands_at_a_stop_line_whose_red_light_is_about_to_turn(name: str, group: int) -> None:
    with _starts_at_lines(name, "green", 16, group) as (distances, pairs):
        assert all(GREEN_START_M[0] - 1.0 <= d <= GREEN_START_M[1] + 1.0 for d in distances), distances
        assert len({round(d, 1) for d in distances}) >= 6  # drawn (route points lie 0.5 m apart)
        # Red at the start and for half a second more, green from 3 s on for the rest of its green.
        red, green = p.TrafficLightState.RED, p.TrafficLightState.GREEN
        assert all(w.lights.state(light, t) == red for w, light in pairs for t in (0.0, 0.45))
        assert all(w.lights.state(light, t) == green for w, light in pairs for t in (3.05, 9.0))
        assert all(w.speed(0) == pytest.approx(0.0, abs=1e-6) for w, _ in pairs)  # standing


def test_a_mixed_lights_start_draws_the_lights_start_a_quarter_of_the_time() -> None:
    town = suites.scenario("town-cross-0")
    own = World(town).egos[0].monitor.index
    kinds = []
    for seed in range(48):
        sc = suites.with_seed(town, seed)
        world = World(sc, start="mixed-lights")
        at_start = world.egos[0].monitor.index == own
        signals_set = world.lights.offset_s != sc.lights_offset_s
        kinds.append("route" if at_start else "lights" if signals_set else "other")
        world.close()
    # 12 of 48 expected of each of route and lights; anywhere and turns share the rest.
    assert 5 <= kinds.count("route") <= 20, kinds
    assert 5 <= kinds.count("lights") <= 20, kinds
    assert kinds.count("other") >= 14, kinds


def test_a_mixed_signals_start_draws_the_green_start_a_fifth_of_the_time() -> None:
    town = suites.scenario("intersection-straight-0")
    kinds = []
    for seed in range(50):
        sc = suites.with_seed(town, seed)
        world = World(sc, start="mixed-signals")
        if world.lights.offset_s == sc.lights_offset_s:  # signals not set: route, anywhere or turns
            kinds.append("other")
        else:
            d, light = _next_stop_line(world)
            red = world.lights.state(light, 0.0) == p.TrafficLightState.RED
            standing_at_red = red and d <= GREEN_START_M[1] + 1.0
            kinds.append("green" if standing_at_red else "lights")
        world.close()
    # 10 of 50 expected of each of green and lights; route, anywhere and turns share the rest.
    assert 3 <= kinds.count("green") <= 19, kinds
    assert 3 <= kinds.count("lights") <= 19, kinds
    assert kinds.count("other") >= 18, kinds


def test_a_mixed_pedestrians_start_adds_a_sudden_pedestrian_ahead_in_half_the_worlds() -> None:
    curve = suites.scenario("curve-0")  # no pedestrian of its own, as the test split's pedestrian routes
    town = suites.scenario("town-cross-0")  # one of its own at 45 m
    added = 0
    for sc in [suites.with_seed(s, seed) for s in (curve, town) for seed in range(12)]:
        world = World(sc, start="mixed-pedestrians")
        same = World(sc, start="mixed-signals")  # the starts are those of mixed-signals
        ego = world.egos[0]
        assert ego.monitor.index == same.egos[0].monitor.index
        assert world.lights.offset_s == same.lights.offset_s
        own = same.pedestrians
        assert [q.crossing.start.tolist() for q in world.pedestrians[: len(own)]] == [
            q.crossing.start.tolist() for q in own
        ]
        extra = world.pedestrians[len(own) :]
        assert len(extra) <= 1
        if extra:
            added += 1
            crossing = extra[0].crossing
            assert crossing.trigger_m is not None  # sudden: steps out as the car comes
            middle = (crossing.start + crossing.end) / 2
            at = float(ego.route.s[np.argmin(np.linalg.norm(ego.route.points - middle, axis=1))])
            ahead = at - float(ego.route.s[ego.monitor.index])
            assert PEDESTRIAN_AHEAD_M[0] - 15.0 <= ahead <= PEDESTRIAN_AHEAD_M[1] + 15.0, (sc.name, ahead)
            # It is in the scene, stepped and seen like the scenario's own.
            world.apply(0, p.Controls.BRAKE)
            world.step()
            assert len(world.actors()) == len(same.actors()) + 1
        world.close()
        same.close()
    # 12 of 24 expected.
    assert 5 <= added <= 19, added


def test_every_sudden_pedestrian_steps_out_for_a_slow_car_nearby() -> None:
    # Suites version 2: the suites' sudden pedestrians, and those mixed-pedestrians draws.
    assert suites.VERSION == 2
    sudden_seen = timed_seen = 0
    town = suites.scenario("town-cross-0")  # one sudden pedestrian of its own at 45 m
    drawn = [suites.with_seed(town, seed) for seed in range(6)]
    for sc, start in [(sc, "route") for split in suites.SUITES for sc in suites.suite(split)] + [
        (sc, "mixed-pedestrians") for sc in drawn
    ]:
        if not sc.pedestrians and start == "route":
            continue
        world = World(sc, start=start)
        for q in world.pedestrians:
            sudden = q.crossing.trigger_m is not None
            assert q.crossing.step_out_m == (NEAR_STEP_OUT_M if sudden else None), sc.name
            sudden_seen += sudden
            timed_seen += not sudden
        world.close()
    assert sudden_seen >= 20, sudden_seen
    assert timed_seen >= 5, timed_seen
    # A scenario may still ask for the pedestrian of version 1.
    old = dataclasses.replace(town, pedestrians=(PedestrianSpec(45.0, sudden=True, step_out_m=None),))
    world = World(old)
    assert [q.crossing.step_out_m for q in world.pedestrians] == [None]
    world.close()

    def steps_out(step_out_m: float | None, before_m: float, speed_mps: float) -> bool:
        """Whether a pedestrian on the kerb at (0, 0), crossing along +y, steps out for a car
        ``before_m`` before the crossing in the lane whose centre it walks to."""
        crossing = Crossing(
            np.array([0.0, 0.0]), np.array([0.0, 10.0]), speed_mps=2.56, trigger_m=30.0, step_out_m=step_out_m
        )
        pedestrian = Pedestrian(0, crossing)
        pedestrian.step(0.05, [(np.array([-before_m, crossing.reach_m]), speed_mps)])
        return pedestrian.walking

    # A creep of 2 m/s never meets the pedestrian in its lane (3.55 m at 2.56 m/s): version 1's
    # stays on the kerb however near the car comes; version 2's steps out for a car within 8 m.
    assert not any(steps_out(None, before, 2.0) for before in (0.0, 1.0, 3.0, 7.0))
    assert steps_out(NEAR_STEP_OUT_M, 7.0, 2.0)
    assert steps_out(NEAR_STEP_OUT_M, 0.0, 2.0)
    assert not steps_out(NEAR_STEP_OUT_M, 7.5, 2.0)  # 8.3 m from the kerb
    # A car that would meet it makes it step out as before, near or not.
    assert steps_out(None, 12.0, 8.0)
    assert steps_out(NEAR_STEP_OUT_M, 12.0, 8.0)
    assert not steps_out(NEAR_STEP_OUT_M, 20.0, 8.0)
