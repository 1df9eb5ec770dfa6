//! `detrive eval`: a suite driven over the bridge, simulator and agent as
//! separate processes, scored by the leaderboard rules into `results.json`.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

use anyhow::{Context, bail};
use detrive_agent::model::checkpoint;
use detrive_agent::policy::ModelPolicy;
use detrive_agent::rl::expert::{self, ExpertAction, ExpertPolicy};
use detrive_agent::video::{VideoOptions, VideoWriter};
use detrive_bridge::Policy;
use detrive_bridge::ZenohArgs;
use detrive_bridge::cli::ServeArgs;
use serde_json::Value;

use crate::model_cmd::DeviceArg;

/// Flags of the front-camera videos (`serve --checkpoint`, `eval`).
#[derive(clap::Args, Debug, Clone)]
pub struct VideoArgs {
    /// Write front-camera GIFs with the model's predicted waypoints (red),
    /// the target point (blue), its detected boxes and its controls drawn
    /// in, one per vehicle and episode, into this directory (eval: default
    /// OUT/video).
    #[arg(long, value_name = "DIR")]
    pub video: Option<PathBuf>,
    /// Put every N-th step into the videos (4: 5 frames a second at 20 Hz).
    #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u64).range(1..))]
    pub video_every: u64,
    /// At most this many frames per video (300 at every 4th step: the
    /// first minute of a route, about 6 MB at 256x256).
    #[arg(long, default_value_t = 300)]
    pub video_max_frames: usize,
}

impl VideoArgs {
    /// The policy, recording into `dir` when there is one.
    pub fn attach(&self, policy: ModelPolicy, dir: Option<&Path>) -> anyhow::Result<ModelPolicy> {
        let Some(dir) = dir.or(self.video.as_deref()) else {
            return Ok(policy);
        };
        let writer = VideoWriter::start(VideoOptions {
            dir: dir.to_owned(),
            every: self.video_every,
            max_frames: self.video_max_frames,
        })
        .with_context(|| format!("--video {}", dir.display()))?;
        Ok(policy.with_video(writer))
    }
}

/// Which simulator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Sim {
    /// `python -m detrive_sim.mujoco` (the embedded default).
    Mujoco,
    /// `python -m detrive_sim.sumo`: city traffic, the synthetic camera.
    Sumo,
}

impl Sim {
    /// The adapter's Python module and its name in results.
    pub fn module(self) -> (&'static str, &'static str) {
        match self {
            Self::Mujoco => ("detrive_sim.mujoco", "mujoco"),
            Self::Sumo => ("detrive_sim.sumo", "sumo"),
        }
    }
}

/// Flags of `detrive eval`.
#[derive(clap::Args, Debug)]
pub struct EvalArgs {
    /// The simulator.
    #[arg(long, value_enum, default_value = "mujoco")]
    sim: Sim,
    /// The split to drive: train, validation or test.
    #[arg(long, default_value = "test")]
    suite: String,
    /// Only these scenarios (repeatable) instead of the whole suite.
    #[arg(long)]
    scenario: Vec<String>,
    /// A checkpoint (Detrive or CILRS), an RL expert's checkpoint
    /// (`detrive expert train`: it drives from the bird's-eye view, which
    /// the simulator then publishes), or `expert` for the rule-based
    /// privileged autopilot.
    #[arg(long)]
    policy: String,
    /// An RL expert's deterministic action: its Beta distributions' modes
    /// (Roach's rule, the default) or their means. Only for an RL expert's
    /// checkpoint.
    #[arg(long, value_enum)]
    expert_action: Option<ExpertAction>,
    /// Output directory: results.json, the simulator's summary, logs.
    #[arg(long)]
    out: PathBuf,
    /// End each route after this many steps (default: the leaderboard's own end rules).
    #[arg(long)]
    max_steps: Option<u64>,
    /// Drive the suite this many times (the leaderboard's repetitions): the
    /// first as it is, each further one with every scenario reseeded from
    /// its seed and the repetition (other traffic; in MuJoCo also other
    /// buildings and colours, and every pedestrian crossing up to 10 m
    /// elsewhere at 0.8-1.2 times its pace; the same routes, lights and
    /// weather) and named `<scenario>-rep<k>`. The driving score is the
    /// mean over every route driven; results.json adds each repetition's
    /// figures, and the table prints them.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
    repetitions: u32,
    /// The project's Python (default: .venv/bin/python beside the repository of this binary).
    #[arg(long)]
    python: Option<PathBuf>,
    /// Where the model runs.
    #[arg(long, value_enum, default_value = "cpu")]
    device: DeviceArg,
    /// libtorch intra-op threads. The simulator runs on the same machine and
    /// renders on its own core: on a 2-core machine, 2 threads oversubscribe
    /// and made the compact policy's step 2.5x slower (p50 21 -> 54 ms).
    #[arg(long, default_value_t = 1)]
    threads: i32,
    /// How long the agent's policy thread spins for an observation's last
    /// part before it sleeps (`detrive serve --spin-us`); 0: sleep at once,
    /// the better choice when the simulator renders on the same 2 cores.
    #[arg(long, value_name = "US", default_value_t = detrive_bridge::serve::DEFAULT_SPIN.as_micros() as u64)]
    spin_us: u64,
    #[command(flatten)]
    video: VideoArgs,
    /// Write no videos.
    #[arg(long, conflicts_with = "video")]
    no_video: bool,
}

