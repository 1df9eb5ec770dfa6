//! `detrive dagger`: the student drives, the expert (the rule-based one, or
//! an RL expert over a second world) labels the states it visits, the new
//! data is mixed half and half with the old (or with all of it), retrain.

use std::path::PathBuf;
use std::process::{Command, Stdio};

use anyhow::Context;
use detrive_agent::model::checkpoint;
use detrive_agent::rl::expert::ExpertPolicy;
use detrive_agent::train;
use tch::Tensor;

/// The world the RL teacher serves beside the student's (`--teacher <checkpoint>`).
const TEACHER_WORLD: &str = "dagger-teacher";

/// Flags of `detrive dagger`.
#[derive(clap::Args, Debug)]
pub struct DaggerArgs {
    /// The student to start from (a checkpoint trained on expert data).
    #[arg(long)]
    init: PathBuf,
    /// The data it was trained on (shard files or directories; repeatable).
    #[arg(long, required = true)]
    data: Vec<PathBuf>,
    /// Who labels the student's states: `autopilot` (the simulator's
    /// rule-based expert, its rollout on a copy of the physics) or an RL
    /// expert checkpoint (`detrive expert train` or `export`): from each
    /// recorded state it drives the world itself for 2 s, over a second,
    /// camera-less world of the bridge, and the world is then put back; its
    /// first controls and its positions are the labels.
    #[arg(long, default_value = "autopilot")]
    teacher: String,
    /// Output directory: `iter<k>/new` (the student's states), `iter<k>/model`.
    #[arg(long)]
    out: PathBuf,
    /// DAgger iterations (the paper: 12).
    #[arg(long, default_value_t = 3)]
    iterations: usize,
    /// The split the student drives.
    #[arg(long, default_value = "train")]
    suite: String,
    /// Drive only every N-th scenario of the suite (1 = all).
    #[arg(long, default_value_t = 1)]
    scenario_stride: usize,
    /// Record every N-th step the student drives.
    #[arg(long, default_value_t = 4)]
    every: u32,
    /// End a student route after N steps.
    #[arg(long, default_value_t = 1500)]
    max_steps: u32,
    /// Training epochs per iteration (fine-tuning from the previous student).
    #[arg(long, default_value_t = 2)]
    epochs: usize,
    /// Samples per step.
    #[arg(long, default_value_t = 32)]
    batch: i64,
    /// Learning rate of the fine-tuning.
    #[arg(long, default_value_t = 1e-4)]
    lr: f64,
    /// Weight of DETR's set loss in the fine-tuning (0 = imitation only; needs shards with boxes).
    #[arg(long, default_value_t = 0.0)]
    detection_weight: f64,
    /// What each iteration retrains on besides its new samples: `half`, as
    /// many old samples as new ones (whole shards, chosen by the seed), or
    /// `all`, every sample so far (the first data and every iteration's new
    /// ones; DAgger's aggregation, as the paper).
    #[arg(long, value_enum, default_value_t = Mix::Half)]
    mix: Mix,
    /// Seed of the mixing and the training.
    #[arg(long, default_value_t = 0)]
    seed: i64,
    /// The project's Python (default: .venv/bin/python beside the repository of this binary).
    #[arg(long)]
    python: Option<PathBuf>,
}

/// What DAgger retrains on besides an iteration's new samples (`--mix`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Mix {
    /// As many old samples as new ones.
    Half,
    /// Every sample so far.
    All,
}

/// Old shards chosen (deterministically) until they hold as many samples as the new ones.
fn half_and_half(old: &[PathBuf], new_samples: i64, seed: i64) -> anyhow::Result<Vec<PathBuf>> {
    let mut order: Vec<(u64, &PathBuf)> = old
        .iter()
        .map(|p| {
            let mut h: u64 = 0xcbf2_9ce4_8422_2325 ^ seed as u64;
            for b in p.to_string_lossy().bytes() {
                h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
            }
            (h, p)
        })
        .collect();
    order.sort();
    let (mut chosen, mut count) = (Vec::new(), 0i64);
    for (_, path) in order {
        if count >= new_samples {
            break;
        }
        let n = Tensor::read_safetensors(path)
            .with_context(|| format!("reading {}", path.display()))?
            .into_iter()
            .find(|(name, _)| name == "speed_mps")
            .map_or(0, |(_, t)| t.size()[0]);
        count += n;
        chosen.push(path.clone());
    }
    Ok(chosen)
}

