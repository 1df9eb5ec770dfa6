//! The Rust model against its PyTorch twin (`agent/tools/twin.py`): the
//! same checkpoint and the same inputs give the same outputs within 1e-4,
//! for checkpoints written by either side, and a `.pth` state_dict of the
//! public code's layout converts and loads.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

use detrive_tests::{binary, python, repo_root};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("detrive-twin-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(command: impl std::borrow::BorrowMut<Command>) -> String {
    let mut command = command;
    let command = command.borrow_mut();
    let output = command.output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(output.status.success(), "{command:?} failed:\n{stderr}");
    stderr
}

fn twin(args: &[&str]) -> Command {
    let mut command = Command::new(python().unwrap());
    command
        .arg(repo_root().join("agent/tools/twin.py"))
        .args(args);
    command
}

fn detrive(args: &[&str]) -> Command {
    let mut command = Command::new(binary("detrive").unwrap());
    command.args(args);
    command
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Runs both sides on `checkpoint` and returns the largest difference per output.
fn compare(dir: &Path, config: &str, checkpoint: &Path) -> Vec<(String, f64)> {
    let inputs = dir.join("inputs.safetensors");
    let (rust, torch) = (dir.join("rust.safetensors"), dir.join("torch.safetensors"));
    run(twin(&[
        "inputs",
        "--config",
        config,
        "--batch",
        "3",
        "--seed",
        "5",
        "--out",
        path(&inputs),
    ]));
    let forward = [
        "--checkpoint",
        path(checkpoint),
        "--inputs",
        path(&inputs),
        "--out",
    ];
    run(detrive(&["model", "forward"]).args(forward).arg(&rust));
    run(twin(&["forward"]).args(forward).arg(&torch));
    // Compared in Python, where both files are plain safetensors.
    let script = format!(
        "import json; from safetensors.torch import load_file; \
         a, b = load_file({rust:?}), load_file({torch:?}); \
         assert a.keys() == b.keys(), (a.keys(), b.keys()); \
         assert all(a[k].shape == b[k].shape for k in a); \
         print(json.dumps({{k: (a[k].double() - b[k].double()).abs().max().item() for k in a}}))",
        rust = path(&rust),
        torch = path(&torch),
    );
    let output = Command::new(python().unwrap())
        .args(["-c", &script])
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{config}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let differences: std::collections::BTreeMap<String, f64> =
        serde_json::from_slice(&output.stdout).unwrap();
    assert!(!differences.is_empty());
    differences.into_iter().collect()
}

fn assert_close(config: &str, differences: &[(String, f64)]) {
    for (name, diff) in differences {
        assert!(*diff <= 1e-4, "{config}: {name} differs by {diff}");
    }
}

#[test]
fn compact_checkpoint_written_by_rust_gives_the_same_waypoints_in_pytorch() {
    let dir = scratch("compact");
    let checkpoint = dir.join("compact.safetensors");
    run(detrive(&[
        "model",
        "init",
        "--config",
        "compact",
        "--seed",
        "1",
        "--out",
        path(&checkpoint),
    ]));
    let differences = compare(&dir, "compact", &checkpoint);
    assert!(differences.iter().any(|(n, _)| n == "waypoints"));
    assert_close("compact", &differences);
}

#[test]
fn released_checkpoint_written_by_pytorch_gives_the_same_waypoints_in_rust() {
    let dir = scratch("released");
    let checkpoint = dir.join("released.safetensors");
    run(twin(&[
        "init",
        "--config",
        "released-ii",
        "--seed",
        "2",
        "--out",
        path(&checkpoint),
    ]));
    assert_close("released-ii", &compare(&dir, "released-ii", &checkpoint));
}

#[test]
fn cilrs_gives_the_same_controls() {
    let dir = scratch("cilrs");
    let checkpoint = dir.join("cilrs.safetensors");
    run(detrive(&[
        "model",
        "init",
        "--config",
        "cilrs",
        "--seed",
        "3",
        "--out",
        path(&checkpoint),
    ]));
    let differences = compare(&dir, "cilrs", &checkpoint);
    assert!(differences.iter().any(|(n, _)| n == "controls"));
    assert_close("cilrs", &differences);
}

/// A `.pth` as the public code saves it (a bare state_dict of `DETRIVE`,
/// here Detrive-I, wrapped the way DataParallel prefixes it) converts,
/// is recognised as Detrive-I and loads in Rust; a wrong one is refused
/// with the names that do not fit.
#[test]
fn a_pth_state_dict_converts_and_loads() {
    let dir = scratch("pth");
    let (pth, out) = (dir.join("model.pth"), dir.join("converted.safetensors"));
    let script = format!(
        "import sys, torch; sys.path.insert(0, {tools:?}); import twin; torch.manual_seed(4); \
         t = twin.Twin(twin.load_config('released-i')); \
         torch.save({{'module.' + k: v for k, v in t.net.state_dict().items()}}, {pth:?}); \
         torch.save({{'join.0.weight': torch.zeros(3, 3)}}, {bad:?})",
        tools = path(&repo_root().join("agent/tools")),
        pth = path(&pth),
        bad = path(&dir.join("bad.pth")),
    );
    run(Command::new(python().unwrap()).args(["-c", &script]));
    let convert = repo_root().join("agent/tools/convert_pth.py");
    run(Command::new(python().unwrap())
        .arg(&convert)
        .arg(&pth)
        .arg("--out")
        .arg(&out));
    let info = detrive(&["model", "info", path(&out)]).output().unwrap();
    let info: serde_json::Value = serde_json::from_slice(&info.stdout).unwrap();
    assert_eq!(info["config"], "released-i");
    assert_eq!(info["parameters"], 41_902_178);
    assert_eq!(info["metadata"]["detrive.source"], "model.pth");
    assert_close("released-i", &compare(&dir, "released-i", &out));

    let refused = Command::new(python().unwrap())
        .arg(&convert)
        .arg(dir.join("bad.pth"))
        .arg("--out")
        .arg(dir.join("bad.safetensors"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(!refused.status.success());
    assert!(
        stderr.contains("missing image_encoder") && stderr.contains("join.0.weight"),
        "{stderr}"
    );
    assert!(!dir.join("bad.safetensors").exists());
}
