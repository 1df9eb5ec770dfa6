//! Training data from a recording: the MuJoCo expert drives with its
//! privileged keys on, `detrive record` writes the MCAP, `detrive dataset`
//! turns it into a shard, and `detrive train` learns from it with the
//! detection loss (so the boxes are there and well-formed).

use std::process::Command;
use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::{Proc, binary, free_port, python, repo_root};
use serde_json::Value;

#[test]
fn a_recorded_expert_drive_becomes_a_shard_that_trains_with_boxes() -> Result<()> {
    let dir = std::env::temp_dir().join(format!("detrive-dataset-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir)?;
    let detrive = binary("detrive").map_err(|e| anyhow!(e))?;
    let endpoint = format!("tcp/127.0.0.1:{}", free_port()?);
    let recording = dir.join("drive.mcap");
    let mut cmd = Command::new(&detrive);
    cmd.args([
        "record",
        "--listen",
        &endpoint,
        "--world",
        "ds",
        "--exit-with-world",
    ])
    .arg("--out")
    .arg(&recording);
    let mut recorder = Proc::spawn("recorder", &mut cmd).map_err(|e| anyhow!(e))?;
    recorder
        .wait_for_stderr("recording", Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    let mut cmd = Command::new(python().map_err(|e| anyhow!(e))?);
    cmd.current_dir(repo_root().join("sim_adapters"))
        .args(["-m", "detrive_sim.mujoco", "run", "--driver", "expert"])
        .args([
            "--privileged",
            "objects,expert",
            "--scenario",
            "val-straight-0",
        ])
        .args(["--world", "ds", "--connect", &endpoint, "--max-steps", "60"]);
    let sim = Proc::spawn("mujoco simulator", &mut cmd)
        .map_err(|e| anyhow!(e))?
        .finish(Duration::from_secs(180))
        .map_err(|e| anyhow!(e))?;
    ensure!(sim.success, "simulator failed:\n{}", sim.stderr);
    let rec = recorder
        .finish(Duration::from_secs(60))
        .map_err(|e| anyhow!(e))?;
    ensure!(rec.success, "recorder failed:\n{}", rec.stderr);

    let data = dir.join("data");
    let out = Command::new(&detrive)
        .arg("dataset")
        .arg("--recording")
        .arg(&recording)
        .arg("--out")
        .arg(&data)
        .output()?;
    ensure!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let reports: Value = serde_json::from_slice(&out.stdout)?;
    let report = &reports[0];
    assert_eq!(report["samples"], 30, "every 2nd of 60 steps: {report:#}");
    assert_eq!(report["boxes"], true, "{report:#}");
    assert_eq!(report["undecodable"], 0);

    // What its labels hold: the expert starts from rest and drives off.
    let described = Command::new(&detrive)
        .args(["dataset", "--json", "--describe"])
        .arg(&data)
        .output()?;
    ensure!(
        described.status.success(),
        "{}",
        String::from_utf8_lossy(&described.stderr)
    );
    let description: Value = serde_json::from_slice(&described.stdout)?;
    let all = &description["all"];
    assert_eq!(all["samples"], 30, "{description:#}");
    assert_eq!(all["shards"], 1);
    assert_eq!(
        description["families"]["drive"], *all,
        "one family, named by the shard"
    );
    let speeds: Vec<f64> = all["speed_percentiles_mps"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_f64).collect())
        .unwrap_or_default();
    assert_eq!(speeds.len(), 5, "{all:#}");
    assert!(speeds.windows(2).all(|w| w[0] <= w[1]), "{speeds:?}");
    assert!(
        speeds[0] < 0.5 && speeds[4] > 1.0,
        "from rest, then moving: {speeds:?}"
    );
    let still = all["still"].as_f64().unwrap_or(-1.0);
    assert!(still > 0.0 && still < 0.5, "{all:#}");
    assert!(
        all["pedestrian_in_view"].is_f64(),
        "the boxes were recorded: {all:#}"
    );
    let table = Command::new(&detrive)
        .args(["dataset", "--describe"])
        .arg(&data)
        .output()?;
    let table = String::from_utf8_lossy(&table.stdout);
    ensure!(
        table.lines().any(|l| l.starts_with("drive "))
            && table.lines().any(|l| l.starts_with("all ")),
        "{table}"
    );
    let both = Command::new(&detrive)
        .args(["dataset", "--describe"])
        .arg(&data)
        .arg("--recording")
        .arg(&recording)
        .output()?;
    ensure!(!both.status.success(), "--describe builds nothing");

    let train = Command::new(&detrive)
        .args([
            "train",
            "--epochs",
            "1",
            "--batch",
            "8",
            "--val-fraction",
            "0",
        ])
        .args(["--detection-weight", "1", "--data"])
        .arg(&data)
        .arg("--out")
        .arg(dir.join("model"))
        .output()?;
    ensure!(
        train.status.success(),
        "{}",
        String::from_utf8_lossy(&train.stderr)
    );
    let log: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("model/train_log.json"))?)?;
    assert!(
        log["epochs"][0]["detection_loss"]
            .as_f64()
            .is_some_and(f64::is_finite)
    );

    // A missing recording is an error that names it.
    let missing = Command::new(&detrive)
        .arg("dataset")
        .arg("--recording")
        .arg(dir.join("missing.mcap"))
        .arg("--out")
        .arg(dir.join("none"))
        .output()?;
    let stderr = String::from_utf8_lossy(&missing.stderr);
    ensure!(
        !missing.status.success() && stderr.contains("missing.mcap"),
        "{stderr}"
    );
    Ok(())
}
