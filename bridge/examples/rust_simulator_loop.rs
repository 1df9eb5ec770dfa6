//! The floor under a simulator runtime: the simulator's side of the step
//! protocol in Rust alone, timed like `bench_bridge`'s bridge rows, against
//! a raw Zenoh ping-pong from Rust, the two loops taking turns a block of
//! steps at a time.
//!
//! `bench_bridge` times both simulator runtimes, the Python one and the
//! native one (`sim_adapters/native`: the step's Zenoh side in Rust behind
//! Python calls). This example does the same step with no Python at all,
//! with `detrive serve --policy echo-step` as the agent: what is left
//! between the native runtime's row and this one is the Python of a step
//! (its messages made, its fields handed over, its action turned into
//! objects). It is a measurement, not a runtime: one vehicle, lockstep, no
//! deadline handling beyond a timeout, no claim arbitration beyond
//! following the first claim.
//!
//! ```text
//! cargo build --release --workspace --example rust_simulator_loop
//! target/release/examples/rust_simulator_loop --detrive target/release/detrive \
//!     [--shm off|on|both] [--steps 1000] [--repeats 3] [--json FILE]
//! ```
//!
//! Each repeat prints both loops' median and p99 and their ratio; the JSON
//! holds, per shared-memory mode, the medians over the repeats and each
//! repeat's ratio. `make bench-all` runs it.

use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use anyhow::{Context, Result, anyhow, bail};
use detrive_bridge::metrics::LatencyWindow;
use detrive_protocol::codec;
use detrive_protocol::{
    Action, AgentId, CameraFrame, Encoding, Fallback, Header, ImageFormat, Intrinsics, Key,
    NavCommand, Pattern, Pixels, Pose3, Route, SensorId, SensorSpec, Speed, StepMode, VehicleId,
    VehicleSpec, WorldId, WorldInfo,
};
use zenoh::Wait;
use zenoh::liveliness::LivelinessToken;
use zenoh::pubsub::Publisher;
use zenoh::qos::CongestionControl;
use zenoh::sample::SampleKind;
use zenoh::{Config, Session};

const WIDTH: u32 = 256;
const HEIGHT: u32 = 256;
const BLOCK: usize = 100;
const WARMUP: usize = 100;
const REWARM: usize = 5;
const TIMEOUT: Duration = Duration::from_secs(5);

struct Options {
    detrive: PathBuf,
    shm: Vec<bool>,
    steps: usize,
    repeats: usize,
    json: Option<PathBuf>,
}

const USAGE: &str = "usage: rust_simulator_loop --detrive PATH [--shm off|on|both] [--steps N] [--repeats R] [--json FILE]";

