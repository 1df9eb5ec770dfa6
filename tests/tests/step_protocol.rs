//! The step protocol end to end: `python -m detrive_sim.fake` (the simulator
//! side, real Zenoh) against `detrive serve` (the Rust bridge), each a process
//! of its own on loopback.

use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::{Output, agent, fake_simulator, free_port, rss_kib};
use serde_json::Value;

const LONG: Duration = Duration::from_secs(180);

fn json(out: &Output, who: &str) -> Result<Value> {
    serde_json::from_str(&out.stdout).map_err(|e| {
        anyhow!(
            "{who} printed no JSON summary ({e}); stderr:\n{}",
            out.stderr
        )
    })
}

fn num(v: &Value, key: &str) -> u64 {
    v[key].as_u64().unwrap_or(u64::MAX)
}

/// Runs the fake simulator and one agent to completion; returns both summaries.
fn drive(world: &str, sim_args: &[&str], agent_args: &[&str]) -> Result<(Value, Value)> {
    let port = free_port()?;
    let sim =
        fake_simulator(port, &[&["--world", world], sim_args].concat()).map_err(|e| anyhow!(e))?;
    let agent = agent(
        port,
        &[&["--world", world, "--exit-with-world"], agent_args].concat(),
    )
    .map_err(|e| anyhow!(e))?;
    let sim_out = sim.finish(LONG).map_err(|e| anyhow!(e))?;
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
    Ok((json(&sim_out, "simulator")?, json(&agent_out, "agent")?))
}

/// Lockstep with 1, 8 and 32 vehicles: every applied action answers the step
/// it was applied to, with the controls computed for that step's observation.
/// The echo policy is instant: the callbacks that complete the batches serve
/// them.
#[test]
fn lockstep_every_action_carries_its_step() -> Result<()> {
    for vehicles in [1u64, 8, 32] {
        let agent = lockstep_checked("lockstep", vehicles, &[])?;
        let (batches, on_callbacks) = (num(&agent, "batches"), num(&agent, "batches_on_callbacks"));
        if vehicles == 1 {
            // Nothing else could serve a lone vehicle's batch.
            assert_eq!(on_callbacks, batches, "{agent:#}");
        } else {
            assert!((1..=batches).contains(&on_callbacks), "{agent:#}");
        }
    }
    Ok(())
}

/// The same with the policy on the policy thread, where a network runs
/// (`--policy-thread`), and with that thread spinning for each batch's last
/// part (`--spin-us`): the heads-up and the ring that finds the loop awake
/// lose no step and answer none twice.
#[test]
fn lockstep_on_the_policy_thread_every_action_carries_its_step() -> Result<()> {
    for (name, spin) in [("lockstep-thread", "0"), ("lockstep-spin", "250")] {
        for vehicles in [1u64, 8] {
            let args = ["--policy-thread", "--spin-us", spin];
            let agent = lockstep_checked(name, vehicles, &args)?;
            assert_eq!(num(&agent, "batches_on_callbacks"), 0, "{agent:#}");
        }
    }
    Ok(())
}

/// Batches cut short (a batch window of 0 ms: the loop serves whatever is
/// ready when it wakes) for a fleet of 32, on the callbacks and on the
/// policy thread: every step of every vehicle is answered. A lost
/// observation costs its vehicle the step (the simulator falls back at its
/// deadline). The race that lost them once, an observation completing
/// unrung while a batch is taken, is pinned by `batcher`'s unit tests; here
/// it is only given many chances.
#[test]
fn lockstep_with_batches_cut_short_loses_no_step() -> Result<()> {
    for args in [&[][..], &["--policy-thread"][..]] {
        let (sim, agent) = drive(
            "lockstep-cut",
            &[
                "--vehicles",
                "32",
                "--steps",
                "100",
                "--expect",
                "echo-step",
                "--require-all",
                "--deadline-ms",
                "5000",
            ],
            &[&["--policy", "echo-step", "--batch-window-ms", "0"], args].concat(),
        )?;
        assert_eq!(num(&sim, "applied"), 3200, "{args:?}: {sim:#}");
        assert_eq!(num(&sim, "missed_deadlines"), 0, "{args:?}: {sim:#}");
        assert_eq!(num(&sim, "mismatches"), 0, "{args:?}: {sim:#}");
        assert_eq!(num(&agent, "steps_served"), 3200, "{args:?}: {agent:#}");
    }
    Ok(())
}

