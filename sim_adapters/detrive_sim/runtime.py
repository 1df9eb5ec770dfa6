"""The simulator side of the step protocol, used by every adapter.

A :class:`Simulator` announces a world (liveliness tokens, ``WorldInfo`` put
and queryable), publishes the sensors of each step, and collects the actions:

* **lockstep**: :meth:`Simulator.collect` waits for the action of the current
  step of every claimed vehicle up to the deadline, then applies the fallback
  and records a ``MissedDeadline`` event;
* **real time**: it never waits; it applies the newest valid action and
  records an ``ActionLatency`` event.

Actions for an old step or another episode, or from an agent that does not
hold the vehicle's claim, are never applied: they are counted and recorded
as ``ActionRejected`` events. Claims are followed through liveliness, so an
agent that disappears stops being waited for, and a new one can claim the
vehicle mid-episode. The simulator arbitrates between claims: it follows the
first it sees and says so with a ``holder`` token naming that agent, which
the agents wait for before they drive.
"""

from __future__ import annotations

import logging
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

import zenoh

from . import protocol as p
from .protocol import keys

if TYPE_CHECKING:
    import argparse
    from collections.abc import Iterable

    from .native import NativeSession, NativeSimulator
    from .net import ZenohArgs

__all__ = [
    "RUNTIMES",
    "Applied",
    "Simulator",
    "VehicleCounters",
    "add_runtime_arg",
    "open_session",
    "open_world",
]

log = logging.getLogger("detrive_sim.runtime")

_ENCODING = "application/x-detrive"


@dataclass
class VehicleCounters:
    """What happened to one vehicle's actions."""

    applied: int = 0
    fallbacks: int = 0
    missed_deadlines: int = 0
    stale: int = 0
    wrong_episode: int = 0
    not_claimed: int = 0
    decode_errors: int = 0
    round_trip_ms: deque = field(default_factory=lambda: deque(maxlen=8192))
    # Per published step, this process's share: encoding the step's messages,
    # and putting them into Zenoh (bench_bridge reports both).
    encode_ms: deque = field(default_factory=lambda: deque(maxlen=8192))
    put_ms: deque = field(default_factory=lambda: deque(maxlen=8192))


@dataclass(frozen=True)
class Applied:
    """The controls applied to one vehicle for one step, and where they came from."""

    controls: p.Controls
    action: p.Action | None
    """The agent's action, or None when the fallback was applied."""
    missed_deadline: bool = False


@dataclass
class _Vehicle:
    spec: p.VehicleSpec
    header: p.Header | None = None
    sent_at: float = 0.0
    holder: p.AgentId | None = None
    claimants: list[p.AgentId] = field(default_factory=list)
    """Agents with a claim token, in the order they were seen; the first holds."""
    holder_token: tuple[p.AgentId, zenoh.LivelinessToken] | None = None
    pending: p.Action | None = None
    last_applied: p.Controls = p.Controls.BRAKE
    counters: VehicleCounters = field(default_factory=VehicleCounters)
    cameras: dict[str, zenoh.Publisher] = field(default_factory=dict)
    """The publisher of each camera, by sensor id (declared once, at start)."""
    speed: zenoh.Publisher | None = None
    route: zenoh.Publisher | None = None


