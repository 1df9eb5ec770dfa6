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
    "compiled_codec",
    "decoder_for",
    "encoder_for",
    "reference_codec",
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


class _Registry:
    """The codec of each type, built once on first use. ``compiled``: whether
    dataclasses get the compiled fast paths (below) or only the field-by-field
    codec that defines the layout (the reference the tests compare with)."""

    def __init__(self, *, compiled: bool) -> None:
        self.compiled = compiled
        self._codecs: dict[Any, tuple[Encoder, Decoder]] = {}

    def codec(self, tp: Any) -> tuple[Encoder, Decoder]:
        pair = self._codecs.get(tp)
        if pair is None:
            pair = self._codecs[tp] = _build(tp, self)
        return pair

    def encoder(self, tp: Any) -> Encoder:
        return self.codec(tp)[0]

    def decoder(self, tp: Any) -> Decoder:
        return self.codec(tp)[1]


_FAST = _Registry(compiled=True)
_REFERENCE = _Registry(compiled=False)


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


_ID_CACHE_SIZE = 4096
"""How many decoded ids of each id class are remembered (then forgotten at once)."""


def _str_codec(cls: type) -> tuple[Encoder, Decoder]:
    # The same few ids (world, vehicle, sensor, agent) arrive in every
    # message: an id class remembers the ids it has decoded and validated,
    # keyed by their bytes, instead of checking each character again.
    known: dict[bytes, Any] | None = None if cls is str else {}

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
        raw = bytes(buf[pos : pos + n])
        if known is not None and (value := known.get(raw)) is not None:
            return value, pos + n
        try:
            text = raw.decode()
        except UnicodeDecodeError as e:
            raise LayoutError(f"invalid UTF-8 in a string: {e}") from e
        if known is None:
            return text, pos + n
        # Id classes validate in their constructor; their error is the reason.
        value = cls(text)
        if len(known) >= _ID_CACHE_SIZE:
            known.clear()
        known[raw] = value
        return value, pos + n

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


def _tagged_codec(cls: type[Tagged], reg: _Registry) -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        variants = cls.variants
        try:
            tag = variants.index(type(value))
        except ValueError:
            raise LayoutError(f"{type(value).__name__} is not a variant of {cls.__name__}") from None
        out.append(_U32.pack(tag))
        reg.encoder(type(value))(value, out)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        variants = cls.variants
        _need(buf, pos, 4)
        (tag,) = _U32.unpack_from(buf, pos)
        if tag >= len(variants):
            raise LayoutError(
                f"invalid value: integer `{tag}`, expected variant index "
                f"0 <= i < {len(variants)} of {cls.__name__}"
            )
        return reg.decoder(variants[tag])(buf, pos + 4)

    return enc, dec


def _dataclass_codec(cls: type, reg: _Registry) -> tuple[Encoder, Decoder]:
    hints = typing.get_type_hints(cls, include_extras=True)
    fields = [f.name for f in dataclasses.fields(cls)]
    encs = [(name, reg.encoder(hints[name])) for name in fields]
    decs = [reg.decoder(hints[name]) for name in fields]

    def enc(value: Any, out: list) -> None:
        for name, e in encs:
            e(getattr(value, name), out)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        values = []
        for d in decs:
            v, pos = d(buf, pos)
            values.append(v)
        return cls(*values), pos

    return _with_fast_paths(cls, enc, dec) if reg.compiled else (enc, dec)


def _list_codec(item: Any, reg: _Registry) -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        e = reg.encoder(item)
        out.append(_U64.pack(len(value)))
        for v in value:
            e(v, out)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        d = reg.decoder(item)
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

    row = _scalar_row(item)
    if reg.compiled and row is not None:
        return _rows_codec(row, enc, dec)
    return enc, dec


