//! `detrive model ...`: configs, checkpoints, a forward pass on a file of
//! inputs (what the parity test compares with the PyTorch twin) and the
//! inference benchmark.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;
use clap::Subcommand;
use detrive_agent::model::checkpoint;
use detrive_agent::model::loss::{Targets, imitation_loss};
use detrive_agent::model::{Inputs, Model, ModelConfig, Outputs};
use tch::{Device, Kind, Tensor};

/// Where tensors live.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DeviceArg {
    /// The CPU (what the tests run on).
    Cpu,
    /// The first CUDA device.
    Cuda,
}

impl DeviceArg {
    /// The tch device, or an error when CUDA is asked for and absent.
    pub fn device(self) -> anyhow::Result<Device> {
        match self {
            Self::Cpu => Ok(Device::Cpu),
            Self::Cuda if tch::Cuda::is_available() => Ok(Device::Cuda(0)),
            Self::Cuda => {
                anyhow::bail!("--device cuda: libtorch sees no CUDA device on this machine")
            }
        }
    }
}

/// The flags of a served model (`serve`, `bench`).
#[derive(clap::Args, Debug, Clone)]
pub struct ServedModelArgs {
    /// Drive with this model checkpoint (.safetensors, config embedded:
    /// Detrive or CILRS).
    #[arg(long)]
    pub checkpoint: Option<PathBuf>,
    /// Where the model runs.
    #[arg(long, value_enum, default_value = "cpu")]
    pub device: DeviceArg,
    /// libtorch intra-op threads for the model.
    #[arg(long, default_value_t = 2)]
    pub threads: i32,
}

impl ServedModelArgs {
    /// The checkpoint's model on its device, libtorch's threads set; `None`
    /// without --checkpoint.
    pub fn load(&self) -> anyhow::Result<Option<Model>> {
        let Some(path) = &self.checkpoint else {
            return Ok(None);
        };
        tch::set_num_threads(self.threads);
        let model = checkpoint::load(path, self.device.device()?, None)
            .with_context(|| format!("--checkpoint {}", path.display()))?;
        Ok(Some(model))
    }
}

/// A preset name (see `detrive model config --list`) or a JSON file.
pub fn parse_config(arg: &str) -> anyhow::Result<ModelConfig> {
    let path = Path::new(arg);
    if path.extension().is_some_and(|e| e == "json") {
        let text = std::fs::read_to_string(path).with_context(|| format!("reading {arg}"))?;
        let config: ModelConfig =
            serde_json::from_str(&text).with_context(|| format!("parsing {arg}"))?;
        config.validate()?;
        return Ok(config);
    }
    Ok(ModelConfig::preset(arg)?)
}

