"""The simulator-side runtime over real Zenoh sessions on loopback, both
of them: the Python one (``detrive_sim.runtime``) and the native one
(``detrive_sim.native``, Rust behind ctypes), held to the same rules.

A hand-written agent (a session in this process) sends crafted actions:
only the one for the current step, from the claiming agent, in the current
episode, is applied; the others are counted and recorded.
"""

from __future__ import annotations

import functools
import socket
import threading
import time
from collections.abc import Callable, Iterator

import numpy as np
import pytest
import zenoh

from detrive_sim import protocol as p
from detrive_sim.native import NativeError, NativeSession, NativeSimulator
from detrive_sim.net import ZenohArgs
from detrive_sim.protocol import keys
from detrive_sim.runtime import RUNTIMES, Simulator, open_session, open_world

WORLD = p.WorldId("rt-test")
EGO = p.VehicleId("ego0")

AnySimulator = Simulator | NativeSimulator
OpenSim = Callable[..., AnySimulator]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(params=RUNTIMES)
def sessions(request) -> Iterator[tuple[OpenSim, zenoh.Session]]:
    """A function that opens a world on one runtime or the other (on a
    session connected to the agent's), and the agent's session."""
    port = free_port()
    agent = ZenohArgs(listen=[f"tcp/127.0.0.1:{port}"]).open()
    sim_session = open_session(ZenohArgs(connect=[f"tcp/127.0.0.1:{port}"]), request.param)
    yield functools.partial(open_world, sim_session), agent
    sim_session.close()
    agent.close()


def spec() -> p.VehicleSpec:
    return p.VehicleSpec(EGO, [p.SpeedSensor(), p.RouteSensor()])


def header(step: int, episode: int = 0) -> p.Header:
    return p.Header(WORLD, EGO, episode, step, step * 0.05, 0)


