//! Simulator, router and agent on three hosts (network namespaces made by
//! the test, see `detrive_tests::netns`), driving the compact Detrive model
//! in lockstep: the applied action stream is the same, byte for byte, as
//! on one host peer-to-peer, over plain TCP and over mutual TLS with the
//! roster's access control. Then faults on the hosts' links: a partition
//! of the agent's link and a slow link; lockstep stays exact, and real
//! time reports the latency the slow link adds.

use std::ffi::OsStr;
use std::path::Path;
use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::netns::{Host, Hosts, ROUTER_FROM_AGENT, ROUTER_FROM_SIM};
use detrive_tests::{
    Proc, client_flags, client_of, completed, detrive, exact_lockstep, fake_command, free_port,
    init_checkpoint,
};
use serde_json::Value;

const WORLD: &str = "mh";

fn err(e: String) -> anyhow::Error {
    anyhow!(e)
}

/// The fake simulator's flags for the comparison runs: two vehicles, 40
/// steps, 128x128 frames, no wall-clock time in the headers (so that the
/// actions, which echo them, compare across runs), the action stream digested.
const SIM: &[&str] = &[
    "--world",
    WORLD,
    "--vehicles",
    "2",
    "--steps",
    "40",
    "--width",
    "128",
    "--height",
    "128",
    "--deadline-ms",
    "20000",
    "--wait-agents-s",
    "60",
    "--zero-wall-time",
    "--digest-actions",
    "--require-all",
];

/// `detrive serve` with the compact model, deterministic: the same agent id
/// (actions carry it), one thread, and every batch holds both vehicles (the
/// window outlasts any step).
fn serve_args(checkpoint: &Path) -> Vec<String> {
    [
        "serve",
        "--world",
        WORLD,
        "--exit-with-world",
        "--agent-id",
        "agent",
        "--threads",
        "1",
        "--batch-window-ms",
        "20000",
        "--report-every-s",
        "0",
        "--wait-s",
        "60",
        "--checkpoint",
    ]
    .iter()
    .map(ToString::to_string)
    .chain([checkpoint.to_string_lossy().into_owned()])
    .collect()
}

fn spawn(
    name: &str,
    hosts: Option<(&Hosts, Host)>,
    mut cmd: std::process::Command,
) -> Result<Proc> {
    match hosts {
        Some((hosts, host)) => hosts.spawn(host, name, &cmd),
        None => Proc::spawn(name, &mut cmd),
    }
    .map_err(err)
}

/// Waits for the simulator and the agent; the simulator's summary, which
/// must show every step of every vehicle applied at its own step.
fn finish(sim: Proc, agent: Proc) -> Result<Value> {
    let summary = exact_lockstep(sim, agent).map_err(err)?;
    ensure!(
        summary["applied"] == 80,
        "not every step applied: {summary:#}"
    );
    Ok(summary)
}

/// A router in the router's namespace, listening on `listen` with extra flags.
fn router(hosts: &Hosts, listen: &str, extra: &[&OsStr]) -> Result<Proc> {
    let mut cmd = detrive(&["router", "--listen", listen]).map_err(err)?;
    cmd.args(extra);
    let mut router = spawn("router", Some((hosts, Host::Router)), cmd)?;
    router
        .wait_for_stderr("router up", Duration::from_secs(30))
        .map_err(err)?;
    Ok(router)
}

fn digest(summary: &Value) -> &str {
    summary["actions_sha256"].as_str().unwrap_or("")
}

