"""The simulator-side runtime over real Zenoh sessions on loopback.

A hand-written agent (a second session in this process) sends crafted
actions: only the one for the current step, from the claiming agent, in the
current episode, is applied; the others are counted and recorded.
"""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator

import pytest
import zenoh

from detrive_sim import protocol as p
from detrive_sim.net import ZenohArgs
from detrive_sim.protocol import keys
from detrive_sim.runtime import Simulator

WORLD = p.WorldId("rt-test")
EGO = p.VehicleId("ego0")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def sessions() -> Iterator[tuple[zenoh.Session, zenoh.Session]]:
    port = free_port()
    sim = ZenohArgs(listen=[f"tcp/127.0.0.1:{port}"]).open()
    agent = ZenohArgs(connect=[f"tcp/127.0.0.1:{port}"]).open()
    yield sim, agent
    agent.close()
    sim.close()


def spec() -> p.VehicleSpec:
    return p.VehicleSpec(EGO, [p.SpeedSensor(), p.RouteSensor()])


def header(step: int, episode: int = 0) -> p.Header:
    return p.Header(WORLD, EGO, episode, step, step * 0.05, 0)


def wait_until(cond, timeout_s: float = 10.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not cond():
        assert time.monotonic() < deadline, "condition not met in time"
        time.sleep(0.01)


def publish(sim: Simulator, step: int, episode: int = 0) -> None:
    h = header(step, episode)
    sim.publish_step(
        header=h, cameras=[], speed=p.Speed(h, 1.0), route=p.Route(h, p.NavCommand.TURN_LEFT, (5.0, 1.0))
    )


def test_only_the_current_claimed_action_is_applied(sessions) -> None:
    sim_session, agent_session = sessions
    events: list[p.Event] = []
    lock = threading.Lock()

    def on_event(sample: zenoh.Sample) -> None:
        with lock:
            events.append(p.decode(sample.payload.to_bytes(), p.Event))

    sub = agent_session.declare_subscriber(keys.events(WORLD, EGO), on_event)
    with Simulator(
        sim_session,
        world=WORLD,
        vehicles=[spec()],
        mode=p.Lockstep(300, p.Fallback.BRAKE),
        control_rate_hz=20.0,
        simulator="test",
    ) as sim:
        token = agent_session.liveliness().declare_token(keys.claim(WORLD, EGO, "good"))
        assert sim.wait_for_claims(10.0)
        pub = agent_session.declare_publisher(keys.action(WORLD, EGO))
        publish(sim, step=5)
        steer = p.Controls(0.25, 0.5, 0.0)
        pub.put(p.encode(p.Action(header(4), p.AgentId("good"), steer)))  # stale
        pub.put(p.encode(p.Action(header(5, episode=9), p.AgentId("good"), steer)))  # wrong episode
        pub.put(p.encode(p.Action(header(5), p.AgentId("intruder"), steer)))  # not claimed
        pub.put(b"garbage")
        pub.put(p.encode(p.Action(header(5), p.AgentId("good"), steer)))  # the one
        applied = sim.collect()[EGO]
        assert applied.action is not None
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
    sim_session, agent_session = sessions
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
    sim = Simulator(
        sim_session,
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
    wait_until(lambda: "second" in sim._vehicles[EGO].claimants)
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
    sim_session, agent_session = sessions
    with Simulator(
        sim_session, world=WORLD, vehicles=[spec()], mode=p.RealTime(), control_rate_hz=10.0, simulator="test"
    ):
        # As an agent does: wait for the simulator's presence token, declared after
        # its queryable, so the query's route exists (querying at once can miss it).
        present = threading.Event()
        live = agent_session.liveliness().declare_subscriber(
            keys.world_presence(WORLD), lambda _s: present.set(), history=True
        )
        assert present.wait(10.0)
        live.undeclare()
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
    sim_session, agent_session = sessions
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
    sim = Simulator(
        sim_session, world=WORLD, vehicles=[spec()], mode=p.RealTime(), control_rate_hz=10.0, simulator="test"
    )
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
