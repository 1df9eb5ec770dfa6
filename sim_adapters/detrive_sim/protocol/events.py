"""Events, mirroring ``protocol/src/messages/events.rs``: the infractions of
the CARLA leaderboard rules, route progress, and the step protocol's own
records (missed deadlines, rejected actions, latency).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import ClassVar

from .ids import AgentId
from .messages import Fallback, Header, MessageKind, _finite, _in_range
from .wire import F32, U32, U64, Tagged

__all__ = [
    "ActionLatency",
    "ActionRejected",
    "AgentBlocked",
    "Collision",
    "CollisionTarget",
    "Event",
    "EventKind",
    "MissedDeadline",
    "NotClaimed",
    "OutsideRouteLanes",
    "RedLight",
    "RejectReason",
    "RouteDeviation",
    "RouteProgress",
    "RouteTimeout",
    "StaleStep",
    "StopSign",
    "WrongEpisode",
]


class CollisionTarget(enum.IntEnum):
    """What the ego vehicle hit."""

    PEDESTRIAN = 0
    VEHICLE = 1
    STATIC = 2


class RejectReason(Tagged):
    """Why a simulator refused an action."""


class EventKind(Tagged):
    """One thing that happened during a step."""


@dataclass(frozen=True, slots=True)
class StaleStep(RejectReason):
    variant: ClassVar[str] = "StaleStep"
    answered_step: U64


@dataclass(frozen=True, slots=True)
class WrongEpisode(RejectReason):
    variant: ClassVar[str] = "WrongEpisode"
    answered_episode: U64


@dataclass(frozen=True, slots=True)
class NotClaimed(RejectReason):
    variant: ClassVar[str] = "NotClaimed"


RejectReason.register(StaleStep, WrongEpisode, NotClaimed)


@dataclass(frozen=True, slots=True)
class Collision(EventKind):
    variant: ClassVar[str] = "Collision"
    target: CollisionTarget
    other_id: U64 | None
    impulse_ns: F32


@dataclass(frozen=True, slots=True)
class RedLight(EventKind):
    variant: ClassVar[str] = "RedLight"
    light_id: U64


@dataclass(frozen=True, slots=True)
class StopSign(EventKind):
    variant: ClassVar[str] = "StopSign"
    sign_id: U64


@dataclass(frozen=True, slots=True)
class OutsideRouteLanes(EventKind):
    variant: ClassVar[str] = "OutsideRouteLanes"
    distance_m: F32


@dataclass(frozen=True, slots=True)
class RouteDeviation(EventKind):
    variant: ClassVar[str] = "RouteDeviation"
    distance_m: F32


@dataclass(frozen=True, slots=True)
class AgentBlocked(EventKind):
    variant: ClassVar[str] = "AgentBlocked"
    still_s: F32


@dataclass(frozen=True, slots=True)
class RouteTimeout(EventKind):
    variant: ClassVar[str] = "RouteTimeout"
    elapsed_s: F32
    allowed_s: F32


@dataclass(frozen=True, slots=True)
class RouteProgress(EventKind):
    variant: ClassVar[str] = "RouteProgress"
    completed_m: F32
    total_m: F32


@dataclass(frozen=True, slots=True)
class MissedDeadline(EventKind):
    variant: ClassVar[str] = "MissedDeadline"
    deadline_ms: U32
    fallback: Fallback


@dataclass(frozen=True, slots=True)
class ActionRejected(EventKind):
    variant: ClassVar[str] = "ActionRejected"
    agent: AgentId
    reason: RejectReason


@dataclass(frozen=True, slots=True)
class ActionLatency(EventKind):
    variant: ClassVar[str] = "ActionLatency"
    latency_ms: F32


EventKind.register(
    Collision,
    RedLight,
    StopSign,
    OutsideRouteLanes,
    RouteDeviation,
    AgentBlocked,
    RouteTimeout,
    RouteProgress,
    MissedDeadline,
    ActionRejected,
    ActionLatency,
)


@dataclass(frozen=True, slots=True)
class Event:
    """One event of one step of one vehicle."""

    KIND: ClassVar[MessageKind] = MessageKind.EVENT
    header: Header
    kind: EventKind

    def validate(self) -> None:
        self.header.check()
        k = self.kind
        if isinstance(k, Collision):
            _finite("kind.impulse_ns", k.impulse_ns)
        elif isinstance(k, OutsideRouteLanes | RouteDeviation):
            _in_range("kind.distance_m", k.distance_m, 0.0, math.inf)
        elif isinstance(k, AgentBlocked):
            _finite("kind.still_s", k.still_s)
        elif isinstance(k, RouteTimeout):
            _finite("kind.elapsed_s", k.elapsed_s)
            _finite("kind.allowed_s", k.allowed_s)
        elif isinstance(k, RouteProgress):
            _finite("kind.total_m", k.total_m)
            _in_range("kind.completed_m", k.completed_m, 0.0, k.total_m)
        elif isinstance(k, ActionLatency):
            _finite("kind.latency_ms", k.latency_ms)
