"""PROTOCOL.md against the Python mirror: the key table and the worked example."""

from __future__ import annotations

import re

from conftest import REPO, VECTORS

from detrive_sim.protocol import keys

DOC = (REPO / "PROTOCOL.md").read_text()


def between(marker: str) -> str:
    return DOC.split(f"<!-- {marker}:start -->")[1].split(f"<!-- {marker}:end -->")[0]


def test_key_table_matches_the_keys_module() -> None:
    documented = set()
    for line in between("key-table").splitlines():
        if line.startswith("| `"):
            cells = [c.strip().strip("`") for c in line.split("|")]
            documented.add((cells[1], cells[2]))
    ids = {"world": "WORLD", "vehicle": "VEHICLE", "sensor": "SENSOR", "agent": "AGENT"}
    built = set()
    for expr in [
        keys.world_info("WORLD"),
        keys.world_presence("WORLD"),
        keys.vehicle_presence("WORLD", "VEHICLE"),
        keys.claim("WORLD", "VEHICLE", "AGENT"),
        keys.holder("WORLD", "VEHICLE", "AGENT"),
        keys.camera("WORLD", "VEHICLE", "SENSOR"),
        keys.speed("WORLD", "VEHICLE"),
        keys.route("WORLD", "VEHICLE"),
        keys.action("WORLD", "VEHICLE"),
        keys.episode("WORLD", "VEHICLE"),
        keys.events("WORLD", "VEHICLE"),
        *(keys.privileged("WORLD", "VEHICLE", k) for k in keys.PRIVILEGED),
    ]:
        template = expr
        for name, placeholder in ids.items():
            template = template.replace(placeholder, f"<{name}>")
        built.add((template, keys.parse(expr).message or "liveliness"))
    assert documented == built


def test_worked_example_is_the_pinned_speed_vector() -> None:
    hex_bytes = bytes(int(t, 16) for t in re.findall(r"\b[0-9a-f]{2}\b", between("speed-hex")))
    assert hex_bytes == (VECTORS / "speed.bin").read_bytes()
