//! The `detrive` command line.

use std::path::PathBuf;
use std::process::ExitCode;

mod bench_cmd;
mod dagger_cmd;
mod eval_cmd;
mod expert_cmd;
mod model_cmd;
mod train_cmd;

use clap::{Parser, Subcommand};
use detrive_agent::policy::ModelPolicy;
use detrive_agent::{doctor, inspect};
use detrive_bridge::ZenohArgs;
use detrive_bridge::cli::ServeArgs;
use detrive_bridge::policy::{Policy, Scripted, ScriptedKind};
use model_cmd::{ModelCommand, ServedModelArgs};

/// Detrive: a Zenoh sim-to-agent bridge with the Detrive driving agent.
///
/// Simulator adapters (MuJoCo, SUMO, your own) publish camera frames, speed
/// and the route on `detrive/v1/<world>/<vehicle>/...`; an agent subscribes,
/// runs the policy and answers each step with steer / throttle / brake.
/// See PROTOCOL.md for the wire format and README.md for the status of each
/// capability.
#[derive(Parser, Debug)]
#[command(name = "detrive", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

// Parsed once per process: the size difference between variants costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Subcommand, Debug)]
enum Command {
    /// Check that libtorch loads and computes on this machine.
    ///
    /// Prints a JSON report (libtorch threads, CUDA devices, a convolution
    /// checked against its exact result) and exits non-zero if a check fails.
    ///
    /// Example: `detrive doctor --device cuda`
    Doctor {
        /// Where to run the check: `cpu` or `cuda`.
        #[arg(long, default_value = "cpu", value_parser = ["cpu", "cuda"])]
        device: String,
    },
    /// Serve a world's vehicles with a policy, over Zenoh.
    ///
    /// Waits for the simulator of --world, claims the chosen vehicles
    /// (refused if another agent holds one), then answers every step of
    /// every vehicle with the policy's action, echoing the step. Stops on
    /// Ctrl-C and prints the final metrics.
    ///
    /// With --checkpoint the policy is that model (Detrive or CILRS): one
    /// batched forward pass per step, PID control per vehicle. Without it,
    /// one of the conformance kit's scripted policies: `constant`,
    /// `echo-step` (controls encode the step, so a simulator can check each
    /// applied action), `slow` (echo-step after --slow-ms) and `failing`
    /// (every batch fails: the bridge must brake, log and count).
    ///
    /// Examples, with the fake simulator of the conformance kit:
    ///
    ///   python -m detrive_sim.fake --vehicles 8 --listen tcp/127.0.0.1:7447 --expect echo-step
    ///
    ///   detrive serve --policy echo-step --connect tcp/127.0.0.1:7447
    ///
    ///   detrive serve --checkpoint compact.safetensors --connect tcp/127.0.0.1:7447
    Serve {
        #[command(flatten)]
        zenoh: ZenohArgs,
        #[command(flatten)]
        serve: ServeArgs,
        /// A scripted policy to drive with (when no --checkpoint is given).
        #[arg(
            long,
            value_enum,
            default_value = "echo-step",
            conflicts_with = "checkpoint"
        )]
        policy: ScriptedKind,
        #[command(flatten)]
        model: ServedModelArgs,
        /// Delay per batch of the `slow` policy, milliseconds.
        #[arg(long, default_value_t = 100)]
        slow_ms: u64,
        /// Stop after this many seconds (default: run until Ctrl-C).
        #[arg(long, value_name = "SECONDS")]
        duration_s: Option<f64>,
        #[command(flatten)]
        video: eval_cmd::VideoArgs,
    },
    /// Run a Zenoh router with the project's defaults.
    ///
    /// Across machines, simulators and agents connect to a router
    /// (`--mode client --connect tcp/ROUTER:7447`) instead of to each other;
    /// a stock `zenohd` works the same. Listens on tcp/0.0.0.0:7447 unless
    /// --listen says otherwise; TLS, authentication and access control come
    /// from a Zenoh config file (--zenoh-config). Stops on Ctrl-C.
    ///
    /// Example: `detrive router --listen tcp/0.0.0.0:7447`
    Router {
        #[command(flatten)]
        zenoh: ZenohArgs,
        /// Stop after this many seconds.
        #[arg(long, value_name = "SECONDS")]
        duration_s: Option<f64>,
    },
    /// Build training shards from MCAP recordings of any simulator.
    ///
    /// One shard per recording (`OUT/<name>.safetensors`, the layout `detrive
    /// train` reads): a sample for every step (or every --every-th) with a
    /// camera frame, speed, route and expert label; the ground-truth image
    /// boxes become detection targets when every such step has them. Record
    /// with the simulator's privileged keys on, for example:
    ///
    ///   python -m detrive_sim.mujoco run --driver expert --privileged objects,expert ...
    ///
    ///   detrive record --world W --out run.mcap --exit-with-world ...
    ///
    ///   detrive dataset --recording run.mcap --out data/recorded
    ///
    /// With --describe, prints what the labels of existing shards hold
    /// instead, per scenario family (a shard's name without its trailing
    /// `-<number>`) and in all: the speed's 5th, 50th and 95th percentiles;
    /// the shares standing still (below 0.5 m/s), whose plan stops (the last
    /// waypoint within 2 m), whose plan slows (moving at 1 m/s or more and
    /// the last step between waypoints under three quarters of the first),
    /// in which the expert brakes, and with a pedestrian's box in the image.
    /// A student learns to stop only from labels that stop: compare
    /// teachers' data here.
    ///
    ///   detrive dataset --describe data/mujoco-train [--json]
    Dataset {
        /// MCAP recordings (repeatable).
        #[arg(long, required_unless_present = "describe")]
        recording: Vec<PathBuf>,
        /// Directory of the shards.
        #[arg(long, required_unless_present = "describe")]
        out: Option<PathBuf>,
        /// Describe these shards or directories of shards (repeatable) instead of building any.
        #[arg(long, conflicts_with_all = ["recording", "out"])]
        describe: Vec<PathBuf>,
        /// With --describe: print JSON instead of the table.
        #[arg(long, requires = "describe")]
        json: bool,
        /// The model the images are sized for (preset or config JSON).
        #[arg(long, default_value = "compact")]
        config: String,
        /// Take every N-th step.
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u64).range(1..))]
        every: u64,
    },
    /// Make a lab's certificates for Zenoh's TLS with client certificates.
    ///
    /// Writes DIR/ca.pem (every party's root certificate) and DIR/ca.key
    /// (keep it private), then for each name NAME.pem, NAME.key (mode 0600)
    /// and NAME.json5, a Zenoh config with TLS, mutual TLS and name
    /// verification on. The certificate's common name is NAME, which Zenoh's
    /// access control matches (`cert_common_names`). Give --hosts the names
    /// or addresses listeners are reached by.
    ///
    /// Example, one router and two parties:
    ///
    ///   detrive certs --out lab --names router,simulator,agent --hosts router.lab,10.0.0.1
    ///
    ///   detrive router --zenoh-config lab/router.json5 --listen tls/0.0.0.0:7447
    ///
    ///   detrive serve --zenoh-config lab/agent.json5 --mode client --connect tls/router.lab:7447 ...
    Certs {
        /// Directory of the files.
        #[arg(long)]
        out: PathBuf,
        /// Identities, comma-separated (letters, digits, '-', '_', '.').
        #[arg(long, value_delimiter = ',', required = true)]
        names: Vec<String>,
        /// DNS names and IP addresses the certificates are valid for.
        #[arg(long, value_delimiter = ',', default_value = "localhost,127.0.0.1")]
        hosts: Vec<String>,
        /// Validity in days.
        #[arg(long, default_value_t = 365)]
        days: u32,
    },
    /// Write a router config whose access control follows a roster.
    ///
    /// The roster (JSON5) names the simulators, the evaluators and the
    /// agents with the vehicles each may drive. The router config written to
    /// --out is --router-config (for example the router.json5 of `detrive
    /// certs`) with an `access_control` block: an agent may claim and drive
    /// only its vehicles and receives only their sensors, no events and no
    /// privileged keys (unless its entry says `privileged: true`); an
    /// evaluator receives everything and publishes nothing; a simulator may
    /// do anything in its world; anyone else is denied. Identities are the
    /// certificates' common names (`auth: "tls"`, the default) or the user
    /// names of user/password authentication (`auth: "usrpwd"`).
    ///
    /// Example roster:
    ///
    ///   { world: "lab", simulators: ["simulator"], evaluators: ["evaluator"],
    ///     agents: [{ identity: "agent-a", vehicles: ["ego0", "ego1"] },
    ///              { identity: "agent-b", vehicles: ["ego2", "ego3"] }] }
    ///
    ///   detrive acl --roster roster.json5 --router-config lab/router.json5 --out lab/router-acl.json5
    ///
    ///   detrive router --zenoh-config lab/router-acl.json5 --listen tls/0.0.0.0:7447
    Acl {
        /// The roster (JSON5).
        #[arg(long)]
        roster: PathBuf,
        /// The router config to add access control to (default: an empty
        /// config with multicast scouting off).
        #[arg(long, value_name = "FILE")]
        router_config: Option<PathBuf>,
        /// Where to write the router's config.
        #[arg(long)]
        out: PathBuf,
    },
    /// Benchmark baseline: a bare Zenoh echo, no protocol.
    ///
    /// Answers every sample on --request with --reply-bytes on --reply, in
    /// the same process layout as `detrive serve`. `python -m
    /// detrive_sim.bench_bridge` runs it to measure what the bridge adds.
    #[command(hide = true)]
    RawEcho {
        #[command(flatten)]
        zenoh: ZenohArgs,
        /// Key to answer.
        #[arg(long, default_value = "detrive-bench/request")]
        request: String,
        /// Key to reply on.
        #[arg(long, default_value = "detrive-bench/reply")]
        reply: String,
        /// Size of each reply.
        #[arg(long, default_value_t = 96)]
        reply_bytes: usize,
    },
    /// Record a world's keys into an MCAP file.
    ///
    /// Subscribes to every key of --world (sensors, actions, episodes,
    /// events, privileged data) and writes one MCAP channel per key with
    /// the protocol payloads unchanged (message encoding
    /// `application/x-detrive`). The file is flushed every --flush-every-s,
    /// so a killed recorder leaves it readable up to then. Stops on Ctrl-C,
    /// after --duration-s, or with --exit-with-world when the simulator
    /// leaves; prints what it wrote as JSON.
    ///
    /// Example: `detrive record --world eval --connect tcp/127.0.0.1:7447 --out eval.mcap`
    Record {
        #[command(flatten)]
        zenoh: ZenohArgs,
        /// The world to record (default: every world).
        #[arg(long)]
        world: Option<detrive_protocol::WorldId>,
        /// The MCAP file to write.
        #[arg(long)]
        out: PathBuf,
        /// Close the chunk and flush the file this often, seconds.
        #[arg(long, default_value_t = 1.0)]
        flush_every_s: f64,
        /// Stop when the simulator of --world leaves.
        #[arg(long, requires = "world")]
        exit_with_world: bool,
        /// With --exit-with-world: how long the simulator may be gone
        /// before the recorder stops (a link that drops for a moment takes
        /// its presence with it until it heals; a simulator that exits
        /// withdraws its world, and the recorder then stops at once). 0: as
        /// soon as the presence goes.
        #[arg(
            long,
            default_value_t = 0.0,
            value_name = "SECONDS",
            requires = "exit_with_world"
        )]
        exit_grace_s: f64,
        /// With --exit-with-world: once the simulator has left, go on
        /// recording until nothing has arrived for this long (at most ten
        /// times it), so the last step's messages, still on their way on
        /// other links, are in the file.
        #[arg(
            long,
            default_value_t = 0.5,
            value_name = "SECONDS",
            requires = "exit_with_world"
        )]
        drain_s: f64,
        /// Stop after this many seconds.
        #[arg(long, value_name = "SECONDS")]
        duration_s: Option<f64>,
    },
    /// Republish an MCAP recording on Zenoh, or describe it (--info).
    ///
    /// Each message goes out on its recorded key with the recorded timing
    /// scaled by --speed (0: as fast as possible). A file whose recorder
    /// was killed replays up to its last flushed chunk.
    ///
    /// Example: `detrive replay eval.mcap --speed 2 --listen tcp/127.0.0.1:7447`
    Replay {
        #[command(flatten)]
        zenoh: ZenohArgs,
        /// The recording.
        file: PathBuf,
        /// Playback speed (1 = real time).
        #[arg(long, default_value_t = 1.0)]
        speed: f64,
        /// Wait up to this long for a subscriber before starting, seconds.
        #[arg(long, default_value_t = 5.0)]
        wait_subscribers_s: f64,
        /// Only read the file and print what it holds.
        #[arg(long)]
        info: bool,
    },
    /// Decode protocol payload files and print them as JSON.
    ///
    /// Useful when writing an adapter: dump the bytes your simulator
    /// publishes to a file and see what a Detrive agent reads, or the
    /// exact reason it refuses them.
    ///
    /// Example: `detrive inspect protocol/tests/vectors/action.bin`
    Inspect {
        /// Payload files (one message each).
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Drive a suite over the bridge and score it by the leaderboard rules.
    ///
    /// Starts the simulator (`python -m detrive_sim.mujoco run`) as its own
    /// process and serves it with --policy (a checkpoint) from this one, or
    /// lets the expert drive (`--policy expert`); writes OUT/results.json
    /// (`global` and `routes`) and prints the table.
    ///
    /// Example: `detrive eval --suite test --policy models/compact.safetensors --out runs/eval`
    Eval(eval_cmd::EvalArgs),
    /// Time the whole system: the fake simulator against this agent, per fleet size.
    ///
    /// For each --vehicles count, starts the conformance kit's fake
    /// simulator (`python -m detrive_sim.fake`, 256x256 RGB frames, speed
    /// and route, unpaced lockstep) as its own process and serves every
    /// vehicle from this one over Zenoh, as `detrive eval` does. Prints
    /// steps per second, the simulator's round trip and the batch sizes;
    /// with --checkpoint also the largest fleet served at 20 Hz. A run in
    /// which any step lost its action, fell back or (echo-step) answered
    /// the wrong step is an error, not a figure. `make bench` runs it.
    /// It prints a line a run; the bridge logs only its warnings here
    /// (`RUST_LOG=info` for its notes on each run).
    ///
    /// Example: `detrive bench --vehicles 1,4,8,12 --steps 100 --checkpoint models/compact-mujoco.safetensors`
    Bench(bench_cmd::BenchArgs),
    /// DAgger: the student drives, the expert labels, mix half and half, retrain.
    ///
    /// Example: `detrive dagger --init runs/compact/best.safetensors --data data/mujoco-train --out runs/dagger`
    Dagger(dagger_cmd::DaggerArgs),
    /// The RL expert (Roach-style PPO on the bird's-eye view): `train`.
    Expert {
        #[command(subcommand)]
        command: expert_cmd::ExpertCommand,
    },
    /// Train a model by imitation from collected shards.
    ///
    /// Example: `detrive train --config compact --data data/mujoco-train --out runs/compact`
    Train(train_cmd::TrainArgs),
    /// Model configs and checkpoints: print, initialise, describe, run, time.
    ///
    /// Example: `detrive model init --config compact --out compact.safetensors`
    Model {
        #[command(subcommand)]
        command: ModelCommand,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    // zenoh-link-unixsock_stream warns on every link it opens from an
    // unnamed client socket (the child worlds' links), then uses the link:
    // its errors still show. `detrive bench` prints its own progress, a
    // line a run: the bridge's notes on each run it serves (serving, the
    // simulator left, final counts) would bury it, so only its warnings
    // show there.
    let mut filter = "info,zenoh=warn,zenoh_link_unixsock_stream::unicast=error".to_owned();
    if matches!(cli.command, Command::Bench(_)) {
        filter.push_str(",detrive_bridge=warn");
    }
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(filter)),
        )
        .with_writer(std::io::stderr)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .init();
    match run(cli.command) {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {}", error_chain(&err));
            ExitCode::FAILURE
        }
    }
}

