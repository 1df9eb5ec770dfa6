"""The MuJoCo world: layouts and their errors, routes and commands, forced
infractions that must produce exactly the right events, ground-truth image
boxes against the segmentation render, control clamping, and the expert on
the validation suite."""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import json
import math

import numpy as np
import pytest
from helpers import drive, only

from detrive_sim import episodes, scoring
from detrive_sim import protocol as p
from detrive_sim.bev import BevGrid
from detrive_sim.episodes import RunOptions, run_episode
from detrive_sim.mujoco import expert, groundtruth, layout, route, suites
from detrive_sim.mujoco.layout import STEP_M
from detrive_sim.mujoco.suites import EgoRoute, PedestrianSpec, Scenario
from detrive_sim.mujoco.traffic import Lights
from detrive_sim.mujoco.world import World

# --- layouts and routes ---------------------------------------------------------


@pytest.mark.parametrize("name", sorted(layout.BUILTIN))
def test_every_builtin_layout_builds_a_connected_lane_graph(name: str) -> None:
    lay = layout.load(name)
    assert lay.road_lanes()
    # Every lane's end meets the start of each successor within a few centimetres.
    for lane in lay.lanes:
        for succ in lane.successors:
            gap = np.linalg.norm(lane.points[-1] - lay.lane(succ).points[0])
            assert gap < 0.6, (name, lane.id, succ, gap)


def test_the_t_junction_gives_the_bar_one_phase_and_the_stem_the_other() -> None:
    lay = layout.load("tjunction")
    # By the heading of the traffic each light controls: eastwards and
    # westwards on the bar, northwards up the stem.
    by_heading = {round(math.degrees(light.heading)) % 360: light for light in lay.lights}
    assert sorted(by_heading) == [0, 90, 180]
    east, west, north = by_heading[0], by_heading[180], by_heading[90]
    assert east.group == west.group != north.group
    lights, green = Lights(lay), p.TrafficLightState.GREEN
    states = [
        (lights.state(east.id, t), lights.state(west.id, t), lights.state(north.id, t))
        for t in np.arange(0.0, lights.cycle_s, 0.5)
    ]
    assert all(e == w for e, w, _ in states)
    assert not any(e == green and n == green for e, _, n in states)
    assert any(e == green for e, _, _ in states)
    assert any(n == green for _, _, n in states)


@pytest.mark.parametrize(
    ("turn", "command"), [("stem-left", 3), ("stem-right", 4), ("bar-left", 3), ("bar-right", 4)]
)
def test_every_t_junction_route_turns_its_way(turn: str, command: int) -> None:
    planned = route.plan(layout.load("tjunction"), list(suites.TJUNCTION_ROUTES[turn]))
    assert set(np.unique(np.asarray(planned.commands)).tolist()) == {0, command}


@pytest.mark.parametrize(
    ("desc", "message"),
    [
        ({"nodes": [], "roads": []}, "missing field 'name'"),
        (
            {"name": "x", "nodes": [{"id": "a", "pos": [0, 0]}], "roads": [{"from": "a", "to": "b"}]},
            "unknown node 'b'",
        ),
        ({"name": "x", "nodes": [{"id": "a", "pos": [0, "y"]}], "roads": []}, "nodes[0].pos"),
        (
            {
                "name": "x",
                "nodes": [{"id": "a", "pos": [0, 0]}, {"id": "b", "pos": [50, 0]}],
                "roads": [{"from": "a", "to": "b", "lanes": 7}],
            },
            "1 to 3 lanes",
        ),
        (
            {
                "name": "x",
                "nodes": [{"id": "a", "pos": [0, 0], "signal": True}, {"id": "b", "pos": [50, 0]}],
                "roads": [{"from": "a", "to": "b"}],
            },
            "not a junction",
        ),
    ],
)
def test_malformed_layouts_are_refused_naming_the_field(desc: dict, message: str) -> None:
    with pytest.raises(layout.LayoutError, match=message.replace("[", r"\[").replace("]", r"\]")):
        layout.parse(desc)


def test_a_layout_file_that_is_not_json_is_refused(tmp_path) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(layout.LayoutError, match="not JSON"):
        layout.load(str(bad))
    with pytest.raises(layout.LayoutError, match="neither a built-in layout"):
        layout.load("atlantis")


def test_unknown_scenarios_and_nodes_are_clear_errors() -> None:
    with pytest.raises(KeyError, match="no scenario 'town-nowhere'"):
        suites.scenario("town-nowhere")
    with pytest.raises(route.RouteError, match="unknown node 'zz'"):
        route.plan(layout.load("town"), ["j00", "zz"])
    with pytest.raises(route.RouteError, match="no road"):
        route.plan(layout.load("town"), ["j00", "j22"])