/// Drives `vehicles` in lockstep against echo-step; returns the agent's report.
fn lockstep_checked(name: &str, vehicles: u64, agent_args: &[&str]) -> Result<Value> {
    let n = vehicles.to_string();
    let world = format!("{name}-{vehicles}");
    let (sim, agent) = drive(
        &world,
        &[
            "--vehicles",
            &n,
            "--steps",
            "60",
            "--expect",
            "echo-step",
            "--require-all",
        ],
        &[&["--policy", "echo-step"], agent_args].concat(),
    )?;
    let expected = vehicles * 60;
    assert_eq!(num(&sim, "applied"), expected, "{sim:#}");
    assert_eq!(num(&sim, "mismatches"), 0, "{sim:#}");
    assert_eq!(num(&sim, "missed_deadlines"), 0, "{sim:#}");
    assert_eq!(num(&sim, "stale"), 0, "{sim:#}");
    assert_eq!(num(&agent, "steps_served"), expected, "{agent:#}");
    // One forward pass serves many vehicles: batches average more than one vehicle.
    let batches = num(&agent, "batches");
    assert!(batches >= 60, "{agent:#}");
    if vehicles > 1 {
        assert!(batches < expected, "no batching happened: {agent:#}");
    }
    Ok(agent)
}

/// Real time: the simulator never waits; it applies the newest action.
#[test]
fn real_time_applies_the_newest_action() -> Result<()> {
    let (sim, agent) = drive(
        "realtime",
        &[
            "--vehicles",
            "4",
            "--steps",
            "40",
            "--step-mode",
            "realtime",
            "--rate-hz",
            "50",
            "--expect",
            "echo-step",
        ],
        &["--policy", "echo-step"],
    )?;
    assert_eq!(num(&sim, "mismatches"), 0, "{sim:#}");
    assert!(num(&sim, "applied") > 100, "{sim:#}");
    assert!(num(&agent, "steps_served") > 100, "{agent:#}");
    Ok(())
}