fn options() -> Result<Options> {
    let (mut detrive, mut shm, mut steps, mut repeats, mut json) =
        (None, vec![false], 1000, 3, None);
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || {
            args.next()
                .with_context(|| format!("{arg} needs a value; {USAGE}"))
        };
        match arg.as_str() {
            "--detrive" => detrive = Some(PathBuf::from(value()?)),
            "--shm" => {
                shm = match value()?.as_str() {
                    "off" => vec![false],
                    "on" => vec![true],
                    "both" => vec![false, true],
                    other => bail!("--shm is off, on or both, not {other:?}"),
                }
            }
            "--steps" => steps = value()?.parse().context("--steps")?,
            "--repeats" => repeats = value()?.parse().context("--repeats")?,
            "--json" => json = Some(PathBuf::from(value()?)),
            "-h" | "--help" => bail!("{USAGE}"),
            other => bail!("unknown argument {other:?}; {USAGE}"),
        }
    }
    let detrive = detrive.context(USAGE)?;
    if !detrive.is_file() {
        bail!(
            "{}: no such binary (cargo build --release --workspace)",
            detrive.display()
        );
    }
    if steps == 0 || repeats == 0 {
        bail!("--steps and --repeats must be at least 1");
    }
    Ok(Options {
        detrive,
        shm,
        steps,
        repeats,
        json,
    })
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("rust_simulator_loop: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

fn run() -> Result<()> {
    let o = options()?;
    let dir = std::env::temp_dir().join(format!("rust-simulator-loop-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let mut report = serde_json::Map::new();
    for &shm in &o.shm {
        let mode = if shm { "shm_on" } else { "shm_off" };
        let config_file = dir.join(format!("zenoh-{mode}.json5"));
        std::fs::write(
            &config_file,
            format!(
                r#"{{"scouting": {{"multicast": {{"enabled": false}}, "gossip": {{"enabled": false}}}},
                   "transport": {{"shared_memory": {{"enabled": {shm}}}}}}}"#
            ),
        )?;
        let mut sim = SimLoop::start(&o.detrive, &config_file, "rust-sim")?;
        // The raw payload: the frame's bytes plus a speed's and a route's, as bench_bridge's.
        let mut raw = RawLoop::start(&o.detrive, &config_file, sim.payload_bytes)?;
        println!(
            "shared memory {}: {} steps a repeat, turns of {BLOCK}",
            if shm { "on" } else { "off" },
            o.steps
        );
        let mut repeats = Vec::new();
        for _ in 0..o.repeats {
            // The bridge's own latency window: nearest-rank percentiles, as its metrics report.
            let (mut raw_ms, mut sim_ms) =
                (LatencyWindow::new(o.steps), LatencyWindow::new(o.steps));
            for start in (0..o.steps).step_by(BLOCK) {
                let n = BLOCK.min(o.steps - start);
                let warm = if start == 0 { WARMUP } else { REWARM };
                raw.run(n, warm)?.into_iter().for_each(|d| raw_ms.record(d));
                sim.run(n, warm)?.into_iter().for_each(|d| sim_ms.record(d));
            }
            let (raw_p50, raw_p99) = p50_p99(&raw_ms);
            let (sim_p50, sim_p99) = p50_p99(&sim_ms);
            println!(
                "raw {raw_p50:.3} ms (p99 {raw_p99:.3}), Rust simulator {sim_p50:.3} ms (p99 {sim_p99:.3}): ratio {:.2}",
                sim_p50 / raw_p50
            );
            repeats.push([raw_p50, sim_p50, sim_p50 / raw_p50]);
        }
        sim.close();
        raw.close();
        let column = |i: usize| median(repeats.iter().map(|r| r[i]).collect());
        report.insert(
            mode.into(),
            serde_json::json!({
                "raw_p50_ms": column(0),
                "rust_simulator_p50_ms": column(1),
                "paired_ratio_p50": column(2),
                "paired_ratio_p50_each": repeats.iter().map(|r| r[2]).collect::<Vec<_>>(),
            }),
        );
    }
    std::fs::remove_dir_all(&dir)?;
    if let Some(path) = o.json {
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)?;
        }
        let steps = serde_json::json!({"steps": o.steps, "repeats": o.repeats, "block": BLOCK});
        report.insert("run".into(), steps);
        std::fs::write(&path, serde_json::to_string_pretty(&report)? + "\n")?;
    }
    Ok(())
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        (values[n / 2 - 1] + values[n / 2]) / 2.0
    }
}

fn p50_p99(window: &LatencyWindow) -> (f64, f64) {
    let summary = window.summary();
    (f64::from(summary.p50_ms), f64::from(summary.p99_ms))
}

fn open(config_file: &Path) -> Result<(Session, u16)> {
    let port = TcpListener::bind("127.0.0.1:0")?.local_addr()?.port();
    let mut config = Config::from_file(config_file).map_err(|e| anyhow!("{e}"))?;
    config
        .insert_json5("mode", "\"peer\"")
        .and_then(|()| {
            config.insert_json5("listen/endpoints", &format!("[\"tcp/127.0.0.1:{port}\"]"))
        })
        .map_err(|e| anyhow!("{e}"))?;
    let session = zenoh::open(config).wait().map_err(|e| anyhow!("{e}"))?;
    Ok((session, port))
}

