"""Python keys against the key table the Rust ``keys`` module wrote."""

from __future__ import annotations

import pytest

from detrive_sim.protocol import AgentId, IdError, SensorId, VehicleId, WorldId, keys


def build(name: str, ids: dict) -> str:
    w, v = ids["world"], ids["vehicle"]
    if name == "world_info":
        return keys.world_info(w)
    if name == "world_presence":
        return keys.world_presence(w)
    if name in ("claim", "holder"):
        return getattr(keys, name)(w, v, ids["agent"])
    if name == "camera":
        return keys.camera(w, v, ids["sensor"])
    if name.startswith("privileged_"):
        return keys.privileged(w, v, name.removeprefix("privileged_"))
    return getattr(keys, name)(w, v)


def test_every_key_matches_rust(key_table: dict) -> None:
    assert len(key_table["keys"]) == 15
    for entry in key_table["keys"]:
        expr = build(entry["name"], key_table["ids"])
        assert expr == entry["expr"]
        parsed = keys.parse(expr)
        assert parsed.name == entry["name"]
        assert parsed.message == entry["message"]
        assert parsed.world == key_table["ids"]["world"]


def test_a_vehicle_named_like_a_topic_does_not_collide() -> None:
    assert keys.parse(keys.speed("w", "info")).name == "speed"
    assert keys.parse("detrive/v1/w/info").name == "world_info"


@pytest.mark.parametrize(
    "key",
    [
        "detrive/v2/w/info",
        "detrive/v1/w/nope",
        "detrive/v1/w/v/privileged/secrets",
        "detrive/v1/w/*/speed",
        "detrive/v1//v/speed",
    ],
)
def test_foreign_and_malformed_keys_are_rejected(key: str) -> None:
    with pytest.raises(keys.KeyParseError):
        keys.parse(key)


def test_patterns() -> None:
    w, v = WorldId("town01"), VehicleId("ego0")
    assert keys.Pattern().cameras() == "detrive/v1/*/*/camera/*"
    assert keys.Pattern(w).speed() == "detrive/v1/town01/*/speed"
    assert keys.Pattern(w, v).claims() == "detrive/v1/town01/ego0/claim/*"
    assert keys.Pattern(w, v).holders() == "detrive/v1/town01/ego0/holder/*"
    assert keys.Pattern().world_presence() == "detrive/v1/*/presence"


@pytest.mark.parametrize("bad", ["a/b", "a*", "$x", "a#b", "why?", "a b", "tab\t", "", "@admin", "x" * 129])
def test_ids_reject_what_would_change_a_key(bad: str) -> None:
    for cls in (WorldId, VehicleId, AgentId, SensorId):
        with pytest.raises(IdError):
            cls(bad)


def test_id_error_names_the_id_and_the_character() -> None:
    with pytest.raises(IdError, match=r"vehicle id 'ego/1' contains '/'"):
        VehicleId("ego/1")
