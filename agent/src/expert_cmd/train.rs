//! `detrive expert train`: the RL expert learns by PPO over the bridge,
//! from several MuJoCo (or SUMO) worlds at once, each its own simulator
//! process that publishes the bird's-eye view and the ego state; one
//! learner in this process serves them all.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use anyhow::{Context, bail};
use detrive_agent::rl::expert::read_options;
use detrive_agent::rl::learner::{Learner, LearnerOptions, LearnerPolicy, UpdateLog};
use detrive_agent::rl::reward::RewardConfig;
use detrive_agent::train::write_atomically;
use detrive_bridge::ServeConfig;
use detrive_protocol::{AgentId, Privileged, WorldId};

use crate::eval_cmd::{CHILD_START, ChildEndpoint, Reaped, Sim, project_python};

/// Flags of `detrive expert train`.
#[derive(clap::Args, Debug)]
pub struct TrainArgs {
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
    /// Continue from OUT/last.safetensors (its options; the budget flags
    /// below still apply).
    #[arg(long, conflicts_with = "init")]
    resume: bool,
    /// Start from the network of this expert checkpoint (full or exported,
    /// e.g. models/expert-rl-mujoco.safetensors) with a fresh optimiser and
    /// this run's options: fine-tuning, say with `--start turns`. Its log
    /// carries on (the update count continues); --bev-size must match.
    #[arg(long, value_name = "CHECKPOINT")]
    init: Option<PathBuf>,
    /// Simulator processes (worlds) driven at once.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=16))]
    worlds: u32,
    /// The simulator (both render Roach's bird's-eye view).
    #[arg(long, value_enum, default_value = "mujoco")]
    sim: Sim,
    /// Ego vehicles per world.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=8))]
    vehicles: u32,
    /// The split the worlds drive.
    #[arg(long, default_value = "train")]
    suite: String,
    /// Only these scenarios (repeatable) instead of the whole split.
    #[arg(long)]
    scenario: Vec<String>,
    /// End a route after this many steps (60 s at 20 Hz by default: short
    /// episodes give more starts and more terminations to learn from).
    #[arg(long, default_value_t = 1200)]
    max_episode_steps: u64,
    /// End a route when the car is this far from it (the leaderboard: 30
    /// m). As in Roach, a collision or a red light ends it too: the
    /// trajectory is over, and driving on from there teaches nothing.
    #[arg(long, default_value_t = 3.5)]
    deviation_m: f64,
    /// Where a world starts each route: `anywhere` (a point drawn from the
    /// world's seed, up to 60 m before the route's end, as Roach spawns
    /// anywhere: the junctions deep into a route get driven too), `turns`
    /// (5-35 m before one of the route's turns, drawn; a route without a
    /// turn starts anywhere: a curriculum for the turns), `lights` (10-40 m
    /// before one of the route's signalled stop lines, with that light
    /// turning red or red as the car arrives: a curriculum for stopping at
    /// red lights; a route without one starts anywhere), `green` (standing
    /// 3.5-8 m before one of them, its light red for 0.5-3 s more: a
    /// curriculum for going when it turns green), `route-start`, `mixed`
    /// (anywhere, turns or route-start drawn per route and round, each a
    /// third of the time: evaluation's starts and the turns in one run),
    /// `mixed-lights` (one of those or lights, each a quarter),
    /// `mixed-signals` (one of those, lights or green, each a fifth), or
    /// `mixed-pedestrians` (the starts of `mixed-signals` and, in half the
    /// worlds, a sudden pedestrian crossing 35-80 m ahead of the start: a
    /// curriculum for pedestrians, who otherwise cross only near a route's
    /// own start). Every sudden pedestrian steps out for a car that would
    /// meet it or that comes within 8 m of it (the suites', version 2).
    /// Default: anywhere with MuJoCo; SUMO's worlds can only start at the
    /// start.
    #[arg(long, value_enum)]
    start: Option<Start>,
    /// Stop after this many updates.
    #[arg(long)]
    updates: Option<u64>,
    /// Stop after this many minutes of wall time (the update running then
    /// finishes first).
    #[arg(long)]
    minutes: Option<f64>,
    /// Steps each vehicle contributes to an update.
    #[arg(long, default_value_t = 512)]
    steps_per_vehicle: usize,
    /// Passes over each rollout.
    #[arg(long, default_value_t = 4)]
    epochs: usize,
    /// Minibatch size.
    #[arg(long, default_value_t = 256)]
    minibatch: usize,
    /// Adam's learning rate.
    #[arg(long, default_value_t = 3e-4)]
    lr: f64,
    /// Stop an update's passes once the KL estimate between the rollout's
    /// policy and the updated one passes 1.5 times this (PPO's early stop);
    /// 0 never stops early (imitation with a large --imitate changes the
    /// policy more per update than PPO alone).
    #[arg(long, default_value_t = 0.03)]
    target_kl: f64,
    /// Also imitate the rule-based expert, with this weight: the worlds
    /// label every step with the expert's controls (no rollout), and each
    /// update adds the L1 distance between the policy's mode (the action
    /// it drives with) and those actions to PPO's loss. The policy still
    /// drives (DAgger's rule: the labels are on the states it visits).
    /// 0: PPO alone, as Roach. The README's runs: 5, with --target-kl 0.1.
    #[arg(long, default_value_t = 0.0, value_name = "WEIGHT")]
    imitate: f64,
    /// With --imitate: also learn the labels of past rollouts, up to this
    /// many states (DAgger's aggregated dataset; a uniform sample of every
    /// labelled state seen). Each minibatch draws as many of them as it
    /// has rows. A state of the 96 px view is 110 KB: 8192 are 0.9 GB.
    /// Not in the checkpoint: a resumed run starts with an empty memory.
    /// 0: the current rollout's labels only.
    #[arg(long, default_value_t = 0, value_name = "STATES")]
    imitate_memory: usize,
    /// With --imitate-memory: take this share (0 to 1) of every memory
    /// draw from the states the rule-based expert brakes in (kept in a
    /// reservoir of their own, as many as the memory), the rest uniformly:
    /// braking is a minority of the labels (the progress line gives its
    /// share of the labels seen), and a uniform memory teaches it less
    /// than driving on. 0: uniform draws.
    #[arg(long, default_value_t = 0.0, value_name = "SHARE")]
    imitate_braking: f64,
    /// With --imitate: drive this share of the episodes (0 to under 1,
    /// drawn per vehicle and episode from the seed) with the policy's mode,
    /// the action evaluation drives with, instead of samples. Their
    /// labelled states train the imitation term (and go to the memory),
    /// never PPO: DAgger's rule for the policy that is evaluated, whose
    /// states the sampled episodes seldom reach (with its samples' spread
    /// the car drives slower than with its mode). 0: every episode sampled.
    #[arg(long, default_value_t = 0.0, value_name = "SHARE")]
    mode_episodes: f64,
    /// Before a red stop line, reward at most the speed from which braking
    /// at this deceleration (m/s^2) stops 4 m before it,
    /// sqrt(2 a (d - 4)): with 1, the desired speed starts falling 22 m
    /// out (from 6 m/s) instead of 10 m out (the ramp kept for every
    /// hazard, as Roach's: 5 m long at its 6 m/s); the rule-based expert,
    /// at 8 m/s, begins to slow about 35 m out. 0: the ramp alone. Written
    /// into the checkpoint.
    #[arg(long, default_value_t = 0.0, value_name = "M_PER_S2")]
    red_light_decel: f64,
    /// Side of the network's bird's-eye view: 96 (CPU, the simulators'
    /// 192 px view max-pooled 2x), 192 (Roach's) or 48 (tests).
    #[arg(long, default_value = "96", value_parser = ["48", "96", "192"])]
    bev_size: String,
    /// Seed of the network, the samples, the minibatches and the worlds.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Keep a copy of the checkpoint every N updates.
    #[arg(long, default_value_t = 10)]
    snapshot_every: u64,
    /// libtorch intra-op threads (the simulators need the other cores).
    #[arg(long, default_value_t = 1)]
    threads: i32,
    /// The project's Python (default: .venv/bin/python beside the repository of this binary).
    #[arg(long)]
    python: Option<PathBuf>,
}

