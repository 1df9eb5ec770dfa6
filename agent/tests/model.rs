//! The model's public API: the released configurations carry the reference
//! `state_dict` names, every preset runs forward and one training step,
//! checkpoints round-trip and refuse weights of another config.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use detrive_agent::model::checkpoint::{self, CheckpointError};
use detrive_agent::model::loss::{Targets, imitation_loss};
use detrive_agent::model::{Inputs, Model, ModelConfig, Outputs};
use tch::{Device, Kind, Tensor, nn::OptimizerConfig};

/// libtorch's generator is one per process and these tests run on
/// parallel threads: each takes its turn, so that a seed gives the same
/// weights and inputs whatever runs beside it.
static GENERATOR: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn turn() -> std::sync::MutexGuard<'static, ()> {
    GENERATOR
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn vectors() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/vectors")
}

/// name -> (shape, dtype) as the reference lists print them.
fn reference_keys(file: &str) -> BTreeMap<String, (String, String)> {
    std::fs::read_to_string(vectors().join(file))
        .unwrap()
        .lines()
        .map(|line| {
            let mut fields = line.split('\t');
            let name = fields.next().unwrap().to_owned();
            let shape = fields.next().unwrap().to_owned();
            let dtype = fields.next().unwrap().to_owned();
            (name, (shape, dtype))
        })
        .collect()
}