/// A failing policy: every step is answered with full brake, logged, counted.
#[test]
fn failing_policy_brakes_logs_and_counts() -> Result<()> {
    let port = free_port()?;
    let sim = fake_simulator(
        port,
        &[
            "--world",
            "failing",
            "--vehicles",
            "2",
            "--steps",
            "30",
            "--expect",
            "brake",
            "--require-all",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let agent = agent(
        port,
        &[
            "--world",
            "failing",
            "--exit-with-world",
            "--policy",
            "failing",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let sim_out = sim.finish(LONG).map_err(|e| anyhow!(e))?;
    let agent_out = agent
        .finish(Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    assert!(sim_out.success, "{}\n{}", sim_out.stdout, sim_out.stderr);
    let report = json(&agent_out, "agent")?;
    for vehicle in ["ego0", "ego1"] {
        assert_eq!(
            report["vehicles"][vehicle]["policy_fallbacks"], 30,
            "{report:#}"
        );
    }
    assert!(
        agent_out
            .stderr
            .contains("the policy failed; answering with full brake"),
        "{}",
        agent_out.stderr
    );
    Ok(())
}

/// Garbage and wrong-version payloads on a sensor key are counted and
/// dropped, the agent keeps serving from the valid messages, and the reason
/// is logged once per key.
#[test]
fn malformed_sensor_payloads_are_counted_not_fatal() -> Result<()> {
    let (sim, agent) = drive(
        "garbage",
        &[
            "--vehicles",
            "2",
            "--steps",
            "40",
            "--inject-garbage-every",
            "4",
            "--expect",
            "echo-step",
            "--require-all",
        ],
        &["--policy", "echo-step"],
    )?;
    assert_eq!(num(&sim, "mismatches"), 0, "{sim:#}");
    for vehicle in ["ego0", "ego1"] {
        // Ten injection steps, two bad payloads each.
        assert_eq!(agent["vehicles"][vehicle]["decode_errors"], 20, "{agent:#}");
        assert_eq!(agent["vehicles"][vehicle]["steps_served"], 40, "{agent:#}");
    }
    Ok(())
}

/// A second agent asking for a vehicle that is controlled is refused with an
/// error that names the holder; the first keeps driving.
#[test]
fn a_second_claim_is_refused_naming_the_holder() -> Result<()> {
    let port = free_port()?;
    let mut sim = fake_simulator(
        port,
        &[
            "--world",
            "claims",
            "--vehicles",
            "2",
            "--steps",
            "100",
            "--pace",
            "--rate-hz",
            "20",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let first = agent(
        port,
        &[
            "--world",
            "claims",
            "--exit-with-world",
            "--agent-id",
            "first",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    sim.wait_for_stderr(
        "vehicle ego1 claimed by agent first",
        Duration::from_secs(60),
    )
    .map_err(|e| anyhow!(e))?;
    let second = agent(
        port,
        &[
            "--world",
            "claims",
            "--vehicles",
            "ego1",
            "--agent-id",
            "second",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let second_out = second
        .finish(Duration::from_secs(60))
        .map_err(|e| anyhow!(e))?;
    assert!(!second_out.success);
    assert!(
        second_out.stderr.contains(
            "vehicle \"ego1\" of world \"claims\" is already controlled by agent \"first\""
        ),
        "{}",
        second_out.stderr
    );
    let sim_out = sim.finish(LONG).map_err(|e| anyhow!(e))?;
    let summary = json(&sim_out, "simulator")?;
    assert_eq!(summary["applied_by_agent"]["first"], 200, "{summary:#}");
    assert_eq!(summary["not_claimed"], 0, "{summary:#}");
    first
        .finish(Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    Ok(())
}

/// Two agents claim the same vehicles at the same instant: the simulator
/// follows one, the other is refused before it sends anything, and every
/// step is applied from the one that won.
#[test]
fn agents_claiming_at_once_are_arbitrated_by_the_simulator() -> Result<()> {
    let port = free_port()?;
    let sim = fake_simulator(
        port,
        &[
            "--world",
            "race",
            "--vehicles",
            "2",
            "--steps",
            "60",
            "--pace",
            "--rate-hz",
            "20",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let args = |id: &'static str| ["--world", "race", "--exit-with-world", "--agent-id", id];
    let a = agent(port, &args("a")).map_err(|e| anyhow!(e))?;
    let b = agent(port, &args("b")).map_err(|e| anyhow!(e))?;
    let sim_out = sim.finish(LONG).map_err(|e| anyhow!(e))?;
    let outs = [
        (
            "a",
            a.finish(Duration::from_secs(30)).map_err(|e| anyhow!(e))?,
        ),
        (
            "b",
            b.finish(Duration::from_secs(30)).map_err(|e| anyhow!(e))?,
        ),
    ];
    let winners: Vec<&str> = outs
        .iter()
        .filter(|(_, o)| o.success)
        .map(|(id, _)| *id)
        .collect();
    ensure!(
        winners.len() == 1,
        "winners {winners:?}: {:?}",
        outs.map(|(_, o)| o.stderr)
    );
    let winner = winners[0];
    let loser = outs
        .iter()
        .find(|(id, _)| *id != winner)
        .expect("two agents");
    ensure!(
        loser
            .1
            .stderr
            .contains(&format!("is already controlled by agent \"{winner}\"")),
        "{}",
        loser.1.stderr
    );
    let summary = json(&sim_out, "simulator")?;
    assert_eq!(summary["applied_by_agent"][winner], 120, "{summary:#}");
    assert_eq!(summary["not_claimed"], 0, "{summary:#}");
    Ok(())
}

/// The agent is killed mid-episode: the simulator falls back within its
/// deadline and keeps stepping; a restarted agent claims the vehicles and
/// driving resumes.
#[test]
fn a_killed_agent_is_replaced_mid_episode() -> Result<()> {
    let port = free_port()?;
    let mut sim = fake_simulator(
        port,
        &[
            "--world",
            "restart",
            "--vehicles",
            "2",
            "--steps",
            "120",
            "--pace",
            "--rate-hz",
            "20",
            "--deadline-ms",
            "100",
            "--expect",
            "echo-step",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let mut first =
        agent(port, &["--world", "restart", "--agent-id", "first"]).map_err(|e| anyhow!(e))?;
    // Mid-episode: the simulator logs its progress every tenth of the run.
    sim.wait_for_stderr("step 24 of 120", Duration::from_secs(60))
        .map_err(|e| anyhow!(e))?;
    first.kill();
    let second = agent(
        port,
        &[
            "--world",
            "restart",
            "--exit-with-world",
            "--agent-id",
            "second",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let sim_out = sim.finish(LONG).map_err(|e| anyhow!(e))?;
    let summary = json(&sim_out, "simulator")?;
    assert!(sim_out.success, "{summary:#}\n{}", sim_out.stderr);
    let by_agent = &summary["applied_by_agent"];
    let second_applied = by_agent["second"].as_u64().unwrap_or(0);
    let first_applied = by_agent["first"].as_u64().unwrap_or(0);
    assert!(second_applied > 0, "driving did not resume: {summary:#}");
    assert!(
        num(&summary, "fallbacks") > 0,
        "nothing fell back: {summary:#}"
    );
    assert_eq!(
        first_applied + second_applied + num(&summary, "fallbacks"),
        240,
        "every step is applied or falls back: {summary:#}"
    );
    assert_eq!(num(&summary, "mismatches"), 0, "{summary:#}");
    second
        .finish(Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    Ok(())
}

/// A policy slower than the deadline: deadlines are missed and counted, the
/// late actions are rejected as stale, and the agent's memory stays flat.
#[test]
fn a_slow_policy_misses_deadlines_with_flat_memory() -> Result<()> {
    let port = free_port()?;
    let steps = 10_000;
    let sim = fake_simulator(
        port,
        &[
            "--world",
            "slow",
            "--vehicles",
            "2",
            "--steps",
            &steps.to_string(),
            "--deadline-ms",
            "2",
            "--width",
            "32",
            "--height",
            "32",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let agent = agent(
        port,
        &[
            "--world",
            "slow",
            "--exit-with-world",
            "--policy",
            "slow",
            "--slow-ms",
            "5",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let pid_agent = agent.pid();
    // Sample the agent's memory while the simulator runs.
    let sampler = std::thread::spawn(move || {
        let mut samples = Vec::new();
        while let Some(kib) = rss_kib(pid_agent) {
            samples.push(kib);
            // Sampling memory a few times a second; nothing waits on this.
            std::thread::sleep(Duration::from_millis(250));
        }
        samples
    });
    let sim_out = sim
        .finish(Duration::from_secs(600))
        .map_err(|e| anyhow!(e))?;
    let agent_out = agent
        .finish(Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    let samples = sampler.join().map_err(|_| anyhow!("sampler panicked"))?;
    let summary = json(&sim_out, "simulator")?;
    let report = json(&agent_out, "agent")?;
    assert!(num(&summary, "missed_deadlines") > steps, "{summary:#}");
    assert!(
        num(&summary, "stale") > 0,
        "late actions were not rejected: {summary:#}"
    );
    assert_eq!(num(&summary, "mismatches"), 0, "{summary:#}");
    // Memory: compare the first quarter of the run with the last samples.
    ensure!(samples.len() >= 8, "too few memory samples: {samples:?}");
    let early = samples[samples.len() / 4];
    let late = *samples.last().unwrap_or(&0);
    eprintln!(
        "agent anonymous RSS {early} KiB at a quarter of the run, {late} KiB at the end; report: {report}"
    );
    assert!(
        late < early + 16 * 1024,
        "RSS grew from {early} KiB to {late} KiB"
    );
    Ok(())
}

/// `make bench`'s bridge benchmark, cut to a few steps in turns of 15:
/// each bridge's agent serves every repeat (raw-echo, `detrive serve`, its twins on the policy
/// thread, sleeping and spinning, and `--against`'s other build, here the
/// same one, up at once), every step gets its action, and the figures the
/// report judges are there for each repeat.
#[test]
fn the_bridge_benchmark_times_every_loop_in_every_repeat() -> Result<()> {
    let detrive = detrive_tests::binary("detrive").map_err(|e| anyhow!(e))?;
    let out =
        std::env::temp_dir().join(format!("detrive-bench-bridge-{}.json", std::process::id()));
    let mut cmd = std::process::Command::new(detrive_tests::python().map_err(|e| anyhow!(e))?);
    cmd.args([
        "-m",
        "detrive_sim.bench_bridge",
        "--steps",
        "40",
        "--warmup",
        "5",
    ])
    // Turns of 15 steps: 3 a repeat, the first after the 5 warm-up steps,
    // the others after 2 untimed ones.
    .args(["--block", "15", "--rewarm", "2"])
    .args(["--repeats", "2", "--spin-us", "100", "--detrive"])
    .arg(&detrive)
    .arg("--against")
    .arg(&detrive)
    .arg("--json")
    .arg(&out)
    .current_dir(detrive_tests::repo_root().join("sim_adapters"));
    let printed = detrive_tests::completed(&mut cmd).map_err(|e| anyhow!(e))?;
    let figures: Value = serde_json::from_str(&std::fs::read_to_string(&out)?)?;
    std::fs::remove_file(&out)?;
    for suffix in ["", "_shm"] {
        for name in [
            "raw",
            "bridge",
            "bridge_thread",
            "bridge_spin",
            "bridge_against",
        ] {
            let p50 = figures[format!("{name}{suffix}_p50_ms")].as_f64();
            ensure!(
                p50.is_some_and(|ms| ms > 0.0),
                "{name}{suffix}: p50 {p50:?}\n{printed}"
            );
            // Percentiles 0 to 100 of both repeats' steps, for the report's plot.
            let quantiles: Vec<f64> = figures[format!("{name}{suffix}_quantiles_ms")]
                .as_array()
                .map(|q| q.iter().filter_map(Value::as_f64).collect())
                .unwrap_or_default();
            ensure!(
                quantiles.len() == 101 && quantiles.is_sorted() && quantiles[0] > 0.0,
                "{name}{suffix}: quantiles {quantiles:?}"
            );
        }
        // The raw loop's put, to set against the bridge's puts.
        let put = figures[format!("raw{suffix}_put_ms")].as_f64();
        ensure!(
            put.is_some_and(|ms| ms > 0.0) && put < figures[format!("raw{suffix}_p50_ms")].as_f64(),
            "raw{suffix}: put {put:?}"
        );
        for prefix in ["", "thread_", "spin_", "against_"] {
            let each = &figures[format!("{prefix}paired_ratio{suffix}_p50_each")];
            ensure!(
                each.as_array().is_some_and(|r| r.len() == 2),
                "{prefix}paired_ratio{suffix}: {each}"
            );
        }
        for name in ["bridge", "bridge_thread", "bridge_spin", "bridge_against"] {
            // One agent served both repeats' 2 x (5 + 40 + 2 x 2) steps.
            let served = &figures[format!("{name}{suffix}_steps_served")];
            ensure!(served == 98, "{name}{suffix}: steps served {served}");
            // The default bridge (and the other build's, served the same
            // way) answers the instant echo policy on the callbacks; the
            // others on the policy thread.
            let on_callbacks = &figures[format!("{name}{suffix}_batches_on_callbacks")];
            let default = name == "bridge" || name == "bridge_against";
            let expected = if default { 98 } else { 0 };
            ensure!(
                on_callbacks == expected,
                "{name}{suffix}: {on_callbacks} batches on the callbacks"
            );
            let parts = &figures[format!("{name}{suffix}_parts_p50_ms")];
            for key in [
                "publish_ms",
                "encode_ms",
                "put_ms",
                "agent_ms",
                "assembly_ms",
                "delivery_ms",
                "after_last_ms",
                "transport_ms",
            ] {
                ensure!(
                    parts[key].as_f64().is_some(),
                    "{name}{suffix}: no {key} in {parts}"
                );
            }
        }
    }
    Ok(())
}

/// `detrive bench`, the whole-system run of `make bench`: the fake
/// simulator as a child process, every vehicle served from the command's
/// own process; a row per fleet size with every step of every vehicle
/// answered (a lost one is an error), warm-up steps served but not timed,
/// echo-step on the callbacks by default and on the policy thread with
/// `--policy-thread`; the simulator on the native runtime by default and
/// on the Python one with `--sim-runtime python`.
#[test]
fn detrive_bench_times_each_fleet_with_every_step_answered() -> Result<()> {
    let detrive = detrive_tests::binary("detrive").map_err(|e| anyhow!(e))?;
    for (thread, on_callbacks, runtime) in [(false, true, "native"), (true, false, "python")] {
        let out = std::env::temp_dir().join(format!(
            "detrive-bench-{}-{thread}.json",
            std::process::id()
        ));
        let mut cmd = std::process::Command::new(&detrive);
        cmd.args([
            "bench",
            "--vehicles",
            "1,4",
            "--steps",
            "30",
            "--warmup-steps",
            "5",
            "--width",
            "64",
        ])
        .args(["--height", "64", "--json"])
        .arg(&out);
        if thread {
            cmd.args(["--policy-thread", "--sim-runtime", "python"]);
        }
        let printed = detrive_tests::completed(&mut cmd).map_err(|e| anyhow!(e))?;
        ensure!(printed.contains("veh-steps/s"), "no table:\n{printed}");
        ensure!(
            printed.contains(&format!("{runtime} simulator runtime")),
            "{printed}"
        );
        let rows: Value = serde_json::from_str(&std::fs::read_to_string(&out)?)?;
        std::fs::remove_file(&out)?;
        let rows = rows
            .as_array()
            .ok_or_else(|| anyhow!("not a list: {rows}"))?;
        ensure!(rows.len() == 2, "{rows:?}");
        for (row, vehicles) in rows.iter().zip([1u64, 4]) {
            assert_eq!(num(row, "vehicles"), vehicles, "{row:#}");
            assert_eq!(row["sim_runtime"], runtime, "{row:#}");
            ensure!(
                row["steps_per_s"].as_f64().is_some_and(|s| s > 0.0),
                "{row:#}"
            );
            // Every step's observations went through one batch or more.
            let sizes = row["batch_sizes"]
                .as_object()
                .ok_or_else(|| anyhow!("{row:#}"))?;
            let observations: u64 = sizes
                .iter()
                .map(|(size, n)| size.parse::<u64>().unwrap_or(0) * n.as_u64().unwrap_or(0))
                .sum();
            assert_eq!(observations, vehicles * 35, "{row:#}");
            // The round trips are the timed steps' alone.
            assert_eq!(
                num(&row["round_trip_ms"], "count"),
                vehicles * 30,
                "{row:#}"
            );
            assert_eq!(
                num(row, "batches_on_callbacks") > 0,
                on_callbacks,
                "{row:#}"
            );
        }
    }
    Ok(())
}

/// A checkpoint that does not load is refused before any simulator starts.
#[test]
fn detrive_bench_refuses_a_missing_checkpoint() -> Result<()> {
    let detrive = detrive_tests::binary("detrive").map_err(|e| anyhow!(e))?;
    let out = std::process::Command::new(detrive)
        .args(["bench", "--checkpoint", "/nonexistent/model.safetensors"])
        .output()?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    ensure!(!out.status.success(), "it ran:\n{stderr}");
    ensure!(
        stderr.contains("--checkpoint /nonexistent/model.safetensors"),
        "{stderr}"
    );
    ensure!(!stderr.contains("vehicles, "), "a run started:\n{stderr}");
    Ok(())
}
