"""The Python codec against the golden vectors that the Rust suite pins.

Both directions: decoding each ``.bin`` gives the values of its ``.json``,
and encoding those values gives the ``.bin`` byte for byte.
"""

from __future__ import annotations

import json

import pytest
from conftest import VECTORS, assert_compiled_reads_as_reference, vector_names

from detrive_sim.protocol import codec, decode_any, encode, from_json, peek_kind, to_json, wire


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


@pytest.mark.parametrize("name", vector_names())
def test_the_compiled_codec_is_the_reference_codec(name: str) -> None:
    """The generated fast path decodes and encodes every vector by itself (no
    fallback) to the same values and bytes as the field-by-field codec."""
    payload, _ = load(name)
    cls = codec.TYPES[peek_kind(payload)]
    ref_enc, ref_dec = wire.reference_codec(cls)
    fast_enc, fast_dec = wire.compiled_codec(cls)
    body = memoryview(payload)
    msg, end = fast_dec(body, codec.PREAMBLE_LEN)
    assert (msg, end) == ref_dec(body, codec.PREAMBLE_LEN)
    assert end == len(payload)
    fast, ref = [], []
    fast_enc(msg, fast)
    ref_enc(msg, ref)
    assert b"".join(fast) == b"".join(ref) == payload[codec.PREAMBLE_LEN :]


@pytest.mark.parametrize("name", vector_names())
def test_the_compiled_decoder_refuses_every_changed_byte_the_reference_refuses(name: str) -> None:
    """Every byte of the vector's body set to 0, 0xff, its value plus one and
    with its low bit flipped: the fast path agrees with the reference each time."""
    payload, _ = load(name)
    for at in range(codec.PREAMBLE_LEN, len(payload)):
        for value in {0, 0xFF, (payload[at] + 1) & 0xFF, payload[at] ^ 1}:
            changed = bytearray(payload)
            changed[at] = value
            assert_compiled_reads_as_reference(bytes(changed))


def test_the_compiled_encoder_packs_runs_of_numbers_in_one_call() -> None:
    """A CameraFrame's header numbers, format, intrinsics and pose are one
    struct: the generated source holds one pack between the sensor id and the pixels."""
    source = wire.compiled_codec(codec.TYPES[codec.MessageKind.CAMERA_FRAME])[0].source
    assert source.count(".pack(") == 2  # the header's numbers, then format + intrinsics + pose
    assert "value.ego_from_camera.rotation_xyzw" in source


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
