//! The model as a bridge [`Policy`]: camera frames to the network's input,
//! one batched forward pass per step, PID control per vehicle.
//!
//! Input handling, per observation (one bad vehicle never costs the others
//! their step):
//! * RGB8, BGR8 and RGBA8 frames are converted to RGB; frames of another
//!   size than the config's are resized (bilinear);
//! * a Mono8 frame, a missing camera or a non-finite speed or target point
//!   answers with the documented fallback, [`Controls::BRAKE`], logged once
//!   per vehicle and reason at WARN and counted;
//! * unknown command values never get here: the codec refuses them.

use std::collections::HashMap;

use detrive_bridge::policy::{Decision, Observation, Policy, PolicyError};
use detrive_protocol::{CameraFrame, Controls, Encoding, VehicleId};
use tch::{Device, Kind, Tensor};

use crate::control::{ControlConfig, Controller, ego_from_reference, reference_from_ego};
use crate::model::loss::detected;
use crate::model::{Inputs, Model, Outputs};
use crate::video::{Overlay, VideoWriter};

/// Detections at this class probability are drawn in videos.
pub const VIDEO_DETECTION_THRESHOLD: f64 = 0.5;

/// Why one observation cannot be fed to the model.
#[derive(Debug, Clone, PartialEq, Eq, Hash, thiserror::Error)]
pub enum InputError {
    /// The world declared no camera for this vehicle.
    #[error("no camera frame in the observation")]
    NoCamera,
    /// The model reads colour images.
    #[error("camera encoding {0:?} is not a colour encoding (rgb8, bgr8, rgba8)")]
    Encoding(Encoding),
    /// Speed or target point is NaN or infinite.
    #[error("{0} is not finite")]
    NotFinite(&'static str),
}

/// Counters of the policy, for logs and tests.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PolicyCounts {
    /// Observations answered by the model.
    pub driven: u64,
    /// Observations answered with the fallback because of their input.
    pub rejected: u64,
    /// Frames resized to the model's input.
    pub resized: u64,
}

/// Per-vehicle controller, reset when the episode changes.
#[derive(Debug)]
struct VehicleState {
    episode: u64,
    controller: Option<Controller>,
    warned: Vec<InputError>,
}

/// The Detrive (or CILRS) model driving over the bridge.
#[derive(Debug)]
pub struct ModelPolicy {
    model: Model,
    name: String,
    control: Option<ControlConfig>,
    vehicles: HashMap<VehicleId, VehicleState>,
    counts: PolicyCounts,
    video: Option<VideoWriter>,
}

impl ModelPolicy {
    /// Wraps a loaded model, its batch norms folded for serving
    /// ([`Model::fold_batch_norms`]).
    pub fn new(mut model: Model) -> Self {
        model.fold_batch_norms();
        let control = model.config().detrive().map(|(.., control)| *control);
        let name = format!("model:{}", model.config().name);
        Self {
            model,
            name,
            control,
            vehicles: HashMap::new(),
            counts: PolicyCounts::default(),
            video: None,
        }
    }

    /// Also records each vehicle's camera with the model's predictions drawn in.
    pub fn with_video(mut self, video: VideoWriter) -> Self {
        self.video = Some(video);
        self
    }

    /// What the policy has done so far.
    pub fn counts(&self) -> PolicyCounts {
        self.counts
    }

    fn state(&mut self, vehicle: &VehicleId, episode: u64) -> &mut VehicleState {
        let control = self.control;
        let state = self
            .vehicles
            .entry(vehicle.clone())
            .or_insert_with(|| VehicleState {
                episode,
                controller: control.map(Controller::new),
                warned: Vec::new(),
            });
        if state.episode != episode {
            state.episode = episode;
            if let Some(controller) = &mut state.controller {
                controller.reset();
            }
        }
        state
    }