/// An error and its causes, `: `-joined as `{:#}` does, without a cause
/// that the message before it already ends with (the errors that show
/// their source, `path: No such file or directory`, would repeat it).
fn error_chain(err: &anyhow::Error) -> String {
    let mut out = String::new();
    for cause in err.chain() {
        let text = cause.to_string();
        if out.ends_with(&text) {
            continue;
        }
        if !out.is_empty() {
            out.push_str(": ");
        }
        out.push_str(&text);
    }
    out
}

/// The async runtime of the Zenoh commands: two workers, named threads.
fn io_runtime() -> std::io::Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .thread_name("detrive-io")
        .enable_all()
        .build()
}

/// Set once Ctrl-C or SIGTERM has reached [`stop_signal`].
static INTERRUPTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Whether Ctrl-C or SIGTERM has stopped a server of this process: a
/// command that serves a simulator it started then stops it and reports
/// nothing (an evaluation would otherwise score the drive without its agent).
fn interrupted() -> bool {
    INTERRUPTED.load(std::sync::atomic::Ordering::SeqCst)
}

/// Ctrl-C or SIGTERM (and [`interrupted`] from then on).
async fn stop_signal() {
    let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()).ok();
    tokio::select! {
        _ = tokio::signal::ctrl_c() => {}
        _ = async {
            match term.as_mut() {
                Some(t) => { t.recv().await; }
                None => std::future::pending::<()>().await,
            }
        } => {}
    }
    INTERRUPTED.store(true, std::sync::atomic::Ordering::SeqCst);
}

