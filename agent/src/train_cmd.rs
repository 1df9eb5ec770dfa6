//! `detrive train`: imitation learning from collected shards.

use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::Context;
use detrive_agent::model::{Model, checkpoint};
use detrive_agent::train::{self, Dataset, TrainOptions};
use tch::Device;

use crate::model_cmd::{DeviceArg, parse_config};

/// Flags of `detrive train`.
#[derive(clap::Args, Debug)]
pub struct TrainArgs {
    /// Preset name or config JSON file (ignored with --resume or --init, which carry their own).
    #[arg(long, default_value = "compact")]
    config: String,
    /// Shard files or directories of shards (repeatable).
    #[arg(long, required = true)]
    data: Vec<PathBuf>,
    /// Output directory: last.safetensors, best.safetensors, train_log.json, loss.svg.
    #[arg(long)]
    out: PathBuf,
    /// Passes over the training split.
    #[arg(long, default_value_t = 20)]
    epochs: usize,
    /// Samples per step (the paper: 128).
    #[arg(long, default_value_t = 128)]
    batch: i64,
    /// Adam's learning rate (the paper: 1e-4).
    #[arg(long, default_value_t = 1e-4)]
    lr: f64,
    /// Seed of initialisation, shuffling and dropout.
    #[arg(long, default_value_t = 0)]
    seed: i64,
    /// Share of the scenarios (shards) held out for validation.
    #[arg(long, default_value_t = 0.1)]
    val_fraction: f64,
    /// Continue from OUT/last.safetensors and OUT/train_log.json (the optimiser's moments restart).
    #[arg(long)]
    resume: bool,
    /// Start from this checkpoint's weights (fine-tuning, DAgger).
    #[arg(long, conflicts_with = "resume")]
    init: Option<PathBuf>,
    /// Add DETR's set loss on the ground-truth boxes, with this weight, to the
    /// waypoint loss (0 = imitation only). Detrive configurations only; every
    /// shard must hold boxes (collected by this version of the collector).
    #[arg(long, default_value_t = 0.0)]
    pub detection_weight: f64,
    /// Also checkpoint every N steps (OUT/last-step.safetensors); 0 = after each epoch only.
    #[arg(long, default_value_t = 0)]
    checkpoint_every_steps: usize,
    /// libtorch intra-op threads.
    #[arg(long, default_value_t = 2)]
    threads: i32,
    /// Where to train.
    #[arg(long, value_enum, default_value = "cpu")]
    device: DeviceArg,
}

fn progress_line(p: &train::Progress, started: &Instant, last: &mut Instant) {
    // At most four updates a second, and always the last step of an epoch.
    if last.elapsed().as_millis() < 250 && p.step != p.steps {
        return;
    }
    *last = Instant::now();
    let width = 24;
    let filled = (p.step * width).div_ceil(p.steps.max(1)).min(width);
    let left_steps = (p.epochs - p.epoch) * p.steps + (p.steps - p.step);
    let per_step = started.elapsed().as_secs_f64() / p.step.max(1) as f64;
    let eta = left_steps as f64 * per_step;
    eprint!(
        "\repoch {}/{} [{}{}] {}/{} loss {:.4} {:.0} samples/s ETA {:.0}m{:02.0}s   ",
        p.epoch,
        p.epochs,
        "#".repeat(filled),
        ".".repeat(width - filled),
        p.step,
        p.steps,
        p.loss,
        p.samples_per_s,
        (eta / 60.0).floor(),
        eta % 60.0
    );
    let _ = std::io::stderr().flush();
}

/// Runs `detrive train`.
pub fn run(args: TrainArgs) -> anyhow::Result<()> {
    tch::set_num_threads(args.threads);
    let device: Device = args.device.device()?;
    let mut log = train::TrainLog::default();
    let last = args.out.join("last.safetensors");
    let mut model = if args.resume {
        log = train::read_log(&args.out)?;
        checkpoint::load(&last, device, None)
            .with_context(|| format!("--resume: {}", last.display()))?
    } else if let Some(init) = &args.init {
        checkpoint::load(init, device, None)?
    } else {
        tch::manual_seed(args.seed);
        Model::new(parse_config(&args.config)?, device)?
    };
    if args.resume && log.epochs.len() >= args.epochs {
        anyhow::bail!(
            "{} already holds {} epochs; raise --epochs to continue",
            args.out.display(),
            log.epochs.len()
        );
    }
    let image = model.config().image;
    let paths = train::dataset::shard_paths(&args.data)?;
    let data = Dataset::load(&paths, (image.height, image.width))?;
    if args.detection_weight > 0.0 {
        if model.config().detrive().is_none() {
            anyhow::bail!(
                "--detection-weight: {} has no detection head (a Detrive configuration has)",
                model.config().name
            );
        }
        data.require_detection()?;
        let classes = model
            .config()
            .detrive()
            .map_or(0, |(detr, ..)| detr.classes);
        if let Some((_, box_classes)) = &data.detection
            && box_classes.numel() > 0
        {
            let highest = box_classes.max().int64_value(&[]);
            if highest >= classes {
                anyhow::bail!(
                    "--detection-weight: the data has boxes of class {highest}, {} detects classes 0..{}",
                    model.config().name,
                    classes - 1
                );
            }
        }
    }
    let split = train::split_by_shard(&data.shards, args.val_fraction, args.seed);
    eprintln!(
        "training {} ({} parameters) on {} samples from {} shards ({} train, {} validation), {} epochs of batch {}",
        model.config().name,
        model.parameter_count(),
        data.len(),
        paths.len(),
        split.0.len(),
        split.1.len(),
        args.epochs,
        args.batch
    );
    let options = TrainOptions {
        epochs: args.epochs,
        batch_size: args.batch,
        learning_rate: args.lr,
        seed: args.seed,
        checkpoint_every_steps: args.checkpoint_every_steps,
        detection_weight: args.detection_weight,
    };
    let mut epoch_started = (0usize, Instant::now());
    let mut last_line = Instant::now();
    let log = train::train(&mut model, &data, &split, &options, &args.out, log, |p| {
        if p.epoch != epoch_started.0 {
            if epoch_started.0 != 0 {
                eprintln!();
            }
            epoch_started = (p.epoch, Instant::now());
        }
        progress_line(&p, &epoch_started.1, &mut last_line);
    })?;
    eprintln!();
    let shown = |v: Option<f64>| v.map(|v| format!("{v:.4}")).unwrap_or_else(|| "-".into());
    for e in &log.epochs {
        let detection = match (e.detection_loss, e.val_boxes) {
            (Some(train), boxes) => format!(
                "  DETR train {train:.3} validation {}  boxes recall {} precision {}",
                shown(e.val_detection_loss),
                shown(boxes.and_then(|b| b.recall())),
                shown(boxes.and_then(|b| b.precision())),
            ),
            _ => String::new(),
        };
        eprintln!(
            "epoch {:>3}: train {:.4}  validation {}{detection}  {:.0} samples/s  {:.0} s",
            e.epoch,
            e.train_loss,
            shown(e.val_loss),
            e.samples_per_s,
            e.seconds
        );
    }
    let summary = serde_json::json!({
        "config": model.config().name,
        "samples": data.len(),
        "train_samples": split.0.len(),
        "val_samples": split.1.len(),
        "epochs": log.epochs,
        "out": args.out,
    });
    println!("{}", serde_json::to_string_pretty(&summary)?);
    eprintln!(
        "wrote {0}/last.safetensors, {0}/best.safetensors, {0}/train_log.json, {0}/loss.svg",
        args.out.display()
    );
    Ok(())
}
