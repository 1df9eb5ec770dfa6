"""The SUMO adapter on real SUMO (libsumo, and traci for one check):
networks and their errors, routes and commands, the synthetic camera,
forced infractions that must produce exactly the right events, and the
expert on the validation suite."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest
from helpers import drive, only

from detrive_sim import episodes, scoring
from detrive_sim import protocol as p
from detrive_sim.episodes import RunOptions, run_episode
from detrive_sim.sumo import camera, network, route, suites
from detrive_sim.sumo.world import SumoWorld

C = p.NavCommand


@pytest.fixture(scope="module")
def grid3() -> network.Network:
    return network.load("grid3")


# --- networks and routes ------------------------------------------------------------


def test_generated_networks_are_signalled_and_connected(grid3: network.Network) -> None:
    assert len(grid3.edges) == 48
    assert {tls for tls, _link in grid3.lights} == {f"{x}{y}" for x in "ABC" for y in "012"}
    for lane in grid3.lanes.values():
        for c in lane.connections:
            # Through the junction: the internal lanes join the two lanes end to start.
            path = [lane.shape[-1]] + [grid3.lanes[v].shape[k] for v in c.via for k in (0, -1)]
            path.append(grid3.lanes[c.to_lane].shape[0])
            gaps = [np.linalg.norm(a - b) for a, b in zip(path[0::2], path[1::2], strict=False)]
            assert max(gaps) < 0.5, (lane.id, c)


def test_bad_networks_and_routes_are_refused_with_the_reason(tmp_path, grid3) -> None:
    with pytest.raises(network.NetworkError, match="no such network file"):
        network.load(str(tmp_path / "missing.net.xml"))
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge id='x'")
    with pytest.raises(network.NetworkError, match="not a SUMO network"):
        network.load(str(bad))
    with pytest.raises(route.RouteError, match="unknown edge 'nope'"):
        route.plan(grid3, ["A0A1", "nope"])
    with pytest.raises(route.RouteError, match="does not connect"):
        route.plan(grid3, ["A0A1", "C2C1"])
    done = subprocess.run(
        [sys.executable, "-m", "detrive_sim.sumo", "run", "--net", str(bad), "--driver", "expert"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 2
    assert "not a SUMO network" in done.stderr


def test_a_route_announces_its_turns_and_lane_changes(grid3) -> None:
    # North on A0->A1, right at A1 onto A1->B1, then left at B1 onto B1->B2:
    # the left turn needs the left lane, so the route changes lanes on A1->B1.
    plan = route.plan(grid3, ["A0A1", "A1B1", "B1B2"])
    cmds = plan.route.commands
    sequence = [int(c) for k, c in enumerate(cmds) if k == 0 or c != cmds[k - 1]]
    assert sequence == [
        C.FOLLOW_LANE,
        C.TURN_RIGHT,
        C.FOLLOW_LANE,
        C.CHANGE_LANE_LEFT,
        C.FOLLOW_LANE,
        C.TURN_LEFT,
        C.FOLLOW_LANE,
    ]
    assert plan.start_lane == "A0A1_0"
    assert len(plan.changes) == 1
    assert plan.changes[0][1] == "A1B1_1"
    # One stop line per signalled junction, at the last point before it, guarded by its light.
    assert [grid3.lights[light][0] for _at, light in plan.stops] == ["A1", "B1"]
    for at, _light in plan.stops:
        assert cmds[at] != C.FOLLOW_LANE
        assert cmds[at + 1] == cmds[at]
    # Target points at every junction entry and exit.
    entries = np.flatnonzero(np.diff(cmds) != 0) + 1
    assert set(entries.tolist()) <= set(plan.route.targets.tolist())
    steps = np.linalg.norm(np.diff(plan.route.points, axis=0), axis=1)
    assert steps.max() < 1.2


def test_suites_are_deterministic_and_the_test_network_is_held_out() -> None:
    first = suites.suite("validation")
    # Built again from scratch (the suites and networks are cached per process).
    suites._suites.cache_clear()
    suites._network.cache_clear()
    assert suites.suite("validation") == first
    test, others = suites.suite("test"), suites.suite("train") + suites.suite("validation")
    assert {sc.network for sc in test}.isdisjoint({sc.network for sc in others})
    for split in suites.SUITES:
        routes = [r for sc in suites.suite(split) for r in sc.routes]
        assert len(routes) == len(set(routes)), split


def test_a_repetition_reseeds_the_traffic_and_keeps_the_route() -> None:
    first = suites.suite("validation")[0]
    second, third = (episodes.repeated(first, k, suites) for k in (2, 3))
    assert episodes.repeated(first, 1, suites) is first
    assert (second.name, third.name) == (f"{first.name}-rep2", f"{first.name}-rep3")
    assert len({first.seed, second.seed, third.seed}) == 3
    assert all(0 <= sc.seed < 2**31 for sc in (second, third))  # SUMO's --seed range
    assert second == dataclasses.replace(first, name=second.name, seed=second.seed)
    assert episodes.repeated(first, 2, suites) == second  # seeded


# --- the camera -----------------------------------------------------------------------


def test_the_camera_sees_road_sky_a_car_ahead_and_the_signal_colour() -> None:
    world = SumoWorld(suites.Scenario("t-cam", "grid3", (("A0A1", "A1A2"),), traffic_per_s=0.0))
    try:
        fmt, intr, _mount = world.camera_spec()
        assert (fmt.width, fmt.height, intr.cx) == (256, 256, 128.0)
        ego = world.egos[0]
        ahead = ego.route.points[40]
        car = camera.Box((float(ahead[0]), float(ahead[1])), ego.yaw, (4.5, 1.8, 1.5), (200, 20, 20))
        img = world.camera.render(ego.xy, ego.yaw, [car])
        assert img.shape == (256, 256, 3)
        assert img.dtype == np.uint8
        sky, road = img[5, 128].astype(int), img[250, 128].astype(int)
        assert sky[2] > sky[0] + 40  # blue above
        assert abs(road[0] - road[2]) < 15
        assert road.max() < 110
        red = (img[..., 0] > 90) & (img[..., 1] < 40) & (img[..., 2] < 40)
        _rows, cols = np.nonzero(red)
        assert red.sum() > 100
        assert 100 < cols.mean() < 156
        # The light of this approach, 20 m before its stop line: drawn in its
        # colour on the head across the junction.
        stop = ego.plan.stops[0][0]
        ego.xy = ego.route.points[stop - 40].copy()
        ego.yaw = ego.route.heading(stop - 40)
        for state, rgb in (("r", (255, 40, 30)), ("G", (40, 230, 80))):
            world.sumo.trafficlight.setRedYellowGreenState("A1", state * len(world._tls_state["A1"]))
            world._read_traffic()
            frame = world.render(0).astype(int)
            lit = np.all(np.abs(frame - np.array(rgb)) < 70, axis=-1)
            assert lit[:128].sum() >= 4, state
    finally:
        world.close()


def bare_step(net: network.Network) -> None:
    """One step of a simulation with no vehicles in this process's libsumo."""
    import libsumo

    libsumo.start(["sumo", "-n", str(net.path), "--no-step-log", "true"])
    try:
        libsumo.simulationStep()
    finally:
        libsumo.close()


