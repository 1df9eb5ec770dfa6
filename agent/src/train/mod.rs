//! Imitation training: epochs of shuffled mini-batches with Adam, a
//! validation split by scenario, a checkpoint after every epoch (and every
//! N steps), resume from the last one, a JSON log and an SVG loss curve.
//! With a detection weight, DETR's set loss on the ground-truth boxes is
//! added to the imitation loss, and validation reports box recall and
//! precision.
//!
//! Deterministic for a seed on the CPU: the shuffle is libtorch's
//! `randperm` from the seeded generator, and dropout draws from it too.

pub mod dataset;
pub mod describe;
pub mod plot;
pub mod recording;

use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::{Deserialize, Serialize};
use tch::nn::OptimizerConfig;
use tch::{Device, Kind, Tensor};

use crate::model::checkpoint::{self, CheckpointError};
use crate::model::loss::{BoxCounts, training_loss};
use crate::model::{Model, Outputs};
pub use dataset::{Dataset, DatasetError};

/// How to train.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TrainOptions {
    /// Passes over the training split.
    pub epochs: usize,
    /// Samples per step (the paper: 128).
    pub batch_size: i64,
    /// Adam's learning rate (the paper: 1e-4).
    pub learning_rate: f64,
    /// Seed of the initialisation, the shuffle and dropout.
    pub seed: i64,
    /// Also checkpoint every this many steps (0: only after each epoch).
    pub checkpoint_every_steps: usize,
    /// Weight of DETR's set loss in the total (0: imitation only).
    #[serde(default)]
    pub detection_weight: f64,
}

/// Detections at this class probability count in the validation's box recall and precision.
pub const DETECTION_THRESHOLD: f64 = 0.5;

/// One epoch's figures.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EpochLog {
    /// 1-based.
    pub epoch: usize,
    /// Mean training imitation loss (waypoint L1, or CILRS's control loss).
    pub train_loss: f64,
    /// Mean validation imitation loss (None without a validation split).
    pub val_loss: Option<f64>,
    /// Mean training DETR loss (with a detection weight).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detection_loss: Option<f64>,
    /// Mean validation DETR loss (with a detection weight).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub val_detection_loss: Option<f64>,
    /// Validation boxes found / detections correct at IoU 0.5 (with a detection weight).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub val_boxes: Option<BoxCounts>,
    /// Training throughput.
    pub samples_per_s: f64,
    /// Wall time of the epoch.
    pub seconds: f64,
}

/// The log written beside the checkpoints.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct TrainLog {
    /// Per epoch.
    pub epochs: Vec<EpochLog>,
    /// Training loss of every step, for the curve.
    pub step_losses: Vec<f64>,
}

/// Why training stopped.
#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    /// Reading or writing the output directory.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A checkpoint could not be written or read.
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
    /// The loss became NaN or infinite.
    #[error("the loss is not finite at epoch {epoch}, step {step}: lower the learning rate")]
    Diverged {
        /// Epoch.
        epoch: usize,
        /// Step within it.
        step: usize,
    },
    /// The optimiser could not be built.
    #[error("optimiser: {0}")]
    Optimiser(tch::TchError),
}

/// What the training loop reports as it goes (for a progress line).
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    /// 1-based epoch.
    pub epoch: usize,
    /// Of this many.
    pub epochs: usize,
    /// Steps done in this epoch.
    pub step: usize,
    /// Steps per epoch.
    pub steps: usize,
    /// Running mean loss of the epoch.
    pub loss: f64,
    /// Samples per second so far in the epoch.
    pub samples_per_s: f64,
}

/// Splits sample indices by shard: a shard goes to validation when its
/// name's hash (with the seed) falls under `fraction`; never all of them.
pub fn split_by_shard(shards: &[String], fraction: f64, seed: i64) -> (Vec<i64>, Vec<i64>) {
    let mut names: Vec<&String> = shards.iter().collect();
    names.sort();
    names.dedup();
    let is_val = |name: &str| {
        // FNV-1a: stable across runs and platforms.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325 ^ seed as u64;
        for b in name.bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
        (h % 10_000) as f64 / 10_000.0 < fraction
    };
    let val_names: Vec<&String> = names.iter().copied().filter(|n| is_val(n)).collect();
    let all_val = val_names.len() == names.len();
    let (mut train, mut val) = (Vec::new(), Vec::new());
    for (i, shard) in shards.iter().enumerate() {
        if !all_val && val_names.contains(&shard) {
            val.push(i as i64);
        } else {
            train.push(i as i64);
        }
    }
    (train, val)
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> TrainError + '_ {
    move |source| TrainError::Io {
        path: path.to_owned(),
        source,
    }
}

