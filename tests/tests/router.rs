//! Through a router: `detrive router`, the fake simulator and `detrive
//! serve` both in client mode connected only to it, lockstep exact.

use std::process::Command;
use std::time::Duration;

use anyhow::{Result, anyhow};
use detrive_tests::{Proc, agent, applied, binary, exact_lockstep, fake_client, free_port};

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
    let sim = fake_client(
        &[
            "--mode".as_ref(),
            "client".as_ref(),
            "--connect".as_ref(),
            endpoint.as_ref(),
        ],
        &[
            "--world",
            "routed",
            "--vehicles",
            "8",
            "--steps",
            "100",
            "--expect",
            "echo-step",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    // The agent helper connects to `port`: the router, here in client mode.
    let served = agent(
        port,
        &["--world", "routed", "--exit-with-world", "--mode", "client"],
    )
    .map_err(|e| anyhow!(e))?;
    let summary = exact_lockstep(sim, served).map_err(|e| anyhow!(e));
    router.kill();
    assert_eq!(applied(&summary?), 800);
    Ok(())
}
