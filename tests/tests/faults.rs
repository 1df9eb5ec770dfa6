//! Faults of the parts between simulator and agent, each checked for
//! nothing misapplied: every applied action answers its own step (the fake
//! simulator checks the echo-step controls of each), steps without an
//! answer fall back and are counted, and driving resumes.
//!
//! * the router is killed and restarted mid-episode (clients reconnect); an
//!   agent that exits with its world rides that out with `--exit-grace-s`,
//!   and without it leaves;
//! * the simulator is killed mid-episode: the agent waits, then serves the
//!   next simulator of the world exactly;
//! * on three hosts (network namespaces), the agent's link is cut for 3 s
//!   and restored, then cut briefly ten times (a lossy link); a slow link
//!   (token-bucket filter) keeps lockstep exact, and real time reports the
//!   latency it adds.
//!
//! `tc netem` is not in every kernel (it is not in this CI's: "Specified
//! qdisc kind is unknown"), so delay comes from a rate-limited link (`tbf`)
//! and loss from cutting the link, which drops everything in flight.
//! A killed agent (`step_protocol.rs`) and a killed recorder (`record.rs`)
//! are tested with the step protocol and the recorder.

use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::netns::{Host, Hosts, ROUTER_FROM_AGENT, ROUTER_FROM_SIM};
use detrive_tests::{Proc, applied, client_of, detrive, fake_command, free_port};
use serde_json::Value;

fn err(e: String) -> anyhow::Error {
    anyhow!(e)
}

fn router_cmd(listen: &str) -> Result<std::process::Command> {
    detrive(&["router", "--listen", listen]).map_err(err)
}

fn start_router(mut cmd: std::process::Command) -> Result<Proc> {
    let mut router = Proc::spawn("router", &mut cmd).map_err(err)?;
    router
        .wait_for_stderr("router up", Duration::from_secs(30))
        .map_err(err)?;
    Ok(router)
}

/// The fake simulator's flags: echo-step checked, paced at 20 Hz so that a
/// fault lands mid-episode, a deadline that a dead link misses quickly.
fn sim_args(world: &str, steps: u64, extra: &[&str]) -> Vec<String> {
    let steps = steps.to_string();
    [
        "--world",
        world,
        "--vehicles",
        "2",
        "--steps",
        &steps,
        "--expect",
        "echo-step",
        "--pace",
        "--deadline-ms",
        "200",
        "--wait-agents-s",
        "60",
    ]
    .iter()
    .chain(extra)
    .map(ToString::to_string)
    .collect()
}

fn fake(endpoint: &str, args: &[String]) -> Result<std::process::Command> {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    fake_command(&client_of(endpoint), &args).map_err(err)
}

/// `detrive serve --policy echo-step` as a client of `endpoint`; it stays
/// when the world goes (no --exit-with-world), as a long-lived agent does.
fn echo_agent(endpoint: &str, world: &str) -> Result<std::process::Command> {
    detrive(&[
        "serve",
        "--mode",
        "client",
        "--connect",
        endpoint,
        "--world",
        world,
        "--agent-id",
        "agent",
        "--policy",
        "echo-step",
        "--report-every-s",
        "0",
        "--wait-s",
        "60",
    ])
    .map_err(err)
}

fn summary(sim: Proc) -> Result<Value> {
    let out = sim.finish(Duration::from_secs(240)).map_err(err)?;
    let summary: Value = serde_json::from_str(&out.stdout)
        .map_err(|e| anyhow!("simulator summary: {e}; stderr:\n{}", out.stderr))?;
    ensure!(out.success, "simulator failed: {summary:#}\n{}", out.stderr);
    Ok(summary)
}

fn num(summary: &Value, key: &str) -> u64 {
    summary[key].as_u64().unwrap_or(u64::MAX)
}

/// The step after the last one that fell back (0 when none did).
fn resumed_at(summary: &Value) -> u64 {
    summary["fallback_steps"]
        .as_array()
        .and_then(|r| r.last())
        .and_then(|last| last[1].as_u64())
        .map_or(0, |step| step + 1)
}

/// Nothing misapplied, the fault visible as fallbacks, driving resumed for
/// at least the last `tail` steps, every step either applied or fallen back.
fn check_resumed(summary: &Value, steps: u64, tail: u64) -> Result<()> {
    eprintln!(
        "applied {}, fallbacks {} at steps {}, stale {}, mismatches {}",
        applied(summary),
        summary["fallbacks"],
        summary["fallback_steps"],
        summary["stale"],
        summary["mismatches"]
    );
    ensure!(num(summary, "mismatches") == 0, "misapplied: {summary:#}");
    ensure!(
        num(summary, "fallbacks") > 0,
        "the fault did not show: {summary:#}"
    );
    ensure!(
        resumed_at(summary) + tail <= steps,
        "driving did not resume for the last {tail} steps: {summary:#}"
    );
    ensure!(
        applied(summary) + num(summary, "fallbacks") == 2 * steps,
        "every step is applied or falls back: {summary:#}"
    );
    Ok(())
}