    /// One observation's image [3, h, w] (RGB, 0..255) at the model's size.
    fn image(&mut self, frame: &CameraFrame<'_>) -> Result<Tensor, InputError> {
        let config = self.model.config().image;
        let rgb = frame_to_rgb(frame, (config.height, config.width))?;
        let format = frame.format;
        if (i64::from(format.height), i64::from(format.width)) != (config.height, config.width) {
            self.counts.resized += 1;
        }
        Ok(rgb)
    }

    fn prepare(&mut self, obs: &Observation) -> Result<(Tensor, f32, i64, [f32; 2]), InputError> {
        let frame = obs.cameras.first().ok_or(InputError::NoCamera)?;
        let speed = obs.speed.speed_mps;
        if !speed.is_finite() {
            return Err(InputError::NotFinite("the speed"));
        }
        let target = obs.route.target_in_ego_m;
        if !target.iter().all(|v| v.is_finite()) {
            return Err(InputError::NotFinite("the target point"));
        }
        let image = self.image(frame)?;
        Ok((
            image,
            speed,
            obs.route.command as i64,
            reference_from_ego(target),
        ))
    }

    fn reject(&mut self, obs: &Observation, error: InputError) -> Decision {
        self.counts.rejected += 1;
        let header = &obs.header;
        let state = self.state(&header.vehicle, header.episode);
        if !state.warned.contains(&error) {
            tracing::warn!(
                vehicle = %header.vehicle, step = header.step,
                "{error}: answering with full brake (logged once per vehicle and reason)"
            );
            state.warned.push(error);
        }
        Decision::from(Controls::BRAKE)
    }

    /// Runs the model on the prepared observations: per-row outputs on the CPU.
    fn forward(&self, prepared: &[(Tensor, f32, i64, [f32; 2])]) -> Outputs {
        let device = self.model.device();
        let images: Vec<&Tensor> = prepared.iter().map(|p| &p.0).collect();
        let speeds: Vec<f32> = prepared.iter().map(|p| p.1).collect();
        let commands: Vec<i64> = prepared.iter().map(|p| p.2).collect();
        let targets: Vec<f32> = prepared.iter().flat_map(|p| p.3).collect();
        let inputs = Inputs {
            images: Tensor::stack(&images, 0).to(device),
            speed_mps: Tensor::from_slice(&speeds).to(device),
            command: Tensor::from_slice(&commands).to(device),
            target_point: Tensor::from_slice(&targets).view([-1, 2]).to(device),
        };
        let _guard = tch::no_grad_guard();
        self.model.forward(&inputs, false)
    }
}

/// A camera frame as the model's input: [3, h, w] RGB floats in 0..255 at
/// `(h, w)` (RGB8, BGR8 and RGBA8, any stride; resized bilinearly).
pub fn frame_to_rgb(
    frame: &CameraFrame<'_>,
    (height, width): (i64, i64),
) -> Result<Tensor, InputError> {
    let format = frame.format;
    let (channels, order): (i64, [i64; 3]) = match format.encoding {
        Encoding::Rgb8 => (3, [0, 1, 2]),
        Encoding::Bgr8 => (3, [2, 1, 0]),
        Encoding::Rgba8 => (4, [0, 1, 2]),
        other => return Err(InputError::Encoding(other)),
    };
    let (h, w) = (i64::from(format.height), i64::from(format.width));
    let stride = i64::from(format.stride_bytes);
    // The codec checked that data holds stride * height bytes.
    let rows = Tensor::from_slice(&frame.data[..]).view([h, stride]);
    let pixels = rows.narrow(1, 0, w * channels).view([h, w, channels]);
    let index = Tensor::from_slice(&order);
    let rgb = pixels
        .index_select(2, &index)
        .permute([2, 0, 1])
        .to_kind(Kind::Float); // [3, h, w]
    if (h, w) == (height, width) {
        return Ok(rgb);
    }
    Ok(rgb
        .unsqueeze(0)
        .upsample_bilinear2d([height, width], false, None, None)
        .squeeze_dim(0))
}