def _tuple_codec(items: tuple[Any, ...], reg: _Registry) -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        if len(value) != len(items):
            raise LayoutError(f"expected {len(items)} items, got {len(value)}")
        for t, v in zip(items, value, strict=True):
            reg.encoder(t)(v, out)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        values = []
        for t in items:
            v, pos = reg.decoder(t)(buf, pos)
            values.append(v)
        return tuple(values), pos

    return enc, dec


def _option_codec(inner: Any, reg: _Registry) -> tuple[Encoder, Decoder]:
    def enc(value: Any, out: list) -> None:
        if value is None:
            out.append(b"\x00")
        else:
            out.append(b"\x01")
            reg.encoder(inner)(value, out)

    def dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        _need(buf, pos, 1)
        tag = buf[pos]
        if tag == 0:
            return None, pos + 1
        if tag != 1:
            raise LayoutError(f"invalid Option tag {tag}")
        return reg.decoder(inner)(buf, pos + 1)

    return enc, dec


# --- compiled fast paths ------------------------------------------------------
#
# The field-by-field codecs above define the layout. Each dataclass also gets
# an encoder and a decoder compiled from the same annotations into Python
# source, once: nested dataclasses and fixed arrays are inlined, and each run
# of adjacent fixed-width fields is packed or unpacked by one struct (a
# CameraFrame's format, intrinsics and pose: 15 numbers, one call); a list of
# fixed arrays of numbers (waypoints) is one struct per item. The
# compiled function runs first; if it raises anything at all, the
# field-by-field codec runs again from the same position and raises its
# precise error, so errors read the same whichever path found them.
# tests/test_golden.py checks, on every golden vector and every one-byte
# change of one, that the compiled path reads and writes what the
# field-by-field codec (``reference_codec``, no compiled path anywhere in it)
# does and refuses what it refuses.

_compiled: dict[type, tuple[Encoder, Decoder]] = {}


class _Source:
    """The lines of a generated function and the objects its names refer to."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.env: dict[str, Any] = {}
        self._count = 0

    def fresh(self) -> str:
        self._count += 1
        return f"_v{self._count}"

    def bind(self, value: Any) -> str:
        name = f"_g{len(self.env)}"
        self.env[name] = value
        return name

    def function(self, signature: str, owner: type) -> Callable:
        body = "\n".join("    " + line for line in self.lines) or "    pass"
        source = f"def f({signature}):\n{body}\n"
        exec(compile(source, f"<detrive wire: {owner.__name__}>", "exec"), self.env)
        fn = self.env["f"]
        fn.source = source
        return fn


def _scalar_of(tp: Any) -> _Scalar | None:
    if get_origin(tp) is Annotated:
        return next((m for m in get_args(tp)[1:] if isinstance(m, _Scalar)), None)
    return None


def _inlined(tp: Any) -> bool:
    """Whether ``tp`` is a dataclass laid out as its fields (not a tagged union)."""
    if not (isinstance(tp, type) and dataclasses.is_dataclass(tp)):
        return False
    return not (issubclass(tp, Tagged) and tp.__dict__.get("variants"))


def _unwrap(tp: Any) -> Any:
    """An ``Annotated`` type without markers of its own, as its base type."""
    while get_origin(tp) is Annotated:
        base, *meta = get_args(tp)
        if any(isinstance(m, (_Scalar, _BytesMarker)) for m in meta):
            return tp
        tp = base
    return tp


def _fields(cls: type) -> list[tuple[str, Any]]:
    hints = typing.get_type_hints(cls, include_extras=True)
    return [(f.name, hints[f.name]) for f in dataclasses.fields(cls)]


def _scalar_row(tp: Any) -> struct.Struct | None:
    """One struct for a fixed array of scalars (a ``Vec2``), or None."""
    if get_origin(tp) is not tuple:
        return None
    scalars = [_scalar_of(_unwrap(item)) for item in get_args(tp)]
    if not scalars or None in scalars:
        return None
    return struct.Struct("<" + "".join(s.fmt for s in scalars))


def _rows_codec(row: struct.Struct, enc: Encoder, dec: Decoder) -> tuple[Encoder, Decoder]:
    """A list of fixed arrays of scalars (waypoints, polygons), one struct per
    item; on any error, ``enc`` or ``dec`` (item by item) again, for its error."""

    def rows_enc(value: Any, out: list) -> None:
        out.append(_U64.pack(len(value)))
        out.extend([row.pack(*v) for v in value])

    def rows_dec(buf: memoryview, pos: int) -> tuple[Any, int]:
        (n,) = _U64.unpack_from(buf, pos)
        start = pos + 8
        end = start + n * row.size
        if end > len(buf):
            raise TruncatedError("the body ends before its last field")
        return list(row.iter_unpack(buf[start:end])), end

    return _falling_back((rows_enc, rows_dec), (enc, dec))


def _falling_back(fast: tuple[Encoder, Decoder], exact: tuple[Encoder, Decoder]) -> tuple[Encoder, Decoder]:
    """``fast``, and on any exception ``exact`` again from the same place
    (its output so far dropped), so that errors are ``exact``'s."""
    fast_enc, fast_dec = fast
    enc, dec = exact

    def encode(value: Any, out: list) -> None:
        mark = len(out)
        try:
            fast_enc(value, out)
        except Exception:
            del out[mark:]
            enc(value, out)

    def decode(buf: memoryview, pos: int) -> tuple[Any, int]:
        try:
            return fast_dec(buf, pos)
        except Exception:
            return dec(buf, pos)

    return encode, decode