/// Serves until the shutdown signal (or `duration_s`), then prints the metrics.
fn serve_with<P: Policy>(
    zenoh: ZenohArgs,
    serve: ServeArgs,
    policy: P,
    duration_s: Option<f64>,
) -> anyhow::Result<()> {
    let json = serve_report(zenoh, &serve, policy, duration_s, false)?;
    println!("{json}");
    Ok(())
}

/// Serves and returns the final metrics as JSON (also written to --metrics-json).
fn serve_report<P: Policy>(
    zenoh: ZenohArgs,
    serve: &ServeArgs,
    policy: P,
    duration_s: Option<f64>,
    ground_truth: bool,
) -> anyhow::Result<String> {
    let mut config = serve.config()?;
    if ground_truth {
        // The RL expert reads the bird's-eye view and the ego state.
        config.ground_truth = vec![
            detrive_protocol::Privileged::Bev,
            detrive_protocol::Privileged::Ego,
        ];
    }
    let shutdown = async move {
        match duration_s {
            Some(s) => tokio::time::sleep(std::time::Duration::from_secs_f64(s)).await,
            None => stop_signal().await,
        }
    };
    let report = io_runtime()?.block_on(zenoh.with_session(async |session| {
        detrive_bridge::serve(session, config, policy, shutdown).await
    }))?;
    let json = serde_json::to_string_pretty(&report)?;
    if let Some(path) = &serve.metrics_json {
        std::fs::write(path, &json)
            .map_err(|e| anyhow::anyhow!("writing {}: {e}", path.display()))?;
    }
    Ok(json)
}

