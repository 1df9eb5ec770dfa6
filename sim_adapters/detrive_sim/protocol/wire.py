"""The body layout of the wire format (bincode 1.3, fixed-width little-endian).

The message classes in :mod:`detrive_sim.protocol.messages` are dataclasses
whose annotations say the wire type of each field; this module compiles an
encoder and a decoder per class once, from those annotations:

* ``U8``, ``U16``, ``U32``, ``U64``, ``F32``, ``F64``: little-endian scalars;
* ``bool``: one byte, 0 or 1;
* ``str``: u64 byte length, then UTF-8 (id classes are ``str`` subclasses);
* ``Bytes``: u64 length, then the bytes; decoding returns a ``memoryview``
  into the payload (no copy), encoding takes any contiguous buffer;
* ``tuple[T, T, ...]``: a fixed-size array, its items without a length;
* ``list[T]``: u64 count, then the items;
* ``T | None``: u8 tag (0 none, 1 some), then the value;
* an ``IntEnum``: u32 variant index (its value);
* a :class:`Tagged` union: u32 variant index, then the variant's fields;
* a dataclass: its fields in declaration order.

This is the only module that knows the layout; the codec adds the preamble.
"""

from __future__ import annotations

import dataclasses
import enum
import struct
import types
import typing
from collections.abc import Callable
from typing import Annotated, Any, ClassVar, get_args, get_origin

__all__ = [
    "F32",
    "F64",
    "U8",
    "U16",
    "U32",
    "U64",
    "Bytes",
    "LayoutError",
    "Tagged",
    "TruncatedError",
    "decoder_for",
    "encoder_for",
    "to_f32",
]


class _Scalar:
    def __init__(self, fmt: str) -> None:
        self.struct = struct.Struct("<" + fmt)
        self.fmt = fmt

    def __repr__(self) -> str:
        return f"_Scalar({self.fmt!r})"


U8 = Annotated[int, _Scalar("B")]
U16 = Annotated[int, _Scalar("H")]
U32 = Annotated[int, _Scalar("I")]
U64 = Annotated[int, _Scalar("Q")]
F32 = Annotated[float, _Scalar("f")]
F64 = Annotated[float, _Scalar("d")]


class _BytesMarker:
    def __repr__(self) -> str:
        return "Bytes"


Bytes = Annotated[Any, _BytesMarker()]
"""A byte string: bytes, bytearray, memoryview or a contiguous numpy array."""

_F32 = struct.Struct("<f")
_U64 = struct.Struct("<Q")
_U32 = struct.Struct("<I")


def to_f32(value: float) -> float:
    """``value`` rounded to the nearest float32, as the wire stores it."""
    return _F32.unpack(_F32.pack(value))[0]


class LayoutError(ValueError):
    """The body does not follow the layout (unknown tag, bad UTF-8, ...)."""


class TruncatedError(LayoutError):
    """The body ends before the message does."""


class Tagged:
    """Base of a tagged union (a Rust enum with data).

    Subclass it once for the union, then once per variant (dataclasses that
    set ``variant``), then call ``Union.register(VariantA, VariantB, ...)`` in
    wire-tag order.
    """

    variant: ClassVar[str]
    variants: ClassVar[tuple[type[Tagged], ...]] = ()

    @classmethod
    def register(cls, *variants: type[Tagged]) -> None:
        for v in variants:
            if not issubclass(v, cls):
                raise TypeError(f"{v.__name__} is not a variant of {cls.__name__}")
        cls.variants = variants


Encoder = Callable[[Any, list], None]
Decoder = Callable[[memoryview, int], tuple[Any, int]]

_encoders: dict[Any, Encoder] = {}
_decoders: dict[Any, Decoder] = {}


def _need(buf: memoryview, pos: int, size: int) -> None:
    if pos + size > len(buf):
        raise TruncatedError("the body ends before its last field")


def _scalar_codec(scalar: _Scalar) -> tuple[Encoder, Decoder]:
    st = scalar.struct
    size = st.size

    def enc(value: Any, out: list) -> None:
        try:
            out.append(st.pack(value))
        except (struct.error, OverflowError) as e:
            raise LayoutError(f"{value!r} does not fit a {scalar.fmt!r} field: {e}") from e

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        _need(buf, pos, size)
        return st.unpack_from(buf, pos)[0], pos + size

    return enc, dec


def _bytes_codec() -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        view = memoryview(value)
        if not view.contiguous:
            raise LayoutError("a byte string must be a contiguous buffer")
        view = view.cast("B")
        out.append(_U64.pack(len(view)))
        out.append(view)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        _need(buf, pos, 8)
        (n,) = _U64.unpack_from(buf, pos)
        pos += 8
        _need(buf, pos, n)
        return buf[pos : pos + n], pos + n

    return enc, dec


def _str_codec(cls: type) -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        if not isinstance(value, str):
            raise LayoutError(f"expected a string, got {type(value).__name__}")
        if cls is not str and not isinstance(value, cls):
            value = cls(value)  # validates: a plain string becomes an id or raises IdError
        data = value.encode()
        out.append(_U64.pack(len(data)))
        out.append(data)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        _need(buf, pos, 8)
        (n,) = _U64.unpack_from(buf, pos)
        pos += 8
        _need(buf, pos, n)
        try:
            text = bytes(buf[pos : pos + n]).decode()
        except UnicodeDecodeError as e:
            raise LayoutError(f"invalid UTF-8 in a string: {e}") from e
        # Id classes validate in their constructor; their error is the reason.
        return (text if cls is str else cls(text)), pos + n

    return enc, dec