class _Run:
    """Adjacent fixed-width fields on their way into one struct: their format
    codes and, per field, the expression or local name the code uses."""

    def __init__(self) -> None:
        self.codes: list[str] = []
        self.names: list[str] = []

    def add(self, code: str, name: str) -> str:
        self.codes.append(code)
        self.names.append(name)
        return name

    def take(self) -> tuple[struct.Struct, str] | None:
        """The run's struct and its names, comma-separated; the run starts again empty."""
        if not self.codes:
            return None
        run = struct.Struct("<" + "".join(self.codes)), ", ".join(self.names)
        self.codes, self.names = [], []
        return run


def _compile_encoder(cls: type) -> Encoder:
    src = _Source()
    run = _Run()

    def flush() -> None:
        if (taken := run.take()) is not None:
            packer, args = taken
            src.lines.append(f"out.append({src.bind(packer)}.pack({args}))")

    def emit(tp: Any, expr: str, inlining: frozenset) -> None:
        tp = _unwrap(tp)
        scalar = _scalar_of(tp)
        if scalar is not None:
            run.add(scalar.fmt, expr)
        elif tp is bool:
            run.add("?", expr)
        elif isinstance(tp, type) and issubclass(tp, enum.IntEnum):
            # A dict of the members' values: anything else is a KeyError.
            run.add("I", f"{src.bind({m.value: m.value for m in tp})}[{expr}]")
        elif get_origin(tp) is tuple:
            items = get_args(tp)
            names = [src.fresh() for _ in items]
            src.lines.append(f"{', '.join(names)}, = {expr}")  # the wrong length raises
            for item, name in zip(items, names, strict=True):
                emit(item, name, inlining)
        elif _inlined(tp) and tp not in inlining:
            for name, field_tp in _fields(tp):
                emit(field_tp, f"{expr}.{name}", inlining | {tp})
        else:
            flush()
            src.lines.append(f"{src.bind(_FAST.encoder(tp))}({expr}, out)")

    emit(cls, "value", frozenset())
    flush()
    return src.function("value, out", cls)


