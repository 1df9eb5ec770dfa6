"""The Python codec against the golden vectors that the Rust suite pins.

Both directions: decoding each ``.bin`` gives the values of its ``.json``,
and encoding those values gives the ``.bin`` byte for byte.
"""

from __future__ import annotations

import json

import pytest
from conftest import VECTORS, vector_names

from detrive_sim.protocol import codec, decode_any, encode, from_json, peek_kind, to_json


def load(name: str) -> tuple[bytes, dict]:
    return (VECTORS / f"{name}.bin").read_bytes(), json.loads((VECTORS / f"{name}.json").read_text())


def test_there_is_a_vector_for_every_message_kind() -> None:
    kinds = {peek_kind((VECTORS / f"{n}.bin").read_bytes()) for n in vector_names()}
    assert kinds == set(codec.TYPES)


@pytest.mark.parametrize("name", vector_names())
def test_decoding_gives_the_pinned_values(name: str) -> None:
    payload, values = load(name)
    msg = decode_any(payload)
    assert msg == from_json(type(msg), values)
    assert json.loads(json.dumps(to_json(msg))) == values or _close(to_json(msg), values)


@pytest.mark.parametrize("name", vector_names())
def test_encoding_gives_the_pinned_bytes(name: str) -> None:
    payload, values = load(name)
    cls = codec.TYPES[peek_kind(payload)]
    assert encode(from_json(cls, values)) == payload


def _close(a: object, b: object) -> bool:
    """JSON equality where floats decoded from f32 fields equal their printed form once rounded."""
    from detrive_sim.protocol.wire import to_f32

    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, float) and isinstance(b, int | float):
        return a == b or a == to_f32(b)
    return a == b
