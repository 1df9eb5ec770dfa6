"""Property tests of what a remote peer can send the Python side: payloads
(the simulator decodes actions, agents decode sensors) and keys.

Hypothesis generates the inputs: any bytes, mutations of the golden vectors,
any text, and well-formed messages. The properties: decoding raises a
``CodecError`` or returns a message that encodes back to the same bytes (the
encoding is canonical, as the Rust fuzz target checks for the Rust decoder);
well-formed messages survive the round trip; a parsed key is the key its
parts build. The runs are seeded (``derandomize``), so CI sees the same
inputs every time.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from conftest import VECTORS, assert_compiled_reads_as_reference, vector_names
from hypothesis import HealthCheck, find, given, settings
from hypothesis import strategies as st

from detrive_sim import protocol as p
from detrive_sim.protocol import codec, keys, wire

PROFILE = settings(
    max_examples=2000,
    derandomize=True,
    database=None,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)
GOLDEN = [(VECTORS / f"{name}.bin").read_bytes() for name in vector_names()]


def decodes_canonically_or_refuses(payload: bytes) -> None:
    try:
        msg = p.decode_any(payload)
    except p.CodecError:
        return
    assert p.encode(msg) == payload


@PROFILE
@given(st.binary(max_size=512))
def test_any_bytes_are_refused_or_canonical(payload: bytes) -> None:
    decodes_canonically_or_refuses(payload)


@st.composite
def mutated_vectors(draw: st.DrawFn) -> bytes:
    data = bytearray(draw(st.sampled_from(GOLDEN)))
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["flip", "set", "insert", "delete", "truncate"]))
        at = draw(st.integers(0, max(0, len(data) - 1)))
        if op == "flip" and data:
            data[at] ^= 1 << draw(st.integers(0, 7))
        elif op == "set" and data:
            data[at] = draw(st.integers(0, 255))
        elif op == "insert":
            data[at:at] = draw(st.binary(min_size=1, max_size=8))
        elif op == "delete" and data:
            del data[at]
        elif op == "truncate":
            del data[at:]
    return bytes(data)


@PROFILE
@given(mutated_vectors())
def test_mutated_golden_payloads_are_refused_or_canonical(payload: bytes) -> None:
    decodes_canonically_or_refuses(payload)


@PROFILE
@given(mutated_vectors())
def test_the_compiled_decoder_reads_mutated_payloads_as_the_reference(payload: bytes) -> None:
    assert_compiled_reads_as_reference(payload)


ids = st.text(
    alphabet=st.characters(
        blacklist_categories=["Cc", "Cs", "Zs", "Zl", "Zp"], blacklist_characters="/*$#?@"
    ),
    min_size=1,
    max_size=24,
).filter(lambda s: not any(ch.isspace() for ch in s) and len(s.encode()) <= 128)
finite = st.floats(allow_nan=False, allow_infinity=False, width=32)
unit = st.floats(0.0, 1.0, width=32)


@st.composite
def headers(draw: st.DrawFn) -> p.Header:
    return p.Header(
        p.WorldId(draw(ids)),
        p.VehicleId(draw(ids)),
        draw(st.integers(0, 2**64 - 1)),
        draw(st.integers(0, 2**64 - 1)),
        draw(st.floats(allow_nan=False, allow_infinity=False)),
        draw(st.integers(0, 2**64 - 1)),
    )


@st.composite
def actions(draw: st.DrawFn) -> p.Action:
    return p.Action(
        draw(headers()),
        p.AgentId(draw(ids)),
        p.Controls(draw(st.floats(-1.0, 1.0, width=32)), draw(unit), draw(unit)),
        draw(st.lists(st.tuples(finite, finite), max_size=6)),
    )


@st.composite
def routes(draw: st.DrawFn) -> p.Route:
    return p.Route(
        draw(headers()), draw(st.sampled_from(list(p.NavCommand))), (draw(finite), draw(finite)), None
    )


@PROFILE
@given(st.one_of(actions(), routes(), headers().map(lambda h: p.Speed(h, 3.5))))
def test_well_formed_messages_round_trip(msg: object) -> None:
    payload = p.encode(msg)
    back = p.decode(payload, type(msg))
    assert p.encode(back) == payload
    fast, ref = [], []
    wire.compiled_codec(type(msg))[0](msg, fast)
    wire.reference_codec(type(msg))[0](msg, ref)
    assert b"".join(fast) == b"".join(ref) == payload[codec.PREAMBLE_LEN :]
    assert b"".join(p.encode_parts(msg)) == payload
    if isinstance(msg, p.Action):
        assert back.header == msg.header
        assert back.agent == msg.agent
        assert back.controls == msg.controls
        assert [tuple(w) for w in back.waypoints_in_ego_m] == [tuple(w) for w in msg.waypoints_in_ego_m]


def test_encode_parts_leaves_a_frames_pixels_in_the_callers_array() -> None:
    """The parts the native runtime copies from: the pixels a view of the
    frame's own array (copied once, by whoever sends them), the small
    fields around them joined."""
    h = p.Header(p.WorldId("w"), p.VehicleId("v"), 0, 0, 0.0, 0)
    fmt = p.ImageFormat.packed(64, 32, p.Encoding.RGB8)
    pixels = np.arange(64 * 32 * 3, dtype=np.uint8).reshape(32, 64, 3)
    frame = p.CameraFrame(
        h, p.SensorId("front"), fmt, p.Intrinsics.from_hfov(64, 32, 1.7), p.Pose3.identity(), pixels
    )
    parts = p.encode_parts(frame)
    assert [type(part) for part in parts] == [bytes, memoryview]
    assert np.shares_memory(np.frombuffer(parts[1], np.uint8), pixels)
    assert b"".join(parts) == p.encode(frame)
    assert [type(part) for part in p.encode_parts(p.Speed(h, 1.0))] == [bytes]


def test_non_finite_values_are_never_sent() -> None:
    h = p.Header(p.WorldId("w"), p.VehicleId("v"), 0, 0, 0.0, 0)
    for bad in (math.nan, math.inf):
        try:
            p.encode(p.Speed(h, bad))
        except p.CodecError:
            continue
        raise AssertionError(f"a speed of {bad} was encoded")


def rebuilt(parsed: keys.ParsedKey) -> str:
    w, v = parsed.world, parsed.vehicle
    simple = {
        "world_info": lambda: keys.world_info(w),
        "world_presence": lambda: keys.world_presence(w),
        "vehicle_presence": lambda: keys.vehicle_presence(w, v),
        "speed": lambda: keys.speed(w, v),
        "route": lambda: keys.route(w, v),
        "action": lambda: keys.action(w, v),
        "episode": lambda: keys.episode(w, v),
        "events": lambda: keys.events(w, v),
        "camera": lambda: keys.camera(w, v, parsed.sensor),
        "claim": lambda: keys.claim(w, v, parsed.agent),
        "holder": lambda: keys.holder(w, v, parsed.agent),
    }
    if parsed.name.startswith("privileged_"):
        return keys.privileged(w, v, parsed.name.removeprefix("privileged_"))
    return simple[parsed.name]()


topics = st.sampled_from(
    [
        "info",
        "presence",
        "speed",
        "route",
        "action",
        "episode",
        "events",
        "camera/front",
        "claim/a",
        "holder/a",
    ]
    + [f"privileged/{k}" for k in ("objects", "bev", "expert", "ego", "secret")]
)


@st.composite
def key_like(draw: st.DrawFn) -> str:
    """Near misses as well as keys: real shapes, arbitrary chunks and text."""
    chunks = draw(st.lists(st.one_of(ids, st.sampled_from(["", "*", "**", "v1", "detrive"])), max_size=3))
    tail = draw(topics)
    root = draw(st.sampled_from([keys.ROOT, "detrive/v2", "detrive", ""]))
    return "/".join([root, *chunks, tail]) if draw(st.booleans()) else draw(st.text(max_size=64))


@PROFILE
@given(key_like())
def test_keys_parse_to_their_parts_or_are_refused(key: str) -> None:
    try:
        parsed = keys.parse(key)
    except keys.KeyParseError:
        return
    assert rebuilt(parsed) == key


def accepts(parse: Callable[[Any], object], value: object) -> bool:
    try:
        parse(value)
    except (p.CodecError, keys.KeyParseError):
        return False
    return True


def test_the_strategies_reach_accepted_inputs_too() -> None:
    """The properties are not only about refusals: the generators also make
    keys that parse and mutated payloads that still decode."""
    seeded = settings(database=None, derandomize=True, max_examples=5000)
    assert keys.parse(find(key_like(), lambda k: accepts(keys.parse, k), settings=seeded))
    mutated = find(mutated_vectors(), lambda b: b not in GOLDEN and accepts(p.decode_any, b), settings=seeded)
    decodes_canonically_or_refuses(mutated)