/// How long a training world's first ready vehicle waits for the others
/// (the batch is taken at once when all are ready).
const WORLD_BATCH_WINDOW: Duration = Duration::from_millis(500);

fn learner_options(args: &TrainArgs) -> LearnerOptions {
    LearnerOptions {
        seed: args.seed,
        steps_per_vehicle: args.steps_per_vehicle,
        vehicles: (args.worlds * args.vehicles) as usize,
        epochs: args.epochs,
        minibatch: args.minibatch,
        learning_rate: args.lr,
        imitation_weight: args.imitate,
        imitation_memory: args.imitate_memory,
        imitation_braking: args.imitate_braking,
        mode_episodes: args.mode_episodes,
        target_kl: args.target_kl,
        bev_size: args.bev_size.parse().unwrap_or(96),
        reward: RewardConfig {
            red_light_decel_mps2: args.red_light_decel as f32,
            ..RewardConfig::default()
        },
        ..LearnerOptions::default()
    }
}

/// Where the training worlds start their routes (`--start`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Start {
    /// A seeded point anywhere along the route.
    Anywhere,
    /// A seeded point shortly before one of the route's turns.
    Turns,
    /// The route's own start, as evaluation does.
    #[value(name = "route-start")]
    Route,
    /// A seeded point shortly before one of the route's signalled stop
    /// lines, that light turning red as the car arrives.
    Lights,
    /// Standing shortly before one of the route's signalled stop lines, its
    /// light red and about to turn green.
    Green,
    /// Anywhere, turns or the route's start, drawn per route and round.
    Mixed,
    /// Anywhere, turns, lights or the route's start, drawn per route and round.
    MixedLights,
    /// Anywhere, turns, lights, green or the route's start, drawn per route
    /// and round.
    MixedSignals,
    /// The starts of mixed-signals and, in half the worlds, a pedestrian
    /// ahead.
    MixedPedestrians,
}