fn spawn(detrive: &Path, args: &[&str], config_file: &Path, port: u16) -> Result<Child> {
    Command::new(detrive)
        .args(args)
        .arg("--zenoh-config")
        .arg(config_file)
        .args(["--connect", &format!("tcp/127.0.0.1:{port}")])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .with_context(|| format!("starting {}", detrive.display()))
}

fn stop(mut child: Child) {
    let deadline = Instant::now() + Duration::from_secs(10);
    while Instant::now() < deadline {
        if let Ok(Some(_)) = child.try_wait() {
            return;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = child.kill();
    let _ = child.wait();
}

/// Main thread waits on a channel that a Zenoh callback fills: as the
/// Python loops do with an Event and a Condition.
struct RawLoop {
    session: Session,
    echo: Child,
    publisher: Publisher<'static>,
    replies: Receiver<()>,
    _subscriber: zenoh::pubsub::Subscriber<()>,
    payload: Vec<u8>,
}

impl RawLoop {
    fn start(detrive: &Path, config_file: &Path, payload_bytes: usize) -> Result<Self> {
        let (session, port) = open(config_file)?;
        let echo = spawn(
            detrive,
            &["raw-echo", "--reply-bytes", "96"],
            config_file,
            port,
        )?;
        let (tx, replies) = sync_channel(16);
        let subscriber = session
            .declare_subscriber("detrive-bench/reply")
            .callback(move |_| {
                let _ = tx.try_send(());
            })
            .wait()
            .map_err(|e| anyhow!("{e}"))?;
        let ready = session
            .liveliness()
            .declare_subscriber("detrive-bench/reply/ready")
            .history(true)
            .wait()
            .map_err(|e| anyhow!("{e}"))?;
        ready
            .recv_timeout(Duration::from_secs(30))
            .map_err(|e| anyhow!("{e}"))?
            .context("raw-echo did not come up")?;
        let publisher = session
            .declare_publisher("detrive-bench/request")
            .congestion_control(CongestionControl::Block)
            .wait()
            .map_err(|e| anyhow!("{e}"))?;
        let payload = (0..payload_bytes).map(|i| i as u8).collect();
        Ok(Self {
            session,
            echo,
            publisher,
            replies,
            _subscriber: subscriber,
            payload,
        })
    }

    fn run(&mut self, steps: usize, warmup: usize) -> Result<Vec<Duration>> {
        let mut ms = Vec::with_capacity(steps);
        for i in 0..warmup + steps {
            let t0 = Instant::now();
            // A copy into the payload, as zenoh-python's put makes of its bytes.
            self.publisher
                .put(self.payload.clone())
                .wait()
                .map_err(|e| anyhow!("{e}"))?;
            self.replies
                .recv_timeout(TIMEOUT)
                .context("raw echo reply lost")?;
            if i >= warmup {
                ms.push(t0.elapsed());
            }
        }
        Ok(ms)
    }

    fn close(self) {
        let _ = self.session.close().wait();
    }
}

/// `raw-echo` has no world to leave with: it is stopped here, on an error too.
impl Drop for RawLoop {
    fn drop(&mut self) {
        let _ = self.echo.kill();
        let _ = self.echo.wait();
    }
}

/// One vehicle in lockstep against `detrive serve --policy echo-step`.
struct SimLoop {
    session: Session,
    agent: Option<Child>,
    world: WorldId,
    vehicle: VehicleId,
    sensor: SensorId,
    format: ImageFormat,
    intrinsics: Intrinsics,
    camera: Publisher<'static>,
    speed: Publisher<'static>,
    route: Publisher<'static>,
    actions: Receiver<Action>,
    pixels: Vec<u8>,
    payload_bytes: usize,
    step: u64,
    /// Subscribers, the queryable and tokens: declared while they live.
    kept: Vec<Box<dyn std::any::Any>>,
    holders: Arc<Mutex<Vec<LivelinessToken>>>,
}

impl SimLoop {
    fn start(detrive: &Path, config_file: &Path, world: &str) -> Result<Self> {
        let (session, port) = open(config_file)?;
        let world = WorldId::new(world)?;
        let vehicle = VehicleId::new("ego0")?;
        let sensor = SensorId::new("front")?;
        let format = ImageFormat::packed(WIDTH, HEIGHT, Encoding::Rgb8);
        let intrinsics = Intrinsics::from_hfov(WIDTH, HEIGHT, 1.7);
        let info = WorldInfo {
            world: world.clone(),
            wall_time_ns: now_ns(),
            simulator: "rust-simulator-loop".into(),
            control_rate_hz: 20.0,
            mode: StepMode::Lockstep {
                deadline_ms: 5000,
                fallback: Fallback::Brake,
            },
            vehicles: vec![VehicleSpec {
                vehicle: vehicle.clone(),
                sensors: vec![
                    SensorSpec::Camera {
                        sensor: sensor.clone(),
                        format,
                        intrinsics,
                        ego_from_camera: Pose3::IDENTITY,
                    },
                    SensorSpec::Speed,
                    SensorSpec::Route,
                ],
            }],
        };
        let info_payload = codec::encode(&info)?;
        let pattern = Pattern::world(&world);
        let z = |e: zenoh::Error| anyhow!("{e}");
        let mut kept: Vec<Box<dyn std::any::Any>> = Vec::new();

        let (tx, actions): (SyncSender<Action>, _) = sync_channel(64);
        kept.push(Box::new(
            session
                .declare_subscriber(pattern.actions())
                .callback(move |sample| {
                    if let Ok(action) = codec::decode::<Action>(&sample.payload().to_bytes()) {
                        let _ = tx.try_send(action);
                    }
                })
                .wait()
                .map_err(z)?,
        ));
        let holders = Arc::new(Mutex::new(Vec::new()));
        let (claimed_tx, claimed) = sync_channel::<AgentId>(4);
        {
            let (session_for_claims, holders, world) =
                (session.clone(), holders.clone(), world.clone());
            kept.push(Box::new(
                session
                    .liveliness()
                    .declare_subscriber(pattern.claims())
                    .history(true)
                    .callback(move |sample| {
                        let Ok(Key::Claim { vehicle, agent, .. }) =
                            Key::parse(sample.key_expr().as_str())
                        else {
                            return;
                        };
                        let mut holders = holders
                            .lock()
                            .unwrap_or_else(std::sync::PoisonError::into_inner);
                        if sample.kind() != SampleKind::Put || !holders.is_empty() {
                            return;
                        }
                        let key = Key::Holder {
                            world: world.clone(),
                            vehicle,
                            agent: agent.clone(),
                        };
                        if let Ok(token) = session_for_claims
                            .liveliness()
                            .declare_token(key.expr())
                            .wait()
                        {
                            holders.push(token);
                            let _ = claimed_tx.try_send(agent);
                        }
                    })
                    .wait()
                    .map_err(z)?,
            ));
        }
        {
            let (payload, key) = (
                info_payload.clone(),
                Key::WorldInfo {
                    world: world.clone(),
                }
                .expr(),
            );
            kept.push(Box::new(
                session
                    .declare_queryable(key.clone())
                    .callback(move |query| {
                        let _ = query.reply(key.clone(), payload.clone()).wait();
                    })
                    .wait()
                    .map_err(z)?,
            ));
        }
        let publisher = |key: Key, express: bool| {
            session
                .declare_publisher(key.expr())
                .congestion_control(CongestionControl::Block)
                .express(express)
                .wait()
                .map_err(z)
        };
        let (w, v) = (world.clone(), vehicle.clone());
        let camera = publisher(
            Key::Camera {
                world: w.clone(),
                vehicle: v.clone(),
                sensor: sensor.clone(),
            },
            true,
        )?;
        let speed_publisher = publisher(
            Key::Speed {
                world: w.clone(),
                vehicle: v.clone(),
            },
            false,
        )?;
        let route_publisher = publisher(
            Key::Route {
                world: w.clone(),
                vehicle: v.clone(),
            },
            false,
        )?;
        session
            .put(Key::WorldInfo { world: w.clone() }.expr(), info_payload)
            .wait()
            .map_err(z)?;
        let live = session.liveliness();
        kept.push(Box::new(
            live.declare_token(
                Key::VehiclePresence {
                    world: w.clone(),
                    vehicle: v,
                }
                .expr(),
            )
            .wait()
            .map_err(z)?,
        ));
        kept.push(Box::new(
            live.declare_token(Key::WorldPresence { world: w }.expr())
                .wait()
                .map_err(z)?,
        ));

        let agent = spawn(
            detrive,
            &[
                "serve",
                "--world",
                world.as_str(),
                "--exit-with-world",
                "--report-every-s",
                "0",
                "--policy",
                "echo-step",
            ],
            config_file,
            port,
        )?;
        claimed
            .recv_timeout(Duration::from_secs(30))
            .context("detrive serve did not claim the vehicle")?;
        let pixels: Vec<u8> = (0..format.buffer_len()).map(|i| (i % 251) as u8).collect();
        let mut sim = Self {
            session,
            agent: Some(agent),
            world,
            vehicle,
            sensor,
            format,
            intrinsics,
            camera,
            speed: speed_publisher,
            route: route_publisher,
            actions,
            pixels,
            payload_bytes: 0,
            step: 0,
            kept,
            holders,
        };
        let header = sim.header(0);
        sim.payload_bytes = codec::encode(&sim.frame(header.clone()))?.len()
            + codec::encode(&speed(header.clone()))?.len()
            + codec::encode(&route(header))?.len();
        Ok(sim)
    }

    fn header(&self, step: u64) -> Header {
        Header {
            world: self.world.clone(),
            vehicle: self.vehicle.clone(),
            episode: 0,
            step,
            sim_time_s: step as f64 * 0.05,
            wall_time_ns: now_ns(),
        }
    }

    fn frame(&self, header: Header) -> CameraFrame<'_> {
        CameraFrame {
            header,
            sensor: self.sensor.clone(),
            format: self.format,
            intrinsics: self.intrinsics,
            ego_from_camera: Pose3::IDENTITY,
            data: Pixels::borrowed(&self.pixels),
        }
    }

    fn run(&mut self, steps: usize, warmup: usize) -> Result<Vec<Duration>> {
        let mut ms = Vec::with_capacity(steps);
        for i in 0..warmup + steps {
            let step = self.step;
            self.step += 1;
            let header = self.header(step);
            let t0 = Instant::now();
            // As the Python runtime: speed and route first, then the frame.
            self.speed
                .put(codec::encode(&speed(header.clone()))?)
                .wait()
                .map_err(|e| anyhow!("{e}"))?;
            self.route
                .put(codec::encode(&route(header.clone()))?)
                .wait()
                .map_err(|e| anyhow!("{e}"))?;
            self.camera
                .put(codec::encode(&self.frame(header))?)
                .wait()
                .map_err(|e| anyhow!("{e}"))?;
            loop {
                let action = self
                    .actions
                    .recv_timeout(TIMEOUT)
                    .with_context(|| format!("no action for step {step}"))?;
                if action.header.step == step {
                    break;
                }
            }
            if i >= warmup {
                ms.push(t0.elapsed());
            }
        }
        Ok(ms)
    }

    fn close(mut self) {
        // The world's exit: the agent leaves with it.
        let _ = self
            .session
            .delete(
                Key::WorldInfo {
                    world: self.world.clone(),
                }
                .expr(),
            )
            .wait();
        self.holders
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .clear();
        self.kept.clear();
        if let Some(agent) = self.agent.take() {
            stop(agent);
        }
        let _ = self.session.close().wait();
    }
}

/// The agent leaves with the world; on an error before `close` it is
/// stopped here instead of riding out its exit grace.
impl Drop for SimLoop {
    fn drop(&mut self) {
        if let Some(mut agent) = self.agent.take() {
            let _ = agent.kill();
            let _ = agent.wait();
        }
    }
}

fn speed(header: Header) -> Speed {
    Speed {
        header,
        speed_mps: 3.0,
    }
}

fn route(header: Header) -> Route {
    Route {
        header,
        command: NavCommand::FollowLane,
        target_in_ego_m: [10.0, 0.0],
        gnss: None,
    }
}

fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as u64)
}