/// The `model` subcommands.
#[derive(Subcommand, Debug)]
pub enum ModelCommand {
    /// Print a preset's config as JSON (the format `--config file.json` reads).
    ///
    /// Presets: paper, released-i, released-ii (alias released), compact, cilrs.
    Config {
        /// The preset.
        #[arg(default_value = "compact")]
        preset: String,
    },
    /// Write a freshly initialised checkpoint.
    Init {
        /// Preset name or config JSON file.
        #[arg(long, default_value = "compact")]
        config: String,
        /// Seed of the initialisation.
        #[arg(long, default_value_t = 0)]
        seed: i64,
        /// The checkpoint to write (.safetensors).
        #[arg(long)]
        out: PathBuf,
    },
    /// Describe a checkpoint: config, parameter counts per module, metadata.
    Info {
        /// The checkpoint.
        checkpoint: PathBuf,
    },
    /// Run a checkpoint on a safetensors file of inputs.
    ///
    /// Inputs: `images` `[b, 3, h, w]` float 0..255 RGB, `speed_mps` `[b]`,
    /// `command` `[b]` int64, `target_point` `[b, 2]` (x right, y backwards).
    /// Outputs: `waypoints` (Detrive) or `controls` and `speed_mps` (CILRS),
    /// plus `logits` and `boxes` for Detrive.
    Forward {
        /// The checkpoint.
        #[arg(long)]
        checkpoint: PathBuf,
        /// The inputs file.
        #[arg(long)]
        inputs: PathBuf,
        /// The outputs file to write.
        #[arg(long)]
        out: PathBuf,
        /// Where to run.
        #[arg(long, value_enum, default_value = "cpu")]
        device: DeviceArg,
    },
    /// Time inference (or, with --train, training steps) at several batch
    /// sizes; prints one JSON line.
    ///
    /// The same measurement as `python agent/tools/twin.py bench`, so the
    /// two can be compared (`python agent/tools/bench_models.py` runs both).
    /// A training step is a forward pass in training mode, the imitation
    /// loss (L1 on waypoints; CILRS: controls and speed), the backward pass
    /// and one Adam update.
    Bench {
        /// Preset name or config JSON file.
        #[arg(long, default_value = "compact")]
        config: String,
        /// Batch sizes, comma-separated.
        #[arg(long, value_delimiter = ',', default_value = "1,8")]
        batch: Vec<i64>,
        /// Timed iterations per batch size.
        #[arg(long, default_value_t = 20)]
        iters: usize,
        /// Untimed warm-up iterations.
        #[arg(long, default_value_t = 3)]
        warmup: usize,
        /// libtorch intra-op threads.
        #[arg(long, default_value_t = 2)]
        threads: i32,
        /// Where to run.
        #[arg(long, value_enum, default_value = "cpu")]
        device: DeviceArg,
        /// Time training steps instead of inference.
        #[arg(long)]
        train: bool,
        /// Inference with the batch norms as separate layers. By default
        /// they are folded into the convolutions, as a serving policy does
        /// (`Model::fold_batch_norms`).
        #[arg(long, conflicts_with = "train")]
        unfolded: bool,
    },
}

fn outputs_to_tensors(outputs: Outputs) -> Vec<(&'static str, Tensor)> {
    match outputs {
        Outputs::Detrive {
            waypoints,
            detections,
        } => vec![
            ("waypoints", waypoints),
            ("logits", detections.logits),
            ("boxes", detections.boxes),
        ],
        Outputs::Cilrs(out) => vec![("controls", out.controls), ("speed_mps", out.speed_mps)],
    }
}

fn read_inputs(path: &Path, device: Device) -> anyhow::Result<Inputs> {
    let mut tensors: std::collections::HashMap<String, Tensor> = Tensor::read_safetensors(path)
        .with_context(|| format!("reading {}", path.display()))?
        .into_iter()
        .collect();
    let mut take = |name: &str| {
        tensors
            .remove(name)
            .map(|t| t.to(device))
            .with_context(|| format!("{}: no tensor {name:?}", path.display()))
    };
    Ok(Inputs {
        images: take("images")?,
        speed_mps: take("speed_mps")?,
        command: take("command")?.to_kind(Kind::Int64),
        target_point: take("target_point")?,
    })
}

fn random_inputs(config: &ModelConfig, batch: i64, device: Device) -> Inputs {
    let options = (Kind::Float, device);
    Inputs {
        images: Tensor::rand([batch, 3, config.image.height, config.image.width], options) * 255.0,
        speed_mps: Tensor::rand([batch], options) * 8.0,
        command: Tensor::arange(batch, (Kind::Int64, device)).remainder(6),
        target_point: Tensor::randn([batch, 2], options) * 10.0,
    }
}

/// Random imitation targets of a batch (for timing training steps).
fn random_targets(config: &ModelConfig, batch: i64, device: Device) -> Targets {
    let options = (Kind::Float, device);
    let waypoints = config
        .detrive()
        .map_or(4, |(_, _, planner, _)| planner.waypoints);
    Targets {
        waypoints: Tensor::randn([batch, waypoints, 2], options) * 5.0,
        controls: Tensor::rand([batch, 3], options),
        speed_mps: Tensor::rand([batch], options) * 8.0,
        detection: None,
    }
}

/// The process's peak resident memory (`VmHWM`), MiB; NaN where unknown.
fn peak_rss_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|status| {
            let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
            line.split_whitespace().nth(1)?.parse::<f64>().ok()
        })
        .map_or(f64::NAN, |kib| kib / 1024.0)
}