/// Validation figures of one pass.
#[derive(Debug, Clone, Copy)]
pub struct Validation {
    /// Mean imitation loss.
    pub imitation: f64,
    /// Mean DETR loss (with a detection weight and boxes).
    pub detection: Option<f64>,
    /// Box recall and precision counts (likewise).
    pub boxes: Option<BoxCounts>,
}

/// Losses over `indices` in evaluation mode.
pub fn evaluate(
    model: &Model,
    data: &Dataset,
    indices: &[i64],
    batch_size: i64,
    detection_weight: f64,
) -> Validation {
    let _guard = tch::no_grad_guard();
    let (mut total, mut detection, mut n) = (0.0, 0.0, 0usize);
    let mut boxes: Option<BoxCounts> = None;
    for chunk in indices.chunks(batch_size.max(1) as usize) {
        let index = Tensor::from_slice(chunk);
        let (inputs, targets) = data.batch(&index, model.device());
        let outputs = model.forward(&inputs, false);
        let loss = training_loss(&outputs, &targets, detection_weight);
        total += loss.imitation * chunk.len() as f64;
        if let (Some(d), Outputs::Detrive { detections, .. }, Some(truth)) =
            (&loss.detection, &outputs, &targets.detection)
        {
            detection += d.total.double_value(&[]) * chunk.len() as f64;
            boxes.get_or_insert_with(BoxCounts::default).add(
                detections,
                truth,
                DETECTION_THRESHOLD,
            );
        }
        n += chunk.len();
    }
    let mean = |v: f64| if n == 0 { f64::NAN } else { v / n as f64 };
    Validation {
        imitation: mean(total),
        detection: boxes.is_some().then(|| mean(detection)),
        boxes,
    }
}

