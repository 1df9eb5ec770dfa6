//! Golden vectors: the bytes of every message type, pinned.
//!
//! `protocol/tests/vectors/<name>.bin` holds the payload and `<name>.json`
//! the values; the Python suite checks the same files. A failing vector
//! means a protocol migration (bump the version, write it up in
//! PROTOCOL.md), not a vector to update. `UPDATE_VECTORS=1 cargo test -p
//! detrive-protocol --test golden` rewrites them.

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod support;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use detrive_protocol::codec;
use detrive_protocol::keys::Key;
use detrive_protocol::messages::MessageKind;
use detrive_protocol::{AgentId, SensorId, VehicleId, WorldId};

fn vectors_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/vectors")
}

fn updating() -> bool {
    std::env::var_os("UPDATE_VECTORS").is_some_and(|v| v == "1")
}

fn pretty(json: &serde_json::Value) -> String {
    serde_json::to_string_pretty(json).unwrap() + "\n"
}

#[test]
fn message_vectors_match_the_pinned_bytes() {
    let dir = vectors_dir();
    let samples = support::all();
    if updating() {
        std::fs::create_dir_all(&dir).unwrap();
    }
    for sample in &samples {
        let bin = dir.join(format!("{}.bin", sample.name));
        let json = dir.join(format!("{}.json", sample.name));
        if updating() {
            std::fs::write(&bin, &sample.bytes).unwrap();
            std::fs::write(&json, pretty(&sample.json)).unwrap();
            continue;
        }
        let pinned = std::fs::read(&bin)
            .unwrap_or_else(|e| panic!("{}: {e} (UPDATE_VECTORS=1 writes it)", bin.display()));
        assert!(
            pinned == sample.bytes,
            "{}: encoding differs from the pinned vector; this is a protocol change",
            sample.name
        );
        let pinned_json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        assert_eq!(pinned_json, sample.json, "{}: values differ", sample.name);
        let decoded = (sample.decode)(&pinned)
            .unwrap_or_else(|e| panic!("{}: pinned vector does not decode: {e}", sample.name));
        assert_eq!(
            decoded, pinned_json,
            "{}: decoded values differ",
            sample.name
        );
    }
}

#[test]
fn every_message_kind_has_a_vector() {
    let kinds: BTreeSet<u16> = support::all()
        .iter()
        .map(|s| codec::peek_kind(&s.bytes).unwrap() as u16)
        .collect();
    let all: BTreeSet<u16> = MessageKind::ALL.iter().map(|k| *k as u16).collect();
    assert_eq!(kinds, all);
}

#[test]
fn no_stray_vector_files() {
    if updating() {
        return;
    }
    let mut expected: BTreeSet<String> = support::all()
        .iter()
        .flat_map(|s| [format!("{}.bin", s.name), format!("{}.json", s.name)])
        .collect();
    expected.insert("keys.json".into());
    let found: BTreeSet<String> = std::fs::read_dir(vectors_dir())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(
        found, expected,
        "vectors/ holds files no test checks, or misses some"
    );
}

/// The key table as the Rust `keys` module builds it, for the Python suite.
fn key_table() -> serde_json::Value {
    let world = WorldId::new("town03-val").unwrap();
    let vehicle = VehicleId::new("ego_7").unwrap();
    let agent = AgentId::new("detrive-compact.2").unwrap();
    let sensor = SensorId::new("front").unwrap();
    let keys = Key::every_family(&world, &vehicle, &sensor, &agent);
    serde_json::json!({
        "ids": { "world": world, "vehicle": vehicle, "agent": agent, "sensor": sensor },
        "keys": keys.iter().map(|key| serde_json::json!({
            "name": key.family(),
            "expr": key.expr(),
            "message": key.message().map(|m| m.name()),
        })).collect::<Vec<_>>(),
    })
}

#[test]
fn key_vector_matches_the_keys_module() {
    let path = vectors_dir().join("keys.json");
    let table = key_table();
    if updating() {
        std::fs::create_dir_all(vectors_dir()).unwrap();
        std::fs::write(&path, pretty(&table)).unwrap();
        return;
    }
    let pinned: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(
        pinned, table,
        "keys.json differs from what the keys module builds"
    );
}