impl Start {
    /// The simulator's `--start` value.
    fn flag(self) -> &'static str {
        match self {
            Start::Anywhere => "anywhere",
            Start::Turns => "turns",
            Start::Route => "route",
            Start::Lights => "lights",
            Start::Green => "green",
            Start::Mixed => "mixed",
            Start::MixedLights => "mixed-lights",
            Start::MixedSignals => "mixed-signals",
            Start::MixedPedestrians => "mixed-pedestrians",
        }
    }
}

impl TrainArgs {
    /// `--start`, defaulted for the simulator; an error where the simulator cannot.
    fn start(&self) -> anyhow::Result<Start> {
        match (self.sim, self.start) {
            (Sim::Sumo, Some(start)) if start != Start::Route => {
                bail!(
                    "--start {} is MuJoCo only: SUMO's worlds start at the route's start",
                    start.flag()
                )
            }
            (Sim::Sumo, _) => Ok(Start::Route),
            (Sim::Mujoco, start) => Ok(start.unwrap_or(Start::Anywhere)),
        }
    }
}

/// One simulator process of the training.
struct World {
    index: u32,
    name: String,
    /// Publishes the rule-based expert's label of every step (`--imitate`).
    labels: bool,
}

/// How many rounds each world has started, kept in `OUT/rounds.json`: a
/// resumed run goes on with new rounds (new seeds, new episode numbers)
/// instead of driving its first rounds' scenarios again.
struct Rounds {
    path: PathBuf,
    started: Mutex<Vec<u64>>,
}

#[derive(serde::Serialize, serde::Deserialize)]
struct RoundsFile {
    /// Rounds started, world by world (index = world).
    started: Vec<u64>,
}

impl Rounds {
    const FILE: &str = "rounds.json";

    /// A new run's record, or (`resume`) the record of the run in `out`.
    fn open(out: &Path, resume: bool) -> anyhow::Result<Self> {
        let path = out.join(Self::FILE);
        let started = match std::fs::read(&path) {
            Ok(bytes) if resume => {
                serde_json::from_slice::<RoundsFile>(&bytes)
                    .with_context(|| format!("--resume: {}", path.display()))?
                    .started
            }
            Err(e) if resume && e.kind() == std::io::ErrorKind::NotFound => {
                eprintln!(
                    "note: {} is missing (a run of an older build): the worlds start at round 0 and drive the seeds of its first rounds again",
                    path.display()
                );
                Vec::new()
            }
            Err(e) if resume => {
                return Err(e).with_context(|| format!("--resume: {}", path.display()));
            }
            _ => Vec::new(),
        };
        Ok(Self {
            path,
            started: Mutex::new(started),
        })
    }