def test_a_world_closed_before_its_first_step_leaves_libsumo_clean(capfd) -> None:
    # libsumo keeps each vehicle moveToXY placed until the next step, across
    # close(): a next simulation with a vehicle of the same name follows the
    # stale pointer into the freed one (CI's segfault); with no such vehicle,
    # SUMO only warns, which is what this checks.
    world = straight_through()
    world.close()
    bare_step(world.net)
    assert "controlled by TraCI" not in capfd.readouterr().err


def test_a_bad_route_is_refused_before_sumo_starts(monkeypatch) -> None:
    from detrive_sim.sumo import world as world_mod

    def no_start(*_args, **_kwargs):
        raise AssertionError("SUMO started before the routes were planned")

    monkeypatch.setattr(world_mod, "_start", no_start)
    sc = suites.Scenario("t-bad", "grid3", (("A0A1", "A1A2"), ("A0A1", "nope")), traffic_per_s=0.0)
    with pytest.raises(network.NetworkError, match="unknown edge 'nope' in grid3"):
        SumoWorld(sc)


def test_a_world_that_fails_after_placing_its_egos_closes_libsumo_clean(monkeypatch, capfd) -> None:
    import libsumo

    def fail(_world: SumoWorld) -> None:
        raise RuntimeError("injected after moveToXY")

    monkeypatch.setattr(SumoWorld, "_read_traffic", fail)
    with pytest.raises(RuntimeError, match="injected"):
        straight_through()
    assert not libsumo.isLoaded()
    monkeypatch.undo()
    bare_step(network.load("grid3"))
    assert "controlled by TraCI" not in capfd.readouterr().err


# --- forced infractions ----------------------------------------------------------------


def steer_only(throttle: float):
    """The expert's steering with a fixed throttle: blind to lights and cars."""

    def controls(world: SumoWorld) -> p.Controls:
        return p.Controls(world.expert_controls(0).steer, throttle, 0.0)

    return controls


