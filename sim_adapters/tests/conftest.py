"""Shared fixtures: where the golden vectors and PROTOCOL.md live."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
VECTORS = REPO / "protocol" / "tests" / "vectors"


def vector_names() -> list[str]:
    return sorted(p.stem for p in VECTORS.glob("*.bin"))


@pytest.fixture(scope="session")
def key_table() -> dict:
    return json.loads((VECTORS / "keys.json").read_text())