def test_route_commands_announce_turns_and_lane_changes() -> None:
    r = route.plan(layout.load("intersection"), ["s", "x", "w"])
    commands = [p.NavCommand(int(r.commands[t])) for t in r.targets]
    assert p.NavCommand.TURN_LEFT in commands
    assert p.NavCommand.TURN_RIGHT not in commands
    r = route.plan(layout.load("intersection"), ["s", "x", "e"])
    assert p.NavCommand.TURN_RIGHT in {p.NavCommand(int(r.commands[t])) for t in r.targets}
    r = route.plan(layout.load("straight"), ["a", "b"], lane=1, changes=[{"at_m": 60, "to": "left"}])
    assert p.NavCommand.CHANGE_LANE_LEFT in {p.NavCommand(int(r.commands[t])) for t in r.targets}
    with pytest.raises(route.RouteError, match="no lane to its left"):
        route.plan(layout.load("straight"), ["a", "b"], lane=0, changes=[{"at_m": 60, "to": "left"}])


def test_the_test_split_uses_layouts_and_seeds_no_other_split_uses() -> None:
    test = suites.suite("test")
    others = suites.suite("train") + suites.suite("validation")
    assert {sc.seed for sc in test}.isdisjoint({sc.seed for sc in others})
    assert {sc.layout for sc in test} - {sc.layout for sc in others}


# --- forced infractions ------------------------------------------------------------


def sudden_pedestrian() -> World:
    """A straight road and a pedestrian who steps out 60 m along the route."""
    return World(
        Scenario(
            "t-ped",
            "straight",
            (EgoRoute(("a", "b"), lane=1),),
            seed=5,
            pedestrians=(PedestrianSpec(60.0, sudden=True),),
        )
    )


def test_running_into_a_crossing_pedestrian_is_exactly_one_pedestrian_collision() -> None:
    world = sudden_pedestrian()
    events = drive(world, lambda w: p.Controls(0.0, 0.6, 0.0), 400)
    hits = only(events, p.Collision)
    assert [h.target for h in hits] == [p.CollisionTarget.PEDESTRIAN], events
    assert hits[0].other_id == 2000
    score = scoring.score_route(
        "t-ped",
        events,
        route_length_m=world.egos[0].route.length_m,
        driven_m=1.0,
        end=world.egos[0].monitor.ended or p.EndReason.ABORTED,
    )
    assert score.penalty == pytest.approx(0.5)


def test_the_expert_stops_for_the_same_pedestrian() -> None:
    world = sudden_pedestrian()
    events = drive(world, lambda w: expert.decide_for(w, 0).controls, 1200)
    assert not only(events, p.Collision)
    assert world.egos[0].monitor.ended == p.EndReason.ROUTE_COMPLETED


@pytest.mark.parametrize("step_out_m", [None, suites.NEAR_STEP_OUT_M])
def test_a_car_that_creeps_up_and_yields_to_a_waiting_pedestrian_sees_it_cross(step_out_m) -> None:
    """Suites version 2: a sudden pedestrian also steps out for a car within 8 m
    of it, however slow. Version 1's (``step_out_m=None``) stepped out only for
    a car that would meet it in its lane: one that crept up under 2.1 m/s and
    stood short of it waited for ever."""
    world = World(
        Scenario(
            "t-ped-yield",
            "straight",
            (EgoRoute(("a", "b"), lane=1),),
            seed=5,
            pedestrians=(PedestrianSpec(60.0, sudden=True, step_out_m=step_out_m),),
        )
    )
    pedestrian = world.pedestrians[0]
    kerb = pedestrian.position()

    def creep_then_stand(w: World) -> p.Controls:
        if np.linalg.norm(w.ego_pose(0)[0] - kerb) <= 7.5:
            return p.Controls.BRAKE
        return p.Controls(0.0, 0.3 if w.speed(0) < 1.5 else 0.0, 0.0)

    events = drive(world, creep_then_stand, 1400)  # about 33 s of creep, then 37 s standing
    standing_m = float(np.linalg.norm(world.ego_pose(0)[0] - kerb))
    assert 6.5 <= standing_m <= 7.5, standing_m
    assert world.speed(0) < 0.05
    assert not only(events, p.Collision)
    if step_out_m is None:
        assert not pedestrian.triggered
        assert pedestrian.t == 0.0  # still on the kerb
    else:
        assert pedestrian.triggered
        assert pedestrian.t == 1.0  # across the road, and there it stays
        assert not pedestrian.walking
        events = drive(world, lambda w: p.Controls(0.0, 0.5, 0.0), 200)
        assert not only(events, p.Collision)
        assert float(np.linalg.norm(world.ego_pose(0)[0] - kerb)) > 20.0  # past the crossing
    world.close()