    /// The round world `index` starts now, recorded before it starts.
    fn start(&self, index: u32) -> anyhow::Result<u64> {
        let mut started = self
            .started
            .lock()
            .map_err(|_| anyhow::anyhow!("the rounds' record is poisoned"))?;
        let i = index as usize;
        if started.len() <= i {
            started.resize(i + 1, 0);
        }
        let round = started[i];
        started[i] += 1;
        let json = serde_json::to_vec_pretty(&RoundsFile {
            started: started.clone(),
        })?;
        write_atomically(&self.path, &json)
            .with_context(|| format!("writing {}", self.path.display()))?;
        Ok(round)
    }
}

impl World {
    /// Starts round `round` of this world: the split (or the chosen
    /// scenarios), each scenario with a seed of its own drawn from the
    /// world's and the round's (`--reseed`), episode numbers that never
    /// repeat.
    fn start(
        &self,
        round: u64,
        args: &TrainArgs,
        root: &Path,
        python: &Path,
        endpoint: &str,
        log: &Path,
    ) -> anyhow::Result<Child> {
        let seed = args.seed * 7919 + u64::from(self.index) * 1009 + round;
        let mut sim = Command::new(python);
        sim.current_dir(root.join("sim_adapters"))
            .args(["-m", args.sim.module().0, "run", "--world", &self.name])
            .args(["--listen", endpoint, "--privileged"])
            .arg(if self.labels {
                "bev,ego,expert-controls"
            } else {
                "bev,ego"
            })
            .args(["--vehicles", &args.vehicles.to_string()])
            .args(["--width", "64", "--height", "64"])
            .args(["--deadline-ms", "600000", "--wait-agents-s", "120"])
            .args(["--reseed", &seed.to_string()])
            .args(["--first-episode", &(round * 1000).to_string()])
            .args(["--max-steps", &args.max_episode_steps.to_string()])
            .args(["--deviation-m", &args.deviation_m.to_string()])
            .arg("--end-on-infraction");
        if args.sim == Sim::Mujoco {
            sim.args(["--start", args.start()?.flag()]);
        }
        if args.scenario.is_empty() {
            sim.args(["--suite", &args.suite]);
        }
        for s in &args.scenario {
            sim.args(["--scenario", s]);
        }
        let log = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(log)
            .with_context(|| format!("opening {}", log.display()))?;
        sim.stdout(Stdio::null()).stderr(log);
        sim.spawn()
            .with_context(|| format!("starting {}", python.display()))
    }
}

/// The progress line of an update.
fn progress_line(line: &UpdateLog, budget: &Budget, started: Instant) -> String {
    let returns = &line.trajectory_returns;
    let mean_return = if returns.is_empty() {
        "-".to_owned()
    } else {
        format!("{:.1}", returns.iter().sum::<f64>() / returns.len() as f64)
    };
    let [collision, red, blocked, other, completed] = line.terminations;
    let elapsed = started.elapsed().as_secs_f64();
    let of = budget.updates.map_or(String::new(), |n| format!("/{n}"));
    let memory = if line.memory_states > 0 {
        let reservoir = if line.memory_braking_states > 0 {
            format!(", {} in their own reservoir", line.memory_braking_states)
        } else {
            String::new()
        };
        format!(
            "; past rollouts {:.3} over {} states (braking {:.1} % of the labels seen{reservoir})",
            line.memory_imitation_loss,
            line.memory_states,
            100.0 * line.memory_braking_share
        )
    } else {
        String::new()
    };
    let mode = if line.mode_steps > 0 {
        format!(
            "; mode episodes {} steps, L1 {:.3}",
            line.mode_steps, line.mode_imitation_loss
        )
    } else {
        String::new()
    };
    let imitation = if line.labelled > 0 || line.mode_steps > 0 {
        format!(
            ", imitation L1 {:.3} ({} labelled{memory}{mode})",
            line.imitation_loss, line.labelled
        )
    } else {
        String::new()
    };
    format!(
        "update {}{of}: {} steps ({:.0} steps/s), reward/step {:.3}, {} trajectories ended (mean return {mean_return}; collisions {collision}, red lights {red}, blocked {blocked}, other {other} (off the route {}), completed {completed}), KL {:.4}{imitation}, {} epochs, rollout {:.0} s + update {:.0} s, {:.1} min",
        line.update,
        line.total_steps,
        (line.samples + line.mode_steps) as f64 / (line.rollout_s + line.update_s).max(1e-9),
        line.mean_reward,
        returns.len(),
        line.deviations,
        line.approx_kl,
        line.epochs,
        line.rollout_s,
        line.update_s,
        elapsed / 60.0,
    )
}

