//! Training shards from MCAP recordings (`detrive record`) of any simulator
//! that speaks the protocol: a sample for every recorded step (or every
//! N-th) that has a camera frame, speed, route and an expert label, with
//! the ground-truth image boxes as detection targets when the recording has
//! them. The shard has the collector's layout (see [`super::dataset`]).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use detrive_bridge::record;
use detrive_protocol::{AnyMessage, CameraFrame, ExpertLabel, GroundTruthObjects, codec};
use tch::{Kind, Tensor};

use crate::control::reference_from_ego;
use crate::policy::frame_to_rgb;

/// Detection targets kept per sample, as the collector (`MAX_BOXES`).
pub const MAX_BOXES: usize = 16;

/// Time between the label's waypoints that the model is trained for, seconds.
pub const WAYPOINT_SPACING_S: f32 = 0.5;

/// Why a recording gave no shard.
#[derive(Debug, thiserror::Error)]
pub enum RecordingError {
    /// The recording could not be read.
    #[error(transparent)]
    Record(#[from] record::RecordError),
    /// No step had every part a sample needs.
    #[error(
        "{0}: no step has a camera frame, speed, route and an expert label (record with the simulator's --privileged expert)"
    )]
    NoSamples(PathBuf),
    /// Writing the shard.
    #[error("{path}: {reason}")]
    Write {
        /// The shard.
        path: PathBuf,
        /// Why.
        reason: String,
    },
}

/// What one recording gave.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ShardReport {
    /// The recording.
    pub recording: PathBuf,
    /// The shard written.
    pub shard: PathBuf,
    /// Samples in it.
    pub samples: usize,
    /// Whether it holds detection targets.
    pub boxes: bool,
    /// Steps left out for a missing part, an unreadable frame, or a label of
    /// another length or waypoint spacing than 4 at 0.5 s.
    pub incomplete_steps: usize,
    /// Payloads that did not decode.
    pub undecodable: usize,
    /// The recording ended where a killed recorder stopped.
    pub truncated: bool,
}

#[derive(Default)]
struct Step {
    camera: Option<CameraFrame<'static>>,
    speed: Option<f32>,
    route: Option<(i64, [f32; 2])>,
    label: Option<ExpertLabel>,
    objects: Option<GroundTruthObjects>,
}

/// Rows (class, cx, cy, w, h) of the visible boxes, largest first, padded with class -1.
fn box_rows(objects: &GroundTruthObjects, width: f32, height: f32) -> Vec<[f32; 5]> {
    let mut rows: Vec<[f32; 5]> = objects
        .objects
        .iter()
        .filter_map(|o| {
            let b = o.box_in_image.as_ref()?;
            let (w, h) = (b.max_px[0] - b.min_px[0], b.max_px[1] - b.min_px[1]);
            Some([
                o.class as i64 as f32,
                (b.min_px[0] + w / 2.0) / width,
                (b.min_px[1] + h / 2.0) / height,
                w / width,
                h / height,
            ])
        })
        .collect();
    rows.sort_by(|a, b| (b[3] * b[4]).total_cmp(&(a[3] * a[4])));
    rows.truncate(MAX_BOXES);
    rows.resize(MAX_BOXES, [-1.0, 0.0, 0.0, 0.0, 0.0]);
    rows
}

