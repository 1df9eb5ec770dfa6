//! Step latency and steps per second of the lockstep loop in each
//! deployment: one host peer-to-peer, one host through a router (TCP, then
//! mutual TLS), and three hosts (network namespaces: simulator, router,
//! agent; TCP, then mutual TLS with the roster's access control). The fake
//! simulator publishes one vehicle's 256x256 RGB camera, speed and route
//! each step; `detrive serve --policy echo-step` answers. Every figure is
//! the median over the repeats with the min and max beside it, and TLS is
//! reported as a ratio to TCP in the same layout, measured in the same run.
//!
//!   cargo run --release -p detrive-tests --bin bench-topologies -- \
//!       [--steps 400] [--repeats 3] [--json bench/out/topologies.json]
//!
//! Three hosts need root (`ip netns`); without it those rows are skipped
//! and say so.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::Duration;

use detrive_tests::netns::{Host, Hosts, ROUTER_FROM_AGENT, ROUTER_FROM_SIM};
use detrive_tests::{Proc, binary, completed, fake_command, free_port};
use serde_json::{Value, json};

struct Options {
    steps: u32,
    repeats: usize,
    json: Option<PathBuf>,
}

fn options() -> Result<Options, String> {
    let mut o = Options {
        steps: 400,
        repeats: 3,
        json: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or(format!("{arg} needs a value"));
        match arg.as_str() {
            "--steps" => o.steps = value()?.parse().map_err(|e| format!("--steps: {e}"))?,
            "--repeats" => o.repeats = value()?.parse().map_err(|e| format!("--repeats: {e}"))?,
            "--json" => o.json = Some(value()?.into()),
            "-h" | "--help" => {
                return Err(
                    "usage: bench-topologies [--steps N] [--repeats R] [--json FILE]".into(),
                );
            }
            other => return Err(format!("unknown argument {other:?} (see --help)")),
        }
    }
    if o.steps == 0 || o.repeats == 0 {
        return Err("--steps and --repeats must be at least 1".into());
    }
    Ok(o)
}

/// Where each process runs and how it reaches the others.
struct Layout<'a> {
    name: &'static str,
    hosts: Option<&'a Hosts>,
    /// The router's flags (none: peer-to-peer, the simulator listens).
    router: Option<Vec<String>>,
    sim: Vec<String>,
    agent: Vec<String>,
}

fn detrive_cmd(args: &[String]) -> Result<Command, String> {
    let mut cmd = Command::new(binary("detrive")?);
    cmd.args(args);
    Ok(cmd)
}

fn spawn(layout: &Layout<'_>, host: Host, name: &str, cmd: &mut Command) -> Result<Proc, String> {
    match layout.hosts {
        Some(hosts) => hosts.spawn(host, name, cmd),
        None => Proc::spawn(name, cmd),
    }
}

/// One run: the simulator's summary.
fn run_once(layout: &Layout<'_>, steps: u32) -> Result<Value, String> {
    let mut router = match &layout.router {
        Some(flags) => {
            let mut args = vec!["router".to_owned()];
            args.extend(flags.iter().cloned());
            let mut r = spawn(layout, Host::Router, "router", &mut detrive_cmd(&args)?)?;
            r.wait_for_stderr("router up", Duration::from_secs(30))?;
            Some(r)
        }
        None => None,
    };
    let steps = steps.to_string();
    let zenoh: Vec<&std::ffi::OsStr> = layout.sim.iter().map(AsRef::as_ref).collect();
    let sim_args = [
        "--world",
        "bench",
        "--vehicles",
        "1",
        "--steps",
        &steps,
        "--width",
        "256",
        "--height",
        "256",
        "--expect",
        "echo-step",
        "--deadline-ms",
        "5000",
        "--wait-agents-s",
        "60",
    ];
    let mut sim_cmd = fake_command(&zenoh, &sim_args)?;
    let sim = spawn(layout, Host::Sim, "simulator", &mut sim_cmd)?;
    let mut agent_args: Vec<String> = ["serve", "--world", "bench", "--policy", "echo-step"]
        .iter()
        .map(ToString::to_string)
        .collect();
    agent_args.extend(
        [
            "--exit-with-world",
            "--report-every-s",
            "0",
            "--wait-s",
            "60",
        ]
        .iter()
        .map(ToString::to_string),
    );
    agent_args.extend(layout.agent.iter().cloned());
    let agent = spawn(layout, Host::Agent, "agent", &mut detrive_cmd(&agent_args)?)?;
    let sim_out = sim.finish(Duration::from_secs(600))?;
    let _ = agent.finish(Duration::from_secs(30));
    if let Some(r) = router.as_mut() {
        r.kill();
    }
    if !sim_out.success {
        return Err(format!(
            "{}: simulator failed:\n{}",
            layout.name, sim_out.stderr
        ));
    }
    let summary: Value = serde_json::from_str(&sim_out.stdout).map_err(|e| e.to_string())?;
    if summary["mismatches"] != 0 || summary["fallbacks"] != 0 {
        return Err(format!("{}: not exact: {summary}", layout.name));
    }
    Ok(summary)
}

