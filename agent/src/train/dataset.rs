//! Training samples in memory, from the collector's safetensors shards
//! (one per scenario): `images` [n, 3, h, w] u8, `speed_mps` [n],
//! `command` [n] i64, `target_point` [n, 2] and `waypoints` [n, 4, 2] in the
//! reference frame, `controls` [n, 3].

use std::path::{Path, PathBuf};

use tch::{Kind, Tensor};

use crate::model::Inputs;
use crate::model::loss::Targets;

/// Why a dataset cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum DatasetError {
    /// A directory could not be listed or a file read.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A shard is not a readable safetensors file.
    #[error("{path} is not a readable dataset shard: {reason}")]
    Corrupt {
        /// The shard.
        path: PathBuf,
        /// The reader's message.
        reason: String,
    },
    /// A shard lacks a tensor or has one of the wrong shape.
    #[error("{path}: {problem}")]
    Layout {
        /// The shard.
        path: PathBuf,
        /// What is wrong.
        problem: String,
    },
    /// No samples at all.
    #[error("no samples in {0} (collect some: python -m detrive_sim.mujoco.collect --out DIR)")]
    Empty(String),
}

/// Samples held in memory (images stay u8 until a batch is taken).
#[derive(Debug)]
pub struct Dataset {
    /// [n, 3, h, w] u8.
    pub images: Tensor,
    /// [n].
    pub speed_mps: Tensor,
    /// [n] i64.
    pub command: Tensor,
    /// [n, 2].
    pub target_point: Tensor,
    /// [n, 4, 2].
    pub waypoints: Tensor,
    /// [n, 3].
    pub controls: Tensor,
    /// The shard each sample came from, for reports.
    pub shards: Vec<String>,
}

const FIELDS: [(&str, Kind); 6] = [
    ("images", Kind::Uint8),
    ("speed_mps", Kind::Float),
    ("command", Kind::Int64),
    ("target_point", Kind::Float),
    ("waypoints", Kind::Float),
    ("controls", Kind::Float),
];

/// The shard files of the given directories or files, sorted.
pub fn shard_paths(sources: &[PathBuf]) -> Result<Vec<PathBuf>, DatasetError> {
    let mut paths = Vec::new();
    for source in sources {
        if source.is_file() {
            paths.push(source.clone());
            continue;
        }
        let entries = std::fs::read_dir(source).map_err(|e| DatasetError::Io {
            path: source.clone(),
            source: e,
        })?;
        for entry in entries.flatten() {
            let path = entry.path();
            if path.extension().is_some_and(|e| e == "safetensors") {
                paths.push(path);
            }
        }
    }
    paths.sort();
    Ok(paths)
}

fn read_shard(path: &Path, image_hw: (i64, i64)) -> Result<[Tensor; 6], DatasetError> {
    let tensors: std::collections::HashMap<String, Tensor> = Tensor::read_safetensors(path)
        .map_err(|e| DatasetError::Corrupt {
            path: path.to_owned(),
            reason: e.to_string(),
        })?
        .into_iter()
        .collect();
    let layout = |problem: String| DatasetError::Layout {
        path: path.to_owned(),
        problem,
    };
    let mut out = Vec::with_capacity(FIELDS.len());
    for (name, kind) in FIELDS {
        let t = tensors
            .get(name)
            .ok_or_else(|| layout(format!("no tensor {name:?}")))?;
        if t.kind() != kind {
            return Err(layout(format!(
                "{name} is {:?}, expected {kind:?}",
                t.kind()
            )));
        }
        out.push(t.shallow_clone());
    }
    let n = out[0].size()[0];
    let shapes: [Vec<i64>; 6] = [
        vec![n, 3, image_hw.0, image_hw.1],
        vec![n],
        vec![n],
        vec![n, 2],
        vec![n, 4, 2],
        vec![n, 3],
    ];
    for ((name, _), (t, want)) in FIELDS.iter().zip(out.iter().zip(shapes.iter())) {
        if &t.size() != want {
            return Err(layout(format!(
                "{name} has shape {:?}, expected {want:?} (images must be at the model's {}x{})",
                t.size(),
                image_hw.1,
                image_hw.0
            )));
        }
    }
    out.try_into()
        .map_err(|_| layout("internal: wrong number of fields".into()))
}

impl Dataset {
    /// Loads every shard of `paths` (images must be `image_hw`).
    pub fn load(paths: &[PathBuf], image_hw: (i64, i64)) -> Result<Self, DatasetError> {
        let mut parts: [Vec<Tensor>; 6] = Default::default();
        let mut shards = Vec::new();
        for path in paths {
            let shard = read_shard(path, image_hw)?;
            let n = shard[0].size()[0];
            let name = path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            shards.extend(std::iter::repeat_n(name, n as usize));
            for (k, t) in shard.into_iter().enumerate() {
                parts[k].push(t);
            }
        }
        if shards.is_empty() {
            let shown = paths
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ");
            return Err(DatasetError::Empty(if shown.is_empty() {
                "the given paths".into()
            } else {
                shown
            }));
        }
        let [images, speed, command, target, waypoints, controls] =
            parts.map(|p| Tensor::cat(&p, 0));
        Ok(Self {
            images,
            speed_mps: speed,
            command,
            target_point: target,
            waypoints,
            controls,
            shards,
        })
    }

    /// Number of samples.
    pub fn len(&self) -> i64 {
        self.images.size()[0]
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The samples at `index` (an i64 tensor), as model inputs and targets on `device`.
    pub fn batch(&self, index: &Tensor, device: tch::Device) -> (Inputs, Targets) {
        let take = |t: &Tensor| t.index_select(0, index).to(device);
        (
            Inputs {
                images: take(&self.images).to_kind(Kind::Float),
                speed_mps: take(&self.speed_mps),
                command: take(&self.command),
                target_point: take(&self.target_point),
            },
            Targets {
                waypoints: take(&self.waypoints),
                controls: take(&self.controls),
                speed_mps: take(&self.speed_mps),
            },
        )
    }
}
