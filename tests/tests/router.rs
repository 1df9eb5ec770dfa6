//! Through a router: `detrive router`, the fake simulator and `detrive
//! serve` both in client mode connected only to it, lockstep exact.

use std::process::Command;
use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::{Proc, agent, binary, free_port, python, repo_root};
use serde_json::Value;

#[test]
fn lockstep_is_exact_through_a_router_with_clients_only() -> Result<()> {
    let port = free_port()?;
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let mut cmd = Command::new(binary("detrive").map_err(|e| anyhow!(e))?);
    cmd.args(["router", "--listen", &endpoint]);
    let mut router = Proc::spawn("router", &mut cmd).map_err(|e| anyhow!(e))?;
    router
        .wait_for_stderr("router up", Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    let mut cmd = Command::new(python().map_err(|e| anyhow!(e))?);
    cmd.current_dir(repo_root().join("sim_adapters")).args([
        "-m",
        "detrive_sim.fake",
        "--mode",
        "client",
        "--connect",
        &endpoint,
        "--world",
        "routed",
        "--vehicles",
        "8",
        "--steps",
        "100",
        "--expect",
        "echo-step",
    ]);
    let sim = Proc::spawn("fake simulator", &mut cmd).map_err(|e| anyhow!(e))?;
    // The agent helper connects to `port`: the router, here in client mode.
    let served = agent(
        port,
        &["--world", "routed", "--exit-with-world", "--mode", "client"],
    )
    .map_err(|e| anyhow!(e))?;
    let sim_out = sim
        .finish(Duration::from_secs(180))
        .map_err(|e| anyhow!(e))?;
    let agent_out = served
        .finish(Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    router.kill();
    ensure!(sim_out.success, "simulator failed:\n{}", sim_out.stderr);
    ensure!(agent_out.success, "agent failed:\n{}", agent_out.stderr);
    let summary: Value = serde_json::from_str(&sim_out.stdout)?;
    assert_eq!(summary["mismatches"], 0, "{summary:#}");
    assert_eq!(summary["fallbacks"], 0, "{summary:#}");
    let applied: u64 = summary["applied_by_agent"]
        .as_object()
        .map(|m| m.values().filter_map(Value::as_u64).sum())
        .unwrap_or(0);
    assert_eq!(applied, 800, "{summary:#}");
    Ok(())
}