/// Trains `model` in place, writing `out/last.safetensors`, `out/best.safetensors`,
/// `out/train_log.json` and `out/loss.svg`. `start_epoch` > 0 resumes.
pub fn train(
    model: &mut Model,
    data: &Dataset,
    split: &(Vec<i64>, Vec<i64>),
    options: &TrainOptions,
    out: &Path,
    mut log: TrainLog,
    mut progress: impl FnMut(Progress),
) -> Result<TrainLog, TrainError> {
    std::fs::create_dir_all(out).map_err(io(out))?;
    let (train_idx, val_idx) = split;
    let mut optimiser = tch::nn::Adam::default()
        .build(model.var_store(), options.learning_rate)
        .map_err(TrainError::Optimiser)?;
    let train_index = Tensor::from_slice(train_idx);
    let n = train_idx.len() as i64;
    let steps = ((n + options.batch_size - 1) / options.batch_size) as usize;
    let start_epoch = log.epochs.len();
    let mut best = log
        .epochs
        .iter()
        .filter_map(|e| e.val_loss)
        .fold(f64::INFINITY, f64::min);
    for epoch in start_epoch + 1..=options.epochs {
        // The shuffle of epoch k depends only on the seed and k, so a resumed run continues exactly.
        tch::manual_seed(
            options
                .seed
                .wrapping_mul(1_000_003)
                .wrapping_add(epoch as i64),
        );
        let order = train_index.index_select(0, &Tensor::randperm(n, (Kind::Int64, Device::Cpu)));
        let started = Instant::now();
        let (mut sum, mut detection_sum, mut seen) = (0.0, 0.0, 0i64);
        for step in 0..steps {
            let lo = step as i64 * options.batch_size;
            let len = options.batch_size.min(n - lo);
            let index = order.narrow(0, lo, len);
            let (inputs, targets) = data.batch(&index, model.device());
            let outputs = model.forward(&inputs, true);
            let loss = training_loss(&outputs, &targets, options.detection_weight);
            let value = loss.imitation;
            if !loss.total.double_value(&[]).is_finite() {
                return Err(TrainError::Diverged { epoch, step });
            }
            optimiser.backward_step(&loss.total);
            if let Some(d) = &loss.detection {
                detection_sum += d.total.double_value(&[]) * len as f64;
            }
            drop(loss);
            drop(outputs);
            sum += value * len as f64;
            seen += len;
            log.step_losses.push(value);
            let elapsed = started.elapsed().as_secs_f64();
            progress(Progress {
                epoch,
                epochs: options.epochs,
                step: step + 1,
                steps,
                loss: sum / seen as f64,
                samples_per_s: seen as f64 / elapsed.max(1e-9),
            });
            if options.checkpoint_every_steps > 0
                && (step + 1) % options.checkpoint_every_steps == 0
            {
                let meta = [
                    ("detrive.epoch", (epoch - 1).to_string()),
                    ("detrive.partial_epoch_step", (step + 1).to_string()),
                ];
                checkpoint::save(model, &out.join("last-step.safetensors"), &meta)?;
            }
        }
        let seconds = started.elapsed().as_secs_f64();
        let validation = (!val_idx.is_empty()).then(|| {
            evaluate(
                model,
                data,
                val_idx,
                options.batch_size,
                options.detection_weight,
            )
        });
        let val_loss = validation.map(|v| v.imitation);
        let with_detection = options.detection_weight > 0.0 && data.detection.is_some();
        log.epochs.push(EpochLog {
            epoch,
            train_loss: sum / seen.max(1) as f64,
            val_loss,
            detection_loss: with_detection.then(|| detection_sum / seen.max(1) as f64),
            val_detection_loss: validation.and_then(|v| v.detection),
            val_boxes: validation.and_then(|v| v.boxes),
            samples_per_s: seen as f64 / seconds.max(1e-9),
            seconds,
        });
        let meta = [
            ("detrive.epoch", epoch.to_string()),
            (
                "detrive.train_loss",
                format!("{:.6}", sum / seen.max(1) as f64),
            ),
            (
                "detrive.val_loss",
                val_loss.map(|v| format!("{v:.6}")).unwrap_or_default(),
            ),
            ("detrive.seed", options.seed.to_string()),
        ];
        checkpoint::save(model, &out.join("last.safetensors"), &meta)?;
        let score = val_loss.unwrap_or(sum / seen.max(1) as f64);
        if score < best {
            best = score;
            checkpoint::save(model, &out.join("best.safetensors"), &meta)?;
        }
        write_log(out, &log)?;
    }
    Ok(log)
}

/// Writes `train_log.json` and `loss.svg` (atomically each).
pub fn write_log(out: &Path, log: &TrainLog) -> Result<(), TrainError> {
    let json = serde_json::to_string_pretty(log).map_err(|e| io(out)(std::io::Error::other(e)))?;
    atomic_write(&out.join("train_log.json"), json.as_bytes())?;
    atomic_write(&out.join("loss.svg"), plot::loss_curves(log).as_bytes())
}

fn atomic_write(path: &Path, bytes: &[u8]) -> Result<(), TrainError> {
    write_atomically(path, bytes).map_err(io(path))
}

/// Writes `bytes` to `path` through a `.partial` file beside it, renamed
/// into place: a crash leaves the previous file or the new one, never half.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let partial = path.with_extension("partial");
    std::fs::write(&partial, bytes)?;
    std::fs::rename(&partial, path)
}

/// Reads a previous run's log (empty if there is none).
pub fn read_log(out: &Path) -> Result<TrainLog, TrainError> {
    let path = out.join("train_log.json");
    match std::fs::read_to_string(&path) {
        Ok(text) => serde_json::from_str(&text).map_err(|e| io(&path)(std::io::Error::other(e))),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(TrainLog::default()),
        Err(e) => Err(io(&path)(e)),
    }
}

/// Mean L1 error of the waypoints (Detrive) or controls (CILRS) on `indices`, for reports.
pub fn mean_l1(model: &Model, data: &Dataset, indices: &[i64]) -> f64 {
    let _guard = tch::no_grad_guard();
    let index = Tensor::from_slice(indices);
    let (inputs, targets) = data.batch(&index, model.device());
    match model.forward(&inputs, false) {
        Outputs::Detrive { waypoints, .. } => (waypoints - targets.waypoints)
            .abs()
            .mean(Kind::Double)
            .double_value(&[]),
        Outputs::Cilrs(out) => (out.controls - targets.controls)
            .abs()
            .mean(Kind::Double)
            .double_value(&[]),
    }
}
