"""The wire format: a 6-byte preamble, then the body in bincode 1.3 layout.

Mirrors ``protocol/src/codec.rs``; PROTOCOL.md documents both. The preamble
is the magic ``DT``, the protocol version (u16 LE) and the message kind
(u16 LE). ``encode`` validates first and never produces an invalid message;
``decode`` rejects truncation, trailing bytes, oversize payloads, other
versions, other kinds and invalid values with a :class:`CodecError`
subclass, and returns byte strings as memoryviews into the payload.
"""

from __future__ import annotations

import struct
from typing import Any, TypeVar

from . import events, messages
from .ids import IdError
from .messages import MessageKind, Violation
from .wire import LayoutError, TruncatedError, decoder_for, encoder_for

__all__ = [
    "MAGIC",
    "MAX_MESSAGE_BYTES",
    "PREAMBLE_LEN",
    "PROTOCOL_VERSION",
    "BadMagic",
    "CodecError",
    "Invalid",
    "Malformed",
    "TooLarge",
    "TooShort",
    "TrailingBytes",
    "Truncated",
    "UnknownKind",
    "UnsupportedVersion",
    "WrongKind",
    "decode",
    "decode_any",
    "encode",
    "encode_parts",
    "peek_kind",
]

MAGIC = b"DT"
PROTOCOL_VERSION = 1
PREAMBLE_LEN = 6
MAX_MESSAGE_BYTES = 64 << 20
_PREAMBLE = struct.Struct("<2sHH")

M = TypeVar("M")

TYPES: dict[MessageKind, type] = {
    cls.KIND: cls
    for cls in (
        messages.WorldInfo,
        messages.Episode,
        messages.CameraFrame,
        messages.Speed,
        messages.Route,
        messages.Action,
        messages.EgoState,
        messages.GroundTruthObjects,
        messages.BirdsEyeView,
        messages.ExpertLabel,
        events.Event,
    )
}


class CodecError(ValueError):
    """A payload that could not be encoded or decoded."""


class TooLarge(CodecError):
    def __init__(self, size: int) -> None:
        super().__init__(f"payload is {size} bytes, more than the limit of {MAX_MESSAGE_BYTES} bytes")
        self.size = size


class TooShort(CodecError):
    def __init__(self, length: int) -> None:
        super().__init__(f"payload is {length} bytes, too short for the {PREAMBLE_LEN}-byte Detrive preamble")


class BadMagic(CodecError):
    def __init__(self, got: bytes) -> None:
        super().__init__(
            f"not a Detrive message: it starts with {_hex(got)}, expected {_hex(MAGIC)} "
            '("DT"); is something else publishing on this key?'
        )
        self.got = got


def _hex(data: bytes) -> str:
    return "[" + ", ".join(f"{b:02x}" for b in data) + "]"


class UnsupportedVersion(CodecError):
    def __init__(self, got: int) -> None:
        super().__init__(
            f"unsupported protocol version {got}: this build speaks version "
            f"{PROTOCOL_VERSION}; upgrade the older side"
        )
        self.got = got
        self.expected = PROTOCOL_VERSION


class UnknownKind(CodecError):
    def __init__(self, got: int) -> None:
        super().__init__(f"unknown message kind tag {got} (known tags are 1..={len(MessageKind)})")
        self.got = got


class WrongKind(CodecError):
    def __init__(self, expected: MessageKind, got: MessageKind) -> None:
        super().__init__(
            f"expected a {expected.type_name} message, got a {got.type_name} message; is it on the right key?"
        )
        self.expected = expected
        self.got = got


class Truncated(CodecError):
    def __init__(self, kind: MessageKind) -> None:
        super().__init__(f"{kind.type_name} message is truncated: the body ends before its last field")
        self.kind = kind


class TrailingBytes(CodecError):
    def __init__(self, kind: MessageKind, count: int) -> None:
        super().__init__(f"{count} unexpected bytes after a complete {kind.type_name} message")
        self.kind = kind
        self.count = count


