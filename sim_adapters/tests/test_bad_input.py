"""Every kind of bad payload raises a typed CodecError, never anything else."""

from __future__ import annotations

import random
import struct

import numpy as np
import pytest
from conftest import VECTORS, vector_names

from detrive_sim import protocol as p
from detrive_sim.protocol import codec


def vector(name: str) -> bytes:
    return (VECTORS / f"{name}.bin").read_bytes()


def header(step: int = 3) -> p.Header:
    return p.Header(p.WorldId("w"), p.VehicleId("ego0"), 1, step, 0.15, 0)


def frame(data: bytes, fmt: p.ImageFormat | None = None) -> p.CameraFrame:
    fmt = fmt or p.ImageFormat(3, 2, 11, p.Encoding.RGB8)
    return p.CameraFrame(
        header(), p.SensorId("front"), fmt, p.Intrinsics(100.0, 100.0, 1.5, 1.0), p.Pose3.identity(), data
    )


@pytest.mark.parametrize("name", vector_names())
def test_truncation_at_every_length(name: str) -> None:
    payload = vector(name)
    for n in range(len(payload)):
        with pytest.raises(p.TooShort if n < codec.PREAMBLE_LEN else p.Truncated):
            p.decode_any(payload[:n])


def test_trailing_bytes_are_counted() -> None:
    with pytest.raises(p.TrailingBytes, match=r"^3 unexpected bytes after a complete Action message$"):
        p.decode(vector("action") + b"\xab\xcd\xef", p.Action)


def test_garbage() -> None:
    with pytest.raises(p.BadMagic, match="not a Detrive message"):
        p.decode(b"hello, world", p.Speed)
    rng = random.Random(7)
    for _ in range(3000):
        body = bytes(rng.randrange(256) for _ in range(rng.randrange(97)))
        payload = b"DT" + struct.pack("<HH", 1, rng.randrange(12)) + body
        with pytest.raises(p.CodecError):
            p.decode_any(payload)


def test_another_version_names_both() -> None:
    payload = bytearray(vector("action"))
    payload[2:4] = struct.pack("<H", 7)
    with pytest.raises(p.UnsupportedVersion) as e:
        p.decode(payload, p.Action)
    assert (
        str(e.value) == "unsupported protocol version 7: this build speaks version 1; upgrade the older side"
    )
    assert (e.value.got, e.value.expected) == (7, 1)


def test_wrong_and_unknown_kind() -> None:
    with pytest.raises(p.WrongKind, match="expected a Speed message, got a Action message"):
        p.decode(vector("action"), p.Speed)
    payload = bytearray(vector("action"))
    payload[4:6] = struct.pack("<H", 99)
    with pytest.raises(p.UnknownKind):
        p.peek_kind(payload)


def test_oversize() -> None:
    with pytest.raises(p.TooLarge):
        p.decode(bytes(codec.MAX_MESSAGE_BYTES + 1), p.CameraFrame)
    big = np.zeros((4096, 4096, 4), dtype=np.uint8)
    with pytest.raises(p.TooLarge):
        p.encode(frame(big, p.ImageFormat.packed(4096, 4096, p.Encoding.RGBA8)))
    payload = bytearray(vector("camera_frame"))
    at = len(payload) - 22 - 8
    assert payload[at : at + 8] == struct.pack("<Q", 22)
    payload[at : at + 8] = struct.pack("<Q", 2**64 - 1)
    with pytest.raises(p.Truncated):
        p.decode(payload, p.CameraFrame)


def test_unknown_enum_tag() -> None:
    payload = bytearray(vector("route_no_gnss"))
    at = len(payload) - 1 - 8 - 4
    assert payload[at : at + 4] == struct.pack("<I", 2)
    payload[at : at + 4] = struct.pack("<I", 6)
    with pytest.raises(p.Malformed, match="6"):
        p.decode(payload, p.Route)


def test_invalid_id_on_the_wire() -> None:
    payload = vector("action").replace(b"ego_7", b"ego/7")
    with pytest.raises(p.Malformed, match="vehicle id 'ego/7' contains '/'"):
        p.decode(payload, p.Action)


def test_image_of_the_wrong_size() -> None:
    with pytest.raises(
        p.Invalid, match="data holds 21 bytes, but 3x2 with a row stride of 11 bytes needs 22"
    ):
        p.encode(frame(bytes(21)))
    with pytest.raises(p.Invalid, match="row stride of 8 bytes is shorter than one row"):
        p.encode(frame(bytes(16), p.ImageFormat(3, 2, 8, p.Encoding.RGB8)))
    payload = bytearray(vector("camera_frame"))
    at = payload.find(struct.pack("<III", 3, 2, 11))
    payload[at + 4] = 1
    with pytest.raises(p.Invalid):
        p.decode(payload, p.CameraFrame)


@pytest.mark.parametrize(("steer", "throttle", "brake"), [(1.5, 0, 0), (0, -0.1, 0), (0, 0, float("nan"))])
def test_out_of_range_controls_are_never_sent(steer: float, throttle: float, brake: float) -> None:
    with pytest.raises(p.Invalid):
        p.encode(p.Action(header(), p.AgentId("a"), p.Controls(steer, throttle, brake)))


def test_nan_speed_message() -> None:
    with pytest.raises(
        p.Invalid, match=r"^invalid Speed message: speed_mps is NaN, expected a finite number$"
    ):
        p.encode(p.Speed(header(), float("nan")))


def test_plain_strings_are_validated_as_ids_on_encode() -> None:
    bad = p.Header("w", "ego/0", 1, 3, 0.15, 0)
    with pytest.raises(p.Invalid, match="vehicle id"):
        p.encode(p.Speed(bad, 1.0))


def test_pixels_are_a_view_into_the_payload() -> None:
    pixels = np.arange(256 * 256 * 3, dtype=np.uint32).astype(np.uint8).reshape(256, 256, 3)
    fmt = p.ImageFormat.packed(256, 256, p.Encoding.RGB8)
    payload = p.encode(frame(pixels, fmt))
    decoded = p.decode(payload, p.CameraFrame)
    assert isinstance(decoded.data, memoryview)
    assert decoded.data.obj is payload
    view = decoded.pixels()
    assert np.shares_memory(view, np.frombuffer(payload, dtype=np.uint8))
    np.testing.assert_array_equal(view, pixels)


def test_strided_pixels() -> None:
    decoded = p.decode(vector("camera_frame"), p.CameraFrame)
    view = decoded.pixels()
    assert view.shape == (2, 3, 3)
    raw = bytes(decoded.data)
    assert view[1, 2].tolist() == list(raw[11 + 6 : 11 + 9])


def test_fuzz_regressions_are_errors() -> None:
    """Inputs the Rust fuzzer found: the Python decoder refuses them too."""
    regressions = sorted((VECTORS.parent / "fuzz_regressions").glob("*.bin"))
    assert regressions
    for path in regressions:
        with pytest.raises(p.CodecError):
            p.decode_any(path.read_bytes())
    with pytest.raises(p.Invalid, match="planes of"):
        p.decode_any((VECTORS.parent / "fuzz_regressions" / "bev_size_overflow.bin").read_bytes())