fn rows(t: &Tensor) -> Result<Vec<Vec<f32>>, PolicyError> {
    let t = t.to_device(Device::Cpu).to_kind(Kind::Float).contiguous();
    let n = t.size().first().copied().unwrap_or(0);
    let flat = Vec::<f32>::try_from(t.view([n, -1]).flatten(0, 1))
        .map_err(|e| PolicyError(format!("reading the model's output: {e}")))?;
    let width = if n == 0 { 0 } else { flat.len() / n as usize };
    Ok(flat.chunks(width.max(1)).map(<[f32]>::to_vec).collect())
}

impl Policy for ModelPolicy {
    fn name(&self) -> &str {
        &self.name
    }

    fn act(&mut self, batch: &[Observation]) -> Result<Vec<Decision>, PolicyError> {
        let mut decisions: Vec<Option<Decision>> = vec![None; batch.len()];
        let mut prepared = Vec::with_capacity(batch.len());
        let mut driven = Vec::with_capacity(batch.len());
        for (i, obs) in batch.iter().enumerate() {
            match self.prepare(obs) {
                Ok(p) => {
                    prepared.push(p);
                    driven.push(i);
                }
                Err(error) => decisions[i] = Some(self.reject(obs, error)),
            }
        }
        if !prepared.is_empty() {
            let outputs = self.forward(&prepared);
            let per_row = match &outputs {
                Outputs::Detrive { waypoints, .. } => rows(waypoints)?,
                Outputs::Cilrs(out) => rows(&out.controls)?,
            };
            let boxes = match (&self.video, &outputs) {
                (Some(_), Outputs::Detrive { detections, .. }) => {
                    detected(detections, VIDEO_DETECTION_THRESHOLD)
                }
                _ => Vec::new(),
            };
            for (k, ((&i, row), p)) in driven.iter().zip(per_row).zip(&prepared).enumerate() {
                let header = &batch[i].header;
                let speed = f64::from(p.1);
                let state = self.state(&header.vehicle, header.episode);
                let decision = match &mut state.controller {
                    Some(controller) => {
                        let waypoints: Vec<[f32; 2]> =
                            row.chunks_exact(2).map(|w| [w[0], w[1]]).collect();
                        match controller.step(&waypoints, speed) {
                            Ok(out) => Decision {
                                controls: Controls {
                                    steer: out.steer as f32,
                                    throttle: out.throttle as f32,
                                    brake: if out.brake { 1.0 } else { 0.0 },
                                },
                                waypoints_in_ego_m: waypoints
                                    .into_iter()
                                    .map(ego_from_reference)
                                    .collect(),
                            },
                            Err(error) => {
                                tracing::warn!(vehicle = %header.vehicle, step = header.step, "{error}: braking");
                                Decision::from(Controls::BRAKE)
                            }
                        }
                    }
                    None => Decision::from(Controls {
                        steer: row[0].clamp(-1.0, 1.0),
                        throttle: row[1].clamp(0.0, 1.0),
                        brake: row[2].clamp(0.0, 1.0),
                    }),
                };
                if let Some(video) = &mut self.video
                    && video.wants(&header.vehicle, header.episode, header.step)
                {
                    let obs = &batch[i];
                    video.push(
                        &obs.cameras[0],
                        &Overlay {
                            waypoints_in_ego_m: &decision.waypoints_in_ego_m,
                            target_in_ego_m: obs.route.target_in_ego_m,
                            boxes: boxes.get(k).map(Vec::as_slice).unwrap_or_default(),
                            controls: decision.controls,
                        },
                    );
                }
                decisions[i] = Some(decision);
                self.counts.driven += 1;
            }
        }
        decisions
            .into_iter()
            .map(|d| d.ok_or_else(|| PolicyError("an observation got no decision".into())))
            .collect()
    }
}