#[test]
fn a_restarted_router_is_rejoined_and_lockstep_resumes_at_the_right_step() -> Result<()> {
    let port = free_port()?;
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let mut router = start_router(router_cmd(&endpoint)?)?;
    let steps = 200;
    let mut sim = Proc::spawn(
        "simulator",
        &mut fake(&endpoint, &sim_args("router-restart", steps, &[]))?,
    )
    .map_err(err)?;
    let mut agent =
        Proc::spawn("agent", &mut echo_agent(&endpoint, "router-restart")?).map_err(err)?;
    sim.wait_for_stderr(&format!("step 40 of {steps}"), Duration::from_secs(120))
        .map_err(err)?;
    router.kill();
    std::thread::sleep(Duration::from_secs(2));
    let mut router = start_router(router_cmd(&endpoint)?)?;
    let summary = summary(sim)?;
    router.kill();
    agent.kill();
    check_resumed(&summary, steps, 40)
}

/// Two worlds through one router, each with an agent that exits with its
/// world: one rides out the router's restart on its grace period, the other
/// (no grace) takes the lost presence token for a simulator that left. When
/// its simulator exits and withdraws the world, the graceful agent leaves
/// without waiting out its grace.
#[test]
fn an_exit_grace_keeps_an_agent_through_a_router_restart() -> Result<()> {
    let port = free_port()?;
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let mut router = start_router(router_cmd(&endpoint)?)?;
    let steps = 200;
    let (mut sims, mut agents) = (Vec::new(), Vec::new());
    for (world, grace_s) in [("grace", "15"), ("no-grace", "0")] {
        let mut sim = fake(&endpoint, &sim_args(world, steps, &[]))?;
        sims.push(Proc::spawn(&format!("simulator {world}"), &mut sim).map_err(err)?);
        let mut agent = echo_agent(&endpoint, world)?;
        agent.args(["--exit-with-world", "--exit-grace-s", grace_s]);
        agents.push(Proc::spawn(&format!("agent {world}"), &mut agent).map_err(err)?);
    }
    for sim in &mut sims {
        sim.wait_for_stderr(&format!("step 40 of {steps}"), Duration::from_secs(120))
            .map_err(err)?;
    }
    router.kill();
    std::thread::sleep(Duration::from_secs(2));
    let mut router = start_router(router_cmd(&endpoint)?)?;
    let mut sims = sims.into_iter();
    let (kept, dropped) = (
        summary(sims.next().unwrap())?,
        summary(sims.next().unwrap())?,
    );
    let mut agents = agents.into_iter();
    let (mut graceful, mut graceless) = (agents.next().unwrap(), agents.next().unwrap());
    let graceless_stayed = graceless.is_running();
    graceless.kill();
    check_resumed(&kept, steps, 40)?;
    ensure!(
        resumed_at(&dropped) == steps && !graceless_stayed,
        "without a grace period the agent should have left at the restart: {dropped:#}"
    );
    // Its simulator has exited (the router still up) and withdrawn the
    // world: the graceful agent leaves at once, not after its 15-s grace.
    let withdrawn =
        graceful.wait_for_stderr("the simulator withdrew the world", Duration::from_secs(60));
    let left = std::time::Instant::now();
    while graceful.is_running() && left.elapsed() < Duration::from_secs(30) {
        std::thread::sleep(Duration::from_millis(200));
    }
    let stayed = graceful.is_running();
    graceful.kill();
    router.kill();
    withdrawn.map_err(err)?;
    ensure!(
        !stayed,
        "the agent with a grace period did not exit after its simulator"
    );
    Ok(())
}

#[test]
fn after_a_killed_simulator_the_agent_serves_the_next_one_exactly() -> Result<()> {
    let port = free_port()?;
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let mut router = start_router(router_cmd(&endpoint)?)?;
    let mut agent =
        Proc::spawn("agent", &mut echo_agent(&endpoint, "sim-restart")?).map_err(err)?;
    let mut first = Proc::spawn(
        "first simulator",
        &mut fake(&endpoint, &sim_args("sim-restart", 200, &[]))?,
    )
    .map_err(err)?;
    first
        .wait_for_stderr("step 40 of 200", Duration::from_secs(120))
        .map_err(err)?;
    first.kill();
    // The agent idles while no simulator runs the world.
    std::thread::sleep(Duration::from_secs(2));
    ensure!(agent.is_running(), "the agent exited with the simulator");
    let second = Proc::spawn(
        "second simulator",
        &mut fake(
            &endpoint,
            &sim_args(
                "sim-restart",
                60,
                &["--episode", "1", "--deadline-ms", "2000"],
            ),
        )?,
    )
    .map_err(err)?;
    let summary = summary(second)?;
    eprintln!("second simulator: {summary}");
    ensure!(
        num(&summary, "mismatches") == 0
            && num(&summary, "fallbacks") == 0
            && applied(&summary) == 120,
        "the next simulator was not served exactly: {summary:#}"
    );
    ensure!(agent.is_running(), "the agent exited");
    agent.kill();
    router.kill();
    Ok(())
}