def _bool_codec() -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        out.append(b"\x01" if value else b"\x00")

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        _need(buf, pos, 1)
        b = buf[pos]
        if b > 1:
            raise LayoutError(f"invalid bool byte {b}")
        return b == 1, pos + 1

    return enc, dec


def _enum_codec(cls: type[enum.IntEnum]) -> tuple[Encoder, Decoder]:
    members = list(cls)

    def enc(value: Any, out: list) -> None:
        out.append(_U32.pack(cls(value).value))

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        _need(buf, pos, 4)
        (tag,) = _U32.unpack_from(buf, pos)
        if tag >= len(members):
            raise LayoutError(
                f"invalid value: integer `{tag}`, expected variant index "
                f"0 <= i < {len(members)} of {cls.__name__}"
            )
        return members[tag], pos + 4

    return enc, dec


def _tagged_codec(cls: type[Tagged]) -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        variants = cls.variants
        try:
            tag = variants.index(type(value))
        except ValueError:
            raise LayoutError(f"{type(value).__name__} is not a variant of {cls.__name__}") from None
        out.append(_U32.pack(tag))
        encoder_for(type(value))(value, out)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        variants = cls.variants
        _need(buf, pos, 4)
        (tag,) = _U32.unpack_from(buf, pos)
        if tag >= len(variants):
            raise LayoutError(
                f"invalid value: integer `{tag}`, expected variant index "
                f"0 <= i < {len(variants)} of {cls.__name__}"
            )
        return decoder_for(variants[tag])(buf, pos + 4)

    return enc, dec


def _dataclass_codec(cls: type) -> tuple[Encoder, Decoder]:
    hints = typing.get_type_hints(cls, include_extras=True)
    fields = [f.name for f in dataclasses.fields(cls)]
    encs = [(name, encoder_for(hints[name])) for name in fields]
    decs = [decoder_for(hints[name]) for name in fields]

    def enc(value: Any, out: list) -> None:
        for name, e in encs:
            e(getattr(value, name), out)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        values = []
        for d in decs:
            v, pos = d(buf, pos)
            values.append(v)
        return cls(*values), pos

    return enc, dec


def _list_codec(item: Any) -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        e = encoder_for(item)
        out.append(_U64.pack(len(value)))
        for v in value:
            e(v, out)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        d = decoder_for(item)
        _need(buf, pos, 8)
        (n,) = _U64.unpack_from(buf, pos)
        pos += 8
        # Every item takes at least one byte: a count beyond the rest is truncation,
        # found before anything is allocated.
        _need(buf, pos, n)
        items = []
        for _ in range(n):
            v, pos = d(buf, pos)
            items.append(v)
        return items, pos

    return enc, dec


def _tuple_codec(items: tuple[Any, ...]) -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        if len(value) != len(items):
            raise LayoutError(f"expected {len(items)} items, got {len(value)}")
        for t, v in zip(items, value, strict=True):
            encoder_for(t)(v, out)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        values = []
        for t in items:
            v, pos = decoder_for(t)(buf, pos)
            values.append(v)
        return tuple(values), pos

    return enc, dec


def _option_codec(inner: Any) -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        if value is None:
            out.append(b"\x00")
        else:
            out.append(b"\x01")
            encoder_for(inner)(value, out)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        _need(buf, pos, 1)
        tag = buf[pos]
        if tag == 0:
            return None, pos + 1
        if tag != 1:
            raise LayoutError(f"invalid Option tag {tag}")
        return decoder_for(inner)(buf, pos + 1)

    return enc, dec


def _build(tp: Any) -> tuple[Encoder, Decoder]:
    origin = get_origin(tp)
    if origin is Annotated:
        base, *meta = get_args(tp)
        for m in meta:
            if isinstance(m, _Scalar):
                return _scalar_codec(m)
            if isinstance(m, _BytesMarker):
                return _bytes_codec()
        return _build(base)
    if origin is list:
        return _list_codec(get_args(tp)[0])
    if origin is tuple:
        return _tuple_codec(get_args(tp))
    if origin in (typing.Union, types.UnionType):
        args = [a for a in get_args(tp) if a is not type(None)]
        if len(args) != 1 or len(get_args(tp)) != 2:
            raise TypeError(f"only `T | None` unions are on the wire, not {tp}")
        return _option_codec(args[0])
    if tp is bool:
        return _bool_codec()
    if isinstance(tp, type):
        if issubclass(tp, str):
            return _str_codec(tp)
        if issubclass(tp, enum.IntEnum):
            return _enum_codec(tp)
        if issubclass(tp, Tagged) and tp.__dict__.get("variants"):
            return _tagged_codec(tp)
        if dataclasses.is_dataclass(tp):
            return _dataclass_codec(tp)
    raise TypeError(f"no wire layout for {tp!r}")


def _codecs(tp: Any) -> None:
    enc, dec = _build(tp)
    _encoders[tp] = enc
    _decoders[tp] = dec


def encoder_for(tp: Any) -> Encoder:
    """The compiled encoder of type ``tp`` (cached)."""
    enc = _encoders.get(tp)
    if enc is None:
        _codecs(tp)
        enc = _encoders[tp]
    return enc


def decoder_for(tp: Any) -> Decoder:
    """The compiled decoder of type ``tp`` (cached)."""
    dec = _decoders.get(tp)
    if dec is None:
        _codecs(tp)
        dec = _decoders[tp]
    return dec