def straight_through() -> SumoWorld:
    return SumoWorld(suites.Scenario("t-straight", "grid3", (("A0A1", "A1A2"),), traffic_per_s=0.0))


def test_crossing_a_stop_line_on_red_is_exactly_one_red_light() -> None:
    world = straight_through()
    try:
        n = len(world._tls_state["A1"])
        world.sumo.trafficlight.setRedYellowGreenState("A1", "r" * n)  # forced: every signal of A1 red
        events = drive(world, steer_only(0.5), 1500)
        reds = only(events, p.RedLight)
        assert len(reds) == 1, events
        assert reds[0].light_id == world.egos[0].plan.stops[0][1]
        assert not only(events, p.Collision)
        assert world.egos[0].monitor.ended == p.EndReason.ROUTE_COMPLETED
    finally:
        world.close()


def test_the_expert_waits_at_red() -> None:
    world = straight_through()
    try:
        world.sumo.trafficlight.setRedYellowGreenState("A1", "r" * len(world._tls_state["A1"]))
        events = drive(world, lambda w: w.expert_controls(0), 900)
        assert not only(events, p.RedLight)
        assert world.egos[0].speed_mps < 0.1
        stop_at = world.egos[0].plan.stops[0][0]
        assert 0 <= stop_at - world.egos[0].monitor.index < 12  # within 6 m of the stop line
    finally:
        world.close()


def parked_car(world: SumoWorld) -> str:
    ts = world.sumo
    ts.route.add("t-block", ["A0A1"])
    ts.vehicle.add("block", "t-block", departLane="0", departPos="60", departSpeed="0")
    ts.vehicle.setSpeed("block", 0.0)
    world.step()
    assert "block" in ts.vehicle.getIDList()
    return "block"


def test_driving_into_a_parked_car_is_exactly_one_vehicle_collision() -> None:
    world = straight_through()
    try:
        block = parked_car(world)
        events: list[p.EventKind] = []
        after = None
        for step in range(400):  # into the car, through it, and 2 s on
            world.apply(0, steer_only(0.5)(world))
            events += world.step()[0]
            if after is None and only(events, p.Collision):
                after = step
            if after is not None and step > after + 40:
                break
        hits = only(events, p.Collision)
        assert [h.target for h in hits] == [p.CollisionTarget.VEHICLE], events
        assert hits[0].other_id == world._ids[block]
        ego = world.egos[0]
        score = scoring.score_route(
            "t", events, route_length_m=ego.route.length_m, driven_m=1.0, end=p.EndReason.ABORTED
        )
        assert score.infractions["collisions_vehicle"] == 1
        assert score.penalty == pytest.approx(0.6)
    finally:
        world.close()


def test_the_expert_stops_behind_the_same_parked_car() -> None:
    world = straight_through()
    try:
        parked_car(world)
        events = drive(world, lambda w: w.expert_controls(0), 600)
        assert not only(events, p.Collision)
        assert world.egos[0].speed_mps < 0.1
    finally:
        world.close()


def test_controls_are_clamped_and_nan_brakes() -> None:
    world = straight_through()
    try:
        world.apply(0, p.Controls(3.0, 2.0, -1.0))
        assert world.egos[0].applied == p.Controls(1.0, 1.0, 0.0)
        assert world.egos[0].clamped == 1
        world.apply(0, p.Controls(float("nan"), 0.5, 0.0))
        assert world.egos[0].applied == p.Controls.BRAKE
        assert world.egos[0].invalid == 1
    finally:
        world.close()


# --- backends, many egos, the expert ----------------------------------------------------


def trajectory(backend: str, steps: int) -> np.ndarray:
    sc = suites.suite("validation")[0]
    world = SumoWorld(sc, backend=backend)
    try:
        out = []
        for _ in range(steps):
            world.apply(0, world.expert_controls(0))
            world.step()
            out.append(world.egos[0].xy.copy())
        return np.array(out)
    finally:
        world.close()


def test_traci_and_libsumo_drive_the_same_seeded_scenario_alike() -> None:
    assert np.allclose(trajectory("libsumo", 300), trajectory("traci", 300), atol=1e-6)


def test_eight_egos_start_apart_and_the_expert_drives_them_without_contact() -> None:
    world = SumoWorld(suites.suite("validation")[0], vehicles=8)
    try:
        starts = np.array([e.xy for e in world.egos])
        gaps = np.linalg.norm(starts[:, None] - starts[None], axis=-1) + np.eye(8) * 1e3
        assert gaps.min() > 5.0
        events = []
        for _ in range(600):
            for i in range(8):
                world.apply(i, world.expert_controls(i))
            for kinds in world.step().values():
                events += kinds
        assert not only(events, p.Collision)
        assert not only(events, p.RedLight)
    finally:
        world.close()


