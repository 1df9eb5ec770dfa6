//! Training on small synthetic shards: deterministic for a seed, resumable,
//! the loss falls, and bad datasets are refused with the reason.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};

use detrive_agent::model::{Model, ModelConfig, checkpoint};
use detrive_agent::train::{self, Dataset, DatasetError, TrainOptions};
use tch::{Device, Kind, Tensor};

/// libtorch's generator is global to the process: tests that seed it take turns.
static SEEDED: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn turn() -> std::sync::MutexGuard<'static, ()> {
    SEEDED
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("detrive-train-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A shard whose waypoints follow from the image (bright images go left),
/// so the loss can fall.
fn write_shard(path: &Path, n: i64, size: i64, seed: i64) {
    tch::manual_seed(seed);
    let options = (Kind::Float, Device::Cpu);
    let brightness = Tensor::rand([n], options);
    let images = (brightness.view([n, 1, 1, 1]) * 255.0)
        .expand([n, 3, size, size], false)
        .to_kind(Kind::Uint8);
    let steps = Tensor::arange_start(1, 5, options).view([1, 4]);
    let right = (brightness.view([n, 1]) - 0.5) * steps.shallow_clone();
    let back = -steps.expand([n, 4], false);
    let waypoints = Tensor::stack(&[right, back], 2);
    let tensors = [
        ("images", images),
        ("speed_mps", Tensor::rand([n], options) * 5.0),
        ("command", Tensor::zeros([n], (Kind::Int64, Device::Cpu))),
        ("target_point", Tensor::zeros([n, 2], options) - 10.0),
        ("waypoints", waypoints),
        ("controls", Tensor::rand([n, 3], options)),
    ];
    Tensor::write_safetensors(&tensors, path).unwrap();
}

fn options(epochs: usize) -> TrainOptions {
    TrainOptions {
        epochs,
        batch_size: 8,
        learning_rate: 1e-3,
        seed: 3,
        checkpoint_every_steps: 0,
        detection_weight: 0.0,
    }
}

fn weights(model: &Model) -> Vec<(String, Tensor)> {
    let mut v: Vec<_> = model.var_store().variables().into_iter().collect();
    v.sort_by(|a, b| a.0.cmp(&b.0));
    v
}

fn run(data_dir: &Path, out: &Path, epochs: usize) -> (Model, train::TrainLog) {
    tch::manual_seed(3);
    let mut model = Model::new(ModelConfig::compact(), Device::Cpu).unwrap();
    let data = Dataset::load(
        &train::dataset::shard_paths(&[data_dir.to_owned()]).unwrap(),
        (128, 128),
    )
    .unwrap();
    let split = train::split_by_shard(&data.shards, 0.34, 3);
    let log = train::train(
        &mut model,
        &data,
        &split,
        &options(epochs),
        out,
        train::TrainLog::default(),
        |_| {},
    )
    .unwrap();
    (model, log)
}

#[test]
fn training_is_deterministic_for_a_seed_and_the_loss_falls() {
    let _turn = turn();
    let dir = scratch("det");
    let data = dir.join("data");
    std::fs::create_dir_all(&data).unwrap();
    for (k, name) in ["a", "b", "c"].iter().enumerate() {
        write_shard(&data.join(format!("{name}.safetensors")), 24, 128, k as i64);
    }
    let (first, log) = run(&data, &dir.join("one"), 3);
    let (second, _) = run(&data, &dir.join("two"), 3);
    for ((name, a), (_, b)) in weights(&first).iter().zip(weights(&second)) {
        assert!(
            a.equal(&b),
            "{name} differs between two runs of the same seed"
        );
    }
    let losses: Vec<f64> = log.epochs.iter().map(|e| e.train_loss).collect();
    assert!(losses[2] < losses[0], "{losses:?}");
    assert!(log.epochs.iter().all(|e| e.val_loss.is_some()));
    for file in [
        "last.safetensors",
        "best.safetensors",
        "train_log.json",
        "loss.svg",
    ] {
        assert!(dir.join("one").join(file).is_file(), "{file}");
    }
    let svg = std::fs::read_to_string(dir.join("one/loss.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("polyline"));
    let meta = checkpoint::read_metadata(&dir.join("one/last.safetensors")).unwrap();
    assert_eq!(meta["detrive.epoch"], "3");
}

#[test]
fn a_resumed_run_continues_from_its_last_checkpoint() {
    let _turn = turn();
    let dir = scratch("resume");
    let data = dir.join("data");
    std::fs::create_dir_all(&data).unwrap();
    write_shard(&data.join("a.safetensors"), 16, 128, 1);
    let out = dir.join("run");
    let (_, log) = run(&data, &out, 1);
    assert_eq!(log.epochs.len(), 1);
    // Resume: the checkpoint and the log of epoch 1, then epochs 2 and 3.
    let mut model = checkpoint::load(&out.join("last.safetensors"), Device::Cpu, None).unwrap();
    let dataset = Dataset::load(&[data.join("a.safetensors")], (128, 128)).unwrap();
    let split = train::split_by_shard(&dataset.shards, 0.0, 3);
    let previous = train::read_log(&out).unwrap();
    let log = train::train(
        &mut model,
        &dataset,
        &split,
        &options(3),
        &out,
        previous,
        |_| {},
    )
    .unwrap();
    assert_eq!(
        log.epochs.iter().map(|e| e.epoch).collect::<Vec<_>>(),
        [1, 2, 3]
    );
    assert_eq!(
        checkpoint::read_metadata(&out.join("last.safetensors")).unwrap()["detrive.epoch"],
        "3"
    );
}

#[test]
fn bad_datasets_are_refused_with_the_reason() {
    let _turn = turn();
    let dir = scratch("bad");
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let paths = train::dataset::shard_paths(std::slice::from_ref(&empty)).unwrap();
    assert!(matches!(
        Dataset::load(&paths, (128, 128)),
        Err(DatasetError::Empty(_))
    ));

    let small = dir.join("small.safetensors");
    write_shard(&small, 4, 64, 0);
    let err = Dataset::load(&[small], (128, 128)).unwrap_err();
    assert!(matches!(err, DatasetError::Layout { .. }), "{err}");
    assert!(err.to_string().contains("128x128"), "{err}");

    let good = dir.join("good.safetensors");
    write_shard(&good, 4, 128, 0);
    let bytes = std::fs::read(&good).unwrap();
    let truncated = dir.join("truncated.safetensors");
    std::fs::write(&truncated, &bytes[..bytes.len() / 3]).unwrap();
    let err = Dataset::load(&[truncated], (128, 128)).unwrap_err();
    assert!(matches!(err, DatasetError::Corrupt { .. }), "{err}");
}

#[test]
fn the_split_is_by_scenario_and_never_empties_training() {
    let shards: Vec<String> = (0..40)
        .flat_map(|k| std::iter::repeat_n(format!("s{k}"), 5))
        .collect();
    let (train_idx, val_idx) = train::split_by_shard(&shards, 0.2, 1);
    assert_eq!(train_idx.len() + val_idx.len(), 200);
    assert!(!val_idx.is_empty() && !train_idx.is_empty());
    for v in &val_idx {
        let name = &shards[*v as usize];
        assert!(
            train_idx.iter().all(|t| &shards[*t as usize] != name),
            "{name} in both splits"
        );
    }
    let (train_all, val_none) = train::split_by_shard(&shards, 1.0, 1);
    assert!(val_none.is_empty() && train_all.len() == 200);
}

/// Adds detection targets to a shard: one box per sample (class 0 at a
/// place that follows the image's brightness), padded to three rows with -1.
fn add_boxes(path: &Path) {
    let mut tensors: Vec<(String, Tensor)> = Tensor::read_safetensors(path).unwrap();
    let images = &tensors.iter().find(|(k, _)| k == "images").unwrap().1;
    let n = images.size()[0];
    let brightness = images
        .to_kind(Kind::Float)
        .mean_dim(&[1i64, 2, 3][..], false, Kind::Float)
        / 255.0;
    let options = (Kind::Float, Device::Cpu);
    let cx = brightness * 0.6 + 0.2;
    let first = Tensor::stack(
        &[
            cx,
            Tensor::full([n], 0.5, options),
            Tensor::full([n], 0.2, options),
            Tensor::full([n], 0.3, options),
        ],
        1,
    );
    let boxes = Tensor::cat(&[first.unsqueeze(1), Tensor::zeros([n, 2, 4], options)], 1);
    let classes = Tensor::cat(
        &[
            Tensor::zeros([n, 1], (Kind::Int64, Device::Cpu)),
            Tensor::full([n, 2], -1, (Kind::Int64, Device::Cpu)),
        ],
        1,
    );
    tensors.push(("boxes".into(), boxes));
    tensors.push(("box_classes".into(), classes));
    Tensor::write_safetensors(&tensors, path).unwrap();
}

#[test]
fn the_detection_loss_trains_the_boxes_and_is_logged() {
    let _turn = turn();
    let dir = scratch("detection");
    let data = dir.join("data");
    std::fs::create_dir_all(&data).unwrap();
    for (k, name) in ["a", "b", "c"].iter().enumerate() {
        let path = data.join(format!("{name}.safetensors"));
        write_shard(&path, 24, 128, k as i64);
        add_boxes(&path);
    }
    tch::manual_seed(3);
    let mut model = Model::new(ModelConfig::compact(), Device::Cpu).unwrap();
    let dataset = Dataset::load(
        &train::dataset::shard_paths(std::slice::from_ref(&data)).unwrap(),
        (128, 128),
    )
    .unwrap();
    dataset.require_detection().unwrap();
    let split = train::split_by_shard(&dataset.shards, 0.34, 3);
    let options = TrainOptions {
        detection_weight: 1.0,
        ..options(4)
    };
    let log = train::train(
        &mut model,
        &dataset,
        &split,
        &options,
        &dir.join("out"),
        train::TrainLog::default(),
        |_| {},
    )
    .unwrap();
    let detection: Vec<f64> = log
        .epochs
        .iter()
        .map(|e| e.detection_loss.unwrap())
        .collect();
    assert!(detection[3] < detection[0], "{detection:?}");
    let boxes = log.epochs[3].val_boxes.expect("validation box counts");
    assert_eq!(
        boxes.targets,
        split.1.len(),
        "one box per validation sample"
    );
    assert!(log.epochs[3].val_detection_loss.is_some());
    let text = std::fs::read_to_string(dir.join("out/train_log.json")).unwrap();
    assert!(text.contains("val_boxes"));
}

#[test]
fn the_detection_loss_needs_boxes_in_every_shard() {
    let _turn = turn();
    let dir = scratch("no-boxes");
    let (with, without) = (
        dir.join("with.safetensors"),
        dir.join("without.safetensors"),
    );
    write_shard(&with, 4, 128, 0);
    add_boxes(&with);
    write_shard(&without, 4, 128, 1);
    let dataset = Dataset::load(&[with.clone(), without.clone()], (128, 128)).unwrap();
    assert!(dataset.detection.is_none());
    let err = dataset.require_detection().unwrap_err().to_string();
    assert!(
        err.contains("without.safetensors") && err.contains("no detection targets"),
        "{err}"
    );
    Dataset::load(&[with], (128, 128))
        .unwrap()
        .require_detection()
        .unwrap();
}