fn python_shape(size: &[i64]) -> String {
    match size {
        [] => "()".into(),
        [d] => format!("({d},)"),
        dims => format!(
            "({})",
            dims.iter()
                .map(i64::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

fn model_keys(model: &Model) -> BTreeMap<String, (String, String)> {
    model
        .var_store()
        .variables()
        .into_iter()
        .map(|(name, t)| {
            let dtype = match t.kind() {
                Kind::Int64 => "torch.int64",
                Kind::Float => "torch.float32",
                other => panic!("{name}: unexpected kind {other:?}"),
            };
            (name, (python_shape(&t.size()), dtype.to_owned()))
        })
        .collect()
}

#[test]
fn released_models_carry_the_reference_state_dict_names_and_shapes() {
    let _turn = turn();
    for (preset, file, entries, parameters) in [
        (
            "released-i",
            "state_dict_keys_detrive_I.txt",
            525,
            41_902_178,
        ),
        (
            "released-ii",
            "state_dict_keys_detrive_II_res.txt",
            527,
            42_033_315,
        ),
    ] {
        let model = Model::new(ModelConfig::preset(preset).unwrap(), Device::Cpu).unwrap();
        let expected = reference_keys(file);
        let got = model_keys(&model);
        let missing: Vec<_> = expected.keys().filter(|k| !got.contains_key(*k)).collect();
        let extra: Vec<_> = got.keys().filter(|k| !expected.contains_key(*k)).collect();
        assert!(
            missing.is_empty() && extra.is_empty(),
            "{preset}: missing {missing:?}, extra {extra:?}"
        );
        for (name, want) in &expected {
            assert_eq!(&got[name], want, "{preset}: {name}");
        }
        assert_eq!(got.len(), entries, "{preset}");
        assert_eq!(model.parameter_count(), parameters, "{preset}");
    }
}

#[test]
fn the_config_files_are_the_presets() {
    let _turn = turn();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs");
    for name in ModelConfig::PRESETS {
        let preset = ModelConfig::preset(name).unwrap();
        let path = dir.join(format!("{name}.json"));
        if std::env::var_os("UPDATE_CONFIGS").is_some() {
            let json = serde_json::to_string_pretty(&preset).unwrap() + "\n";
            std::fs::write(&path, json).unwrap();
        }
        let text = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (UPDATE_CONFIGS=1 writes it)", path.display()));
        let parsed: ModelConfig = serde_json::from_str(&text).unwrap();
        assert_eq!(parsed, preset, "{} differs from the preset", path.display());
    }
}

fn inputs(config: &ModelConfig, batch: i64, seed: i64) -> Inputs {
    tch::manual_seed(seed);
    let (h, w) = (config.image.height, config.image.width);
    Inputs {
        images: Tensor::rand([batch, 3, h, w], (Kind::Float, Device::Cpu)) * 255.0,
        speed_mps: Tensor::rand([batch], (Kind::Float, Device::Cpu)) * 8.0,
        command: Tensor::arange(batch, (Kind::Int64, Device::Cpu)).remainder(6),
        target_point: Tensor::randn([batch, 2], (Kind::Float, Device::Cpu)) * 10.0,
    }
}

fn targets(batch: i64) -> Targets {
    let options = (Kind::Float, Device::Cpu);
    Targets {
        waypoints: Tensor::randn([batch, 4, 2], options),
        controls: Tensor::rand([batch, 3], options),
        speed_mps: Tensor::rand([batch], options),
        detection: None,
    }
}

fn all_finite(t: &Tensor) -> bool {
    t.isfinite().all().int64_value(&[]) == 1
}

#[test]
fn every_preset_runs_forward_and_one_training_step() {
    let _turn = turn();
    for name in ModelConfig::PRESETS {
        let config = ModelConfig::preset(name).unwrap();
        let model = Model::new(config.clone(), Device::Cpu).unwrap();
        let batch = 2;
        let x = inputs(&config, batch, 7);
        {
            let _guard = tch::no_grad_guard();
            match model.forward(&x, false) {
                Outputs::Detrive {
                    waypoints,
                    detections,
                } => {
                    assert_eq!(waypoints.size(), [batch, 4, 2], "{name}");
                    assert!(all_finite(&waypoints), "{name}");
                    let (_, _, queries, classes) = match config.detrive() {
                        Some((detr, ..)) => (0, 0, detr.queries, detr.classes),
                        None => unreachable!(),
                    };
                    assert_eq!(detections.logits.size(), [batch, queries, classes + 1]);
                    assert_eq!(detections.boxes.size(), [batch, queries, 4]);
                    let (lo, hi) = (
                        detections.boxes.min().double_value(&[]),
                        detections.boxes.max().double_value(&[]),
                    );
                    assert!(
                        (0.0..=1.0).contains(&lo) && (0.0..=1.0).contains(&hi),
                        "{name}"
                    );
                }
                Outputs::Cilrs(out) => {
                    assert_eq!(out.controls.size(), [batch, 3]);
                    let steer = out.controls.select(1, 0);
                    assert!(steer.abs().max().double_value(&[]) <= 1.0);
                }
            }
        }
        let mut optimiser = tch::nn::Adam::default()
            .build(model.var_store(), 1e-4)
            .unwrap();
        let before: Vec<Tensor> = model
            .var_store()
            .trainable_variables()
            .iter()
            .map(Tensor::copy)
            .collect();
        let y = targets(batch);
        let loss = imitation_loss(&model.forward(&x, true), &y);
        assert!(all_finite(&loss), "{name}: loss {loss:?}");
        optimiser.backward_step(&loss);
        let changed = model
            .var_store()
            .trainable_variables()
            .iter()
            .zip(&before)
            .filter(|(after, before)| !after.equal(before))
            .count();
        // Everything upstream of the loss moves; argmax labels and the
        // no-gradient class head of the release are the only exceptions.
        assert!(
            changed * 10 >= before.len() * 8,
            "{name}: {changed} of {} parameters changed",
            before.len()
        );
    }
}

fn waypoints(model: &Model, x: &Inputs) -> Tensor {
    let _guard = tch::no_grad_guard();
    match model.forward(x, false) {
        Outputs::Detrive { waypoints, .. } => waypoints,
        Outputs::Cilrs(out) => out.controls,
    }
}

#[test]
fn checkpoints_round_trip_and_refuse_other_configs() {
    let _turn = turn();
    let dir = tempdir();
    let path = dir.join("compact.safetensors");
    tch::manual_seed(3);
    let model = Model::new(ModelConfig::compact(), Device::Cpu).unwrap();
    checkpoint::save(&model, &path, &[("detrive.note", "test".into())]).unwrap();
    let loaded = checkpoint::load(&path, Device::Cpu, None).unwrap();
    assert_eq!(loaded.config(), model.config());
    let x = inputs(model.config(), 3, 11);
    assert!(waypoints(&model, &x).equal(&waypoints(&loaded, &x)));
    assert_eq!(
        checkpoint::read_metadata(&path).unwrap()["detrive.note"],
        "test"
    );

    // Weights of another config: a named variable is missing or has another shape.
    let err = checkpoint::load(&path, Device::Cpu, Some(ModelConfig::cilrs())).unwrap_err();
    assert!(matches!(err, CheckpointError::Unexpected { .. }), "{err}");
    let mut wider = ModelConfig::compact();
    wider.name = "wider".into();
    if let detrive_agent::model::Architecture::Detrive { detr, .. } = &mut wider.architecture {
        detr.queries = 32;
    }
    let err = checkpoint::load(&path, Device::Cpu, Some(wider)).unwrap_err();
    let message = err.to_string();
    assert!(matches!(err, CheckpointError::Mismatch { .. }), "{message}");
    assert!(
        message.contains("query_pos") && message.contains("wider"),
        "{message}"
    );

    // A truncated file and a file that is not one.
    let bytes = std::fs::read(&path).unwrap();
    let truncated = dir.join("truncated.safetensors");
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).unwrap();
    let err = checkpoint::load(&truncated, Device::Cpu, None).unwrap_err();
    assert!(matches!(err, CheckpointError::Format { .. }), "{err}");
    let err = checkpoint::load(&dir.join("absent.safetensors"), Device::Cpu, None).unwrap_err();
    assert!(matches!(err, CheckpointError::Io { .. }), "{err}");
}

fn tempdir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("detrive-model-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Gives every batch norm of `model` running statistics and an affine
/// transform far from the identity, so that folding them has work to do.
fn perturb_batch_norms(model: &Model, seed: i64) {
    let _guard = tch::no_grad_guard();
    tch::manual_seed(seed);
    let mut touched = 0;
    // In name order: the variables come in a hash map's order, which
    // changes from run to run, and so would each one's draw.
    let mut variables: Vec<_> = model.var_store().variables().into_iter().collect();
    variables.sort_by(|a, b| a.0.cmp(&b.0));
    for (name, mut var) in variables {
        let in_batch_norm =
            name.split('.').any(|part| part.starts_with("bn")) || name.contains("downsample.1.");
        let (lo, hi) = match name.rsplit('.').next() {
            Some("running_mean" | "bias") => (-0.5, 0.5),
            Some("running_var") => (0.2, 3.0),
            Some("weight") => (0.5, 1.5),
            _ => continue,
        };
        if in_batch_norm {
            let _ = var.uniform_(lo, hi);
            touched += 1;
        }
    }
    assert!(touched > 20, "only {touched} batch-norm tensors found");
}

#[test]
fn folded_batch_norms_agree_with_the_unfolded_network() {
    let _turn = turn();
    for name in ModelConfig::PRESETS {
        let config = ModelConfig::preset(name).unwrap();
        tch::manual_seed(1);
        let mut model = Model::new(config.clone(), Device::Cpu).unwrap();
        perturb_batch_norms(&model, 3);
        let x = inputs(&config, 3, 11);
        let unfolded = waypoints(&model, &x);
        let variables: Vec<(String, Tensor)> = {
            let mut v: Vec<_> = model.var_store().variables().into_iter().collect();
            v.sort_by(|a, b| a.0.cmp(&b.0));
            v.into_iter().map(|(n, t)| (n, t.copy())).collect()
        };
        model.fold_batch_norms();
        let folded = waypoints(&model, &x);
        let scale = unfolded.abs().max().double_value(&[]).max(1.0);
        let diff = (&folded - &unfolded).abs().max().double_value(&[]);
        eprintln!("{name}: folded and unfolded differ by {diff:.3e} (largest value {scale:.1})");
        assert!(
            diff <= 1e-4 * scale,
            "{name}: folded and unfolded differ by {diff} (largest value {scale})"
        );
        // The variables (what a checkpoint saves) are left as they were.
        for (var, before) in &variables {
            let now = &model.var_store().variables()[var];
            assert!(now.equal(before), "{name}: folding changed {var}");
        }
    }
}

#[test]
#[should_panic(expected = "for evaluation only")]
fn a_folded_network_refuses_to_train() {
    let _turn = turn();
    let config = ModelConfig::preset("compact").unwrap();
    let mut model = Model::new(config.clone(), Device::Cpu).unwrap();
    model.fold_batch_norms();
    let _ = model.forward(&inputs(&config, 1, 0), true);
}