def wait_until(cond, timeout_s: float = 10.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not cond():
        assert time.monotonic() < deadline, "condition not met in time"
        time.sleep(0.01)


def wait_for_world(agent_session: zenoh.Session, world: p.WorldId) -> None:
    """As an agent does before it acts: the world's presence token, declared
    after its subscriptions, says the routes to them exist (an action put
    before then can be lost)."""
    present = threading.Event()
    live = agent_session.liveliness().declare_subscriber(
        keys.world_presence(world), lambda _s: present.set(), history=True
    )
    assert present.wait(10.0), f"world {world} never appeared"
    live.undeclare()


def publish(sim: AnySimulator, step: int, episode: int = 0) -> None:
    h = header(step, episode)
    sim.publish_step(
        header=h, cameras=[], speed=p.Speed(h, 1.0), route=p.Route(h, p.NavCommand.TURN_LEFT, (5.0, 1.0))
    )


def test_only_the_current_claimed_action_is_applied(sessions) -> None:
    open_sim, agent_session = sessions
    events: list[p.Event] = []
    lock = threading.Lock()

    def on_event(sample: zenoh.Sample) -> None:
        with lock:
            events.append(p.decode(sample.payload.to_bytes(), p.Event))

    sub = agent_session.declare_subscriber(keys.events(WORLD, EGO), on_event)
    with open_sim(
        world=WORLD,
        vehicles=[spec()],
        mode=p.Lockstep(300, p.Fallback.BRAKE),
        control_rate_hz=20.0,
        simulator="test",
    ) as sim:
        wait_for_world(agent_session, WORLD)
        token = agent_session.liveliness().declare_token(keys.claim(WORLD, EGO, "good"))
        assert sim.wait_for_claims(10.0)
        pub = agent_session.declare_publisher(keys.action(WORLD, EGO))
        publish(sim, step=5)
        steer = p.Controls(0.25, 0.5, 0.0)
        pub.put(p.encode(p.Action(header(4), p.AgentId("good"), steer)))  # stale
        pub.put(p.encode(p.Action(header(5, episode=9), p.AgentId("good"), steer)))  # wrong episode
        pub.put(p.encode(p.Action(header(5), p.AgentId("intruder"), steer)))  # not claimed
        pub.put(b"garbage")
        the_one = p.Action(header(5), p.AgentId("good"), steer, [(1.5, 0.25), (3.0, -0.5)])
        pub.put(p.encode(the_one))
        applied = sim.collect()[EGO]
        assert applied.action == p.decode(p.encode(the_one), p.Action)
        assert applied.controls == p.Controls(0.25, 0.5, 0.0)
        assert applied.action.header.step == 5
        c = sim.counters()[EGO]
        assert (c.stale, c.wrong_episode, c.not_claimed, c.decode_errors, c.applied) == (1, 1, 1, 1, 1)
        # Rejections are recorded as events of the current step.
        wait_until(lambda: len(events) >= 3)
        with lock:
            reasons = sorted(
                type(e.kind.reason).__name__ for e in events if isinstance(e.kind, p.ActionRejected)
            )
        assert reasons == ["NotClaimed", "StaleStep", "WrongEpisode"]

        # Next step: no action arrives -> deadline, fallback, missed-deadline event.
        publish(sim, step=6)
        start = time.monotonic()
        applied = sim.collect()[EGO]
        waited = time.monotonic() - start
        assert applied.action is None
        assert applied.missed_deadline
        assert applied.controls == p.Controls.BRAKE
        assert waited >= 0.29, "collect returned before the 300 ms deadline"
        wait_until(lambda: any(isinstance(e.kind, p.MissedDeadline) for e in events))

        # The agent leaves: the simulator no longer waits for it.
        token.undeclare()
        wait_until(lambda: sim.claimed()[EGO] is None)
        publish(sim, step=7)
        applied = sim.collect()[EGO]
        assert applied.action is None
        assert not applied.missed_deadline
        # Each published step left its encoding and put times.
        c = sim.counters()[EGO]
        assert len(c.encode_ms) == len(c.put_ms) == 3
        assert all(ms > 0 for ms in (*c.encode_ms, *c.put_ms))
        pub.undeclare()
    sub.undeclare()


def test_the_simulator_arbitrates_claims_with_a_holder_token(sessions) -> None:
    """The first claim seen holds; the holder token names it, and follows the
    claims as agents come and go; closing the world withdraws it."""
    open_sim, agent_session = sessions
    holders: list[str] = []
    lock = threading.Lock()

    def on_holder(sample: zenoh.Sample) -> None:
        agent = keys.parse(str(sample.key_expr)).agent
        with lock:
            if sample.kind == zenoh.SampleKind.PUT:
                holders.append(str(agent))
            elif str(agent) in holders:
                holders.remove(str(agent))

    def now() -> list[str]:
        with lock:
            return list(holders)

    live = agent_session.liveliness()
    sub = live.declare_subscriber(keys.Pattern(WORLD, EGO).holders(), on_holder, history=True)
    sim = open_sim(
        world=WORLD,
        vehicles=[spec()],
        mode=p.Lockstep(300, p.Fallback.BRAKE),
        control_rate_hz=20.0,
        simulator="test",
    )
    first = live.declare_token(keys.claim(WORLD, EGO, "first"))
    wait_until(lambda: now() == ["first"])
    second = live.declare_token(keys.claim(WORLD, EGO, "second"))
    # Once the simulator has seen the second claim, the first still holds.
    wait_until(lambda: sim.claimants()[EGO] == ["first", "second"])
    assert now() == ["first"]
    assert sim.claimed()[EGO] == "first"
    first.undeclare()
    wait_until(lambda: now() == ["second"])
    assert sim.claimed()[EGO] == "second"
    sim.close()
    wait_until(lambda: now() == [])
    second.undeclare()
    sub.undeclare()


def test_world_info_is_announced_and_queryable(sessions) -> None:
    open_sim, agent_session = sessions
    with open_sim(world=WORLD, vehicles=[spec()], mode=p.RealTime(), control_rate_hz=10.0, simulator="test"):
        # The presence token comes after the queryable: the query's route
        # exists (querying at once can miss it).
        wait_for_world(agent_session, WORLD)
        replies = list(agent_session.get(keys.world_info(WORLD), timeout=5.0))
        infos = [p.decode(r.ok.payload.to_bytes(), p.WorldInfo) for r in replies if r.ok is not None]
        assert infos
        assert infos[0].vehicles[0].vehicle == EGO
        assert isinstance(infos[0].mode, p.RealTime)
        live = list(agent_session.liveliness().get(keys.Pattern(WORLD).vehicle_presence(), timeout=5.0))
        assert [str(r.ok.key_expr) for r in live if r.ok is not None] == [keys.vehicle_presence(WORLD, EGO)]


def test_closing_withdraws_the_world_once(sessions) -> None:
    """An exit deletes the world's info as the presence token goes: a
    watcher can tell it from a dropped link, which takes the token alone."""
    open_sim, agent_session = sessions
    seen: list[str] = []
    lock = threading.Lock()

    def note(what: str) -> None:
        with lock:
            seen.append(what)

    info = agent_session.declare_subscriber(
        keys.world_info(WORLD), lambda s: note("info " + str(s.kind).rsplit(".", 1)[-1].lower())
    )
    present = threading.Event()

    def on_presence(s: zenoh.Sample) -> None:
        if s.kind == zenoh.SampleKind.PUT:
            present.set()
        else:
            note("presence gone")

    live = agent_session.liveliness().declare_subscriber(
        keys.world_presence(WORLD), on_presence, history=True
    )
    sim = open_sim(world=WORLD, vehicles=[spec()], mode=p.RealTime(), control_rate_hz=10.0, simulator="test")
    assert present.wait(10.0)
    sim.close()
    sim.close()  # closing twice withdraws once
    wait_until(lambda: "presence gone" in seen and "info delete" in seen)
    time.sleep(0.2)
    live.undeclare()
    info.undeclare()
    assert seen.count("info delete") == 1, seen


def test_fallback_steps_are_reported_as_runs() -> None:
    from detrive_sim.fake import step_ranges

    assert step_ranges([]) == []
    assert step_ranges([4]) == [[4, 4]]
    assert step_ranges([1, 2, 3, 7, 9, 10]) == [[1, 3], [7, 7], [9, 10]]


def camera_spec() -> p.VehicleSpec:
    fmt = p.ImageFormat.packed(64, 48, p.Encoding.RGB8)
    cam = p.CameraSensor(p.SensorId("front"), fmt, p.Intrinsics.from_hfov(64, 48, 1.7), p.Pose3.identity())
    return p.VehicleSpec(EGO, [cam, p.SpeedSensor(), p.RouteSensor()])


def test_a_steps_messages_arrive_as_the_codec_encodes_them(sessions) -> None:
    """Speed, route and the camera frame (its pixels borrowed from the
    caller's array by the native runtime) arrive byte for byte."""
    open_sim, agent_session = sessions
    got: dict[str, bytes] = {}
    lock = threading.Lock()

    def on_sample(sample: zenoh.Sample) -> None:
        with lock:
            got[str(sample.key_expr)] = sample.payload.to_bytes()

    wanted = [keys.speed(WORLD, EGO), keys.route(WORLD, EGO), keys.camera(WORLD, EGO, p.SensorId("front"))]
    subs = [agent_session.declare_subscriber(k, on_sample) for k in wanted]
    spec = camera_spec()
    with open_sim(
        world=WORLD,
        vehicles=[spec],
        mode=p.Lockstep(300, p.Fallback.BRAKE),
        control_rate_hz=20.0,
        simulator="t",
    ) as sim:
        token = agent_session.liveliness().declare_token(keys.claim(WORLD, EGO, "a"))
        assert sim.wait_for_claims(10.0)
        h = header(3)
        rng = np.random.default_rng(0)
        pixels = rng.integers(0, 256, (48, 64, 3), dtype=np.uint8)
        cam = spec.sensors[0]
        frame = p.CameraFrame(h, cam.sensor, cam.format, cam.intrinsics, cam.ego_from_camera, pixels)
        speed, route = (
            p.Speed(h, 2.5),
            p.Route(h, p.NavCommand.GO_STRAIGHT, (7.0, -1.0), p.Gnss(48.1, 11.5, 520.0)),
        )
        sim.publish_step(header=h, cameras=[frame], speed=speed, route=route)
        wait_until(lambda: len(got) == 3)
        with lock:
            assert [got[k] for k in wanted] == [p.encode(speed), p.encode(route), p.encode(frame)]
            got.clear()
        # A frame that is not as its SensorSpec (the native runtime encodes
        # such a step with the Python codec).
        h = header(4)
        other = p.Intrinsics(50.0, 50.0, 31.5, 23.5)
        frame = p.CameraFrame(h, cam.sensor, cam.format, other, cam.ego_from_camera, pixels[::-1].copy())
        speed, route = (
            p.Speed(h, -1.0),
            p.Route(h, p.NavCommand.TURN_RIGHT, (2.0, 3.0), p.Gnss(48.1, 11.5, 520.0)),
        )
        sim.publish_step(header=h, cameras=[frame], speed=speed, route=route)
        wait_until(lambda: len(got) == 3)
        with lock:
            assert [got[k] for k in wanted] == [p.encode(speed), p.encode(route), p.encode(frame)]
        # An invalid message fails as the Python codec says, and publishes nothing.
        h = header(5)
        frame = p.CameraFrame(h, cam.sensor, cam.format, cam.intrinsics, cam.ego_from_camera, pixels)
        route = p.Route(h, p.NavCommand.TURN_RIGHT, (2.0, 3.0))
        with lock:
            got.clear()
        for bad in (p.Speed(h, float("nan")), p.Speed(h, 1e39)):
            with pytest.raises((p.Invalid, p.Malformed), match=r"speed_mps|fit"):
                sim.publish_step(header=h, cameras=[frame], speed=bad, route=route)
        time.sleep(0.2)
        with lock:
            assert got == {}
        token.undeclare()
    for sub in subs:
        sub.undeclare()


def test_real_time_applies_the_newest_action_and_records_its_latency(sessions) -> None:
    open_sim, agent_session = sessions
    latencies: list[float] = []
    lock = threading.Lock()

    def on_event(sample: zenoh.Sample) -> None:
        event = p.decode(sample.payload.to_bytes(), p.Event)
        if isinstance(event.kind, p.ActionLatency):
            with lock:
                latencies.append(event.kind.latency_ms)

    sub = agent_session.declare_subscriber(keys.events(WORLD, EGO), on_event)
    with open_sim(
        world=WORLD, vehicles=[spec()], mode=p.RealTime(), control_rate_hz=20.0, simulator="t"
    ) as sim:
        wait_for_world(agent_session, WORLD)
        token = agent_session.liveliness().declare_token(keys.claim(WORLD, EGO, "a"))
        assert sim.wait_for_claims(10.0)
        pub = agent_session.declare_publisher(keys.action(WORLD, EGO))
        # Nothing yet: real time never waits, and holds the last applied (the brake).
        publish(sim, step=10)
        assert sim.collect()[EGO].action is None
        for step, steer in ((9, 0.1), (10, 0.2)):
            pub.put(p.encode(p.Action(header(step), p.AgentId("a"), p.Controls(steer, 0.5, 0.0))))
        wait_until(lambda: len(sim.counters()[EGO].round_trip_ms) == 1)
        applied = sim.collect()[EGO]
        assert applied.action is not None
        assert applied.action.header.step == 10
        # The next step applies it again, 50 ms of simulation older.
        publish(sim, step=11)
        again = sim.collect()[EGO]
        assert again.controls == applied.controls
        assert not again.missed_deadline
        wait_until(lambda: len(latencies) == 2)
        with lock:
            assert latencies == pytest.approx([0.0, 50.0], abs=1e-3)
        c = sim.counters()[EGO]
        assert (c.applied, c.fallbacks, c.stale) == (2, 1, 0)
        pub.undeclare()
        token.undeclare()
    sub.undeclare()


def test_bad_calls_fail_clearly(sessions) -> None:
    open_sim, _ = sessions
    sim = open_sim(world=WORLD, vehicles=[spec()], mode=p.RealTime(), control_rate_hz=20.0, simulator="t")
    h = p.Header(WORLD, p.VehicleId("ego9"), 0, 0, 0.0, 0)
    with pytest.raises(ValueError, match=r"ego9.*not in world"):
        sim.publish_step(
            header=h, cameras=[], speed=p.Speed(h, 0.0), route=p.Route(h, p.NavCommand.GO_STRAIGHT, (1, 0))
        )
    frame = camera_spec().sensors[0]
    h = header(0)
    stray = p.CameraFrame(
        h, frame.sensor, frame.format, frame.intrinsics, frame.ego_from_camera, bytes(64 * 48 * 3)
    )
    with pytest.raises(
        ValueError, match=r"camera SensorId\('front'\) of vehicle .* is not in its VehicleSpec"
    ):
        sim.publish_step(
            header=h,
            cameras=[stray],
            speed=p.Speed(h, 0.0),
            route=p.Route(h, p.NavCommand.GO_STRAIGHT, (1, 0)),
        )
    sim.close()
    # Closed, a world's counters and claims can still be read (the episode
    # runner reports them after the world is withdrawn).
    assert sim.counters()[EGO].applied == 0
    assert sim.claimed() == {EGO: None}
    if isinstance(sim, NativeSimulator):
        with pytest.raises(NativeError, match="closed"):
            publish(sim, step=1)


def test_a_missing_native_library_says_how_to_build_it(monkeypatch, tmp_path) -> None:
    from detrive_sim import native

    monkeypatch.setattr(native, "_LIB", None)
    monkeypatch.setenv(native.LIBRARY_ENV, str(tmp_path / "nowhere.so"))
    with pytest.raises(NativeError, match=r"nowhere\.so: no native runtime .*cargo build --release"):
        NativeSession(ZenohArgs())


def test_worlds_share_a_session_and_outlive_each_other(sessions) -> None:
    """Two worlds on one session (the student's and the teacher's of a
    DAgger collection), each stepped by its own agent; closing one leaves
    the other, and the session, serving."""
    open_sim, agent_session = sessions
    other = p.WorldId("rt-test-2")
    worlds = {
        w: open_sim(
            world=w,
            vehicles=[spec()],
            mode=p.Lockstep(2000, p.Fallback.BRAKE),
            control_rate_hz=20.0,
            simulator="t",
        )
        for w in (WORLD, other)
    }
    for w in worlds:
        wait_for_world(agent_session, w)
    tokens = [agent_session.liveliness().declare_token(keys.claim(w, EGO, f"agent-{w}")) for w in worlds]
    pubs = {w: agent_session.declare_publisher(keys.action(w, EGO)) for w in worlds}
    for w, sim in worlds.items():
        assert sim.wait_for_claims(10.0)
        assert sim.claimed() == {EGO: p.AgentId(f"agent-{w}")}
    for step, w in enumerate([WORLD, other, other]):
        sim = worlds[w]
        h = p.Header(w, EGO, 0, step, step * 0.05, 0)
        sim.publish_step(
            header=h,
            cameras=[],
            speed=p.Speed(h, 1.0),
            route=p.Route(h, p.NavCommand.FOLLOW_LANE, (5.0, 0.0)),
        )
        pubs[w].put(p.encode(p.Action(h, p.AgentId(f"agent-{w}"), p.Controls(0.0, float(step) / 4, 0.0))))
        applied = sim.collect()[EGO]
        assert applied.action is not None
        assert applied.action.header == h
        if step == 1:
            worlds[WORLD].close()
    assert worlds[other].counters()[EGO].applied == 2
    worlds[other].close()
    for t in tokens:
        t.undeclare()
    for pub in pubs.values():
        pub.undeclare()


def test_a_library_of_another_version_is_refused(monkeypatch) -> None:
    """A library built from another checkout (its C functions' layouts not
    these) is refused when loaded, before any call could misread it."""
    from detrive_sim import native

    monkeypatch.setattr(native, "_LIB", None)
    monkeypatch.setattr(native, "_ABI_VERSION", native._ABI_VERSION + 1)
    with pytest.raises(NativeError, match=r"layout \[1, .*expected \[2, .*rebuild it"):
        NativeSession(ZenohArgs())
