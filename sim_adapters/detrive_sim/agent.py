"""The agent side of the step protocol in Python, for environments and
tools written in Python (the Rust bridge is the agent side for models).

An :class:`Agent` finds a world (its simulator's presence token and
``WorldInfo``), claims vehicles as PROTOCOL.md section 3 describes (a claim
token, then the simulator's holder token naming this agent), assembles each
vehicle's observation of a step from its camera, speed and route samples,
and answers with an ``Action`` that carries the observation's header. It
also follows the vehicles' episode starts and ends and their events.
"""

from __future__ import annotations

import os
import threading
import time
from dataclasses import dataclass, field

import numpy as np
import zenoh

from . import protocol as p
from .protocol import keys

__all__ = ["Agent", "AgentError", "ClaimRefused", "Observation"]

_ENCODING = "application/x-detrive"


class AgentError(RuntimeError):
    """The world could not be found, or a vehicle not claimed."""


class ClaimRefused(AgentError):
    """Another agent holds the vehicle."""

    def __init__(self, vehicle: str, holder: str) -> None:
        super().__init__(f"vehicle {vehicle!r} is already controlled by agent {holder!r}")
        self.vehicle, self.holder = vehicle, holder


@dataclass
class Observation:
    """One vehicle's sensors at one step."""

    header: p.Header
    image: np.ndarray
    """[h, w, 3] uint8 RGB (a copy: it outlives the sample)."""
    speed_mps: float
    command: p.NavCommand
    target_in_ego_m: tuple[float, float]


@dataclass
class _Vehicle:
    parts: dict[tuple[int, int], dict] = field(default_factory=dict)
    """(episode, step) -> the samples received so far."""
    latest: Observation | None = None
    ended: dict[int, p.EpisodeEnd] = field(default_factory=dict)
    events: dict[tuple[int, int], list[p.EventKind]] = field(default_factory=dict)
    """(episode, step) -> its events, for the newest :data:`EVENT_STEPS_KEPT` steps that had any."""

    def remember(self, episode: int, step: int, kind: p.EventKind) -> None:
        self.events.setdefault((episode, step), []).append(kind)
        while len(self.events) > EVENT_STEPS_KEPT:
            del self.events[next(iter(self.events))]  # the oldest


EVENT_STEPS_KEPT = 4096
"""Steps whose events an :class:`Agent` keeps per vehicle: a simulator that never stops must not grow it."""


