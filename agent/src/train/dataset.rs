//! Training samples in memory, from the collector's safetensors shards
//! (one per scenario): `images` `[n, 3, h, w]` u8, `speed_mps` `[n]`,
//! `command` `[n]` i64, `target_point` `[n, 2]` and `waypoints` `[n, 4, 2]`
//! in the reference frame, `controls` `[n, 3]`; and, from collectors that
//! record them, the detection targets `boxes` `[n, m, 4]` (cx, cy, w, h
//! relative to the image) with `box_classes` `[n, m]` i64 (-1 for no box).

use std::path::{Path, PathBuf};

use tch::{Kind, Tensor};

use crate::model::Inputs;
use crate::model::loss::{DetectionTargets, Targets};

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
    /// `[n]`.
    pub speed_mps: Tensor,
    /// `[n]` i64.
    pub command: Tensor,
    /// [n, 2].
    pub target_point: Tensor,
    /// [n, 4, 2].
    pub waypoints: Tensor,
    /// [n, 3].
    pub controls: Tensor,
    /// Detection targets (`boxes`, `box_classes`) when every shard has them.
    pub detection: Option<(Tensor, Tensor)>,
    /// A shard without detection targets, if any (for the error of [`Dataset::require_detection`]).
    pub shard_without_boxes: Option<PathBuf>,
    /// The shard each sample came from, for reports.
    pub shards: Vec<String>,
}

/// Waypoints per label in a shard.
pub const SHARD_WAYPOINTS: usize = 4;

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

/// One shard's tensors: the six fields (in the order of `FIELDS`), and the
/// detection targets if it has them.
pub(crate) type Shard = ([Tensor; 6], Option<(Tensor, Tensor)>);

/// Reads one shard; `image_hw` the image size it must have (`None`: any).
pub(crate) fn read_shard(path: &Path, image_hw: Option<(i64, i64)>) -> Result<Shard, DatasetError> {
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
    let image_hw = image_hw.unwrap_or_else(|| {
        let size = out[0].size();
        (
            size.get(2).copied().unwrap_or(0),
            size.get(3).copied().unwrap_or(0),
        )
    });
    let shapes: [Vec<i64>; 6] = [
        vec![n, 3, image_hw.0, image_hw.1],
        vec![n],
        vec![n],
        vec![n, 2],
        vec![n, SHARD_WAYPOINTS as i64, 2],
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
    let detection = match (tensors.get("boxes"), tensors.get("box_classes")) {
        (None, None) => None,
        (Some(boxes), Some(classes)) => {
            let m = classes.size().get(1).copied().unwrap_or(0);
            if boxes.kind() != Kind::Float || classes.kind() != Kind::Int64 {
                return Err(layout(format!(
                    "boxes / box_classes are {:?} / {:?}, expected Float / Int64",
                    boxes.kind(),
                    classes.kind()
                )));
            }
            if boxes.size() != [n, m, 4] || classes.size() != [n, m] {
                return Err(layout(format!(
                    "boxes {:?} and box_classes {:?} do not match [{n}, m, 4] and [{n}, m]",
                    boxes.size(),
                    classes.size()
                )));
            }
            Some((boxes.shallow_clone(), classes.shallow_clone()))
        }
        _ => {
            return Err(layout(
                "has one of boxes / box_classes without the other".into(),
            ));
        }
    };
    let fields = out
        .try_into()
        .map_err(|_| layout("internal: wrong number of fields".into()))?;
    Ok((fields, detection))
}

impl Dataset {
    /// Loads every shard of `paths` (images must be `image_hw`).
    pub fn load(paths: &[PathBuf], image_hw: (i64, i64)) -> Result<Self, DatasetError> {
        let mut parts: [Vec<Tensor>; 6] = Default::default();
        let (mut boxes, mut classes) = (Vec::new(), Vec::new());
        let mut shard_without_boxes = None;
        let mut shards = Vec::new();
        for path in paths {
            let (shard, detection) = read_shard(path, Some(image_hw))?;
            match detection {
                Some((b, c)) => {
                    if let Some(first) = classes.first().map(|t: &Tensor| t.size()[1])
                        && c.size()[1] != first
                    {
                        return Err(DatasetError::Layout {
                            path: path.clone(),
                            problem: format!(
                                "holds {} boxes per sample, earlier shards {first}",
                                c.size()[1]
                            ),
                        });
                    }
                    boxes.push(b);
                    classes.push(c);
                }
                None => {
                    shard_without_boxes.get_or_insert_with(|| path.clone());
                }
            }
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
        let detection = shard_without_boxes
            .is_none()
            .then(|| (Tensor::cat(&boxes, 0), Tensor::cat(&classes, 0)));
        Ok(Self {
            images,
            speed_mps: speed,
            command,
            target_point: target,
            waypoints,
            controls,
            detection,
            shard_without_boxes,
            shards,
        })
    }

    /// Checks that every sample has detection targets (for the detection loss).
    pub fn require_detection(&self) -> Result<(), DatasetError> {
        match &self.shard_without_boxes {
            None => Ok(()),
            Some(path) => Err(DatasetError::Layout {
                path: path.clone(),
                problem: "has no detection targets (boxes, box_classes): it was collected before \
                          they were recorded; collect it again, or train without --detection-weight"
                    .into(),
            }),
        }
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
                detection: self
                    .detection
                    .as_ref()
                    .map(|(boxes, classes)| DetectionTargets {
                        boxes: take(boxes),
                        classes: take(classes),
                    }),
            },
        )
    }
}
