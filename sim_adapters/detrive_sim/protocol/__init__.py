"""The Detrive protocol in pure Python: messages, codec and keys.

A mirror of the Rust ``detrive-protocol`` crate; the golden vectors in
``protocol/tests/vectors/`` keep the two byte-identical.

>>> from detrive_sim.protocol import Header, Speed, encode, decode
>>> h = Header("town01", "ego0", episode=0, step=42, sim_time_s=2.1, wall_time_ns=0)
>>> decode(encode(Speed(h, 7.5)), Speed).speed_mps
7.5
"""

from . import keys
from .codec import (
    MAX_MESSAGE_BYTES,
    PROTOCOL_VERSION,
    BadMagic,
    CodecError,
    Invalid,
    Malformed,
    TooLarge,
    TooShort,
    TrailingBytes,
    Truncated,
    UnknownKind,
    UnsupportedVersion,
    WrongKind,
    decode,
    decode_any,
    encode,
    encode_parts,
    peek_kind,
)
from .events import *  # noqa: F403
from .events import __all__ as _events_all
from .ids import AgentId, IdError, SensorId, VehicleId, WorldId
from .jsonvalue import from_json, to_json
from .messages import *  # noqa: F403
from .messages import __all__ as _messages_all

__all__ = [
    "MAX_MESSAGE_BYTES",
    "PROTOCOL_VERSION",
    "AgentId",
    "BadMagic",
    "CodecError",
    "IdError",
    "Invalid",
    "Malformed",
    "SensorId",
    "TooLarge",
    "TooShort",
    "TrailingBytes",
    "Truncated",
    "UnknownKind",
    "UnsupportedVersion",
    "VehicleId",
    "WorldId",
    "WrongKind",
    "decode",
    "decode_any",
    "encode",
    "encode_parts",
    "from_json",
    "keys",
    "peek_kind",
    "to_json",
    *_events_all,
    *_messages_all,
]
