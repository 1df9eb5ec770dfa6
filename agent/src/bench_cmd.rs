//! `detrive bench`: the whole system timed. For each fleet size, the fake
//! simulator of the conformance kit (`python -m detrive_sim.fake`, its own
//! process) runs unpaced lockstep steps of 256x256 camera frames, speed and
//! route, and this process serves every vehicle over Zenoh, as `detrive
//! eval` serves its simulator. The simulator times each step's round trip;
//! the agent's metrics give the batch sizes and the policy's time.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context, bail};
use detrive_agent::model::Model;
use detrive_agent::policy::ModelPolicy;
use detrive_bridge::policy::{Scripted, ScriptedKind};
use serde_json::{Value, json};

use crate::eval_cmd::{
    CHILD_START, ChildEndpoint, Reaped, project_python, serve_child_world, wait_child,
};
use crate::model_cmd::ServedModelArgs;

/// `detrive bench` flags.
#[derive(clap::Args, Debug)]
pub struct BenchArgs {
    /// Fleet sizes, one run each, in this order.
    #[arg(long, value_delimiter = ',', default_value = "1,8", value_parser = clap::value_parser!(u32).range(1..=256))]
    vehicles: Vec<u32>,
    /// Lockstep steps per run, timed.
    #[arg(long, default_value_t = 200, value_parser = clap::value_parser!(u32).range(1..))]
    steps: u32,
    /// Steps before the timed ones, served and checked like them (a
    /// model's first forward passes are slower: one vehicle of the compact
    /// model, 41 steps/s over 10 steps against 54 over 100).
    #[arg(long, default_value_t = 10, value_name = "N")]
    warmup_steps: u32,
    /// Camera width in pixels.
    #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u32).range(1..=4096))]
    width: u32,
    /// Camera height in pixels.
    #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u32).range(1..=4096))]
    height: u32,
    // The model to serve (--checkpoint): the whole-system figure, vehicles
    // served at 20 Hz. Without one, the echo-step policy, whose every
    // applied action the simulator checks against the step it answers: the
    // bridge's own figure.
    #[command(flatten)]
    model: ServedModelArgs,
    /// How long the first ready observation waits for the other vehicles'
    /// (`detrive serve --batch-window-ms`; default: 5 ms in lockstep).
    #[arg(long, value_name = "MS")]
    batch_window_ms: Option<u64>,
    /// Serve echo-step on the policy thread, where a network runs
    /// (`detrive serve --policy-thread`), not on the callbacks. A model
    /// always runs there.
    #[arg(long, conflicts_with = "checkpoint")]
    policy_thread: bool,
    /// The fake simulator's runtime (its `--runtime`): `native`, the step
    /// protocol's simulator side in Rust behind the Python API (the
    /// adapters' default), or `python`, zenoh-python.
    #[arg(long, value_parser = ["native", "python"], default_value = "native")]
    sim_runtime: String,
    /// Write the rows as JSON to this file.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
    /// The project's Python (default: .venv/bin/python beside the repository of this binary).
    #[arg(long)]
    python: Option<PathBuf>,
}

/// Runs every fleet size, prints the table, writes the rows (after each
/// run, so that a failure keeps the rows before it).
pub fn run(args: BenchArgs) -> anyhow::Result<()> {
    let (root, python) = project_python(args.python.clone())?;
    // Loaded before any simulator starts: a bad checkpoint leaves nothing
    // running. A policy serves one run: the runs after the first load the
    // checkpoint again, each before its simulator starts.
    let mut loaded = args.model.load()?;
    let policy = match &args.model.checkpoint {
        Some(path) => format!("model {}", path.display()),
        None => "echo-step".to_owned(),
    };
    let mut rows = Vec::new();
    for (i, &vehicles) in args.vehicles.iter().enumerate() {
        // Between runs too: a Ctrl-C during the last run's table or the
        // model's load starts no further simulator.
        if crate::interrupted() {
            bail!(
                "interrupted (Ctrl-C or SIGTERM) after {i} of {} runs",
                args.vehicles.len()
            );
        }
        eprintln!(
            "[{}/{}] {vehicles} vehicles, {} steps after {} of warm-up, {policy}",
            i + 1,
            args.vehicles.len(),
            args.steps,
            args.warmup_steps
        );
        let model = match loaded.take() {
            Some(model) => Some(model),
            None => args.model.load()?,
        };
        let row = fleet(&args, &root, &python, vehicles, model)?;
        eprintln!(
            "        {:.0} steps/s, round trip p50 {:.2} ms",
            row["steps_per_s"].as_f64().unwrap_or(0.0),
            row["round_trip_ms"]["p50_ms"].as_f64().unwrap_or(0.0)
        );
        rows.push(row);
        if let Some(path) = &args.json {
            write_rows(path, &rows)?;
        }
    }
    println!("{}", table(&rows, &args, &policy));
    Ok(())
}