/// The repository root of this binary (`target/<profile>/detrive`), if it is one.
fn repo_root() -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    let root = exe.parent()?.parent()?.parent()?.to_path_buf();
    root.join("sim_adapters").is_dir().then_some(root)
}

/// The repository root and its Python (`--python` if given, else `.venv/bin/python`).
pub fn project_python(python: Option<PathBuf>) -> anyhow::Result<(PathBuf, PathBuf)> {
    let root =
        repo_root().context("cannot find the repository (sim_adapters/) beside this binary")?;
    // Absolute: the children run in sim_adapters/.
    let python = match python {
        Some(path) => {
            std::path::absolute(&path).with_context(|| format!("--python {}", path.display()))?
        }
        None => root.join(".venv/bin/python"),
    };
    if !python.is_file() {
        bail!(
            "{} is missing: run `make setup`, or pass --python",
            python.display()
        );
    }
    Ok((root, python))
}

/// A private endpoint for a child simulator to listen on and this process
/// to connect to: a Unix socket in a directory of its own (mode 0700),
/// removed when this is dropped.
///
/// It replaced a loopback TCP port picked free and released for the child
/// to bind: between the release and the child's bind the kernel could give
/// the port to anyone, this process's own Zenoh session included (a `make
/// test` saw `CONNECTION_TO_SELF`). Nothing else can take a path in a fresh
/// private directory, and no other user can connect to it.
#[derive(Debug)]
pub struct ChildEndpoint {
    dir: PathBuf,
    socket: PathBuf,
    locator: String,
}

impl ChildEndpoint {
    /// A fresh socket path under the system's temporary directory.
    pub fn new() -> anyhow::Result<Self> {
        use std::os::unix::fs::DirBuilderExt;
        use std::sync::atomic::{AtomicU64, Ordering};
        static NEXT: AtomicU64 = AtomicU64::new(0);
        let base = std::env::temp_dir();
        let dir = loop {
            let dir = base.join(format!(
                "detrive-{}-{}",
                std::process::id(),
                NEXT.fetch_add(1, Ordering::Relaxed)
            ));
            match std::fs::DirBuilder::new().mode(0o700).create(&dir) {
                Ok(()) => break dir,
                // Left by an earlier process of the same id: take the next name.
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => {
                    return Err(e).with_context(|| format!("creating {}", dir.display()));
                }
            }
        };
        let socket = dir.join("zenoh.sock");
        // sun_path holds 108 bytes with its terminating zero.
        if socket.as_os_str().len() > 100 {
            let _ = std::fs::remove_dir(&dir);
            bail!(
                "the socket path {} is too long for a Unix socket: point TMPDIR at a shorter directory",
                socket.display()
            );
        }
        Ok(Self {
            locator: format!("unixsock-stream/{}", socket.display()),
            socket,
            dir,
        })
    }

