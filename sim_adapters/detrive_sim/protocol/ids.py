"""Validated identifiers, mirroring ``protocol/src/ids.rs``.

Every id becomes one chunk of a Zenoh key expression, so it may not contain
``/``, ``*``, ``$``, ``#``, ``?``, whitespace or control characters, may not
start with ``@``, may not be empty, and is at most 128 bytes of UTF-8.
"""

from __future__ import annotations

import unicodedata

__all__ = ["MAX_ID_BYTES", "AgentId", "IdError", "SensorId", "VehicleId", "WorldId"]

MAX_ID_BYTES = 128
_FORBIDDEN = set("/*$#?")


class IdError(ValueError):
    """A string that is not a valid id."""


def _check(what: str, value: str) -> None:
    if not value:
        raise IdError(f"{what} id is empty")
    n = len(value.encode())
    if n > MAX_ID_BYTES:
        raise IdError(f"{what} id is {n} bytes long; the limit is {MAX_ID_BYTES}")
    for ch in value:
        if ch in _FORBIDDEN or ch.isspace() or unicodedata.category(ch) == "Cc":
            raise IdError(
                f"{what} id {value!r} contains {ch!r}, which is not allowed in a key chunk "
                "(ids may not contain '/', '*', '$', '#', '?', whitespace or control characters)"
            )
    if value.startswith("@"):
        raise IdError(f"{what} id {value!r} starts with '@', which Zenoh reserves for verbatim chunks")


class _Id(str):
    what = "id"

    def __new__(cls, value: str) -> _Id:
        value = str(value)
        _check(cls.what, value)
        return super().__new__(cls, value)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({str(self)!r})"


class WorldId(_Id):
    """A simulated world: one simulator instance with its own clock."""

    what = "world"


class VehicleId(_Id):
    """A vehicle within a world."""

    what = "vehicle"


class AgentId(_Id):
    """An agent process that claims and drives vehicles."""

    what = "agent"


class SensorId(_Id):
    """A sensor on a vehicle, for example the camera ``front``."""

    what = "sensor"