#[test]
fn three_hosts_apply_the_same_action_stream_as_one_byte_for_byte() -> Result<()> {
    let checkpoint = init_checkpoint("compact").map_err(err)?;
    let serve = serve_args(&checkpoint);
    let serve: Vec<&str> = serve.iter().map(String::as_str).collect();

    // One host, peer to peer.
    let port = free_port()?;
    let local = format!("tcp/127.0.0.1:{port}");
    let sim = spawn(
        "simulator",
        None,
        fake_command(&["--listen".as_ref(), local.as_ref()], SIM).map_err(err)?,
    )?;
    let mut cmd = detrive(&serve).map_err(err)?;
    cmd.args(["--connect", &local]);
    let agent = spawn("agent", None, cmd)?;
    let one_host = finish(sim, agent)?;

    // Three hosts, plain TCP through the router.
    let hosts = Hosts::new().map_err(err)?;
    let mut plain_router = router(&hosts, "tcp/0.0.0.0:7447", &[])?;
    let (sim_at, agent_at) = (
        format!("tcp/{ROUTER_FROM_SIM}:7447"),
        format!("tcp/{ROUTER_FROM_AGENT}:7447"),
    );
    let sim = spawn(
        "simulator",
        Some((&hosts, Host::Sim)),
        fake_command(&client_of(&sim_at), SIM).map_err(err)?,
    )?;
    let mut cmd = detrive(&serve).map_err(err)?;
    cmd.args(client_of(&agent_at));
    let agent = spawn("agent", Some((&hosts, Host::Agent)), cmd)?;
    let three_hosts = finish(sim, agent)?;
    plain_router.kill();

    // Three hosts, mutual TLS with the certificates of `detrive certs`
    // (valid for the router's two addresses) and the roster's ACL.
    let lab = std::env::temp_dir().join(format!("detrive-multihost-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&lab);
    let mut certs = detrive(&[
        "certs",
        "--names",
        "router,simulator,agent",
        "--hosts",
        &format!("{ROUTER_FROM_SIM},{ROUTER_FROM_AGENT}"),
        "--out",
    ])
    .map_err(err)?;
    completed(certs.arg(&lab)).map_err(err)?;
    let roster = lab.join("roster.json5");
    std::fs::write(
        &roster,
        format!(
            "{{ world: {WORLD:?}, simulators: [\"simulator\"], agents: [{{ identity: \"agent\", vehicles: [\"ego0\", \"ego1\"] }}] }}"
        ),
    )?;
    let acl = lab.join("router-acl.json5");
    let mut make_acl = detrive(&["acl"]).map_err(err)?;
    make_acl
        .arg("--roster")
        .arg(&roster)
        .arg("--router-config")
        .arg(lab.join("router.json5"))
        .arg("--out")
        .arg(&acl);
    completed(&mut make_acl).map_err(err)?;
    let mut tls_router = router(
        &hosts,
        "tls/0.0.0.0:7447",
        &["--zenoh-config".as_ref(), acl.as_os_str()],
    )?;
    let sim_config = lab.join("simulator.json5");
    let tls_endpoint = format!("tls/{ROUTER_FROM_SIM}:7447");
    let tls_sim = client_flags(&sim_config, &tls_endpoint);
    let sim = spawn(
        "simulator",
        Some((&hosts, Host::Sim)),
        fake_command(&tls_sim, SIM).map_err(err)?,
    )?;
    let mut cmd = detrive(&serve).map_err(err)?;
    cmd.arg("--zenoh-config")
        .arg(lab.join("agent.json5"))
        .args(["--mode", "client", "--connect"])
        .arg(format!("tls/{ROUTER_FROM_AGENT}:7447"));
    let agent = spawn("agent", Some((&hosts, Host::Agent)), cmd)?;
    let tls_hosts = finish(sim, agent)?;
    tls_router.kill();

    eprintln!(
        "action streams: one host {}, three hosts {}, three hosts with mTLS and ACL {}",
        digest(&one_host),
        digest(&three_hosts),
        digest(&tls_hosts)
    );
    ensure!(digest(&one_host).len() == 64, "no digest: {one_host:#}");
    ensure!(
        digest(&one_host) == digest(&three_hosts) && digest(&one_host) == digest(&tls_hosts),
        "the action streams differ"
    );
    Ok(())
}