def _compile_decoder(cls: type) -> Decoder:
    src = _Source()
    run = _Run()

    def flush() -> None:
        if (taken := run.take()) is not None:
            unpacker, targets = taken
            src.lines.append(f"{targets}, = {src.bind(unpacker)}.unpack_from(buf, pos)")
            src.lines.append(f"pos += {unpacker.size}")

    def take(code: str) -> str:
        return run.add(code, src.fresh())

    def value_of(tp: Any, inlining: frozenset) -> str:
        """An expression for the value, over locals that the lines so far assign."""
        tp = _unwrap(tp)
        scalar = _scalar_of(tp)
        if scalar is not None:
            return take(scalar.fmt)
        if tp is bool:
            return f"{src.bind((False, True))}[{take('B')}]"  # a byte above 1 is an IndexError
        if isinstance(tp, type) and issubclass(tp, enum.IntEnum):
            return f"{src.bind(tuple(tp))}[{take('I')}]"
        if get_origin(tp) is tuple:
            return "(" + "".join(f"{value_of(item, inlining)}, " for item in get_args(tp)) + ")"
        if _inlined(tp) and tp not in inlining:
            fields = [value_of(field_tp, inlining | {tp}) for _, field_tp in _fields(tp)]
            return f"{src.bind(tp)}({', '.join(fields)})"
        flush()
        name = src.fresh()
        src.lines.append(f"{name}, pos = {src.bind(_FAST.decoder(tp))}(buf, pos)")
        return name

    expr = value_of(cls, frozenset())
    flush()
    src.lines.append(f"return {expr}, pos")
    return src.function("buf, pos", cls)


def _with_fast_paths(cls: type, enc: Encoder, dec: Decoder) -> tuple[Encoder, Decoder]:
    """``cls``'s compiled codec, falling back to ``enc`` and ``dec`` on any error."""
    _compiled[cls] = (_compile_encoder(cls), _compile_decoder(cls))
    return _falling_back(_compiled[cls], (enc, dec))


def _build(tp: Any, reg: _Registry) -> tuple[Encoder, Decoder]:
    origin = get_origin(tp)
    if origin is Annotated:
        base, *meta = get_args(tp)
        for m in meta:
            if isinstance(m, _Scalar):
                return _scalar_codec(m)
            if isinstance(m, _BytesMarker):
                return _bytes_codec()
        return _build(base, reg)
    if origin is list:
        return _list_codec(get_args(tp)[0], reg)
    if origin is tuple:
        return _tuple_codec(get_args(tp), reg)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in get_args(tp) if a is not type(None)]
        if len(args) != 1 or len(get_args(tp)) != 2:
            raise TypeError(f"only `T | None` unions are on the wire, not {tp}")
        return _option_codec(args[0], reg)
    if tp is bool:
        return _bool_codec()
    if isinstance(tp, type):
        if issubclass(tp, str):
            return _str_codec(tp)
        if issubclass(tp, enum.IntEnum):
            return _enum_codec(tp)
        if issubclass(tp, Tagged) and tp.__dict__.get("variants"):
            return _tagged_codec(tp, reg)
        if dataclasses.is_dataclass(tp):
            return _dataclass_codec(tp, reg)
    raise TypeError(f"no wire layout for {tp!r}")


def encoder_for(tp: Any) -> Encoder:
    """The encoder of type ``tp`` (built once, compiled where it can be)."""
    return _FAST.encoder(tp)


def decoder_for(tp: Any) -> Decoder:
    """The decoder of type ``tp`` (built once, compiled where it can be)."""
    return _FAST.decoder(tp)


def reference_codec(cls: type) -> tuple[Encoder, Decoder]:
    """The field-by-field encoder and decoder of ``cls``, all the way down
    (no compiled path anywhere in it): the layout's definition."""
    return _REFERENCE.codec(cls)


def compiled_codec(cls: type) -> tuple[Encoder, Decoder]:
    """The compiled encoder and decoder of dataclass ``cls`` alone, without
    their fallback; the generated source is their ``source`` attribute."""
    _FAST.encoder(cls)
    return _compiled[cls]