def test_two_traffic_cars_that_enter_a_junction_at_once_do_not_wait_for_each_other_for_ever() -> None:
    """Each of two cars that meet inside a junction has the other in its path
    ahead: without a rule that lets one go, both stand there for good (and a
    test drive behind them, ``test-town2-long-1-rep2``, is blocked)."""
    world = World(dataclasses.replace(suites.scenario("intersection-straight-0"), npcs=2))
    lay = world.layout

    # Straight through the junction: a road lane, its connector, the lane after.
    def chain(*lanes) -> tuple[np.ndarray, np.ndarray]:
        points = [lanes[0].points] + [lane.points[1:] for lane in lanes[1:]]
        ids = [np.full(len(q), lane.id) for q, lane in zip(points, lanes, strict=True)]
        return np.concatenate(points), np.concatenate(ids)

    through = [
        (chain(a, c, lay.lane(c.successors[0])), c)
        for a in lay.road_lanes()
        for c in map(lay.lane, a.successors)
        if c.road.endswith(":junction") and c.command == p.NavCommand.GO_STRAIGHT
    ]

    def direction(connector) -> np.ndarray:
        d = connector.points[-1] - connector.points[0]
        return d / np.linalg.norm(d)

    # Two of them across the junction at right angles, and where they cross.
    pa, pb = next(
        (u[0], v[0])
        for u, v in itertools.combinations(through, 2)
        if abs(float(np.dot(direction(u[1]), direction(v[1])))) < 0.1
    )
    d = np.linalg.norm(pa[0][:, None] - pb[0][None], axis=2)
    i, j = np.unravel_index(int(np.argmin(d)), d.shape)
    assert d[i, j] < 0.5
    a, b = world.cars[:2]
    for car, (path, lanes), k in ((a, pa, i), (b, pb, j)):
        car.path, car.lanes = path, lanes
        car.s, car.v = (k - 3) * STEP_M, 4.0  # 1.5 m before the crossing point, each
    for _ in range(300):
        world.apply(0, p.Controls.BRAKE)
        world.step()
    # Both are well past the point where they met.
    assert a.s > i * STEP_M + 15.0, (a.s, i * STEP_M)
    assert b.s > j * STEP_M + 15.0, (b.s, j * STEP_M)
    world.close()


def test_the_expert_drives_through_a_junction_two_traffic_cars_had_jammed() -> None:
    """The drive where two traffic cars stood in a junction, each in the other's
    way: the expert, turning off behind one of them, hit it and stood pinned
    against it (blocked, DS 15.1)."""
    name = "test-town2-long-1-rep2"
    world = World(suites.repeated(suites.scenario("test-town2-long-1"), name, 1485934912))
    events = drive(world, lambda w: expert.decide_for(w, 0).controls, 6000)
    assert not only(events, p.Collision)
    assert world.egos[0].monitor.ended == p.EndReason.ROUTE_COMPLETED
    world.close()


def test_a_restored_world_drives_on_as_if_the_detour_never_happened() -> None:
    """DAgger's teacher rollouts drive the world itself from a snapshot and
    restore it: the drive after a detour must be the drive without one, to
    the bit (physics, traffic, pedestrians, monitor, and the random draws
    of respawning traffic: drawn here by hand, no car respawns this soon)."""
    sc = suites.scenario("town-cross-0")  # six traffic cars

    def state(world: World) -> tuple:
        xy, yaw = world.ego_pose(0)
        m = world.egos[0].monitor
        actors = [(a.id, a.xy.tolist(), a.yaw) for a in world.actors()]
        return (xy.tolist(), yaw, world.time_s, world.step_index, actors, m.index, m.outside_m, m.ended)

    def run(detour: bool) -> list:
        world = World(sc)
        trace = []
        for k in range(160):
            if detour and k in (40, 100):
                saved = world.snapshot()
                before = state(world)
                events = drive(world, lambda w: p.Controls(1.0, 1.0, 0.0), 60)  # hard right, full throttle
                world.rng.random(3)
                assert only(events, p.OutsideRouteLanes)
                assert state(world) != before
                world.restore(saved)
                assert state(world) == before
            world.apply(0, expert.decide_for(world, 0).controls)
            trace.append((world.step()[0], state(world)))
        trace.append(world.rng.random())
        return trace

    assert run(detour=True) == run(detour=False)