class Agent:
    """Claims ``vehicles`` of ``world`` (all of them by default) on ``session``."""

    def __init__(
        self,
        session: zenoh.Session,
        world: str,
        *,
        vehicles: list[str] | None = None,
        agent_id: str | None = None,
        timeout_s: float = 60.0,
    ) -> None:
        self.session = session
        self.world = p.WorldId(world)
        self.agent = p.AgentId(agent_id or f"python-{os.getpid()}")
        self.info = self._find_world(timeout_s)
        names = [str(v.vehicle) for v in self.info.vehicles]
        chosen = names if vehicles is None else list(vehicles)
        for v in chosen:
            if v not in names:
                raise AgentError(f"world {world!r} has no vehicle {v!r} (it has: {', '.join(names)})")
        self.vehicles = [p.VehicleId(v) for v in chosen]
        self.camera = next(s for v in self.info.vehicles for s in v.sensors if isinstance(s, p.CameraSensor))
        self._cond = threading.Condition()
        self._state = {v: _Vehicle() for v in self.vehicles}
        self._declared: list = []
        pattern = keys.Pattern(self.world)
        for expr in (
            pattern.cameras(),
            pattern.speed(),
            pattern.route(),
            pattern.episodes(),
            pattern.events(),
        ):
            self._declared.append(session.declare_subscriber(expr, self._on_sample))
        self._publishers = {
            v: session.declare_publisher(
                keys.action(self.world, v),
                encoding=_ENCODING,
                congestion_control=zenoh.CongestionControl.BLOCK,
            )
            for v in self.vehicles
        }
        try:
            for v in self.vehicles:
                self._declared.append(self._claim(v, timeout_s))
        except AgentError:
            self.close()
            raise

    # --- set-up ---------------------------------------------------------------------

    def _find_world(self, timeout_s: float) -> p.WorldInfo:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            for reply in self.session.get(keys.world_info(self.world), timeout=0.5):
                if reply.ok is not None:
                    return p.decode(reply.ok.payload.to_bytes(), p.WorldInfo)
            time.sleep(0.1)
        raise AgentError(
            f"no simulator answered for world {str(self.world)!r} within {timeout_s:.0f} s: "
            "is it running, and are both sides on the same endpoints?"
        )

    def _claim(self, vehicle: p.VehicleId, timeout_s: float) -> zenoh.LivelinessToken:
        holders: list[str] = []
        ready = threading.Event()

        def on_holder(sample: zenoh.Sample) -> None:
            if sample.kind == zenoh.SampleKind.PUT:
                parsed = keys.parse(str(sample.key_expr))
                holders.append(str(parsed.agent))
                ready.set()

        live = self.session.liveliness()
        sub = live.declare_subscriber(keys.Pattern(self.world, vehicle).holders(), on_holder, history=True)
        token = live.declare_token(keys.claim(self.world, vehicle, self.agent))
        try:
            if not ready.wait(timeout_s):
                token.undeclare()
                raise AgentError(
                    f"the simulator did not answer the claim of {str(vehicle)!r} within {timeout_s:.0f} s"
                )
            if holders[0] != self.agent:
                token.undeclare()
                raise ClaimRefused(str(vehicle), holders[0])
            return token
        finally:
            sub.undeclare()

    def close(self) -> None:
        """Withdraws the claims, subscribers and publishers."""
        for d in reversed(self._declared):
            d.undeclare()
        for pub in self._publishers.values():
            pub.undeclare()
        self._declared.clear()
        self._publishers.clear()

    # --- samples (Zenoh threads) --------------------------------------------------------

    def _on_sample(self, sample: zenoh.Sample) -> None:
        try:
            parsed = keys.parse(str(sample.key_expr))
        except keys.KeyParseError:
            return
        vehicle = p.VehicleId(parsed.vehicle) if parsed.vehicle else None
        if vehicle not in self._state:
            return
        payload = sample.payload.to_bytes()
        try:
            kind = parsed.name
            message = p.decode(payload, _TYPES[kind])
        except (p.CodecError, KeyError):
            return
        with self._cond:
            state = self._state[vehicle]
            if kind == "episode":
                if isinstance(message.phase, p.EpisodeEnd):
                    state.ended[message.header.episode] = message.phase
            elif kind == "events":
                h = message.header
                state.remember(h.episode, h.step, message.kind)
            else:
                h = message.header
                parts = state.parts.setdefault((h.episode, h.step), {})
                parts[kind] = message
                if len(parts) == 3:
                    del state.parts[(h.episode, h.step)]
                    state.latest = _observation(parts)
                    # Older partial steps will never complete.
                    for old in [k for k in state.parts if k < (h.episode, h.step)]:
                        del state.parts[old]
            self._cond.notify_all()

    # --- stepping ----------------------------------------------------------------------

    def next_step(self, vehicle: str, after: p.Header, *, timeout_s: float) -> Observation | p.EpisodeEnd:
        """The vehicle's next observation in ``after``'s episode, or that episode's end."""
        v = p.VehicleId(vehicle)

        def ready(state: _Vehicle):
            obs = state.latest
            if obs is not None and obs.header.episode == after.episode and obs.header.step > after.step:
                return obs
            return state.ended.get(after.episode)

        return self._wait(v, ready, timeout_s, f"step {after.step + 1} of episode {after.episode}")

    def first_step(self, vehicle: str, after_episode: int | None, *, timeout_s: float) -> Observation:
        """The vehicle's first observation of an episode after ``after_episode`` (any if None)."""
        v = p.VehicleId(vehicle)

        def ready(state: _Vehicle):
            obs = state.latest
            if obs is not None and (after_episode is None or obs.header.episode > after_episode):
                return obs
            return None

        return self._wait(v, ready, timeout_s, "a new episode")  # type: ignore[return-value]

    def _wait(self, v: p.VehicleId, ready, timeout_s: float, what: str):
        deadline = time.monotonic() + timeout_s
        with self._cond:
            while (found := ready(self._state[v])) is None:
                left = deadline - time.monotonic()
                if left <= 0 or not self._cond.wait(left):
                    raise AgentError(f"{v}: no {what} within {timeout_s:.0f} s")
            return found

    def act(self, obs: Observation, controls: p.Controls) -> None:
        """Answers ``obs`` with ``controls``."""
        v = p.VehicleId(obs.header.vehicle)
        self._publishers[v].put(p.encode(p.Action(obs.header, self.agent, controls)))

    def events(self, vehicle: str, episode: int, step: int) -> list[p.EventKind]:
        """The events the simulator recorded for that step (so far)."""
        with self._cond:
            return list(self._state[p.VehicleId(vehicle)].events.get((episode, step), []))


_TYPES = {
    "camera": p.CameraFrame,
    "speed": p.Speed,
    "route": p.Route,
    "episode": p.Episode,
    "events": p.Event,
}


def _observation(parts: dict) -> Observation:
    cam: p.CameraFrame = parts["camera"]
    fmt = cam.format
    rows = np.frombuffer(cam.data, np.uint8).reshape(fmt.height, fmt.stride_bytes)
    channels = fmt.encoding.bytes_per_pixel
    image = rows[:, : fmt.width * channels].reshape(fmt.height, fmt.width, channels)
    if fmt.encoding == p.Encoding.BGR8:
        image = image[..., ::-1]
    image = np.ascontiguousarray(image[..., :3])
    route: p.Route = parts["route"]
    return Observation(
        cam.header,
        image,
        float(parts["speed"].speed_mps),
        p.NavCommand(route.command),
        (float(route.target_in_ego_m[0]), float(route.target_in_ego_m[1])),
    )