class Malformed(CodecError):
    def __init__(self, kind: MessageKind, reason: str) -> None:
        super().__init__(f"malformed {kind.type_name} message: {reason}")
        self.kind = kind
        self.reason = reason


class Invalid(CodecError):
    def __init__(self, kind: MessageKind, violation: Violation) -> None:
        super().__init__(f"invalid {kind.type_name} message: {violation}")
        self.kind = kind
        self.violation = violation


def encode(msg: Any) -> bytes:
    """The payload of ``msg`` (validated first)."""
    payload = b"".join(_parts(msg))
    if len(payload) > MAX_MESSAGE_BYTES:
        raise TooLarge(len(payload))
    return payload


# Parts at least this long stay views of the caller's buffers in encode_parts.
_BORROW_BYTES = 4096


def encode_parts(msg: Any) -> list[bytes | memoryview]:
    """The payload of ``msg`` (validated first) as parts to be concatenated:
    the runs of small fields joined, and byte strings of 4 KiB or more
    (camera frames, rasters) left as views of the message's own buffers, so
    that whoever sends the parts copies the pixels once."""
    out: list[bytes | memoryview] = []
    run: list = []
    total = 0
    for part in _parts(msg):
        n = len(part)
        total += n
        if n >= _BORROW_BYTES and isinstance(part, memoryview):
            if run:
                out.append(b"".join(run))
                run = []
            out.append(part)
        else:
            run.append(part)
    if run:
        out.append(b"".join(run))
    if total > MAX_MESSAGE_BYTES:
        raise TooLarge(total)
    return out


def _parts(msg: Any) -> list:
    """``msg`` validated and encoded into its parts: the preamble, then its fields'."""
    kind: MessageKind = type(msg).KIND
    try:
        msg.validate()
    except Violation as v:
        raise Invalid(kind, v) from None
    parts: list = [_PREAMBLE.pack(MAGIC, PROTOCOL_VERSION, kind)]
    try:
        encoder_for(type(msg))(msg, parts)
    except IdError as e:
        raise Invalid(kind, Violation(str(e))) from None
    except LayoutError as e:
        raise Malformed(kind, str(e)) from None
    return parts


def peek_kind(payload: bytes | bytearray | memoryview) -> MessageKind:
    """The message kind of a payload, from its preamble alone."""
    n = memoryview(payload).nbytes
    if n > MAX_MESSAGE_BYTES:
        raise TooLarge(n)
    if n < PREAMBLE_LEN:
        raise TooShort(n)
    magic, version, tag = _PREAMBLE.unpack_from(payload, 0)
    if magic != MAGIC:
        raise BadMagic(magic)
    if version != PROTOCOL_VERSION:
        raise UnsupportedVersion(version)
    try:
        return MessageKind(tag)
    except ValueError:
        raise UnknownKind(tag) from None


def decode_any(payload: bytes | bytearray | memoryview) -> Any:
    """Decodes a payload of whatever kind its preamble names."""
    return _decode(payload, TYPES[peek_kind(payload)])


def decode(payload: bytes | bytearray | memoryview, cls: type[M]) -> M:
    """Decodes a payload that must hold a ``cls`` message."""
    kind = peek_kind(payload)
    expected: MessageKind = cls.KIND  # type: ignore[attr-defined]
    if kind != expected:
        raise WrongKind(expected, kind)
    return _decode(payload, cls)


def _decode(payload: bytes | bytearray | memoryview, cls: type[M]) -> M:
    kind: MessageKind = cls.KIND  # type: ignore[attr-defined]
    buf = memoryview(payload).cast("B")
    try:
        msg, end = decoder_for(cls)(buf, PREAMBLE_LEN)
    except TruncatedError:
        raise Truncated(kind) from None
    except (LayoutError, IdError) as e:
        raise Malformed(kind, str(e)) from None
    if end != len(buf):
        raise TrailingBytes(kind, len(buf) - end)
    try:
        msg.validate()  # type: ignore[attr-defined]
    except Violation as v:
        raise Invalid(kind, v) from None
    return msg