def test_crossing_a_stop_line_on_red_is_exactly_one_red_light() -> None:
    world = World(Scenario("t-red", "intersection", (EgoRoute(("s", "x", "n")),), seed=1))
    world.lights.state = lambda light, t: p.TrafficLightState.RED  # forced: every light red
    events = drive(world, lambda w: expert_steer_only(w, throttle=0.55), 900)
    reds = only(events, p.RedLight)
    assert len(reds) == 1, events
    stop_lanes = {world.layout.lanes[i].light for i in world.egos[0].route.lanes.tolist()} - {None}
    assert reds[0].light_id in stop_lanes
    assert not only(events, p.Collision)


def test_the_expert_waits_at_red_and_crosses_on_green() -> None:
    world = World(
        Scenario("t-light", "intersection", (EgoRoute(("s", "x", "n")),), seed=1, lights_offset_s=12.0)
    )
    events = drive(world, lambda w: expert.decide_for(w, 0).controls, 2000)
    assert not only(events, p.RedLight)
    assert world.egos[0].monitor.ended == p.EndReason.ROUTE_COMPLETED


def test_the_route_trace_shows_the_expert_standing_before_the_red_line(tmp_path) -> None:
    world = World(
        Scenario("t-light", "intersection", (EgoRoute(("s", "x", "n")),), seed=1, lights_offset_s=0.0)
    )
    result = run_episode(None, world, 0, RunOptions(driver="expert", plots=str(tmp_path)))
    assert sorted(f.name for f in tmp_path.iterdir()) == [
        "t-light-timeline.png",
        "t-light.csv",
        "t-light.png",
    ]
    header, *lines = (tmp_path / "t-light.csv").read_text().splitlines()
    assert header.split(",")[7:9] == ["stop_line_m", "light"]
    rows = [line.split(",") for line in lines]
    assert len(rows) == result.steps
    assert [float(r[0]) for r in rows[:2]] == [0.05, 0.1]
    stop = [float(r[7]) if r[7] else None for r in rows]
    ahead = [d for d in stop if d is not None]
    assert ahead, "the route has a signalled stop line"
    assert all(a >= b for a, b in itertools.pairwise(ahead)), "progress never goes back"
    assert stop[-1] is None, "the line is behind at the end"
    # Once moving, it stood (below 0.1 m/s) with the light red, a few metres before its line.
    moved = next(k for k, r in enumerate(rows) if float(r[3]) > 1.0)
    waiting = [
        (d, r) for d, r in zip(stop[moved:], rows[moved:], strict=True) if r[8] == "red" and float(r[3]) < 0.1
    ]
    assert len(waiting) > 20, "a second or more"
    assert all(2.0 < d < 8.0 for d, _ in waiting), [d for d, _ in waiting]
    # The controls' columns show it giving no throttle meanwhile.
    assert all(float(r[5]) == 0.0 for _, r in waiting)
    assert not any(r[12] for r in rows), "no infraction"
    assert not any(r[9] or r[10] or r[11] for r in rows), "the expert drove: no teacher's columns"


def expert_steer_only(world: World, throttle: float) -> p.Controls:
    """The expert's steering with a fixed throttle: follows the route, ignores everything."""
    return p.Controls(expert.decide_for(world, 0).controls.steer, throttle, 0.0)


def test_driving_off_the_road_is_outside_lanes_then_one_static_collision() -> None:
    world = World(Scenario("t-off", "straight", (EgoRoute(("a", "b"), lane=1),), seed=2))
    lane_y = float(world.egos[0].route.points[0][1])  # the straight road runs along x
    events: list[p.EventKind] = []
    outside_by_geometry = 0.0
    xy = world.ego_pose(0)[0]
    while world.egos[0].monitor.ended is None and world.step_index < 1500:
        world.apply(0, p.Controls(0.35 if world.step_index < 60 else 0.0, 0.5, 0.0))
        events += world.step()[0]
        new = world.ego_pose(0)[0]
        if abs(new[1] - lane_y) > 1.9:
            outside_by_geometry += float(np.linalg.norm(new - xy))
        xy = new
    outside = only(events, p.OutsideRouteLanes)
    assert outside_by_geometry > 10.0
    assert sum(e.distance_m for e in outside) == pytest.approx(outside_by_geometry, rel=0.05)
    # It ends against a building beside the road: one collision, however long it pushes.
    hits = only(events, p.Collision)
    assert [h.target for h in hits] == [p.CollisionTarget.STATIC], hits
    assert world.speed(0) < 0.5