struct Budget {
    updates: Option<u64>,
    deadline: Option<Instant>,
}

impl Budget {
    fn spent(&self, updates: u64) -> bool {
        self.updates.is_some_and(|n| updates >= n)
            || self.deadline.is_some_and(|d| Instant::now() >= d)
    }
}

pub(super) fn train(args: TrainArgs) -> anyhow::Result<()> {
    if args.updates.is_none() && args.minutes.is_none() {
        bail!("give a budget: --updates N and/or --minutes M");
    }
    if !(args.imitate.is_finite() && args.imitate >= 0.0) {
        bail!("--imitate {}: give a weight of 0 or more", args.imitate);
    }
    if args.imitate_memory > 0 && args.imitate == 0.0 {
        bail!("--imitate-memory is a memory of labels for the imitation term: give --imitate too");
    }
    if !(0.0..=1.0).contains(&args.imitate_braking) {
        bail!(
            "--imitate-braking {}: give a share from 0 to 1",
            args.imitate_braking
        );
    }
    if !(args.red_light_decel.is_finite() && args.red_light_decel >= 0.0) {
        bail!(
            "--red-light-decel {}: give a deceleration of 0 m/s^2 or more",
            args.red_light_decel
        );
    }
    if args.imitate_braking > 0.0 && args.imitate_memory == 0 {
        bail!("--imitate-braking draws from the memory of labels: give --imitate-memory too");
    }
    if !(0.0..1.0).contains(&args.mode_episodes) {
        bail!(
            "--mode-episodes {}: give a share from 0 to under 1 (PPO learns from the sampled episodes only)",
            args.mode_episodes
        );
    }
    if args.mode_episodes > 0.0 && args.imitate == 0.0 {
        bail!("--mode-episodes teaches the imitation term only: give --imitate too");
    }
    if !(args.target_kl.is_finite() && args.target_kl >= 0.0) {
        bail!("--target-kl {}: give 0 (off) or more", args.target_kl);
    }
    args.start()?; // refused before anything starts
    let (root, python) = project_python(args.python.clone())?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let out = args.out.canonicalize()?;
    tch::set_num_threads(args.threads);
    let last = out.join("last.safetensors");
    let learner = if args.resume {
        let mut options =
            read_options(&last).with_context(|| format!("--resume: {}", last.display()))?;
        // The vehicles follow this run's --worlds and --vehicles; everything
        // else is the checkpoint's.
        let asked = learner_options(&args);
        options.vehicles = asked.vehicles;
        let ignored = differing(&options, &asked);
        if !ignored.is_empty() {
            eprintln!(
                "note: --resume trains with the checkpoint's options; ignoring {}",
                ignored.join(", ")
            );
        }
        if options.imitation_memory > 0 {
            eprintln!(
                "note: the memory of past rollouts' labels is not in the checkpoint: it starts empty"
            );
        }
        let learner = Learner::resume(options, &last)
            .with_context(|| format!("--resume: {}", last.display()))?;
        eprintln!(
            "resuming after update {} from {}",
            learner.updates(),
            last.display()
        );
        learner
    } else {
        if last.exists() {
            bail!(
                "{} exists: pass --resume to continue it, or choose another --out",
                last.display()
            );
        }
        match &args.init {
            Some(init) => {
                let learner = Learner::from_weights(learner_options(&args), init)
                    .with_context(|| format!("--init {}", init.display()))?;
                eprintln!(
                    "starting from the network of {} (after update {}) with a fresh optimiser",
                    init.display(),
                    learner.updates()
                );
                learner
            }
            None => Learner::new(learner_options(&args)),
        }
    };
    let learner = Arc::new(learner);
    let started = Instant::now();
    let start_updates = learner.updates();
    let budget = Arc::new(Budget {
        updates: args.updates.map(|n| n + start_updates),
        deadline: args
            .minutes
            .map(|m| started + Duration::from_secs_f64(m * 60.0)),
    });
    let (stop_tx, stop_rx) = tokio::sync::watch::channel(false);
    let stop_tx = Arc::new(stop_tx);
    let stopping = Arc::new(AtomicBool::new(false));
    {
        let (out, python, root) = (out.clone(), python.clone(), root.clone());
        let (budget, stopping, stop_tx) = (budget.clone(), stopping.clone(), stop_tx.clone());
        let snapshot_every = args.snapshot_every.max(1);
        learner.on_update(move |view| {
            let Some(line) = view.log.last() else { return };
            eprintln!("{}", progress_line(line, &budget, started));
            if let Err(e) = view.save(&out.join("last.safetensors")) {
                eprintln!("error: writing the checkpoint: {e}");
            }
            if line.update % snapshot_every == 0 {
                let snapshot = out.join(format!("update-{}.safetensors", line.update));
                if let Err(e) = view.save(&snapshot) {
                    eprintln!("error: writing {}: {e}", snapshot.display());
                }
            }
            let log_path = out.join("expert_log.json");
            match serde_json::to_string_pretty(view.log) {
                Ok(json) => {
                    if let Err(e) = write_atomically(&log_path, json.as_bytes()) {
                        eprintln!("error: writing {}: {e}", log_path.display());
                    }
                }
                Err(e) => eprintln!("error: the log: {e}"),
            }
            plot_rewards(&python, &root, &log_path, &out.join("rewards.png"));
            if budget.spent(line.update) {
                stopping.store(true, Ordering::SeqCst);
                let _ = stop_tx.send(true);
            }
        });
    }
    let runtime = Arc::new(
        tokio::runtime::Builder::new_multi_thread()
            .worker_threads(2)
            .thread_name("detrive-io")
            .enable_all()
            .build()?,
    );
    // Ctrl-C or SIGTERM stops the run at once. A terminal's Ctrl-C stops
    // the simulators too, and a world that ended is otherwise restarted:
    // without this the training would go on.
    let signalled = Arc::new(AtomicBool::new(false));
    {
        let (stopping, signalled) = (stopping.clone(), signalled.clone());
        runtime.spawn(async move {
            crate::stop_signal().await;
            signalled.store(true, Ordering::SeqCst);
            stopping.store(true, Ordering::SeqCst);
            let _ = stop_tx.send(true);
        });
    }
    eprintln!(
        "training the RL expert: {} worlds x {} vehicles of the {} split, {} steps per vehicle per update; logs: {}/world-<k>.log",
        args.worlds,
        args.vehicles,
        if args.scenario.is_empty() {
            args.suite.as_str()
        } else {
            "chosen scenarios of the"
        },
        args.steps_per_vehicle,
        out.display()
    );
    let rounds = Arc::new(Rounds::open(&out, args.resume)?);
    // The learner's weight, not the flag's: a resumed run keeps its checkpoint's.
    let labels = learner.options().imitation_weight > 0.0;
    let args = Arc::new(args);
    let mut threads = Vec::new();
    for index in 0..args.worlds {
        let (args, learner, runtime) = (args.clone(), learner.clone(), runtime.clone());
        let rounds = rounds.clone();
        let (root, python, out) = (root.clone(), python.clone(), out.clone());
        let (stopping, stop_rx) = (stopping.clone(), stop_rx.clone());
        threads.push(
            std::thread::Builder::new()
                .name(format!("world-{index}"))
                .spawn(move || -> anyhow::Result<()> {
                    let world = World {
                        index,
                        name: format!("rl{index}"),
                        labels,
                    };
                    let log = out.join(format!("world-{index}.log"));
                    while !stopping.load(Ordering::SeqCst) {
                        let round = rounds.start(index)?;
                        let endpoint = ChildEndpoint::new()?;
                        // Stopped when dropped: after this round, or on an error.
                        let child = Reaped(world.start(
                            round,
                            &args,
                            &root,
                            &python,
                            endpoint.locator(),
                            &log,
                        )?);
                        let mut config = ServeConfig::new(
                            AgentId::new(format!("rl-learner-{index}"))?,
                            WorldId::new(world.name.clone())?,
                        );
                        config.ground_truth = vec![Privileged::Bev, Privileged::Ego];
                        if world.labels {
                            config.ground_truth.push(Privileged::Expert);
                        }
                        // A world's vehicles are served together (in lockstep
                        // each has a step every time): served one by one, which
                        // of them acted after an update depended on timing.
                        config.batch_window = Some(WORLD_BATCH_WINDOW);
                        config.events = true;
                        config.exit_with_world = true;
                        config.discovery_timeout = CHILD_START;
                        config.report_interval = None;
                        let zenoh = endpoint.server_session();
                        let mut rx = stop_rx.clone();
                        let shutdown = async move {
                            let _ = rx.wait_for(|stop| *stop).await;
                        };
                        let served = runtime.block_on(zenoh.with_session(async |session| {
                            detrive_bridge::serve(
                                session,
                                config,
                                LearnerPolicy(learner.clone()),
                                shutdown,
                            )
                            .await
                        }));
                        drop(child);
                        if let Err(e) = served {
                            if stopping.load(Ordering::SeqCst) {
                                break;
                            }
                            bail!("world {index}: {e}; see {}", log.display());
                        }
                    }
                    Ok(())
                })?,
        );
    }
    let mut failure = None;
    for t in threads {
        match t.join() {
            Ok(Ok(())) => {}
            Ok(Err(e)) => {
                // One world failing stops the others: a run is all or nothing.
                stopping.store(true, Ordering::SeqCst);
                failure.get_or_insert(e);
            }
            Err(_) => {
                failure.get_or_insert(anyhow::anyhow!("a world's thread panicked"));
            }
        }
    }
    if signalled.load(Ordering::SeqCst) {
        // The rollout under way is lost; every update before it is saved.
        if learner.updates() == 0 {
            bail!("stopped by a signal before the first update: nothing was saved");
        }
        bail!(
            "stopped by a signal after update {}: {} holds it (--resume continues)",
            learner.updates(),
            out.join("last.safetensors").display()
        );
    }
    if let Some(e) = failure {
        return Err(e);
    }
    let log = learner.log();
    eprintln!(
        "done: {} updates, {} steps in {:.1} min; checkpoint {}, curves {}",
        log.last().map_or(0, |l| l.update),
        log.last().map_or(0, |l| l.total_steps),
        started.elapsed().as_secs_f64() / 60.0,
        out.join("last.safetensors").display(),
        out.join("rewards.png").display()
    );
    Ok(())
}