/// Runs one `model` subcommand.
pub fn run(command: ModelCommand) -> anyhow::Result<()> {
    match command {
        ModelCommand::Config { preset } => {
            println!("{}", serde_json::to_string_pretty(&parse_config(&preset)?)?);
        }
        ModelCommand::Init { config, seed, out } => {
            tch::manual_seed(seed);
            let model = Model::new(parse_config(&config)?, Device::Cpu)?;
            checkpoint::save(&model, &out, &[("detrive.seed", seed.to_string())])?;
            eprintln!(
                "wrote {} ({}, {} parameters)",
                out.display(),
                model.config().name,
                model.parameter_count()
            );
        }
        ModelCommand::Info { checkpoint: path } => {
            let model = checkpoint::load(&path, Device::Cpu, None)?;
            let mut modules: std::collections::BTreeMap<String, i64> = Default::default();
            for (name, tensor) in model.var_store().variables() {
                if tensor.requires_grad() {
                    let top = name.split('.').take(2).collect::<Vec<_>>().join(".");
                    *modules.entry(top).or_default() += tensor.numel() as i64;
                }
            }
            let metadata = checkpoint::read_metadata(&path)?;
            let info = serde_json::json!({
                "checkpoint": path,
                "config": model.config().name,
                "parameters": model.parameter_count(),
                "parameters_by_module": modules,
                "metadata": metadata.iter().filter(|(k, _)| *k != checkpoint::CONFIG_KEY).collect::<std::collections::BTreeMap<_, _>>(),
            });
            println!("{}", serde_json::to_string_pretty(&info)?);
        }
        ModelCommand::Forward {
            checkpoint: path,
            inputs,
            out,
            device,
        } => {
            let device = device.device()?;
            let model = checkpoint::load(&path, device, None)?;
            let inputs = read_inputs(&inputs, device)?;
            let outputs = {
                let _guard = tch::no_grad_guard();
                outputs_to_tensors(model.forward(&inputs, false))
            };
            let cpu: Vec<(&str, Tensor)> = outputs
                .into_iter()
                .map(|(n, t)| (n, t.to(Device::Cpu).contiguous()))
                .collect();
            Tensor::write_safetensors(&cpu, &out)
                .with_context(|| format!("writing {}", out.display()))?;
        }
        ModelCommand::Bench {
            config,
            batch,
            iters,
            warmup,
            threads,
            device,
            train,
            unfolded,
        } => {
            tch::set_num_threads(threads);
            let device = device.device()?;
            let mut model = Model::new(parse_config(&config)?, device)?;
            let folded = !train && !unfolded;
            if folded {
                model.fold_batch_norms();
            }
            let mut optimiser =
                tch::nn::OptimizerConfig::build(tch::nn::Adam::default(), model.var_store(), 1e-4)?;
            let _guard = (!train).then(tch::no_grad_guard);
            let mut rows = Vec::new();
            for &b in &batch {
                let inputs = random_inputs(model.config(), b, device);
                let targets = random_targets(model.config(), b, device);
                let mut once = || {
                    let start = Instant::now();
                    let out = model.forward(&inputs, train);
                    if train {
                        optimiser.backward_step(&imitation_loss(&out, &targets));
                    }
                    if let Outputs::Detrive { waypoints, .. } = &out {
                        let _synchronised = waypoints.to(Device::Cpu); // waits for a CUDA stream
                    }
                    start.elapsed().as_secs_f64() * 1e3
                };
                for _ in 0..warmup {
                    once();
                }
                let mut times_ms: Vec<f64> = (0..iters).map(|_| once()).collect();
                times_ms.sort_by(f64::total_cmp);
                rows.push(serde_json::json!({
                    "batch": b,
                    "median_ms": times_ms.get(times_ms.len() / 2).copied().unwrap_or(f64::NAN),
                    "min_ms": times_ms.first().copied().unwrap_or(f64::NAN),
                    "max_ms": times_ms.last().copied().unwrap_or(f64::NAN),
                }));
            }
            let report = serde_json::json!({
                "config": model.config().name,
                "mode": if train { "train" } else { "inference" },
                "folded_batch_norms": folded,
                "parameters": model.parameter_count(),
                "peak_rss_mib": peak_rss_mib(),
                "rows": rows,
            });
            println!("{report}");
        }
    }
    Ok(())
}