def test_rl_training_ends_a_route_at_a_small_deviation_or_at_the_first_collision() -> None:
    def off_road(world: World) -> World:
        # Steer off the road into the building beside it (as above), by run_episode.
        world.expert_controls = lambda i: p.Controls(0.35 if world.step_index < 60 else 0.0, 0.5, 0.0)
        return world

    def scenario() -> Scenario:
        return Scenario("t-rl", "straight", (EgoRoute(("a", "b"), lane=1),), seed=2)

    leaderboard = off_road(World(scenario()))
    full = run_episode(None, leaderboard, 0, RunOptions(driver="expert", max_steps=1500))
    assert leaderboard.egos[0].monitor.ended is None, "the leaderboard drives on after the crash"
    near = off_road(World(scenario()))
    early = run_episode(None, near, 0, RunOptions(driver="expert", max_steps=1500, deviation_m=3.0))
    assert near.egos[0].monitor.ended == p.EndReason.ROUTE_DEVIATION
    assert early.steps < full.steps
    crash = off_road(World(scenario()))
    ended = run_episode(None, crash, 0, RunOptions(driver="expert", max_steps=1500, end_on_infraction=True))
    assert crash.egos[0].monitor.ended == p.EndReason.ABORTED
    assert any("Collision" in e for e in ended.events["ego0"]), ended.events
    assert early.steps < ended.steps < full.steps


def test_taking_the_wrong_turn_is_a_route_deviation() -> None:
    world = World(
        Scenario("t-dev", "intersection", (EgoRoute(("s", "x", "n")),), seed=3, lights_offset_s=12.0)
    )
    wrong = route.plan(world.layout, ["s", "x", "w"])
    index = 0
    events: list[p.EventKind] = []
    while world.egos[0].monitor.ended is None and world.step_index < 2000:
        xy, yaw = world.ego_pose(0)
        index = wrong.project(xy, index)[0]
        decision = expert.decide(
            xy=xy,
            yaw=yaw,
            speed_mps=world.speed(0),
            route=wrong,
            index=index,
            actors=[],
            lights=world.lights,
            time_s=world.time_s,
            layout=world.layout,
        )
        world.apply(0, decision.controls)
        events += world.step()[0]
    deviation = only(events, p.RouteDeviation)
    assert len(deviation) == 1
    assert deviation[0].distance_m > 30.0
    assert world.egos[0].monitor.ended == p.EndReason.ROUTE_DEVIATION
    assert not only(events, p.Collision)


def test_standing_still_is_blocked_after_the_limit() -> None:
    from detrive_sim.monitor import Limits

    world = World(
        Scenario("t-still", "straight", (EgoRoute(("a", "b")),), seed=3), limits=Limits(blocked_s=5.0)
    )
    events = drive(world, lambda w: p.Controls.BRAKE, 200)
    blocked = only(events, p.AgentBlocked)
    assert len(blocked) == 1
    assert blocked[0].still_s == pytest.approx(5.0, abs=0.06)
    assert world.egos[0].monitor.ended == p.EndReason.AGENT_BLOCKED


# --- controls ---------------------------------------------------------------------


def test_nan_controls_brake_and_out_of_range_ones_are_clamped_and_counted() -> None:
    world = World(Scenario("t-ctl", "straight", (EgoRoute(("a", "b")),), seed=4))
    world.apply(0, p.Controls(float("nan"), 0.5, 0.0))
    assert world.egos[0].applied == p.Controls.BRAKE
    assert world.egos[0].invalid == 1
    world.apply(0, p.Controls(3.0, -1.0, 2.0))
    assert world.egos[0].applied == p.Controls(1.0, 0.0, 1.0)
    assert world.egos[0].clamped == 1
    world.apply(0, p.Controls(0.2, 0.5, 0.0))
    assert world.egos[0].clamped == 1
    assert world.egos[0].invalid == 1


def test_positive_steer_turns_right() -> None:
    world = World(Scenario("t-steer", "straight", (EgoRoute(("a", "b"), lane=1),), seed=4))
    _, yaw0 = world.ego_pose(0)
    drive(world, lambda w: p.Controls(0.5, 0.5, 0.0), 60)
    _, yaw1 = world.ego_pose(0)
    assert (yaw1 - yaw0 + math.pi) % (2 * math.pi) - math.pi < -0.1


# --- ground truth -----------------------------------------------------------------


def park(car, start: np.ndarray, end: np.ndarray) -> None:
    """Puts a traffic car at ``start``, facing ``end``, standing still."""
    n = int(np.linalg.norm(end - start) / layout.STEP_M) + 1
    car.path = np.linspace(start, end, n)
    car.lanes, car.s, car.v = np.zeros(n, dtype=int), 0.0, 0.0