fn run(command: Command) -> anyhow::Result<ExitCode> {
    match command {
        Command::Doctor { device } => {
            let device = match device.as_str() {
                "cuda" if !tch::Cuda::is_available() => {
                    anyhow::bail!("--device cuda: libtorch sees no CUDA device on this machine")
                }
                "cuda" => tch::Device::Cuda(0),
                _ => tch::Device::Cpu,
            };
            let report = doctor::run(device);
            println!("{}", serde_json::to_string_pretty(&report)?);
            Ok(if report.ok() {
                ExitCode::SUCCESS
            } else {
                eprintln!("error: the convolution check gave a wrong result");
                ExitCode::FAILURE
            })
        }
        Command::Serve {
            zenoh,
            serve,
            policy,
            model,
            slow_ms,
            duration_s,
            video,
        } => {
            if video.video.is_some() && model.checkpoint.is_none() {
                anyhow::bail!("--video draws a model's predictions: it needs --checkpoint");
            }
            match (model.load()?, &model.checkpoint) {
                (Some(loaded), Some(path)) => {
                    tracing::info!(
                        "model {} from {} ({} parameters)",
                        loaded.config().name,
                        path.display(),
                        loaded.parameter_count()
                    );
                    let policy = video.attach(ModelPolicy::new(loaded), None)?;
                    serve_with(zenoh, serve, policy, duration_s)?;
                }
                _ => {
                    let policy = Scripted::new(policy, std::time::Duration::from_millis(slow_ms));
                    serve_with(zenoh, serve, policy, duration_s)?;
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Record {
            zenoh,
            world,
            out,
            flush_every_s,
            exit_with_world,
            exit_grace_s,
            drain_s,
            duration_s,
        } => {
            let config = detrive_bridge::record::RecordConfig {
                world,
                path: out,
                flush_every: std::time::Duration::from_secs_f64(flush_every_s.max(0.01)),
                exit_with_world,
                exit_grace: std::time::Duration::from_secs_f64(exit_grace_s.max(0.0)),
                drain: std::time::Duration::from_secs_f64(drain_s.max(0.0)),
            };
            let shutdown = async move {
                match duration_s {
                    Some(s) => tokio::time::sleep(std::time::Duration::from_secs_f64(s)).await,
                    None => stop_signal().await,
                }
            };
            let report = io_runtime()?.block_on(zenoh.with_session(async |session| {
                detrive_bridge::record::record(session, config, shutdown)
                    .await
                    .map_err(|e| detrive_bridge::BridgeError::Recording(e.to_string()))
            }))?;
            println!("{}", serde_json::to_string_pretty(&report)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Replay {
            zenoh,
            file,
            speed,
            wait_subscribers_s,
            info,
        } => {
            let report = if info {
                detrive_bridge::record::read(&file)?.1
            } else {
                let config = detrive_bridge::record::ReplayConfig {
                    path: file,
                    speed,
                    wait_subscribers: std::time::Duration::from_secs_f64(wait_subscribers_s),
                };
                io_runtime()?.block_on(zenoh.with_session(async |session| {
                    detrive_bridge::record::replay(session, config)
                        .await
                        .map_err(|e| detrive_bridge::BridgeError::Recording(e.to_string()))
                }))?
            };
            println!("{}", serde_json::to_string_pretty(&report)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Eval(args) => {
            eval_cmd::run(args)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Bench(args) => {
            bench_cmd::run(args)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Dagger(args) => {
            dagger_cmd::run(args)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Expert { command } => {
            expert_cmd::run(command)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Train(args) => {
            train_cmd::run(args)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Model { command } => {
            model_cmd::run(command)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Dataset { describe, json, .. } if !describe.is_empty() => {
            let paths = detrive_agent::train::dataset::shard_paths(&describe)?;
            if paths.is_empty() {
                let shown: Vec<String> = describe.iter().map(|p| p.display().to_string()).collect();
                anyhow::bail!("no .safetensors shards in {}", shown.join(", "));
            }
            let description = detrive_agent::train::describe::describe(&paths)?;
            if json {
                println!("{}", serde_json::to_string_pretty(&description)?);
            } else {
                print!("{}", description.table());
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Dataset {
            recording,
            out,
            config,
            every,
            ..
        } => {
            let out = out.ok_or_else(|| anyhow::anyhow!("--out is required"))?;
            let image = model_cmd::parse_config(&config)?.image;
            let mut reports = Vec::new();
            for path in &recording {
                let report = detrive_agent::train::recording::shard_from_recording(
                    path,
                    &out,
                    (image.height, image.width),
                    every,
                )?;
                eprintln!(
                    "{}: {} samples{} -> {}",
                    path.display(),
                    report.samples,
                    if report.boxes { " with boxes" } else { "" },
                    report.shard.display()
                );
                reports.push(report);
            }
            println!("{}", serde_json::to_string_pretty(&reports)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Certs {
            out,
            names,
            hosts,
            days,
        } => {
            let pki = detrive_bridge::certs::lab_pki(&out, &names, &hosts, days)?;
            println!("{}", serde_json::to_string_pretty(&pki)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Acl {
            roster,
            router_config,
            out,
        } => {
            let roster = detrive_bridge::acl::Roster::from_file(&roster)?;
            let report =
                detrive_bridge::acl::write_router_config(&roster, router_config.as_deref(), &out)?;
            println!("{}", serde_json::to_string_pretty(&report)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::Router {
            mut zenoh,
            duration_s,
        } => {
            if zenoh
                .mode
                .is_some_and(|m| m != detrive_bridge::session::Mode::Router)
            {
                anyhow::bail!("detrive router runs in router mode; drop --mode");
            }
            zenoh.mode = Some(detrive_bridge::session::Mode::Router);
            if zenoh.listen.is_empty() && zenoh.zenoh_config.is_none() {
                zenoh.listen.push("tcp/0.0.0.0:7447".into());
            }
            let listen = zenoh.listen.clone();
            io_runtime()?.block_on(zenoh.with_session(async |session| {
                let zid = session.zid().to_string();
                tracing::info!(zid = %zid, listen = ?listen, "router up");
                match duration_s {
                    Some(s) => tokio::time::sleep(std::time::Duration::from_secs_f64(s)).await,
                    None => stop_signal().await,
                }
                println!("{}", serde_json::json!({ "zid": zid, "listen": listen }));
                Ok(())
            }))?;
            Ok(ExitCode::SUCCESS)
        }
        Command::RawEcho {
            zenoh,
            request,
            reply,
            reply_bytes,
        } => {
            let answered = io_runtime()?.block_on(zenoh.with_session(async |session| {
                detrive_bridge::raw_echo::run(session, &request, &reply, reply_bytes, stop_signal())
                    .await
            }))?;
            eprintln!("raw-echo: answered {answered} samples");
            Ok(ExitCode::SUCCESS)
        }
        Command::Inspect { files } => {
            let mut failed = false;
            for file in &files {
                match inspect::file_to_json(file) {
                    Ok(json) => println!("{json}"),
                    Err(err) => {
                        eprintln!("error: {}", error_chain(&err));
                        failed = true;
                    }
                }
            }
            Ok(if failed {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::error_chain;

    #[test]
    fn an_error_chain_names_each_cause_once() {
        #[derive(Debug, thiserror::Error)]
        #[error("x.safetensors: {source}")]
        struct ShowsItsSource {
            source: std::io::Error,
        }
        let io = std::io::Error::new(std::io::ErrorKind::NotFound, "No such file");
        let err =
            anyhow::Error::new(ShowsItsSource { source: io }).context("--teacher x.safetensors");
        assert_eq!(
            error_chain(&err),
            "--teacher x.safetensors: x.safetensors: No such file"
        );
        // A cause the message does not show is named.
        let err = anyhow::anyhow!("inner").context("outer");
        assert_eq!(error_chain(&err), "outer: inner");
    }
}
