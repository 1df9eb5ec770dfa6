//! The Detrive model driving the MuJoCo world over Zenoh: `python -m
//! detrive_sim.mujoco run` (real MuJoCo physics and rendering) against
//! `detrive serve --checkpoint`, lockstep, two ego vehicles.

use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::{agent, free_port, init_checkpoint, mujoco_simulator};
use serde_json::Value;

#[test]
fn a_model_drives_two_mujoco_egos_in_lockstep_every_step_answered() -> Result<()> {
    let checkpoint = init_checkpoint("compact").map_err(|e| anyhow!(e))?;
    let dir = checkpoint
        .parent()
        .map(std::path::Path::to_path_buf)
        .unwrap_or_default();
    let summary = dir.join("summary.json");
    let port = free_port()?;
    let summary_arg = summary.to_string_lossy().into_owned();
    let sim = mujoco_simulator(
        port,
        &[
            "--scenario",
            "val-town-0",
            "--vehicles",
            "2",
            "--world",
            "mj",
            "--max-steps",
            "80",
            "--deadline-ms",
            "10000",
            "--summary-json",
            &summary_arg,
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let checkpoint = checkpoint.to_string_lossy().into_owned();
    let served = agent(
        port,
        &[
            "--world",
            "mj",
            "--exit-with-world",
            "--checkpoint",
            &checkpoint,
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let sim_out = sim
        .finish(Duration::from_secs(300))
        .map_err(|e| anyhow!(e))?;
    let agent_out = served
        .finish(Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    ensure!(sim_out.success, "simulator failed:\n{}", sim_out.stderr);
    ensure!(agent_out.success, "agent failed:\n{}", agent_out.stderr);
    let summary: Value = serde_json::from_str(&std::fs::read_to_string(&summary)?)?;
    let report: Value = serde_json::from_str(&agent_out.stdout)?;
    assert_eq!(summary["steps"], 80, "{summary:#}");
    assert_eq!(
        summary["fallbacks"], 0,
        "every step of both egos got its action: {summary:#}"
    );
    assert_eq!(report["steps_served"], 160, "{report:#}");
    // Two egos of one world at the same step: one forward pass for both
    // (nearly always: a loaded machine may split a step's frames past the batch window).
    let pairs = report["batch_sizes"]["2"].as_u64().unwrap_or(0);
    assert!(
        pairs >= 70,
        "only {pairs} of 80 steps batched both egos: {report:#}"
    );
    assert_eq!(
        summary["routes"].as_array().map(Vec::len),
        Some(2),
        "{summary:#}"
    );
    Ok(())
}