def test_image_boxes_agree_with_the_segmentation_render_within_2_px() -> None:
    world = World(Scenario("t-gt", "straight", (EgoRoute(("a", "b"), lane=1),), seed=6, npcs=1))
    ego_xy, yaw = world.ego_pose(0)
    ahead = np.array([math.cos(yaw), math.sin(yaw)])
    # The traffic car 14 m ahead, a little to the left, at an angle.
    park(world.cars[0], ego_xy + ahead * 14 + [0, 1.2], ego_xy + ahead * 30 + [0, 5.2])
    world._place_actors()
    import mujoco

    mujoco.mj_forward(world.model, world.data)
    header = p.Header("w", "ego0", 0, 0, 0.0, 0)
    found = [o for o in groundtruth.objects(world, 0, header).objects if o.id == 1000]
    assert found
    assert found[0].box_in_image is not None
    box = found[0].box_in_image
    seg = groundtruth._segmentation(world, 0)
    mask = np.isin(seg, world.actor_geoms[1000])
    rows, cols = np.nonzero(mask)
    assert len(rows) > 200
    seg_box = (cols.min(), rows.min(), cols.max() + 1, rows.max() + 1)
    ours = (*box.min_px, *box.max_px)
    assert np.allclose(ours, seg_box, atol=2.0), (ours, seg_box)
    # Its 3D box is ahead and to the left in the ego frame.
    assert 10 < found[0].box_in_ego.center_m[0] < 18
    assert found[0].box_in_ego.center_m[1] > 0


def test_detection_targets_are_relative_boxes_largest_first_padded_and_capped() -> None:
    from detrive_sim.mujoco.collect import MAX_BOXES, detection_targets

    header = p.Header("w", "ego0", 0, 0, 0.0, 0)
    box3 = p.Box3((5.0, 0.0, 0.0), (4.0, 2.0, 1.5), 0.0)

    def obj(i: int, cls: p.ObjectClass, box: p.Box2 | None) -> p.GroundTruthObject:
        return p.GroundTruthObject(i, cls, box3, (0.0, 0.0), box, None)

    small = p.Box2((10.0, 20.0), (30.0, 60.0))  # 20 x 40 px
    large = p.Box2((0.0, 128.0), (128.0, 256.0))  # 128 x 128 px
    objects = p.GroundTruthObjects(
        header,
        p.SensorId("front"),
        [
            obj(1, p.ObjectClass.PEDESTRIAN, small),
            obj(2, p.ObjectClass.VEHICLE, None),
            obj(3, p.ObjectClass.VEHICLE, large),
        ],
    )
    rows = detection_targets(objects, 256, 256)
    assert rows.shape == (MAX_BOXES, 5)
    assert np.allclose(rows[0], [p.ObjectClass.VEHICLE, 0.25, 0.75, 0.5, 0.5])
    assert np.allclose(rows[1], [p.ObjectClass.PEDESTRIAN, 20 / 256, 40 / 256, 20 / 256, 40 / 256])
    assert (rows[2:, 0] == -1).all(), "an occluded object (no image box) is not a target; the rest is padding"
    crowd = p.GroundTruthObjects(
        header, p.SensorId("front"), [obj(i, p.ObjectClass.VEHICLE, small) for i in range(MAX_BOXES + 5)]
    )
    assert (detection_targets(crowd, 256, 256)[:, 0] == 0).all()


def test_an_actor_behind_a_building_has_no_image_box_and_in_front_of_it_has_one() -> None:
    import mujoco

    world = World(Scenario("t-occ", "straight", (EgoRoute(("a", "b"), lane=1),), seed=6, npcs=1))
    ego_xy, _ = world.ego_pose(0)
    centre, half, _ = min(world.scene.buildings, key=lambda b: np.linalg.norm(b[0][:2] - ego_xy))
    # Turn the ego to face the nearest building, then park a car behind it and in front of it.
    to_building = centre[:2] - ego_xy
    distance = float(np.linalg.norm(to_building))
    direction = to_building / distance
    heading = math.atan2(direction[1], direction[0])
    qpos = world.model.jnt_qposadr[world.model.body_jntadr[world.egos[0].body]]
    world.data.qpos[qpos + 3 : qpos + 7] = (math.cos(heading / 2), 0, 0, math.sin(heading / 2))
    side = np.array([-direction[1], direction[0]])
    seen = {}
    for where, along in (("behind", distance + float(np.linalg.norm(half[:2])) + 4.0), ("in front", 6.5)):
        spot = ego_xy + direction * along
        park(world.cars[0], spot - side * 2, spot + side * 2)
        world._place_actors()
        mujoco.mj_forward(world.model, world.data)
        objs = {o.id: o for o in groundtruth.objects(world, 0, p.Header("w", "ego0", 0, 0, 0.0, 0)).objects}
        seen[where] = objs[1000].box_in_image
    assert seen["behind"] is None, seen
    assert seen["in front"] is not None, seen


