//! Imitation losses: L1 on the expert's waypoints for Detrive (the paper,
//! TransFuser's AIM), L1 on the expert's controls plus the speed
//! regulariser for CILRS.

use tch::{Reduction, Tensor};

use crate::model::Outputs;

/// What the expert did at the sample's state.
#[derive(Debug)]
pub struct Targets {
    /// The expert's future waypoints in the reference frame: [b, n, 2].
    pub waypoints: Tensor,
    /// The expert's steer, throttle, brake: [b, 3].
    pub controls: Tensor,
    /// The measured speed, m/s: [b] (CILRS's speed branch predicts it).
    pub speed_mps: Tensor,
}

/// Weight of CILRS's speed prediction term (Codevilla et al. use 0.05 of the
/// control term's scale; the TransFuser baseline 0.05 too).
pub const CILRS_SPEED_WEIGHT: f64 = 0.05;

/// The scalar imitation loss of one batch.
pub fn imitation_loss(outputs: &Outputs, targets: &Targets) -> Tensor {
    match outputs {
        Outputs::Detrive { waypoints, .. } => {
            waypoints.l1_loss(&targets.waypoints, Reduction::Mean)
        }
        Outputs::Cilrs(out) => {
            out.controls.l1_loss(&targets.controls, Reduction::Mean)
                + out.speed_mps.l1_loss(&targets.speed_mps, Reduction::Mean) * CILRS_SPEED_WEIGHT
        }
    }
}
