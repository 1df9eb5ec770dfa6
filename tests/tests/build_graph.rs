#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The test build reuses the release build's dependencies.
//!
//! `make setup` builds the workspace (`cargo build --release --workspace`)
//! and `make test` then builds the tests (`cargo test --release
//! --workspace`). Cargo compiles a dependency again when anything that goes
//! into its fingerprint differs between the two: its features, its profile
//! or any dependency's. Dev-dependencies take part in the test build's
//! feature resolution only, so one that turns on a feature of a crate deep
//! in the graph (criterion, through regex, turned on two regex-automata
//! features under tracing-subscriber and Zenoh) makes the test build compile
//! Zenoh and everything above it a second time: minutes of CI on two cores.
//!
//! Both builds' unit graphs (`cargo --unit-graph`, unstable: enabled with
//! RUSTC_BOOTSTRAP=1, nothing is compiled) are compared here: every unit
//! that both builds need must be the same unit, its features, profile and
//! dependencies, recursively. The fix when this fails is to ask for the
//! listed features in a normal dependency (the workspace Cargo.toml's
//! `regex-automata` entry is the example).

use std::collections::{BTreeSet, HashMap};
use std::hash::{DefaultHasher, Hash, Hasher};
use std::process::Command;

use detrive_tests::repo_root;
use serde_json::Value;

/// The unit graph of `cargo <args> --unit-graph` for the workspace.
fn unit_graph(args: &[&str]) -> Value {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(args)
        .args(["--unit-graph", "-Z", "unstable-options"])
        .env("RUSTC_BOOTSTRAP", "1")
        .current_dir(repo_root())
        .output()
        .expect("running cargo");
    assert!(
        out.status.success(),
        "cargo {args:?} --unit-graph failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("cargo printed a unit graph")
}

/// What names a unit across the two builds: package, target, mode and
/// platform (a crate built for the host and for the target is two units).
fn identity(unit: &Value) -> String {
    format!(
        "{} {} {} {} {}",
        unit["pkg_id"].as_str().unwrap(),
        unit["target"]["name"].as_str().unwrap(),
        unit["target"]["kind"],
        unit["mode"].as_str().unwrap(),
        unit["platform"],
    )
}

/// What decides whether cargo reuses a unit: its identity, features and
/// profile (the profile's name aside: `bench` and `test` inherit `release`
/// and share its artifacts) and the same of every dependency, recursively;
/// hashed, a dependency by its own hash.
fn fingerprints(graph: &Value) -> Vec<u64> {
    fn of(i: usize, units: &[Value], memo: &mut HashMap<usize, u64>) -> u64 {
        if let Some(&f) = memo.get(&i) {
            return f;
        }
        let unit = &units[i];
        let mut profile = unit["profile"].clone();
        profile.as_object_mut().unwrap().remove("name");
        let mut deps: Vec<u64> = unit["dependencies"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| of(d["index"].as_u64().unwrap() as usize, units, memo))
            .collect();
        deps.sort_unstable();
        let mut h = DefaultHasher::new();
        (
            identity(unit),
            unit["features"].to_string(),
            profile.to_string(),
            deps,
        )
            .hash(&mut h);
        let f = h.finish();
        memo.insert(i, f);
        f
    }
    let units = graph["units"].as_array().unwrap();
    let mut memo = HashMap::new();
    (0..units.len()).map(|i| of(i, units, &mut memo)).collect()
}

#[test]
fn the_test_build_needs_no_dependency_the_release_build_compiled_differently() {
    let release = unit_graph(&["build", "--release", "--workspace"]);
    let test = unit_graph(&["test", "--release", "--workspace", "--no-run"]);
    let release_units = release["units"].as_array().unwrap();
    let test_units = test["units"].as_array().unwrap();
    assert!(
        release_units.len() > 100 && test_units.len() > release_units.len(),
        "unexpected graphs: {} release units, {} test units",
        release_units.len(),
        test_units.len()
    );
    let in_release: BTreeSet<String> = release_units.iter().map(identity).collect();
    let release_fingerprints: BTreeSet<u64> = fingerprints(&release).into_iter().collect();
    let mut shared = 0;
    let mut differ = Vec::new();
    for (unit, fingerprint) in test_units.iter().zip(fingerprints(&test)) {
        let id = identity(unit);
        if !in_release.contains(&id) {
            continue; // a test target, or a dependency of tests only
        }
        shared += 1;
        if !release_fingerprints.contains(&fingerprint) {
            differ.push(format!("{id} (features {})", unit["features"]));
        }
    }
    assert!(shared > 100, "only {shared} units shared");
    assert!(
        differ.is_empty(),
        "the test build compiles {} of the {shared} units it shares with the release build again, \
         a feature or a dependency of theirs differing from the release build's \
         (a dev-dependency turns one on?):\n  {}",
        differ.len(),
        differ.join("\n  ")
    );
}