class Simulator:
    """One world on the protocol. Use as a context manager, or call :meth:`close`."""

    def __init__(
        self,
        session: zenoh.Session,
        *,
        world: p.WorldId | str,
        vehicles: list[p.VehicleSpec],
        mode: p.StepMode,
        control_rate_hz: float,
        simulator: str,
    ) -> None:
        self.session = session
        self.world = p.WorldId(world)
        self.mode = mode
        self.info = p.WorldInfo(self.world, time.time_ns(), simulator, control_rate_hz, mode, list(vehicles))
        self._info_payload = p.encode(self.info)
        self._cond = threading.Condition()
        self._vehicles = {p.VehicleId(v.vehicle): _Vehicle(v) for v in vehicles}
        self._action_keys = {keys.action(self.world, vid): v for vid, v in self._vehicles.items()}
        self._rejections: list[tuple[p.Header, p.EventKind]] = []
        self._logged_bad_keys: set[str] = set()
        self._declared: list = []
        self._holder_lock = threading.Lock()
        self._closed = False
        self._publishers: dict[str, zenoh.Publisher] = {}
        self._start()

    # --- set-up -------------------------------------------------------------

    def _publisher(self, key: str, *, drop: bool, express: bool = False) -> zenoh.Publisher:
        pub = self._publishers.get(key)
        if pub is None:
            pub = self.session.declare_publisher(
                key,
                encoding=_ENCODING,
                congestion_control=zenoh.CongestionControl.DROP if drop else zenoh.CongestionControl.BLOCK,
                express=express,
            )
            self._publishers[key] = pub
        return pub

    def _start(self) -> None:
        w = self.world
        live = self.session.liveliness()
        # Subscriptions first, presence last: an agent that sees the presence
        # token can rely on the routes back to this simulator.
        self._declared.append(self.session.declare_subscriber(keys.Pattern(w).actions(), self._on_action))
        self._declared.append(live.declare_subscriber(keys.Pattern(w).claims(), self._on_claim, history=True))
        self._declared.append(self.session.declare_queryable(keys.world_info(w), self._on_info_query))
        for vehicle, v in self._vehicles.items():
            for spec in v.spec.sensors:
                if isinstance(spec, p.CameraSensor):
                    # Real time: a late frame is worthless, drop under congestion.
                    # Lockstep: the simulator waits anyway, and a dropped frame costs the step.
                    drop = not isinstance(self.mode, p.Lockstep)
                    # Express: the frame, published after its step's speed and
                    # route, sends the batch at once. Batched, the three small
                    # messages of a step over shared memory waited about 1.2 ms
                    # in 1.2-2.6 % of steps (bench_bridge, p99 1.3-1.6 ms against
                    # 0.37-0.41 ms express, p50 no worse).
                    v.cameras[spec.sensor] = self._publisher(
                        keys.camera(w, vehicle, spec.sensor), drop=drop, express=True
                    )
            v.speed = self._publisher(keys.speed(w, vehicle), drop=False)
            v.route = self._publisher(keys.route(w, vehicle), drop=False)
        self.session.put(keys.world_info(w), self._info_payload, encoding=_ENCODING)
        for vehicle in self._vehicles:
            self._declared.append(live.declare_token(keys.vehicle_presence(w, vehicle)))
        self._declared.append(live.declare_token(keys.world_presence(w)))

    def close(self) -> None:
        """Withdraws the world: deletes its info (an exit, not a dropped
        link, PROTOCOL.md section 3), then tokens, subscribers, publishers."""
        if not self._closed:
            self.session.delete(keys.world_info(self.world), congestion_control=zenoh.CongestionControl.BLOCK)
        with self._holder_lock:
            self._closed = True
            for v in self._vehicles.values():
                if v.holder_token is not None:
                    v.holder_token[1].undeclare()
                    v.holder_token = None
        for d in reversed(self._declared):
            d.undeclare()
        for pub in self._publishers.values():
            pub.undeclare()
        self._declared.clear()
        self._publishers.clear()

    def __enter__(self) -> Simulator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- callbacks (Zenoh threads) -----------------------------------------------

    def _on_info_query(self, query: zenoh.Query) -> None:
        query.reply(keys.world_info(self.world), self._info_payload, encoding=_ENCODING)

    def _on_claim(self, sample: zenoh.Sample) -> None:
        try:
            parsed = keys.parse(str(sample.key_expr))
        except keys.KeyParseError:
            return
        with self._cond:
            v = self._vehicles.get(parsed.vehicle) if parsed.vehicle else None
            if v is None or parsed.agent is None:
                return
            agent = parsed.agent
            before = v.holder
            if sample.kind == zenoh.SampleKind.PUT:
                if agent not in v.claimants:
                    v.claimants.append(agent)
            elif agent in v.claimants:
                v.claimants.remove(agent)
            v.holder = v.claimants[0] if v.claimants else None
            if v.holder != before:
                v.pending = None
                if before is not None:
                    log.warning("agent %s left vehicle %s", before, parsed.vehicle)
                if v.holder is not None:
                    log.info("vehicle %s claimed by agent %s", parsed.vehicle, v.holder)
            self._cond.notify_all()
        self._sync_holder_token(p.VehicleId(parsed.vehicle))

    def _sync_holder_token(self, vehicle: p.VehicleId) -> None:
        """Makes the vehicle's holder token name its current holder.

        Outside the state lock, so that no Zenoh declaration runs under it;
        serialised, and always towards the newest holder, so callbacks that
        race end in the same state.
        """
        v = self._vehicles[vehicle]
        with self._holder_lock:
            with self._cond:
                want = v.holder
            have = v.holder_token[0] if v.holder_token is not None else None
            if want == have or self._closed:
                return
            if v.holder_token is not None:
                v.holder_token[1].undeclare()
                v.holder_token = None
            if want is not None:
                token = self.session.liveliness().declare_token(keys.holder(self.world, vehicle, want))
                v.holder_token = (want, token)

    def _on_action(self, sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        now = time.perf_counter()
        # The subscription matches every action key of this world; one that
        # is not a declared vehicle's (another simulator's vehicle) is not ours.
        v = self._action_keys.get(key)
        if v is None:
            return
        # Wake the thread that waits in collect before decoding: its wake-up
        # (tens of microseconds) overlaps the decoding, and it runs on only
        # once this callback has returned the GIL, by when the action is in
        # place. A rejected action wakes it for nothing; it waits again.
        # (bench_bridge, the action's callback to collect's return: 103 ->
        # 89 us over the socket, 106 -> 80 us with shared memory.)
        with self._cond:
            self._cond.notify_all()
        try:
            action = p.decode(sample.payload.to_bytes(), p.Action)
            if action.header.world != self.world or action.header.vehicle != v.spec.vehicle:
                raise p.CodecError(
                    f"header names {action.header.world}/{action.header.vehicle}, the key {key}"
                )
        except p.CodecError as e:
            with self._cond:
                v.counters.decode_errors += 1
                first = key not in self._logged_bad_keys
                self._logged_bad_keys.add(key)
            if first:
                log.error("dropping an action that does not decode on %s: %s (logged once per key)", key, e)
            return
        with self._cond:
            if v.header is None:
                return
            reason = self._reject_reason(v, action)
            if reason is not None:
                self._rejections.append((v.header, p.ActionRejected(action.agent, reason)))
                return
            if v.pending is None or action.header.step >= v.pending.header.step:
                v.pending = action
            if action.header.step == v.header.step:
                v.counters.round_trip_ms.append((now - v.sent_at) * 1e3)
            self._cond.notify_all()

    def _reject_reason(self, v: _Vehicle, action: p.Action) -> p.RejectReason | None:
        assert v.header is not None
        if v.holder != action.agent:
            v.counters.not_claimed += 1
            return p.NotClaimed()
        if action.header.episode != v.header.episode:
            v.counters.wrong_episode += 1
            return p.WrongEpisode(action.header.episode)
        step = action.header.step
        if isinstance(self.mode, p.Lockstep):
            # Only the current step is applied; an older one is stale, and a
            # newer one answers an observation that was never sent.
            stale = step != v.header.step
        else:
            # The newest action wins; one older than what is already held is stale.
            stale = step > v.header.step or (v.pending is not None and step < v.pending.header.step)
        if stale:
            v.counters.stale += 1
            return p.StaleStep(step)
        return None

    # --- stepping ---------------------------------------------------------------

    def claimed(self) -> dict[p.VehicleId, p.AgentId | None]:
        """Each vehicle and the agent holding its claim (None: unclaimed)."""
        with self._cond:
            return {vid: v.holder for vid, v in self._vehicles.items()}

    def claimants(self) -> dict[p.VehicleId, list[p.AgentId]]:
        """Each vehicle's agents with a claim, in the order they were seen (the first holds)."""
        with self._cond:
            return {vid: list(v.claimants) for vid, v in self._vehicles.items()}

    def wait_for_claims(self, timeout_s: float) -> bool:
        """Waits until every vehicle is claimed; False if the timeout passed first."""
        deadline = time.monotonic() + timeout_s
        with self._cond:
            while any(v.holder is None for v in self._vehicles.values()):
                left = deadline - time.monotonic()
                if left <= 0 or not self._cond.wait(left):
                    return all(v.holder is not None for v in self._vehicles.values())
            return True

    def publish_step(
        self,
        *,
        header: p.Header,
        cameras: list[p.CameraFrame],
        speed: p.Speed,
        route: p.Route,
    ) -> None:
        """Publishes the sensors of one vehicle for one step (all with ``header``)."""
        vid = header.vehicle
        v = self._vehicles.get(vid)
        if v is None:
            raise not_in_world(self.world, vid, self._vehicles)
        camera_publishers = []
        for frame in cameras:
            pub = v.cameras.get(frame.sensor)
            if pub is None:
                raise not_in_spec(frame.sensor, vid)
            camera_publishers.append(pub)
        with self._cond:
            v.header = header
            if v.pending is not None and (v.pending.header.episode != header.episode):
                v.pending = None
            v.sent_at = time.perf_counter()
        # The small messages first: they reach the agent while the frames
        # are encoded, and the step completes with the last frame
        # (bench_bridge, shared memory off: p50 0.48 -> 0.41 ms, p99 1.78 -> 0.87 ms).
        outgoing: list[tuple[Any, Any]] = [(v.speed, speed), (v.route, route)]
        outgoing += zip(camera_publishers, cameras, strict=True)
        encode_s = put_s = 0.0
        for pub, message in outgoing:
            t0 = time.perf_counter()
            payload = p.encode(message)
            t1 = time.perf_counter()
            pub.put(payload)
            encode_s += t1 - t0
            put_s += time.perf_counter() - t1
        v.counters.encode_ms.append(encode_s * 1e3)
        v.counters.put_ms.append(put_s * 1e3)

    def collect(self) -> dict[p.VehicleId, Applied]:
        """The controls to apply for the current step of every vehicle.

        Lockstep: waits for every claimed vehicle up to the deadline. Real
        time: takes what has arrived.
        """
        lockstep = isinstance(self.mode, p.Lockstep)
        with self._cond:
            if lockstep:
                deadline = time.monotonic() + self.mode.deadline_ms / 1e3
                while not self._all_answered():
                    left = deadline - time.monotonic()
                    if left <= 0:
                        break
                    self._cond.wait(left)
            applied = {vid: self._apply(v, lockstep) for vid, v in self._vehicles.items()}
            rejections, self._rejections = self._rejections, []
        for header, kind in rejections:
            self.publish_event(header, kind)
        for vid, a in applied.items():
            header = self._vehicles[vid].header
            if header is None:
                continue
            if a.missed_deadline:
                assert isinstance(self.mode, p.Lockstep)
                self.publish_event(header, p.MissedDeadline(self.mode.deadline_ms, self.mode.fallback))
            elif not lockstep and a.action is not None:
                lag_s = header.sim_time_s - a.action.header.sim_time_s
                self.publish_event(header, p.ActionLatency(lag_s * 1e3))
        return applied

    def _all_answered(self) -> bool:
        return all(
            v.holder is None
            or (v.pending is not None and v.header is not None and v.pending.header.step == v.header.step)
            for v in self._vehicles.values()
        )

    def _apply(self, v: _Vehicle, lockstep: bool) -> Applied:
        action = v.pending
        current = (
            action is not None
            and v.header is not None
            and (action.header.step == v.header.step or not lockstep)
        )
        if current and action is not None:
            v.counters.applied += 1
            v.last_applied = action.controls
            if lockstep:
                v.pending = None
            return Applied(action.controls, action)
        v.counters.fallbacks += 1
        missed = lockstep and v.holder is not None
        if missed:
            v.counters.missed_deadlines += 1
        controls = self._fallback(v)
        v.last_applied = controls
        return Applied(controls, None, missed_deadline=missed)

    def _fallback(self, v: _Vehicle) -> p.Controls:
        fallback = self.mode.fallback if isinstance(self.mode, p.Lockstep) else p.Fallback.HOLD
        if fallback == p.Fallback.HOLD:
            return v.last_applied
        return p.Controls.ZERO if fallback == p.Fallback.ZERO else p.Controls.BRAKE

    def counters(self) -> dict[p.VehicleId, VehicleCounters]:
        with self._cond:
            return {vid: v.counters for vid, v in self._vehicles.items()}

    # --- other keys ---------------------------------------------------------------

    def publish_event(self, header: p.Header, kind: p.EventKind) -> None:
        self.session.put(
            keys.events(self.world, header.vehicle), p.encode(p.Event(header, kind)), encoding=_ENCODING
        )

    _PRIVILEGED_TOPICS: ClassVar[dict[type, str]] = {
        p.GroundTruthObjects: "objects",
        p.BirdsEyeView: "bev",
        p.ExpertLabel: "expert",
        p.EgoState: "ego",
    }

    def publish_privileged(
        self, message: p.GroundTruthObjects | p.BirdsEyeView | p.ExpertLabel | p.EgoState
    ) -> None:
        """Publishes ground truth on the vehicle's ``privileged/*`` key.

        Those keys are for the expert and the recorder, never for an agent under evaluation.
        """
        topic = self._PRIVILEGED_TOPICS[type(message)]
        key = keys.privileged(self.world, message.header.vehicle, topic)
        # Express, as the frames: ground truth follows its step's sensors,
        # and an agent that asked for it waits for it last.
        pub = self._publisher(key, drop=False, express=True)
        pub.put(p.encode(message))

    def publish_episode(self, header: p.Header, phase: p.EpisodePhase) -> None:
        self.session.put(
            keys.episode(self.world, header.vehicle), p.encode(p.Episode(header, phase)), encoding=_ENCODING
        )


# --- shared by both runtimes ------------------------------------------------------


def not_in_world(world: p.WorldId, vehicle: p.VehicleId, declared: Iterable[p.VehicleId]) -> ValueError:
    """``publish_step``'s error for a header naming a vehicle the world does not have."""
    return ValueError(f"vehicle {vehicle!r} is not in world {world!r}; declared: {sorted(declared)}")


def not_in_spec(sensor: p.SensorId, vehicle: p.VehicleId) -> ValueError:
    """``publish_step``'s error for a frame of a camera the vehicle's spec does not have."""
    return ValueError(f"camera {sensor!r} of vehicle {vehicle!r} is not in its VehicleSpec")


# --- choosing the runtime -------------------------------------------------------

RUNTIMES = ("native", "python")
"""The simulator runtimes: ``native`` (:mod:`detrive_sim.native`, the
default) and ``python`` (:class:`Simulator`, on a ``zenoh.Session``)."""


def add_runtime_arg(parser: argparse.ArgumentParser) -> None:
    """Adds ``--runtime``, which :func:`open_session` reads."""
    parser.add_argument(
        "--runtime",
        choices=RUNTIMES,
        default="native",
        help="the simulator side of the step protocol: native (Rust, in this process; "
        "the default) or python (zenoh-python); see detrive_sim.native (default: %(default)s)",
    )


def open_session(args: ZenohArgs, runtime: str = "native") -> zenoh.Session | NativeSession:
    """A Zenoh session with ``args``' flags for the worlds of ``runtime``; close it after them."""
    if runtime == "native":
        from .native import NativeSession

        return NativeSession(args)
    if runtime == "python":
        return args.open()
    raise ValueError(f"runtime {runtime!r} is not one of {RUNTIMES}")


def open_world(session: zenoh.Session | NativeSession, **world: Any) -> Simulator | NativeSimulator:
    """A world on ``session`` (``Simulator``'s keyword arguments), served by
    the runtime the session belongs to."""
    from .native import NativeSession, NativeSimulator

    if isinstance(session, NativeSession):
        return NativeSimulator(session, **world)
    return Simulator(session, **world)


if TYPE_CHECKING:
    AnySimulator = Simulator | NativeSimulator
    """A world on either runtime: what :func:`open_world` returns."""