/// The options whose values differ, as `name (checkpoint: x, asked: y)`.
fn differing(saved: &LearnerOptions, asked: &LearnerOptions) -> Vec<String> {
    let (Ok(serde_json::Value::Object(a)), Ok(serde_json::Value::Object(b))) =
        (serde_json::to_value(saved), serde_json::to_value(asked))
    else {
        return Vec::new();
    };
    a.iter()
        .filter(|(k, v)| b.get(*k) != Some(v))
        .map(|(k, v)| {
            let asked = b.get(k).map_or("-".to_owned(), ToString::to_string);
            format!("{k} (checkpoint: {v}, asked: {asked})")
        })
        .collect()
}

/// Draws the reward curves with the project's Python (matplotlib); a
/// failure is reported, never fatal.
fn plot_rewards(python: &Path, root: &Path, log: &Path, png: &Path) {
    let status = Command::new(python)
        .current_dir(root.join("sim_adapters"))
        .args(["-m", "detrive_sim.plots", "rewards"])
        .arg(log)
        .arg(png)
        .stdout(Stdio::null())
        .stderr(Stdio::inherit())
        .status();
    match status {
        Ok(s) if s.success() => {}
        Ok(s) => eprintln!("warning: plotting {} failed ({s})", png.display()),
        Err(e) => eprintln!("warning: plotting {}: {e}", png.display()),
    }
}
