"""Messages to and from the JSON form that Rust's serde writes.

The golden vectors in ``protocol/tests/vectors/`` pair each payload with its
values in this form; it is also handy for logs and debugging. Conventions
(serde's defaults): structs are objects keyed by field name; unit enum
variants are their name as a string (``"TurnLeft"``); variants with data
are ``{"Name": {fields}}``; ``None`` is ``null``; byte strings and
fixed-size arrays are lists. ``F32`` fields are rounded to float32 on the
way in, as the wire would.
"""

from __future__ import annotations

import dataclasses
import enum
import types
import typing
from typing import Annotated, Any, get_args, get_origin

from .wire import Tagged, _BytesMarker, _Scalar, to_f32

__all__ = ["from_json", "to_json"]


def _enum_name(member: enum.IntEnum) -> str:
    return "".join(part.capitalize() for part in member.name.split("_"))


def _json_name(f: dataclasses.Field) -> str:
    return f.metadata.get("json", f.name)


def to_json(value: Any) -> Any:
    """The serde JSON value of a message or any part of one."""
    if isinstance(value, enum.IntEnum):
        return _enum_name(value)
    if isinstance(value, Tagged):
        fields = dataclasses.fields(value)  # type: ignore[arg-type]
        if not fields:
            return value.variant
        return {value.variant: {_json_name(f): to_json(getattr(value, f.name)) for f in fields}}
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {_json_name(f): to_json(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, bytes | bytearray | memoryview):
        return list(memoryview(value).cast("B"))
    if isinstance(value, list | tuple):
        return [to_json(v) for v in value]
    if isinstance(value, str):
        return str(value)
    return value


def from_json(tp: Any, value: Any) -> Any:
    """A value of type ``tp`` from its serde JSON form."""
    origin = get_origin(tp)
    if origin is Annotated:
        base, *meta = get_args(tp)
        for m in meta:
            if isinstance(m, _Scalar):
                return to_f32(value) if m.fmt == "f" else (float(value) if m.fmt == "d" else int(value))
            if isinstance(m, _BytesMarker):
                return bytes(value)
        return from_json(base, value)
    if origin is list:
        return [from_json(get_args(tp)[0], v) for v in value]
    if origin is tuple:
        return tuple(from_json(t, v) for t, v in zip(get_args(tp), value, strict=True))
    if origin in (typing.Union, types.UnionType):
        if value is None:
            return None
        (inner,) = [a for a in get_args(tp) if a is not type(None)]
        return from_json(inner, value)
    if isinstance(tp, type) and issubclass(tp, enum.IntEnum):
        by_name = {_enum_name(m): m for m in tp}
        return by_name[value]
    if isinstance(tp, type) and issubclass(tp, Tagged) and tp.__dict__.get("variants"):
        by_name = {v.variant: v for v in tp.variants}
        if isinstance(value, str):
            return by_name[value]()
        ((name, fields),) = value.items()
        return _dataclass_from_json(by_name[name], fields)
    if dataclasses.is_dataclass(tp):
        return _dataclass_from_json(tp, value)
    if isinstance(tp, type) and issubclass(tp, str):
        return tp(value)
    if tp is bool:
        return bool(value)
    raise TypeError(f"no JSON form for {tp!r}")


def _dataclass_from_json(cls: Any, value: dict) -> Any:
    hints = typing.get_type_hints(cls, include_extras=True)
    return cls(**{f.name: from_json(hints[f.name], value[_json_name(f)]) for f in dataclasses.fields(cls)})