fn write_rows(path: &Path, rows: &[Value]) -> anyhow::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(path, serde_json::to_string_pretty(rows)? + "\n")
        .with_context(|| format!("writing {}", path.display()))
}

/// One run: the fake simulator with `vehicles` vehicles, served from here
/// with `model` (echo-step without one).
fn fleet(
    args: &BenchArgs,
    root: &Path,
    python: &Path,
    vehicles: u32,
    model: Option<Model>,
) -> anyhow::Result<Value> {
    let endpoint = ChildEndpoint::new()?;
    let world = format!("bench-{vehicles}");
    let summary = endpoint.file("simulator.json");
    let log = endpoint.file("simulator.log");
    let report = endpoint.file("agent.json");
    let mut sim = Command::new(python);
    sim.current_dir(root.join("sim_adapters"))
        .args(["-m", "detrive_sim.fake", "--world", &world])
        .args(["--vehicles", &vehicles.to_string()])
        .args(["--steps", &args.steps.to_string()])
        .args(["--warmup-steps", &args.warmup_steps.to_string()])
        .args(["--width", &args.width.to_string()])
        .args(["--height", &args.height.to_string()])
        .args(["--runtime", &args.sim_runtime])
        // Lockstep without pacing; a step of the model may take long.
        .args(["--deadline-ms", "10000", "--listen", endpoint.locator()])
        .arg("--summary-json")
        .arg(&summary);
    if model.is_none() {
        sim.args(["--expect", "echo-step"]);
    }
    sim.stdout(Stdio::null())
        .stderr(std::fs::File::create(&log)?);
    let mut child = Reaped(
        sim.spawn()
            .with_context(|| format!("starting {}", python.display()))?,
    );
    let mut flags = Vec::new();
    if let Some(ms) = args.batch_window_ms {
        flags.extend(["--batch-window-ms".to_owned(), ms.to_string()]);
    }
    if args.policy_thread {
        flags.push("--policy-thread".to_owned());
    }
    let served = listening(&endpoint, &mut child).and_then(|()| match model {
        Some(model) => {
            let policy = ModelPolicy::new(model);
            serve_child_world(&endpoint, &world, policy, &report, false, &flags)
        }
        None => {
            let policy = Scripted::new(ScriptedKind::EchoStep, std::time::Duration::ZERO);
            serve_child_world(&endpoint, &world, policy, &report, false, &flags)
        }
    });
    let waited = served.and_then(|()| wait_child(&mut child, "the fake simulator", &log));
    if let Err(e) = waited {
        // The endpoint's directory goes with it: keep the log, and show its end.
        let kept = std::env::temp_dir().join(format!(
            "detrive-bench-{}-{vehicles}.log",
            std::process::id()
        ));
        let text = std::fs::read_to_string(&log).unwrap_or_default();
        let _ = std::fs::write(&kept, &text);
        let lines: Vec<&str> = text.lines().collect();
        let tail = &lines[lines.len().saturating_sub(20)..];
        let log = if tail.is_empty() {
            format!("its log ({}) is empty", kept.display())
        } else {
            format!(
                "its log (kept in {}) ends:\n{}",
                kept.display(),
                tail.join("\n")
            )
        };
        bail!("{e:#}\n{log}");
    }
    let sim: Value = read_json(&summary)?;
    let agent: Value = read_json(&report)?;
    let expected = u64::from(vehicles) * (u64::from(args.warmup_steps) + u64::from(args.steps));
    let count = |v: &Value| v.as_u64().unwrap_or(u64::MAX);
    // The simulator counts a braking fallback of the agent's as applied:
    // the agent's own count says whether the policy answered every step.
    let agent_fallbacks: u64 = agent["vehicles"]
        .as_object()
        .map(|v| v.values().map(|v| count(&v["policy_fallbacks"])).sum())
        .unwrap_or(u64::MAX);
    if count(&sim["applied"]) != expected
        || count(&sim["mismatches"]) != 0
        || count(&sim["fallbacks"]) != 0
        || count(&agent["steps_served"]) != expected
        || agent_fallbacks != 0
    {
        bail!(
            "{vehicles} vehicles: {} of {expected} actions applied, {} mismatches, {} simulator \
             fallbacks, {} served, {agent_fallbacks} policy fallbacks: a figure over lost or \
             failed steps would mislead",
            sim["applied"],
            sim["mismatches"],
            sim["fallbacks"],
            agent["steps_served"]
        );
    }
    let steps_per_s = sim["steps_per_s"].as_f64().unwrap_or(0.0);
    Ok(json!({
        "vehicles": vehicles,
        "batch_window_ms": args.batch_window_ms,
        "steps_per_s": steps_per_s,
        "vehicle_steps_per_s": steps_per_s * f64::from(vehicles),
        "round_trip_ms": sim["round_trip_ms"],
        "batch_sizes": agent["batch_sizes"],
        "batches_on_callbacks": agent["batches_on_callbacks"],
        "policy": if args.model.checkpoint.is_some() { "checkpoint" } else { "echo-step" },
        "policy_ms": agent["policy_ms"],
        "sim_runtime": args.sim_runtime,
    }))
}