/// Builds `out/<recording stem>.safetensors` from one recording, images at
/// `image_hw`, every `every`-th step.
pub fn shard_from_recording(
    recording: &Path,
    out: &Path,
    image_hw: (i64, i64),
    every: u64,
) -> Result<ShardReport, RecordingError> {
    let (messages, read) = record::read(recording)?;
    let mut steps: BTreeMap<(String, u64, u64), Step> = BTreeMap::new();
    let mut undecodable = 0;
    for m in &messages {
        let Ok(message) = codec::decode_any(&m.payload) else {
            undecodable += 1;
            continue;
        };
        let Some(header) = message.header() else {
            continue;
        };
        if !header.step.is_multiple_of(every.max(1)) {
            continue;
        }
        let key = (header.vehicle.to_string(), header.episode, header.step);
        let step = steps.entry(key).or_default();
        match message {
            AnyMessage::CameraFrame(f) if step.camera.is_none() => {
                step.camera = Some(f.into_owned())
            }
            AnyMessage::Speed(s) => step.speed = Some(s.speed_mps),
            AnyMessage::Route(r) => step.route = Some((r.command as i64, r.target_in_ego_m)),
            AnyMessage::ExpertLabel(l) => step.label = Some(l),
            AnyMessage::GroundTruthObjects(o) => step.objects = Some(o),
            _ => {}
        }
    }
    let total = steps.len();
    let (mut images, mut speed, mut command, mut target) = (vec![], vec![], vec![], vec![]);
    let (mut waypoints, mut controls, mut boxes) = (vec![], vec![], vec![]);
    for step in steps.into_values() {
        let (Some(frame), Some(v), Some((cmd, tp)), Some(label)) =
            (step.camera, step.speed, step.route, step.label)
        else {
            continue;
        };
        // The model's targets are 4 waypoints 0.5 s apart, as the collector writes them.
        if label.waypoints_in_ego_m.len() != 4
            || (label.waypoint_spacing_s - WAYPOINT_SPACING_S).abs() > 1e-3
        {
            continue;
        }
        let Ok(rgb) = frame_to_rgb(&frame, image_hw) else {
            continue;
        };
        images.push(rgb.round().clamp(0.0, 255.0).to_kind(Kind::Uint8));
        speed.push(v);
        command.push(cmd);
        target.extend(reference_from_ego(tp));
        waypoints.extend(
            label
                .waypoints_in_ego_m
                .iter()
                .flat_map(|&w| reference_from_ego(w)),
        );
        let c = label.controls;
        controls.extend([c.steer, c.throttle, c.brake]);
        let (w, h) = (frame.format.width as f32, frame.format.height as f32);
        boxes.push(step.objects.as_ref().map(|o| box_rows(o, w, h)));
    }
    // Detection targets only when every sample has its ground truth.
    let with_boxes = boxes.iter().all(Option::is_some);
    let n = images.len() as i64;
    if n == 0 {
        return Err(RecordingError::NoSamples(recording.to_owned()));
    }
    let mut tensors = vec![
        ("images", Tensor::stack(&images, 0)),
        ("speed_mps", Tensor::from_slice(&speed)),
        ("command", Tensor::from_slice(&command)),
        ("target_point", Tensor::from_slice(&target).view([n, 2])),
        ("waypoints", Tensor::from_slice(&waypoints).view([n, 4, 2])),
        ("controls", Tensor::from_slice(&controls).view([n, 3])),
    ];
    if with_boxes {
        let rows: Vec<f32> = boxes
            .iter()
            .flatten()
            .flatten()
            .flatten()
            .copied()
            .collect();
        let rows = Tensor::from_slice(&rows).view([n, MAX_BOXES as i64, 5]);
        tensors.push(("boxes", rows.narrow(2, 1, 4).contiguous()));
        tensors.push(("box_classes", rows.select(2, 0).to_kind(Kind::Int64)));
    }
    std::fs::create_dir_all(out).map_err(|e| RecordingError::Write {
        path: out.to_owned(),
        reason: e.to_string(),
    })?;
    let stem = recording
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "recording".into());
    let shard = out.join(format!("{stem}.safetensors"));
    let partial = shard.with_extension("partial");
    let write = |reason: String| RecordingError::Write {
        path: shard.clone(),
        reason,
    };
    Tensor::write_safetensors(&tensors, &partial).map_err(|e| write(e.to_string()))?;
    std::fs::rename(&partial, &shard).map_err(|e| write(e.to_string()))?;
    Ok(ShardReport {
        recording: recording.to_owned(),
        shard,
        samples: n as usize,
        boxes: with_boxes,
        incomplete_steps: total - n as usize,
        undecodable,
        truncated: read.truncated,
    })
}
