//! Many vehicles in SUMO: `python -m detrive_sim.sumo run` (real SUMO
//! through libsumo, eight ego vehicles, the synthetic camera) against two
//! `detrive serve` processes that claim four vehicles each, lockstep.

use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::{agent, free_port, sumo_simulator};
use serde_json::Value;

const STEPS: u64 = 120;

#[test]
fn eight_sumo_egos_served_by_two_agents_get_every_action_at_its_own_step() -> Result<()> {
    let dir = std::env::temp_dir().join(format!("detrive-sumo-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let summary = dir.join("summary.json");
    let port = free_port()?;
    let steps = STEPS.to_string();
    let summary_arg = summary.to_string_lossy().into_owned();
    let sim = sumo_simulator(
        port,
        &[
            "--scenario",
            "sumo-val-grid3-0",
            "--vehicles",
            "8",
            "--world",
            "city",
            "--max-steps",
            &steps,
            "--deadline-ms",
            "10000",
            "--summary-json",
            &summary_arg,
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let serve = |id: &str, vehicles: &str| {
        agent(
            port,
            &[
                "--world",
                "city",
                "--exit-with-world",
                "--agent-id",
                id,
                "--vehicles",
                vehicles,
                "--policy",
                "echo-step",
            ],
        )
        .map_err(|e| anyhow!(e))
    };
    let a = serve("left", "ego0,ego1,ego2,ego3")?;
    let b = serve("right", "ego4,ego5,ego6,ego7")?;
    let sim_out = sim
        .finish(Duration::from_secs(600))
        .map_err(|e| anyhow!(e))?;
    let outs = [
        a.finish(Duration::from_secs(30)).map_err(|e| anyhow!(e))?,
        b.finish(Duration::from_secs(30)).map_err(|e| anyhow!(e))?,
    ];
    ensure!(sim_out.success, "simulator failed:\n{}", sim_out.stderr);
    for out in &outs {
        ensure!(out.success, "agent failed:\n{}", out.stderr);
    }
    let summary: Value = serde_json::from_str(&std::fs::read_to_string(&summary)?)?;
    assert_eq!(summary["steps"], STEPS, "{summary:#}");
    // Every step of every ego: the action of that step, from the agent holding it.
    assert_eq!(summary["fallbacks"], 0, "{summary:#}");
    assert_eq!(summary["step_mismatches"], 0, "{summary:#}");
    assert_eq!(
        summary["applied_by_agent"]["left"],
        4 * STEPS,
        "{summary:#}"
    );
    assert_eq!(
        summary["applied_by_agent"]["right"],
        4 * STEPS,
        "{summary:#}"
    );
    let rejected = summary["rejected_actions"]
        .as_object()
        .ok_or_else(|| anyhow!("no rejected_actions: {summary:#}"))?;
    assert_eq!(rejected.len(), 8, "{summary:#}");
    assert!(rejected.values().all(|n| n == 0), "{summary:#}");
    for out in &outs {
        let report: Value = serde_json::from_str(&out.stdout)?;
        assert_eq!(report["steps_served"], 4 * STEPS, "{report:#}");
    }
    assert_eq!(
        summary["routes"].as_array().map(Vec::len),
        Some(8),
        "{summary:#}"
    );
    Ok(())
}