def test_the_expert_drives_the_validation_suite_with_a_driving_score_of_at_least_95() -> None:
    scores = []
    for sc in suites.suite("validation"):
        world = SumoWorld(sc)
        try:
            scores += run_episode(None, world, 0, RunOptions(driver="expert")).scores
        finally:
            world.close()
    total = scoring.summarise(scores)
    assert total["driving_score"] >= 95.0, scoring.table(scores)
    assert total["route_completion"] >= 99.0, scoring.table(scores)


def test_privileged_messages_encode_and_describe_the_scene(tmp_path) -> None:
    from detrive_sim.sumo.privileged import Privileged

    world = SumoWorld(suites.suite("validation")[0])
    try:
        source = Privileged(world, ("objects", "bev", "ego", "expert"))
        for _ in range(3):
            source.record()
            world.apply(0, world.expert_controls(0))
            world.step()
        header = p.Header("w", "ego0", 0, 3, world.time_s, 0)
        messages = {type(m).__name__: m for m in source.messages(0, header)}
        for m in messages.values():  # valid on the wire (floats travel as f32)
            wire = p.encode(m)
            assert p.encode(p.decode(wire, type(m))) == wire
        objs = messages["GroundTruthObjects"].objects
        assert {o.object_class for o in objs} >= {p.ObjectClass.VEHICLE, p.ObjectClass.TRAFFIC_LIGHT}
        bev = messages["BirdsEyeView"]
        planes = np.frombuffer(bev.data, np.uint8).reshape(len(bev.channels), bev.height, bev.width)
        road = planes[bev.channels.index("road")]
        ego_row, ego_col = int(bev.ego_px[1]), int(bev.ego_px[0])
        assert road[ego_row, ego_col] == 255  # the ego stands on the road
        assert planes[bev.channels.index("route")][ego_row - 10, ego_col] == 255  # its route ahead
        label = messages["ExpertLabel"]
        assert len(label.waypoints_in_ego_m) == 4
        assert all(w[0] >= 0.0 for w in label.waypoints_in_ego_m)  # ahead (x forward)
        # The controls alone (no rollout): the same decision, no waypoints.
        (cheap,) = Privileged(world, ("expert-controls",)).messages(0, header)
        assert cheap.controls == label.controls
        assert cheap.waypoints_in_ego_m == []
    finally:
        world.close()


def test_background_traffic_from_a_route_file(tmp_path) -> None:
    rou = tmp_path / "city.rou.xml"
    rou.write_text(
        '<routes><route id="r" edges="C2C1 C1C0"/>'
        '<flow id="f" route="r" begin="0" end="600" period="4" departLane="best"/></routes>'
    )
    world = SumoWorld(
        suites.Scenario("t-rou", "grid3", (("A0A1", "A1A2"),), traffic_per_s=0.0, route_file=str(rou))
    )
    try:
        assert world.others
        assert all(o.id.startswith("f.") for o in world.others)
    finally:
        world.close()


def test_the_cli_drives_your_own_network_with_a_route_file(tmp_path) -> None:
    # README's `run --net ... --route ...`: the flags reach the scenario (this
    # raised AttributeError on the missing --route-file until stop 37).
    rou = tmp_path / "city.rou.xml"
    rou.write_text(
        '<routes><route id="r" edges="C2C1 C1C0"/>'
        '<flow id="f" route="r" begin="0" end="600" period="4" departLane="best"/></routes>'
    )
    summary = tmp_path / "summary.json"
    done = subprocess.run(
        [
            sys.executable, "-m", "detrive_sim.sumo", "run", "--net", "grid3", "--route", "A0A1,A1A2",
            "--route-file", str(rou), "--driver", "expert", "--max-steps", "40",
            "--summary-json", str(summary),
        ],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    figures = json.loads(summary.read_text())
    assert figures["steps"] == 40
    assert [r["route"] for r in figures["routes"]] == ["custom-grid3"]


@pytest.mark.parametrize(
    ("runtime", "says"),
    [("native", "an endpoint is LINK/ADDRESS"), ("python", "Endpoints must be of the form")],
)
def test_a_bad_zenoh_endpoint_is_an_error_and_leaves_libsumo_closed(capsys, runtime: str, says: str) -> None:
    import libsumo

    from detrive_sim.sumo.__main__ import main

    # The world is built before the session opens: it must be closed when the session fails.
    args = ["run", "--net", "grid3", "--route", "A0A1,A1A2", "--traffic", "0", "--connect", "nope"]
    rc = main([*args, "--runtime", runtime])
    assert rc == 2
    assert says in capsys.readouterr().err
    assert not libsumo.isLoaded()