/// Router, simulator and echo agent on three hosts, plain TCP.
fn three_hosts(hosts: &Hosts, world: &str, sim: &[String]) -> Result<(Proc, Proc, Proc)> {
    let mut router = hosts
        .spawn(Host::Router, "router", &router_cmd("tcp/0.0.0.0:7447")?)
        .map_err(err)?;
    router
        .wait_for_stderr("router up", Duration::from_secs(30))
        .map_err(err)?;
    let sim = hosts
        .spawn(
            Host::Sim,
            "simulator",
            &fake(&format!("tcp/{ROUTER_FROM_SIM}:7447"), sim)?,
        )
        .map_err(err)?;
    let agent = hosts
        .spawn(
            Host::Agent,
            "agent",
            &echo_agent(&format!("tcp/{ROUTER_FROM_AGENT}:7447"), world)?,
        )
        .map_err(err)?;
    Ok((router, sim, agent))
}

#[test]
fn a_partitioned_and_a_lossy_agent_link_fall_back_and_lockstep_resumes_exactly() -> Result<()> {
    let hosts = Hosts::new().map_err(err)?;
    let steps = 300;
    let (mut router, mut sim, mut agent) =
        three_hosts(&hosts, "partition", &sim_args("partition", steps, &[]))?;
    sim.wait_for_stderr(&format!("step 60 of {steps}"), Duration::from_secs(120))
        .map_err(err)?;
    hosts.partition(Host::Agent, true).map_err(err)?;
    std::thread::sleep(Duration::from_secs(3));
    hosts.partition(Host::Agent, false).map_err(err)?;
    // Then a lossy link: 150 ms cuts every 300 ms for 3 s, each losing what
    // is in flight.
    sim.wait_for_stderr(&format!("step 150 of {steps}"), Duration::from_secs(120))
        .map_err(err)?;
    for _ in 0..10 {
        hosts.partition(Host::Agent, true).map_err(err)?;
        std::thread::sleep(Duration::from_millis(150));
        hosts.partition(Host::Agent, false).map_err(err)?;
        std::thread::sleep(Duration::from_millis(150));
    }
    let summary = summary(sim)?;
    agent.kill();
    router.kill();
    check_resumed(&summary, steps, 60)
}

#[test]
fn a_slow_link_keeps_lockstep_exact_and_real_time_reports_its_latency() -> Result<()> {
    let hosts = Hosts::new().map_err(err)?;
    // Real time, 10 Hz, one vehicle, 64x64 frames (12 KiB): the round trip
    // on the plain link, then with the router's link to the agent at
    // 2 Mbit/s: past the filter's 4 KiB burst a frame takes at least
    // (12,288 - 4,096) x 8 bit / 2 Mbit/s = 33 ms.
    let realtime = |world: &str| -> Vec<String> {
        [
            "--world",
            world,
            "--vehicles",
            "1",
            "--steps",
            "60",
            "--step-mode",
            "realtime",
            "--rate-hz",
            "10",
            "--wait-agents-s",
            "60",
        ]
        .iter()
        .map(ToString::to_string)
        .collect()
    };
    let round_trip_p50 = |world: &str| -> Result<f64> {
        let (mut router, sim, mut agent) = three_hosts(&hosts, world, &realtime(world))?;
        let summary = summary(sim)?;
        agent.kill();
        router.kill();
        ensure!(num(&summary, "applied") > 0, "nothing applied: {summary:#}");
        Ok(summary["round_trip_ms"]["p50_ms"].as_f64().unwrap_or(0.0))
    };
    let plain = round_trip_p50("fast")?;
    hosts
        .shape(Host::Agent, Some(("2mbit", "1s")))
        .map_err(err)?;
    let slow = round_trip_p50("slow")?;
    eprintln!("real-time round trip p50: plain link {plain:.2} ms, 2 Mbit/s link {slow:.2} ms");
    ensure!(
        slow >= 30.0 && slow > plain,
        "the slow link's latency is not reported: {plain} ms plain, {slow} ms slow"
    );

    // Lockstep over the slow link: slower, and still exact.
    let (mut router, sim, mut agent) = three_hosts(
        &hosts,
        "slow-lockstep",
        &sim_args("slow-lockstep", 40, &["--deadline-ms", "5000"]),
    )?;
    let summary = summary(sim)?;
    agent.kill();
    router.kill();
    eprintln!("lockstep over the slow link: {summary}");
    ensure!(
        num(&summary, "mismatches") == 0
            && num(&summary, "fallbacks") == 0
            && applied(&summary) == 80,
        "lockstep over the slow link is not exact: {summary:#}"
    );
    Ok(())
}
