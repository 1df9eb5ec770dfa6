//! PROTOCOL.md says what the code does: its key table is the one the `keys`
//! module builds, and its worked example is the pinned `speed.bin`.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::collections::BTreeSet;
use std::path::Path;

use detrive_protocol::keys::Key;
use detrive_protocol::{AgentId, SensorId, VehicleId, WorldId};

fn protocol_md() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../PROTOCOL.md");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn between<'a>(text: &'a str, marker: &str) -> &'a str {
    let start = format!("<!-- {marker}:start -->");
    let end = format!("<!-- {marker}:end -->");
    let from = text.find(&start).expect("start marker") + start.len();
    let to = text.find(&end).expect("end marker");
    &text[from..to]
}

/// Every key family, built with placeholder ids and turned back into its template.
fn built_table() -> BTreeSet<(String, String)> {
    let keys = Key::every_family(
        &WorldId::new("WORLD").unwrap(),
        &VehicleId::new("VEHICLE").unwrap(),
        &SensorId::new("SENSOR").unwrap(),
        &AgentId::new("AGENT").unwrap(),
    );
    keys.iter()
        .map(|key| {
            let template = key
                .expr()
                .replace("WORLD", "<world>")
                .replace("VEHICLE", "<vehicle>")
                .replace("SENSOR", "<sensor>")
                .replace("AGENT", "<agent>");
            let message = key.message().map_or("liveliness", |m| m.name()).to_owned();
            (template, message)
        })
        .collect()
}

#[test]
fn key_table_matches_the_keys_module() {
    let doc = protocol_md();
    let documented: BTreeSet<(String, String)> = between(&doc, "key-table")
        .lines()
        .filter(|l| l.starts_with("| `"))
        .map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            (
                cells[1].trim_matches('`').to_owned(),
                cells[2].trim_matches('`').to_owned(),
            )
        })
        .collect();
    assert_eq!(documented, built_table());
}

#[test]
fn worked_example_is_the_pinned_speed_vector() {
    let doc = protocol_md();
    let hex: Vec<u8> = between(&doc, "speed-hex")
        .split_whitespace()
        .filter(|t| t.len() == 2)
        .map(|t| u8::from_str_radix(t, 16).expect("hex byte"))
        .collect();
    let pinned =
        std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/vectors/speed.bin"))
            .expect("speed.bin");
    assert_eq!(hex, pinned);
}