def test_birds_eye_view_has_the_road_under_the_ego_and_the_route_ahead() -> None:
    world = World(Scenario("t-bev", "straight", (EgoRoute(("a", "b"), lane=1),), seed=7, npcs=0))
    bev = groundtruth.BirdsEye(world)
    bev.record()
    msg = bev.render(0, p.Header("w", "ego0", 0, 0, 0.0, 0))
    msg = p.decode(p.encode(msg), p.BirdsEyeView)  # it is a valid protocol message
    planes = msg.planes()
    col, row = int(msg.ego_px[0]), int(msg.ego_px[1])
    road, route_plane = (
        planes[groundtruth.BEV_CHANNELS.index("road")],
        planes[groundtruth.BEV_CHANNELS.index("route")],
    )
    assert road[row, col] == 255
    assert road[row, col + 60] == 0  # 12 m to the right is off the road
    assert route_plane[row - 50, col] == 255  # 10 m ahead
    assert planes[groundtruth.BEV_CHANNELS.index("lane_markings")].any()


def test_a_view_box_sets_exactly_the_pixels_whose_centres_lie_inside_it() -> None:
    """The box is tested on a window of pixels only: it must set the pixels
    a test of the whole grid sets, rotated, at the view's edges and outside it."""
    rng = np.random.default_rng(3)
    for size, ppm in ((192, 5.0), (96, 2.5), (48, 5.0)):
        grid = BevGrid(size, ppm, 40 * size // 192)
        for _ in range(60):
            ego, ego_yaw = rng.uniform(-50, 50, 2), float(rng.uniform(-math.pi, math.pi))
            wx, wy = grid.world_coords(ego, ego_yaw)
            xy = ego + rng.uniform(-45, 45, 2)
            yaw, length, width = (
                float(rng.uniform(-4, 4)),
                float(rng.uniform(0.3, 6)),
                float(rng.uniform(0.3, 3)),
            )
            grow = float(rng.choice([0.0, 0.3]))
            ca, sa = math.cos(yaw), math.sin(yaw)
            dx, dy = wx - xy[0], wy - xy[1]
            whole = (np.abs(ca * dx + sa * dy) <= length / 2 + grow) & (
                np.abs(-sa * dx + ca * dy) <= width / 2 + grow
            )
            assert np.array_equal(
                grid.box(xy, yaw, (length, width), wx, wy, grow), whole.astype(np.uint8) * 255
            )


def test_expert_labels_are_four_waypoints_ahead_half_a_second_apart() -> None:
    world = World(Scenario("t-wp", "straight", (EgoRoute(("a", "b"), lane=1),), seed=8))
    drive(world, lambda w: expert.decide_for(w, 0).controls, 80)
    speed = world.speed(0)
    labels = expert.waypoint_labels(world, 0)
    assert len(labels) == 4
    xs = [x for x, _ in labels]
    assert all(b > a for a, b in itertools.pairwise(xs))
    assert labels[0][0] == pytest.approx(speed * 0.5, rel=0.35)
    assert all(abs(y) < 1.0 for _, y in labels)


def test_expert_controls_label_the_step_like_the_full_label_without_its_rollout() -> None:
    from detrive_sim.mujoco.privileged import Privileged

    world = World(Scenario("t-ctl", "straight", (EgoRoute(("a", "b"), lane=1),), seed=8))
    drive(world, lambda w: expert.decide_for(w, 0).controls, 40)
    header = p.Header("w", "ego0", 0, 40, world.time_s, 0)
    (full,) = Privileged(world, ("expert",)).messages(0, header)
    (cheap,) = Privileged(world, ("expert-controls",)).messages(0, header)
    assert (len(full.waypoints_in_ego_m), len(cheap.waypoints_in_ego_m)) == (4, 0)
    assert cheap.controls == full.controls
    assert cheap.target_speed_mps == full.target_speed_mps
    wire = p.encode(cheap)  # valid on the wire without waypoints
    assert p.encode(p.decode(wire, p.ExpertLabel)) == wire
    assert episodes.parse_privileged("bev,ego,expert-controls") == ("bev", "ego", "expert-controls")
    with pytest.raises(argparse.ArgumentTypeError, match="choose one"):
        episodes.parse_privileged("expert,expert-controls")


# --- the expert on the validation suite ----------------------------------------------


def test_the_expert_drives_the_validation_suite_with_a_driving_score_of_at_least_95(tmp_path) -> None:
    results = [
        run_episode(None, World(sc), k, RunOptions(driver="expert"))
        for k, sc in enumerate(suites.suite("validation"))
    ]
    scores = [s for r in results for s in r.scores]
    total = scoring.summarise(scores)
    (tmp_path / "validation.json").write_text(json.dumps(total))
    print(scoring.table(scores))
    assert len(scores) == len(suites.suite("validation"))
    assert total["driving_score"] >= 95.0, scoring.table(scores)


# --- on the protocol -------------------------------------------------------------------


def test_an_episode_on_zenoh_publishes_sensors_privileged_keys_events_and_episode_marks() -> None:
    import socket
    import time

    from detrive_sim import episodes as run_mod
    from detrive_sim.net import ZenohArgs
    from detrive_sim.runtime import Simulator

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    sim_session = ZenohArgs(listen=[f"tcp/127.0.0.1:{port}"]).open()
    observer = ZenohArgs(connect=[f"tcp/127.0.0.1:{port}"]).open()
    received: dict[str, list] = {}

    def on_sample(sample) -> None:
        name = p.keys.parse(str(sample.key_expr)).name
        kind = name.replace("privileged_", "privileged/")
        received.setdefault(kind, []).append(p.decode_any(sample.payload.to_bytes()))

    try:
        sub = observer.declare_subscriber("detrive/v1/mj-test/**", on_sample)
        probe = observer.declare_subscriber(
            "detrive-probe/mj", lambda s: received.setdefault("probe", []).append(1)
        )
        deadline = time.monotonic() + 10
        while "probe" not in received:
            assert time.monotonic() < deadline
            sim_session.put("detrive-probe/mj", b"x")
            time.sleep(0.05)
        world = World(
            Scenario("t-zenoh", "intersection", (EgoRoute(("s", "x", "n")),), seed=9, npcs=2),
            width=96,
            height=96,
        )
        opts = run_mod.RunOptions(
            world_id="mj-test",
            driver="expert",
            width=96,
            height=96,
            privileged=("objects", "bev", "expert", "ego"),
            max_steps=12,
        )
        with Simulator(
            sim_session,
            world="mj-test",
            vehicles=run_mod.vehicle_specs(world),
            mode=p.Lockstep(200, p.Fallback.BRAKE),
            control_rate_hz=20.0,
            simulator="test",
        ) as sim:
            result = run_mod.run_episode(sim, world, 3, opts)
        deadline = time.monotonic() + 10
        while len(received.get("privileged/expert", [])) < 12 or len(received.get("episode", [])) < 2:
            assert time.monotonic() < deadline, {k: len(v) for k, v in received.items()}
            time.sleep(0.05)
        sub.undeclare()
        probe.undeclare()
    finally:
        observer.close()
        sim_session.close()
    assert result.steps == 12
    for kind in (
        "camera",
        "speed",
        "route",
        "privileged/objects",
        "privileged/bev",
        "privileged/expert",
        "privileged/ego",
    ):
        assert len(received[kind]) == 12, kind
    frame = received["camera"][0]
    assert frame.format.width == 96
    assert frame.pixels().shape == (96, 96, 3)
    assert frame.pixels().std() > 5
    labels = received["privileged/expert"]
    assert all(len(lab.waypoints_in_ego_m) == 4 for lab in labels)
    starts = [e for e in received["episode"] if isinstance(e.phase, p.EpisodeStart)]
    assert starts
    assert starts[0].header.episode == 3
    assert starts[0].phase.scenario == "t-zenoh"
    progress = [e for e in received["events"] if isinstance(e.kind, p.RouteProgress)]
    assert len(progress) == 12


def test_the_cli_refuses_a_malformed_layout_and_an_unknown_scenario_before_starting(tmp_path) -> None:
    import subprocess
    import sys

    bad = tmp_path / "bad.json"
    bad.write_text(
        '{"name": "bad", "nodes": [{"id": "a", "pos": [0, 0]}], "roads": [{"from": "a", "to": "q"}]}'
    )
    for args, message in (
        (["--layout", str(bad), "--route", "a,q"], "unknown node 'q'"),
        (["--scenario", "val-nowhere-9"], "no scenario 'val-nowhere-9'"),
    ):
        out = subprocess.run(
            [sys.executable, "-m", "detrive_sim.mujoco", "run", "--driver", "expert", *args],
            capture_output=True,
            text=True,
            timeout=60,
            check=False,
        )
        assert out.returncode == 2, out.stderr
        assert message in out.stderr
        assert "episode 1" not in out.stderr  # nothing started
