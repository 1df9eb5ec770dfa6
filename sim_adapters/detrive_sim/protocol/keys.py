"""Every key expression of the protocol, mirroring ``protocol/src/keys.rs``.

World-level keys are ``detrive/v1/<world>/<topic>`` (four chunks);
vehicle-level keys are ``detrive/v1/<world>/<vehicle>/<topic>[/<name>]``.
Call sites never format a key: they call these functions, and
:func:`parse` turns a received key back into its parts.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

from .ids import AgentId, IdError, SensorId, VehicleId, WorldId

__all__ = [
    "PRIVILEGED",
    "ROOT",
    "KeyParseError",
    "ParsedKey",
    "Pattern",
    "action",
    "camera",
    "claim",
    "episode",
    "events",
    "holder",
    "parse",
    "privileged",
    "route",
    "speed",
    "vehicle_presence",
    "world_info",
    "world_presence",
]

ROOT = "detrive/v1"
PRIVILEGED = {
    "objects": "GroundTruthObjects",
    "bev": "BirdsEyeView",
    "expert": "ExpertLabel",
    "ego": "EgoState",
}


class KeyParseError(ValueError):
    """A string that is not a key of this protocol."""


def world_info(world: WorldId) -> str:
    return f"{ROOT}/{WorldId(world)}/info"


def world_presence(world: WorldId) -> str:
    return f"{ROOT}/{WorldId(world)}/presence"


def _vehicle(world: WorldId, vehicle: VehicleId) -> str:
    return f"{ROOT}/{WorldId(world)}/{VehicleId(vehicle)}"


def vehicle_presence(world: WorldId, vehicle: VehicleId) -> str:
    return f"{_vehicle(world, vehicle)}/presence"


def claim(world: WorldId, vehicle: VehicleId, agent: AgentId) -> str:
    return f"{_vehicle(world, vehicle)}/claim/{AgentId(agent)}"


def holder(world: WorldId, vehicle: VehicleId, agent: AgentId) -> str:
    """The simulator's token while it follows ``agent``'s claim of ``vehicle``."""
    return f"{_vehicle(world, vehicle)}/holder/{AgentId(agent)}"


def camera(world: WorldId, vehicle: VehicleId, sensor: SensorId) -> str:
    return f"{_vehicle(world, vehicle)}/camera/{SensorId(sensor)}"


def speed(world: WorldId, vehicle: VehicleId) -> str:
    return f"{_vehicle(world, vehicle)}/speed"


def route(world: WorldId, vehicle: VehicleId) -> str:
    return f"{_vehicle(world, vehicle)}/route"


def action(world: WorldId, vehicle: VehicleId) -> str:
    return f"{_vehicle(world, vehicle)}/action"


def episode(world: WorldId, vehicle: VehicleId) -> str:
    return f"{_vehicle(world, vehicle)}/episode"


def events(world: WorldId, vehicle: VehicleId) -> str:
    return f"{_vehicle(world, vehicle)}/events"


def privileged(world: WorldId, vehicle: VehicleId, kind: str) -> str:
    if kind not in PRIVILEGED:
        raise KeyParseError(f"unknown privileged topic {kind!r}; known: {sorted(PRIVILEGED)}")
    return f"{_vehicle(world, vehicle)}/privileged/{kind}"


@dataclass(frozen=True)
class ParsedKey:
    """A received key, split into its parts.

    ``name`` is the key's family as in ``protocol/tests/vectors/keys.json``:
    ``world_info``, ``camera``, ``privileged_bev``, ...
    """

    name: str
    world: WorldId
    vehicle: VehicleId | None = None
    sensor: SensorId | None = None
    agent: AgentId | None = None

    @property
    def message(self) -> str | None:
        """The message type published on the key; ``None`` for liveliness keys."""
        return _MESSAGES.get(self.name)


_MESSAGES = {
    "world_info": "WorldInfo",
    "camera": "CameraFrame",
    "speed": "Speed",
    "route": "Route",
    "action": "Action",
    "episode": "Episode",
    "events": "Event",
    **{f"privileged_{k}": v for k, v in PRIVILEGED.items()},
}
_SIMPLE = {
    "presence": "vehicle_presence",
    "speed": "speed",
    "route": "route",
    "action": "action",
    "episode": "episode",
    "events": "events",
}


@functools.lru_cache(maxsize=4096)
def parse(key: str) -> ParsedKey:
    """Splits a concrete key into its parts; raises :class:`KeyParseError` if it is not one.

    Remembers the last 4096 keys it parsed (each sample of a vehicle's key
    is parsed again on receipt, and checking every id's characters is most
    of a sample's decoding time in Python); a ``ParsedKey`` is immutable."""
    prefix = ROOT + "/"
    if not key.startswith(prefix):
        raise KeyParseError(f"key {key!r} is not under {ROOT}/ (another protocol version or application?)")
    chunks = key[len(prefix) :].split("/")
    try:
        world = WorldId(chunks[0])
        rest = chunks[1:]
        if rest == ["info"]:
            return ParsedKey("world_info", world)
        if rest == ["presence"]:
            return ParsedKey("world_presence", world)
        if len(rest) < 2:
            raise KeyParseError(f"key {key!r} is not a Detrive key: unknown world-level topic")
        vehicle = VehicleId(rest[0])
        topic = rest[1:]
        if len(topic) == 1 and topic[0] in _SIMPLE:
            return ParsedKey(_SIMPLE[topic[0]], world, vehicle)
        if len(topic) == 2 and topic[0] == "camera":
            return ParsedKey("camera", world, vehicle, sensor=SensorId(topic[1]))
        if len(topic) == 2 and topic[0] == "claim":
            return ParsedKey("claim", world, vehicle, agent=AgentId(topic[1]))
        if len(topic) == 2 and topic[0] == "holder":
            return ParsedKey("holder", world, vehicle, agent=AgentId(topic[1]))
        if len(topic) == 2 and topic[0] == "privileged" and topic[1] in PRIVILEGED:
            return ParsedKey(f"privileged_{topic[1]}", world, vehicle)
    except IdError as e:
        raise KeyParseError(f"key {key!r}: {e}") from None
    raise KeyParseError(f"key {key!r} is not a Detrive key: unknown vehicle-level topic")


@dataclass(frozen=True)
class Pattern:
    """Wildcard expressions: a world and a vehicle, each fixed or open (``None`` = ``*``)."""

    world: WorldId | None = None
    vehicle: VehicleId | None = None

    def _world(self) -> str:
        return "*" if self.world is None else WorldId(self.world)

    def _prefix(self) -> str:
        vehicle = "*" if self.vehicle is None else VehicleId(self.vehicle)
        return f"{ROOT}/{self._world()}/{vehicle}"

    def world_info(self) -> str:
        return f"{ROOT}/{self._world()}/info"

    def world_presence(self) -> str:
        return f"{ROOT}/{self._world()}/presence"

    def vehicle_presence(self) -> str:
        return f"{self._prefix()}/presence"

    def claims(self) -> str:
        return f"{self._prefix()}/claim/*"

    def holders(self) -> str:
        return f"{self._prefix()}/holder/*"

    def cameras(self) -> str:
        return f"{self._prefix()}/camera/*"

    def speed(self) -> str:
        return f"{self._prefix()}/speed"

    def route(self) -> str:
        return f"{self._prefix()}/route"

    def actions(self) -> str:
        return f"{self._prefix()}/action"

    def episodes(self) -> str:
        return f"{self._prefix()}/episode"

    def events(self) -> str:
        return f"{self._prefix()}/events"

    def privileged(self) -> str:
        return f"{self._prefix()}/privileged/*"