/// Runs `detrive dagger`.
pub fn run(args: DaggerArgs) -> anyhow::Result<()> {
    let (root, python) = crate::eval_cmd::project_python(args.python.clone())?;
    // Checked before anything starts.
    let rl_teacher = (args.teacher != "autopilot").then(|| PathBuf::from(&args.teacher));
    if let Some(path) = &rl_teacher {
        ExpertPolicy::load(path).with_context(|| {
            format!(
                "--teacher {} (autopilot or an RL expert checkpoint)",
                path.display()
            )
        })?;
    }
    let mut student = args.init.clone();
    let mut all_shards = train::dataset::shard_paths(&args.data)?;
    for k in 1..=args.iterations {
        let dir = args.out.join(format!("iter{k}"));
        let new = dir.join("new");
        std::fs::create_dir_all(&new)?;
        // The collector runs in sim_adapters/: hand it an absolute path.
        let new = new.canonicalize()?;
        eprintln!(
            "dagger iteration {k}/{}: {} drives the {} suite",
            args.iterations,
            student.display(),
            args.suite
        );
        // 1. The student drives; the expert labels.
        let endpoint = crate::eval_cmd::ChildEndpoint::new()?;
        let log = std::fs::File::create(dir.join("collect.log"))?;
        let mut collector = crate::eval_cmd::Reaped(
            Command::new(&python)
                .current_dir(root.join("sim_adapters"))
                .args([
                    "-m",
                    "detrive_sim.mujoco.collect",
                    "--student",
                    "--world",
                    "dagger",
                    "--listen",
                    endpoint.locator(),
                ])
                .args([
                    "--suite",
                    &args.suite,
                    "--part",
                    &format!("0/{}", args.scenario_stride.max(1)),
                ])
                .args([
                    "--every",
                    &args.every.to_string(),
                    "--max-steps",
                    &args.max_steps.to_string(),
                ])
                .args(["--seed", &(args.seed + k as i64).to_string()])
                .args(if rl_teacher.is_some() {
                    &[
                        "--teacher",
                        "agent-rollout",
                        "--teacher-world",
                        TEACHER_WORLD,
                    ][..]
                } else {
                    &[]
                })
                .arg("--out")
                .arg(&new)
                .stdout(Stdio::null())
                .stderr(log)
                .spawn()
                .context("starting the collector")?,
        );
        // One thread while the collector renders beside it (see `eval --threads`);
        // the retraining below sets its own.
        tch::set_num_threads(1);
        let model = checkpoint::load(&student, tch::Device::Cpu, None)?;
        let image = model.config().image;
        let student_policy = detrive_agent::policy::ModelPolicy::new(model);
        let student_report = dir.join("agent.json");
        let serve_student = || {
            crate::eval_cmd::serve_child_world(
                &endpoint,
                "dagger",
                student_policy,
                &student_report,
                false,
                &[],
            )
        };
        match &rl_teacher {
            None => serve_student()?,
            Some(path) => {
                let teacher = ExpertPolicy::load(path)?;
                let teacher_report = dir.join("teacher.json");
                let (student, teacher) = std::thread::scope(|scope| {
                    let teacher = scope.spawn(|| {
                        crate::eval_cmd::serve_child_world(
                            &endpoint,
                            TEACHER_WORLD,
                            teacher,
                            &teacher_report,
                            true,
                            &[],
                        )
                    });
                    let student = serve_student();
                    (student, teacher.join())
                });
                student.context("serving the student")?;
                teacher
                    .unwrap_or_else(|_| Err(anyhow::anyhow!("its serving thread panicked")))
                    .context("serving the teacher")?;
            }
        }
        crate::eval_cmd::wait_child(&mut collector, "the collector", &dir.join("collect.log"))?;
        // 2. The new samples and old ones: as many, or all of them. The old
        // shards are handed over as files: shards of one scenario from
        // several iterations share a name (which keeps a scenario on one
        // side of the validation split).
        let new_shards = train::dataset::shard_paths(std::slice::from_ref(&new))?;
        let new_samples = train::Dataset::load(&new_shards, (image.height, image.width))?.len();
        let old = match args.mix {
            Mix::Half => half_and_half(&all_shards, new_samples, args.seed + k as i64)?,
            Mix::All => all_shards.clone(),
        };
        let listed: Vec<String> = old.iter().map(|p| p.display().to_string()).collect();
        std::fs::write(dir.join("mix.json"), serde_json::to_string_pretty(&listed)?)?;
        eprintln!(
            "dagger iteration {k}: {new_samples} new samples, with {} old shards ({}); retraining",
            old.len(),
            match args.mix {
                Mix::Half => "as many samples",
                Mix::All => "every one so far",
            }
        );
        // 3. Retrain from the current student.
        #[derive(clap::Parser)]
        struct TrainFlags {
            #[command(flatten)]
            train: crate::train_cmd::TrainArgs,
        }
        let model_dir = dir.join("model");
        let init = student.to_string_lossy().into_owned();
        // Canonical paths: the training orders its shards by path.
        let mut data = vec![new.to_string_lossy().into_owned()];
        for path in old {
            let path = path
                .canonicalize()
                .with_context(|| format!("resolving {}", path.display()))?;
            data.push(path.to_string_lossy().into_owned());
        }
        let data = data.into_iter().flat_map(|p| ["--data".to_owned(), p]);
        let flags = [
            "train".to_owned(),
            "--init".into(),
            init,
            "--out".into(),
            model_dir.to_string_lossy().into_owned(),
            "--epochs".into(),
            args.epochs.to_string(),
            "--batch".into(),
            args.batch.to_string(),
            "--lr".into(),
            args.lr.to_string(),
            "--seed".into(),
            (args.seed + k as i64).to_string(),
            "--detection-weight".into(),
            args.detection_weight.to_string(),
        ];
        let train_args =
            <TrainFlags as clap::Parser>::try_parse_from(flags.into_iter().chain(data))?.train;
        crate::train_cmd::run(train_args)?;
        all_shards.extend(new_shards);
        student = model_dir.join("best.safetensors");
    }
    eprintln!("dagger: final student {}", student.display());
    Ok(())
}
