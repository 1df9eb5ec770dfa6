//! The Detrive model served over the bridge: `detrive serve --checkpoint`
//! against the fake simulator, every vehicle answered at every step.

use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::{agent, fake_simulator, free_port, init_checkpoint};
use serde_json::Value;

#[test]
fn a_compact_checkpoint_drives_every_step_of_four_vehicles() -> Result<()> {
    let checkpoint = init_checkpoint("compact").map_err(|e| anyhow!(e))?;

    let port = free_port()?;
    // 256x256 frames: the policy resizes them to the compact model's 128x128.
    let sim = fake_simulator(
        port,
        &[
            "--world",
            "model",
            "--vehicles",
            "4",
            "--steps",
            "40",
            "--width",
            "256",
            "--height",
            "256",
            "--deadline-ms",
            "5000",
            "--require-all",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let checkpoint = checkpoint.to_string_lossy().into_owned();
    let agent = agent(
        port,
        &[
            "--world",
            "model",
            "--exit-with-world",
            "--checkpoint",
            &checkpoint,
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let sim_out = sim
        .finish(Duration::from_secs(240))
        .map_err(|e| anyhow!(e))?;
    let agent_out = agent
        .finish(Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    ensure!(
        sim_out.success,
        "simulator failed:\n{}\n{}",
        sim_out.stdout,
        sim_out.stderr
    );
    ensure!(agent_out.success, "agent failed:\n{}", agent_out.stderr);
    let sim: Value = serde_json::from_str(&sim_out.stdout)?;
    let served: Value = serde_json::from_str(&agent_out.stdout)?;
    assert_eq!(sim["applied"], 160, "{sim:#}");
    assert_eq!(sim["missed_deadlines"], 0, "{sim:#}");
    assert_eq!(sim["stale"], 0, "{sim:#}");
    assert_eq!(served["steps_served"], 160, "{served:#}");
    assert_eq!(served["policy"], "model:compact", "{served:#}");
    assert!(
        agent_out.stderr.contains("model compact from"),
        "{}",
        agent_out.stderr
    );
    Ok(())
}
