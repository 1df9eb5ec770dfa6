//! `detrive expert ...`: train the RL expert (`train`, its own module),
//! collect imitation data with it as the teacher, export its network.

mod train;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::{Context, bail};
use detrive_agent::rl::expert::ExpertPolicy;

use crate::eval_cmd::{ChildEndpoint, Reaped, project_python};
use train::TrainArgs;

/// `detrive expert ...`.
#[derive(clap::Subcommand, Debug)]
pub enum ExpertCommand {
    /// Train the RL expert (Roach-style PPO on the bird's-eye view).
    ///
    /// Starts --worlds simulators (MuJoCo by default, the train split, each
    /// with its own seed), serves them all from one learner and updates when every
    /// vehicle has contributed --steps-per-vehicle steps. Writes
    /// OUT/last.safetensors after every update (network, optimiser moments,
    /// options and log), `OUT/update-<n>.safetensors` every
    /// --snapshot-every updates, OUT/expert_log.json and OUT/rewards.png.
    /// --resume continues from OUT/last.safetensors with its options.
    ///
    /// Example: `detrive expert train --out runs/expert --worlds 2 --minutes 30`
    Train(TrainArgs),
    /// Collect imitation data with a trained RL expert as the teacher.
    ///
    /// Starts the MuJoCo collector (`detrive_sim.mujoco.collect --student
    /// --teacher agent`), which publishes the bird's-eye view and ego state,
    /// and drives it with the expert of --checkpoint from this process. Each
    /// recorded state is labelled with the expert's applied controls and its
    /// own logged future positions (4 waypoints, 0.5 s apart); a route's
    /// drive ends at the expert's first collision (--keep-after-collision
    /// drives on); shards in the layout `detrive train` reads, one per
    /// scenario, in --out.
    ///
    /// Example: `detrive expert collect --checkpoint runs/expert/last.safetensors --out data/rl-train`
    Collect(CollectArgs),
    /// Write a checkpoint's network without the optimiser's moments.
    ///
    /// The options, config and training log come along; the file is a
    /// third of the size. `eval --policy` and `expert collect` load it like
    /// the full checkpoint; `expert train --resume` needs the full one.
    ///
    /// Example: `detrive expert export --checkpoint runs/expert/last.safetensors --out models/expert.safetensors`
    Export {
        /// A checkpoint of `detrive expert train`.
        #[arg(long)]
        checkpoint: PathBuf,
        /// The file to write.
        #[arg(long)]
        out: PathBuf,
    },
}

/// Flags of `detrive expert collect`.
#[derive(clap::Args, Debug)]
pub struct CollectArgs {
    /// The RL expert (a checkpoint of `detrive expert train`).
    #[arg(long)]
    checkpoint: PathBuf,
    /// Directory of shards.
    #[arg(long)]
    out: PathBuf,
    /// The split to drive.
    #[arg(long, default_value = "train")]
    suite: String,
    /// Only these scenarios (repeatable) instead of the whole split.
    #[arg(long)]
    scenario: Vec<String>,
    /// Record every N-th control step.
    #[arg(long, default_value_t = 2)]
    every: u32,
    /// End a route after N steps.
    #[arg(long, default_value_t = 1500)]
    max_steps: u32,
    /// Drive and record on after the expert's first collision of a route.
    /// By default its demonstration of the route ends there, with the
    /// samples of the 2 s before it (their future runs into the
    /// collision): an expert pinned against what it hit stands with the
    /// throttle on through green phases, and its logged future teaches
    /// the student to stand.
    #[arg(long)]
    keep_after_collision: bool,
    /// Collectors run at once, each on every N-th scenario with its own
    /// world and its own copy of the expert (one per core is about right;
    /// the shards are the same whatever the count).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=16))]
    parts: u32,
    /// The project's Python (default: .venv/bin/python beside the repository of this binary).
    #[arg(long)]
    python: Option<PathBuf>,
}

/// Runs an `expert` subcommand.
pub fn run(command: ExpertCommand) -> anyhow::Result<()> {
    match command {
        ExpertCommand::Train(args) => train::train(args),
        ExpertCommand::Collect(args) => collect(args),
        ExpertCommand::Export { checkpoint, out } => {
            let tensors = detrive_agent::rl::expert::export(&checkpoint, &out)
                .with_context(|| format!("exporting {}", checkpoint.display()))?;
            let bytes = std::fs::metadata(&out).map(|m| m.len()).unwrap_or(0);
            println!(
                "{}: the network of {} ({tensors} tensors, {:.1} MB)",
                out.display(),
                checkpoint.display(),
                bytes as f64 / 1e6
            );
            Ok(())
        }
    }
}