/// Waits until the child simulator listens; an error if it exits first, is
/// interrupted, or takes longer than [`CHILD_START`].
fn listening(endpoint: &ChildEndpoint, child: &mut Reaped) -> anyhow::Result<()> {
    let started = Instant::now();
    while !endpoint.wait_listening(Duration::from_millis(200)) {
        if let Some(status) = child.try_wait()? {
            bail!("the fake simulator exited before it listened ({status})");
        }
        if crate::interrupted() {
            bail!("interrupted (Ctrl-C or SIGTERM)");
        }
        if started.elapsed() > CHILD_START {
            bail!("the fake simulator did not listen within {CHILD_START:?}");
        }
    }
    Ok(())
}

fn read_json(path: &Path) -> anyhow::Result<Value> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))
}

/// Steps per second that count as 20 Hz: a quarter step of slack, as
/// `bench/report.py` judges the whole-system goal.
const AT_20_HZ: f64 = 20.0 - 0.25;

/// The rows as a table for people, and the 20 Hz line with a model.
fn table(rows: &[Value], args: &BenchArgs, policy: &str) -> String {
    let mut out = format!(
        "lockstep, unpaced, {}x{} RGB8, {policy}, {} steps after {} of warm-up, {} simulator runtime\n\
         {:>8} {:>8} {:>12} {:>10} {:>10} {:>12}  batch sizes\n",
        args.width,
        args.height,
        args.steps,
        args.warmup_steps,
        args.sim_runtime,
        "vehicles",
        "steps/s",
        "veh-steps/s",
        "rt p50 ms",
        "rt p99 ms",
        "policy p50"
    );
    for r in rows {
        let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
        out += &format!(
            "{:>8} {:>8.0} {:>12.0} {:>10.2} {:>10.2} {:>9.2} ms  {}\n",
            r["vehicles"].as_u64().unwrap_or(0),
            f(&r["steps_per_s"]),
            f(&r["vehicle_steps_per_s"]),
            f(&r["round_trip_ms"]["p50_ms"]),
            f(&r["round_trip_ms"]["p99_ms"]),
            f(&r["policy_ms"]["p50_ms"]),
            r["batch_sizes"]
        );
    }
    if args.model.checkpoint.is_some() {
        let at_20 = rows
            .iter()
            .filter(|r| r["steps_per_s"].as_f64().is_some_and(|s| s >= AT_20_HZ))
            .filter_map(|r| r["vehicles"].as_u64())
            .max();
        out += &match at_20 {
            Some(n) => format!("vehicles served at 20 Hz or faster: {n}"),
            None => "vehicles served at 20 Hz or faster: none of those tried".to_owned(),
        };
    }
    out.trim_end().to_owned()
}
