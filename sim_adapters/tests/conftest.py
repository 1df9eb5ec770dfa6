"""Shared fixtures: where the golden vectors and PROTOCOL.md live; the
check that the compiled codec reads a payload as the reference codec does."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path
from types import ModuleType

import pytest

from detrive_sim import protocol as p
from detrive_sim.protocol import codec, wire

REPO = Path(__file__).resolve().parents[2]


def load_script(relative: str) -> ModuleType:
    """A script of the repository that is not in a package (``bench/report.py``,
    ``agent/tools/bench_models.py``), loaded as a module for its tests."""
    path = REPO / relative
    spec = importlib.util.spec_from_file_location(path.stem, path)
    assert spec is not None
    assert spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


VECTORS = REPO / "protocol" / "tests" / "vectors"


def vector_names() -> list[str]:
    return sorted(p.stem for p in VECTORS.glob("*.bin"))


@pytest.fixture(scope="session")
def key_table() -> dict:
    return json.loads((VECTORS / "keys.json").read_text())


def assert_compiled_reads_as_reference(payload: bytes) -> None:
    """The generated fast decoder is never more lenient than the field-by-field
    decoder (which the codec falls back to for its error), and where both
    accept a body they read the same message from it, to the same end."""
    try:
        cls = codec.TYPES[p.peek_kind(payload)]
    except p.CodecError:
        return
    ref_enc, ref_dec = wire.reference_codec(cls)
    _, fast_dec = wire.compiled_codec(cls)
    body = memoryview(payload)
    try:
        expected = ref_dec(body, codec.PREAMBLE_LEN)
    except Exception:
        expected = None
    try:
        got = fast_dec(body, codec.PREAMBLE_LEN)
    except Exception:
        got = None
    assert (got is None) == (expected is None), f"compiled {got!r}, reference {expected!r}"
    if got is not None and expected is not None:
        assert got[1] == expected[1]
        # Compared as bytes, so that a NaN read from a changed byte equals itself.
        mine: list = []
        theirs: list = []
        ref_enc(got[0], mine)
        ref_enc(expected[0], theirs)
        assert b"".join(mine) == b"".join(theirs)