fn collect(args: CollectArgs) -> anyhow::Result<()> {
    let (root, python) = project_python(args.python.clone())?;
    // A part without a scenario would have nothing to drive.
    let parts = match args.scenario.len() {
        0 => args.parts,
        n => args.parts.min(n as u32),
    };
    let policies = (0..parts)
        .map(|_| ExpertPolicy::load(&args.checkpoint))
        .collect::<Result<Vec<_>, _>>()
        .with_context(|| format!("--checkpoint {}", args.checkpoint.display()))?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    // The collector runs in sim_adapters/: hand it an absolute path.
    let out = args.out.canonicalize()?;
    let mut collectors = Vec::new();
    for part in 0..parts {
        let (world, log_path) = if parts == 1 {
            ("rl-collect".to_owned(), out.join("collect.log"))
        } else {
            (
                format!("rl-collect-{part}"),
                out.join(format!("collect-{part}.log")),
            )
        };
        let endpoint = ChildEndpoint::new()?;
        let log = std::fs::File::create(&log_path)?;
        let mut collector = Command::new(&python);
        collector
            .current_dir(root.join("sim_adapters"))
            .args([
                "-m",
                "detrive_sim.mujoco.collect",
                "--student",
                "--teacher",
                "agent",
            ])
            .args(["--world", &world, "--listen", endpoint.locator()])
            .args(["--part", &format!("{part}/{parts}")])
            .args(["--every", &args.every.to_string()])
            .args(["--max-steps", &args.max_steps.to_string()])
            .arg("--out")
            .arg(&out);
        if args.keep_after_collision {
            collector.arg("--keep-after-collision");
        }
        if args.scenario.is_empty() {
            collector.args(["--suite", &args.suite]);
        }
        for s in &args.scenario {
            collector.args(["--scenario", s]);
        }
        // Reaped: an error before the parts are served stops those started.
        let child = Reaped(
            collector
                .stdout(Stdio::null())
                .stderr(log)
                .spawn()
                .context("starting the collector")?,
        );
        eprintln!(
            "collecting with {} as the teacher; collector log: {}",
            args.checkpoint.display(),
            log_path.display()
        );
        collectors.push((child, world, endpoint, log_path));
    }
    tch::set_num_threads(1);
    // Each part's server runs until its collector's world leaves; a part
    // that fails is reported as it fails and does not stop the others
    // (their shards are whole scenarios, written as each ends).
    let served: Vec<anyhow::Result<()>> = std::thread::scope(|scope| {
        let servers: Vec<_> = collectors
            .iter()
            .zip(policies)
            .map(|((_, world, endpoint, log_path), policy)| {
                let report = if parts == 1 {
                    out.join("agent.json")
                } else {
                    out.join(format!("agent-{world}.json"))
                };
                scope.spawn(move || {
                    let served = crate::eval_cmd::serve_child_world(
                        endpoint,
                        world,
                        policy,
                        &report,
                        true,
                        &[],
                    );
                    if let Err(e) = &served {
                        eprintln!(
                            "serving {world} failed: {e:#}; collector log: {}",
                            log_path.display()
                        );
                    }
                    served
                })
            })
            .collect();
        servers
            .into_iter()
            .map(|server| {
                server
                    .join()
                    .unwrap_or_else(|_| Err(anyhow::anyhow!("its serving thread panicked")))
            })
            .collect()
    });
    let mut failed = Vec::new();
    for ((mut child, world, _, log_path), served) in collectors.into_iter().zip(served) {
        let outcome = match served {
            // The collector's own failure first: it is what its log explains.
            Ok(()) => crate::eval_cmd::wait_child(&mut child, "the collector", &log_path),
            Err(e) => match child.try_wait() {
                Ok(Some(status)) if !status.success() => Err(anyhow::anyhow!(
                    "the collector failed ({status}); see {}",
                    log_path.display()
                )),
                _ => {
                    drop(child); // stops it
                    Err(e.context(format!(
                        "serving {world}; collector log: {}",
                        log_path.display()
                    )))
                }
            },
        };
        if let Err(e) = outcome {
            failed.push(format!("{world}: {e:#}"));
        }
    }
    if !failed.is_empty() {
        bail!(
            "{} of {parts} collector parts failed (the shards of the scenarios that ended are in {}):\n{}",
            failed.len(),
            out.display(),
            failed.join("\n")
        );
    }
    if parts > 1 {
        merge_outcomes(&out, parts)?;
    }
    eprintln!(
        "shards in {} (outcomes: {})",
        out.display(),
        out.join("student_outcomes.json").display()
    );
    Ok(())
}

/// Joins the parts' `student_outcomes_part<k>of<n>.json` into
/// `student_outcomes.json`, in the suite's order.
fn merge_outcomes(out: &Path, parts: u32) -> anyhow::Result<()> {
    let mut by_part = Vec::new();
    for part in 0..parts {
        let path = out.join(format!("student_outcomes_part{part}of{parts}.json"));
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("reading {}", path.display()))?;
        let rows: Vec<serde_json::Value> =
            serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))?;
        by_part.push(rows);
    }
    let path = out.join("student_outcomes.json");
    std::fs::write(&path, serde_json::to_string_pretty(&suite_order(by_part))?)
        .with_context(|| format!("writing {}", path.display()))
}

/// The rows of the parts in the suite's order: part `k` of `n` drove the
/// scenarios `k`, `k + n`, `k + 2n`, ... (`collect --part k/n`).
fn suite_order<T>(by_part: Vec<Vec<T>>) -> Vec<T> {
    let mut parts: Vec<_> = by_part.into_iter().map(Vec::into_iter).collect();
    let mut all = Vec::new();
    loop {
        let before = all.len();
        all.extend(parts.iter_mut().filter_map(Iterator::next));
        if all.len() == before {
            return all;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::suite_order;

    #[test]
    fn parts_merge_in_the_suites_order_also_when_one_stopped_early() {
        // 7 scenarios in 3 parts: 0, 3, 6 / 1, 4 / 2, 5; then part 1 without its last.
        let parts = vec![vec![0, 3, 6], vec![1, 4], vec![2, 5]];
        assert_eq!(suite_order(parts), [0, 1, 2, 3, 4, 5, 6]);
        assert_eq!(suite_order(vec![vec![0, 2, 4], vec![1]]), [0, 1, 2, 4]);
        assert_eq!(suite_order::<u8>(vec![vec![], vec![]]), Vec::<u8>::new());
    }
}