/// Median, min and max.
fn spread(mut values: Vec<f64>) -> Value {
    values.sort_by(f64::total_cmp);
    let median = values[values.len() / 2];
    json!({ "median": median, "min": values[0], "max": values[values.len() - 1] })
}

fn measure(layout: &Layout<'_>, o: &Options) -> Result<Value, String> {
    let mut p50 = Vec::new();
    let mut p99 = Vec::new();
    let mut rate = Vec::new();
    for _ in 0..o.repeats {
        let s = run_once(layout, o.steps)?;
        p50.push(s["round_trip_ms"]["p50_ms"].as_f64().unwrap_or(f64::NAN));
        p99.push(s["round_trip_ms"]["p99_ms"].as_f64().unwrap_or(f64::NAN));
        rate.push(s["steps_per_s"].as_f64().unwrap_or(f64::NAN));
    }
    Ok(json!({
        "layout": layout.name,
        "p50_ms": spread(p50),
        "p99_ms": spread(p99),
        "steps_per_s": spread(rate),
    }))
}

fn strings(v: &[&str]) -> Vec<String> {
    v.iter().map(ToString::to_string).collect()
}

fn certs(dir: &Path, hosts: &str) -> Result<(), String> {
    let _ = std::fs::remove_dir_all(dir);
    let mut cmd = Command::new(binary("detrive")?);
    let out = cmd
        .args([
            "certs",
            "--names",
            "router,simulator,agent",
            "--hosts",
            hosts,
            "--out",
        ])
        .arg(dir);
    completed(out).map(drop)
}

fn tls_client(lab: &Path, who: &str, endpoint: &str) -> Vec<String> {
    vec![
        "--zenoh-config".into(),
        lab.join(format!("{who}.json5"))
            .to_string_lossy()
            .into_owned(),
        "--mode".into(),
        "client".into(),
        "--connect".into(),
        endpoint.into(),
    ]
}

fn main() -> ExitCode {
    match bench() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench-topologies: {e}");
            ExitCode::FAILURE
        }
    }
}

