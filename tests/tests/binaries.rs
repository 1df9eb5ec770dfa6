//! The `detrive` binary as a user runs it: without any environment set up.

use std::process::Command;

use anyhow::{Context, Result, anyhow};
use detrive_tests::{binary, python, repo_root};

fn detrive() -> Result<Command> {
    let mut cmd = Command::new(binary("detrive").map_err(|e| anyhow!(e))?);
    // The rpath alone must find libtorch.
    cmd.env_remove("LD_LIBRARY_PATH").env_remove("LIBTORCH");
    Ok(cmd)
}

#[test]
fn doctor_runs_libtorch_without_any_library_path() -> Result<()> {
    let out = detrive()?.arg("doctor").output()?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "doctor failed: {stderr}");
    let report: serde_json::Value = serde_json::from_slice(&out.stdout)?;
    assert_eq!(report["conv_checksum"], report["conv_expected"]);
    assert_eq!(report["protocol_version"], 1);
    Ok(())
}

#[test]
fn inspect_prints_a_golden_vector() -> Result<()> {
    let vector = repo_root().join("protocol/tests/vectors/action.bin");
    let out = detrive()?.arg("inspect").arg(&vector).output()?;
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout)?;
    assert_eq!(json["Action"]["agent"], "detrive-compact.2");
    assert_eq!(json["Action"]["header"]["step"], 247);
    Ok(())
}

#[test]
fn inspect_explains_a_bad_file_and_fails() -> Result<()> {
    let dir = tempdir()?;
    let path = dir.join("garbage.bin");
    std::fs::write(&path, b"hello, world")?;
    let out = detrive()?.arg("inspect").arg(&path).output()?;
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("not a Detrive message"), "{stderr}");
    Ok(())
}

/// A payload written by the Python mirror at run time (not a golden vector)
/// reads back in Rust with the same values.
#[test]
fn python_encoded_payload_decodes_in_rust() -> Result<()> {
    let dir = tempdir()?;
    let path = dir.join("frame.bin");
    let script = r#"
import sys
import numpy as np
from detrive_sim import protocol as p
h = p.Header("py-world", "car-3", episode=2, step=1001, sim_time_s=50.05, wall_time_ns=17)
pixels = (np.arange(8 * 6 * 3) % 251).astype(np.uint8).reshape(6, 8, 3)
frame = p.CameraFrame(h, p.SensorId("front"), p.ImageFormat.packed(8, 6, p.Encoding.RGB8),
                      p.Intrinsics.from_hfov(8, 6, 1.5), p.Pose3.identity(), pixels)
open(sys.argv[1], "wb").write(p.encode(frame))
"#;
    let status = Command::new(python().map_err(|e| anyhow!(e))?)
        .args(["-c", script])
        .arg(&path)
        .current_dir(repo_root().join("sim_adapters"))
        .status()
        .context("running the Python mirror")?;
    assert!(status.success());
    let out = detrive()?.arg("inspect").arg(&path).output()?;
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout)?;
    let frame = &json["CameraFrame"];
    assert_eq!(frame["header"]["vehicle"], "car-3");
    assert_eq!(frame["header"]["step"], 1001);
    assert_eq!(frame["format"]["width"], 8);
    let data: Vec<u64> = serde_json::from_value(frame["data"].clone())?;
    assert_eq!(data.len(), 8 * 6 * 3);
    assert!(data.iter().enumerate().all(|(i, &b)| b == (i as u64) % 251));
    Ok(())
}

fn tempdir() -> Result<std::path::PathBuf> {
    let dir = std::env::temp_dir().join(format!(
        "detrive-test-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)?
            .as_nanos()
    ));
    std::fs::create_dir_all(&dir)?;
    Ok(dir)
}