    /// Waits until the child listens (a connection to its socket succeeds;
    /// the probe closes before any handshake, which Zenoh's listener drops
    /// without a word), at most `limit`: a session opened before would log
    /// a failed link every half second while the child starts, and the
    /// socket's file exists a moment before it accepts. Past the limit the
    /// caller goes on and its own discovery timeout reports the missing
    /// simulator.
    pub fn wait_listening(&self, limit: Duration) -> bool {
        let started = std::time::Instant::now();
        while std::os::unix::net::UnixStream::connect(&self.socket).is_err() {
            if started.elapsed() >= limit || crate::interrupted() {
                return false;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        true
    }

    /// A path for `name` in the endpoint's private directory, which goes
    /// when the endpoint does (a child's logs and summaries).
    pub fn file(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// The Zenoh endpoint (`unixsock-stream/<path>`).
    pub fn locator(&self) -> &str {
        &self.locator
    }

    /// The session flags of this process's side, once the child listens
    /// (at most [`CHILD_START`]): connect to the child's socket, listen
    /// nowhere.
    pub fn server_session(&self) -> ZenohArgs {
        self.wait_listening(CHILD_START);
        ZenohArgs {
            connect: vec![self.locator.clone()],
            connect_only: true,
            ..ZenohArgs::default()
        }
    }
}

impl Drop for ChildEndpoint {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// How long a child simulator may take to start listening, and then to
/// announce its world.
pub const CHILD_START: Duration = Duration::from_secs(120);

/// Serves `world` at `endpoint` with `model` until the simulator leaves;
/// writes the agent's final metrics to `report`. `flags`: further `detrive
/// serve` flags (`--spin-us 250`, `--policy-thread`), parsed as its command
/// line is.
pub fn serve_child_world(
    endpoint: &ChildEndpoint,
    world: &str,
    policy: impl Policy,
    report: &Path,
    ground_truth: bool,
    flags: &[String],
) -> anyhow::Result<()> {
    let zenoh = endpoint.server_session();
    // The serving flags' own defaults, with these set: parsed like the command line.
    #[derive(clap::Parser)]
    struct Flags {
        #[command(flatten)]
        serve: ServeArgs,
    }
    let wait = CHILD_START.as_secs().to_string();
    let fixed = [
        "serve",
        "--world",
        world,
        "--exit-with-world",
        "--wait-s",
        &wait,
        "--report-every-s",
        "60",
    ];
    let serve = <Flags as clap::Parser>::try_parse_from(
        fixed.into_iter().chain(flags.iter().map(String::as_str)),
    )?
    .serve;
    let json = crate::serve_report(zenoh, &serve, policy, None, ground_truth)?;
    if crate::interrupted() {
        bail!("interrupted (Ctrl-C or SIGTERM)");
    }
    std::fs::write(report, json).with_context(|| format!("writing {}", report.display()))
}

/// A child process (a simulator, a collector) that is killed if it is
/// still running when this is dropped: an error or Ctrl-C leaves nothing
/// behind.
pub struct Reaped(pub std::process::Child);

impl std::ops::Deref for Reaped {
    type Target = std::process::Child;
    fn deref(&self) -> &Self::Target {
        &self.0
    }
}

impl std::ops::DerefMut for Reaped {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.0
    }
}

impl Drop for Reaped {
    fn drop(&mut self) {
        if matches!(self.0.try_wait(), Ok(None)) {
            let _ = self.0.kill();
        }
        let _ = self.0.wait();
    }
}

/// Waits for a child process; an error names its log when it failed.
pub fn wait_child(child: &mut std::process::Child, what: &str, log: &Path) -> anyhow::Result<()> {
    let status = loop {
        if let Some(status) = child.try_wait()? {
            break status;
        }
        std::thread::sleep(Duration::from_millis(200));
    };
    if !status.success() {
        bail!("{what} failed ({status}); see {}", log.display());
    }
    Ok(())
}

/// Runs `detrive eval`; returns the results.
pub fn run(args: EvalArgs) -> anyhow::Result<Value> {
    let (root, python) = project_python(args.python.clone())?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    // The simulator runs in sim_adapters/: hand it absolute paths.
    let out = args
        .out
        .canonicalize()
        .with_context(|| format!("resolving {}", args.out.display()))?;
    let args = EvalArgs { out, ..args };
    let expert = args.policy == "expert";
    let rl_expert = !expert && is_rl_expert(Path::new(&args.policy));
    if args.expert_action.is_some() && !rl_expert {
        bail!(
            "--expert-action is for an RL expert's checkpoint; {} is not one",
            args.policy
        );
    }
    // Loaded before the simulator starts: a bad checkpoint leaves nothing running.
    tch::set_num_threads(args.threads);
    let path = Path::new(&args.policy);
    let model = if expert || rl_expert {
        None
    } else {
        Some(
            checkpoint::load(path, args.device.device()?, None)
                .with_context(|| format!("--policy {}", path.display()))?,
        )
    };
    let rl_policy = if rl_expert {
        let policy =
            ExpertPolicy::load(path).with_context(|| format!("--policy {}", path.display()))?;
        Some(policy.with_action(args.expert_action.unwrap_or_default()))
    } else {
        None
    };
    let endpoint = ChildEndpoint::new()?;
    let started = std::time::Instant::now();
    let summary = args.out.join("simulator.json");
    let mut sim = Command::new(&python);
    sim.current_dir(root.join("sim_adapters"))
        .args([
            "-m",
            args.sim.module().0,
            "run",
            "--world",
            "eval",
            "--listen",
            endpoint.locator(),
        ])
        .arg("--summary-json")
        .arg(&summary)
        .arg("--plots")
        .arg(args.out.join("plots"))
        .args(["--driver", if expert { "expert" } else { "agent" }]);
    if args.scenario.is_empty() {
        sim.args(["--suite", &args.suite]);
    }
    for scenario in &args.scenario {
        sim.args(["--scenario", scenario]);
    }
    if let Some(n) = args.max_steps {
        sim.args(["--max-steps", &n.to_string()]);
    }
    sim.args(["--repetitions", &args.repetitions.to_string()]);
    if rl_expert {
        sim.args(["--privileged", "bev,ego"]);
    }
    let log = std::fs::File::create(args.out.join("simulator.log"))?;
    sim.stdout(Stdio::null()).stderr(log);
    let mut child = Reaped(
        sim.spawn()
            .with_context(|| format!("starting {}", python.display()))?,
    );
    eprintln!(
        "evaluating {} on the {} suite ({}); simulator log: {}",
        args.policy,
        if args.scenario.is_empty() {
            args.suite.as_str()
        } else {
            "chosen scenarios of the"
        },
        endpoint.locator(),
        args.out.join("simulator.log").display()
    );
    let video_dir = (!args.no_video).then(|| {
        args.video
            .video
            .clone()
            .unwrap_or_else(|| args.out.join("video"))
    });
    let spin = ["--spin-us".to_owned(), args.spin_us.to_string()];
    if let Some(model) = model {
        let policy = args
            .video
            .attach(ModelPolicy::new(model), video_dir.as_deref())?;
        serve_child_world(
            &endpoint,
            "eval",
            policy,
            &args.out.join("agent.json"),
            false,
            &spin,
        )?;
    } else if let Some(policy) = rl_policy {
        serve_child_world(
            &endpoint,
            "eval",
            policy,
            &args.out.join("agent.json"),
            true,
            &spin,
        )?;
    }
    wait_child(&mut child, "the simulator", &args.out.join("simulator.log"))?;
    let summary: Value = serde_json::from_str(&std::fs::read_to_string(&summary)?)?;
    if let Some(dir) = video_dir.as_deref().filter(|d| d.is_dir()) {
        name_videos(dir, &summary)?;
    }
    let results = serde_json::json!({
        "policy": args.policy,
        "sim": args.sim.module().1,
        "suite": if args.scenario.is_empty() { Value::from(args.suite.clone()) } else { Value::from(args.scenario.clone()) },
        "suites_version": summary["suites_version"],
        "global": summary["global"],
        "routes": summary["routes"],
        "repetitions": summary.get("repetitions").cloned().unwrap_or_else(|| serde_json::json!([])),
        "steps": summary["steps"],
        "fallbacks": summary["fallbacks"],
        "wall_time_s": started.elapsed().as_secs_f64(),
        "wall_s_per_km": summary["global"]["km_driven"]
            .as_f64()
            .filter(|km| *km > 0.0)
            .map(|km| started.elapsed().as_secs_f64() / km),
    });
    let path = args.out.join("results.json");
    std::fs::write(&path, serde_json::to_string_pretty(&results)?)?;
    print_table(&results);
    if let Some(per_km) = results["wall_s_per_km"].as_f64() {
        eprintln!(
            "wall time {:.0} s, {per_km:.0} s per km driven",
            started.elapsed().as_secs_f64()
        );
    }
    eprintln!("wrote {}", path.display());
    eprintln!(
        "trajectories over the map: {}/plots/<route>.png",
        args.out.display()
    );
    eprintln!(
        "timelines (speed, controls, the next stop line and its light): {}/plots/<route>-timeline.png, \
         step by step with the rule-based expert's controls: {}/plots/<route>.csv \
         (`python -m detrive_sim.plots red-lights` or `waits` tables them)",
        args.out.display(),
        args.out.display()
    );
    if let Some(dir) = video_dir.as_deref().filter(|_| !expert && !rl_expert) {
        eprintln!(
            "front camera with the model's waypoints and boxes: {}/<route>-<vehicle>.gif",
            dir.display()
        );
    }
    Ok(results)
}

/// Whether `path` is a checkpoint of `detrive expert train`.
fn is_rl_expert(path: &Path) -> bool {
    checkpoint::read_metadata(path).is_ok_and(|m| {
        m.get(checkpoint::FORMAT_KEY).map(String::as_str) == Some(expert::FORMAT_VALUE)
    })
}

/// Renames `<vehicle>-episode<k>.gif` after the route episode k drove:
/// `<scenario>-<vehicle>.gif`.
fn name_videos(dir: &Path, summary: &Value) -> anyhow::Result<()> {
    for episode in summary["episodes"].as_array().into_iter().flatten() {
        let (Some(k), Some(scenario)) = (episode["episode"].as_u64(), episode["scenario"].as_str())
        else {
            continue;
        };
        let suffix = format!("-episode{k}.gif");
        for entry in std::fs::read_dir(dir)?.flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            if let Some(vehicle) = name.strip_suffix(&suffix) {
                let to = dir.join(format!("{scenario}-{vehicle}.gif"));
                std::fs::rename(entry.path(), &to)
                    .with_context(|| format!("naming {}", to.display()))?;
            }
        }
    }
    Ok(())
}

fn print_table(results: &Value) {
    eprintln!(
        "{:<28} {:>6} {:>6} {:>5}  status",
        "route", "DS", "RC %", "IP"
    );
    for r in results["routes"].as_array().into_iter().flatten() {
        eprintln!(
            "{:<28} {:>6.1} {:>6.1} {:>5.2}  {}",
            r["route"].as_str().unwrap_or("?"),
            r["driving_score"].as_f64().unwrap_or(f64::NAN),
            r["route_completion"].as_f64().unwrap_or(f64::NAN),
            r["infraction_penalty"].as_f64().unwrap_or(f64::NAN),
            r["status"].as_str().unwrap_or("?")
        );
    }
    let g = &results["global"];
    eprintln!(
        "{:<28} {:>6.1} {:>6.1} {:>5.2}  ({:.2} km)",
        "driving score (mean)",
        g["driving_score"].as_f64().unwrap_or(f64::NAN),
        g["route_completion"].as_f64().unwrap_or(f64::NAN),
        g["infraction_penalty"].as_f64().unwrap_or(f64::NAN),
        g["km_driven"].as_f64().unwrap_or(f64::NAN)
    );
    for r in results["repetitions"].as_array().into_iter().flatten() {
        eprintln!(
            "{:<28} {:>6.1} {:>6.1} {:>5.2}  ({:.2} km)",
            format!("repetition {}", r["repetition"].as_u64().unwrap_or(0)),
            r["driving_score"].as_f64().unwrap_or(f64::NAN),
            r["route_completion"].as_f64().unwrap_or(f64::NAN),
            r["infraction_penalty"].as_f64().unwrap_or(f64::NAN),
            r["km_driven"].as_f64().unwrap_or(f64::NAN)
        );
    }
    if let Some(per_km) = g["infractions_per_km"].as_object() {
        let shown: Vec<String> = per_km
            .iter()
            .filter(|(_, v)| v.as_f64().unwrap_or(0.0) > 0.0)
            .map(|(k, v)| format!("{k} {:.2}", v.as_f64().unwrap_or(0.0)))
            .collect();
        eprintln!(
            "infractions per km: {}",
            if shown.is_empty() {
                "none".into()
            } else {
                shown.join(", ")
            }
        );
    }
    if let Some(version) = results["suites_version"].as_u64() {
        eprintln!("suites version {version} (scores compare within a version)");
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use std::os::unix::fs::PermissionsExt;

    #[test]
    fn a_child_endpoint_is_a_private_socket_removed_with_it() {
        let (a, b) = (ChildEndpoint::new().unwrap(), ChildEndpoint::new().unwrap());
        assert_ne!(a.locator(), b.locator());
        let path = PathBuf::from(a.locator().strip_prefix("unixsock-stream/").unwrap());
        let dir = path.parent().unwrap().to_path_buf();
        let mode = std::fs::metadata(&dir).unwrap().permissions().mode();
        assert_eq!(mode & 0o777, 0o700, "{}", dir.display());
        assert!(!a.wait_listening(Duration::ZERO), "nothing listens yet");
        // The path takes a socket (as the child's Zenoh listener binds it).
        let listener = std::os::unix::net::UnixListener::bind(&path).unwrap();
        assert!(a.wait_listening(Duration::from_secs(5)));
        let flags = a.server_session();
        assert_eq!(flags.connect, [a.locator()]);
        assert!(flags.connect_only && flags.listen.is_empty());
        drop(listener);
        drop(a);
        assert!(!dir.exists(), "{} outlived its endpoint", dir.display());
    }
}