fn bench() -> Result<(), String> {
    let o = options()?;
    let scratch =
        std::env::temp_dir().join(format!("detrive-bench-topologies-{}", std::process::id()));
    let local_lab = scratch.join("local");
    certs(&local_lab, "localhost,127.0.0.1")?;
    let mut rows = Vec::new();

    let port = free_port().map_err(|e| e.to_string())?;
    let p2p = format!("tcp/127.0.0.1:{port}");
    let port = free_port().map_err(|e| e.to_string())?;
    let tcp = format!("tcp/127.0.0.1:{port}");
    let port = free_port().map_err(|e| e.to_string())?;
    let (tls_listen, tls) = (
        format!("tls/127.0.0.1:{port}"),
        format!("tls/localhost:{port}"),
    );
    let client = |endpoint: &str| strings(&["--mode", "client", "--connect", endpoint]);
    let one_host = [
        Layout {
            name: "one host, peer to peer (TCP)",
            hosts: None,
            router: None,
            sim: strings(&["--listen", &p2p]),
            agent: strings(&["--connect", &p2p]),
        },
        Layout {
            name: "one host, through a router (TCP)",
            hosts: None,
            router: Some(strings(&["--listen", &tcp])),
            sim: client(&tcp),
            agent: client(&tcp),
        },
        Layout {
            name: "one host, through a router (mutual TLS)",
            hosts: None,
            router: Some(vec![
                "--listen".into(),
                tls_listen.clone(),
                "--zenoh-config".into(),
                local_lab
                    .join("router.json5")
                    .to_string_lossy()
                    .into_owned(),
            ]),
            sim: tls_client(&local_lab, "simulator", &tls),
            agent: tls_client(&local_lab, "agent", &tls),
        },
    ];
    for layout in &one_host {
        eprintln!("bench-topologies: {}", layout.name);
        rows.push(measure(layout, &o)?);
    }

    match Hosts::new() {
        Ok(hosts) => {
            let lab = scratch.join("hosts");
            certs(&lab, &format!("{ROUTER_FROM_SIM},{ROUTER_FROM_AGENT}"))?;
            let three = [
                Layout {
                    name: "three hosts, through a router (TCP)",
                    hosts: Some(&hosts),
                    router: Some(strings(&["--listen", "tcp/0.0.0.0:7447"])),
                    sim: client(&format!("tcp/{ROUTER_FROM_SIM}:7447")),
                    agent: client(&format!("tcp/{ROUTER_FROM_AGENT}:7447")),
                },
                Layout {
                    name: "three hosts, through a router (mutual TLS)",
                    hosts: Some(&hosts),
                    router: Some(vec![
                        "--listen".into(),
                        "tls/0.0.0.0:7447".into(),
                        "--zenoh-config".into(),
                        lab.join("router.json5").to_string_lossy().into_owned(),
                    ]),
                    sim: tls_client(&lab, "simulator", &format!("tls/{ROUTER_FROM_SIM}:7447")),
                    agent: tls_client(&lab, "agent", &format!("tls/{ROUTER_FROM_AGENT}:7447")),
                },
            ];
            for layout in &three {
                eprintln!("bench-topologies: {}", layout.name);
                rows.push(measure(layout, &o)?);
            }
        }
        Err(e) => eprintln!("bench-topologies: three hosts skipped: {e}"),
    }

    let median = |row: &Value, what: &str| row[what]["median"].as_f64().unwrap_or(f64::NAN);
    let ratio = |tcp: usize, tls: usize| -> Option<f64> {
        Some(median(rows.get(tls)?, "p50_ms") / median(rows.get(tcp)?, "p50_ms"))
    };
    let tls_cost = json!({
        "one_host_p50_ratio": ratio(1, 2),
        "three_hosts_p50_ratio": ratio(3, 4),
    });
    println!(
        "{:<44} {:>22} {:>22} {:>20}",
        "layout (256x256 RGB camera, 1 vehicle)",
        "p50 ms (min-max)",
        "p99 ms (min-max)",
        "steps/s (min-max)"
    );
    for row in &rows {
        let cell = |what: &str| {
            format!(
                "{:.2} ({:.2}-{:.2})",
                median(row, what),
                row[what]["min"].as_f64().unwrap_or(f64::NAN),
                row[what]["max"].as_f64().unwrap_or(f64::NAN)
            )
        };
        println!(
            "{:<44} {:>22} {:>22} {:>20}",
            row["layout"].as_str().unwrap_or(""),
            cell("p50_ms"),
            cell("p99_ms"),
            cell("steps_per_s")
        );
    }
    println!("TLS / TCP at p50: {tls_cost}");
    let report = json!({
        "steps": o.steps,
        "repeats": o.repeats,
        "camera": "256x256 RGB8",
        "rows": rows,
        "tls_cost": tls_cost,
    });
    if let Some(path) = &o.json {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
        }
        std::fs::write(
            path,
            serde_json::to_string_pretty(&report).unwrap_or_default(),
        )
        .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let _ = std::fs::remove_dir_all(&scratch);
    Ok(())
}
