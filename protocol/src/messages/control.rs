//! What an agent sends back.

use serde::{Deserialize, Serialize};

use super::Header;
use crate::ids::AgentId;
use crate::validate::{Validate, Violation, all_finite, in_range};

/// Vehicle controls as the leaderboard defines them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Controls {
    /// Steering in [-1, 1]; positive steers right, as in CARLA.
    pub steer: f32,
    /// Throttle in [0, 1].
    pub throttle: f32,
    /// Brake in [0, 1].
    pub brake: f32,
}

impl Controls {
    /// Full brake, straight wheels.
    pub const BRAKE: Self = Self {
        steer: 0.0,
        throttle: 0.0,
        brake: 1.0,
    };

    /// No input at all (the vehicle coasts).
    pub const ZERO: Self = Self {
        steer: 0.0,
        throttle: 0.0,
        brake: 0.0,
    };

    /// Field names for errors when the controls sit in a field called `controls`.
    pub(crate) const FIELD_NAMES: [&'static str; 3] =
        ["controls.steer", "controls.throttle", "controls.brake"];

    /// Checks the ranges; `names` are the dotted field paths for errors.
    pub(crate) fn validate(&self, names: [&'static str; 3]) -> Result<(), Violation> {
        let [steer, throttle, brake] = names;
        in_range(steer, f64::from(self.steer), -1.0, 1.0)?;
        in_range(throttle, f64::from(self.throttle), 0.0, 1.0)?;
        in_range(brake, f64::from(self.brake), 0.0, 1.0)
    }
}

/// The answer of an agent to one observation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Action {
    /// The header of the observation this action answers (world, vehicle,
    /// episode and step are echoed; the times are the observation's).
    pub header: Header,
    /// The agent that computed it; it must hold the vehicle's claim.
    pub agent: AgentId,
    /// The controls to apply.
    pub controls: Controls,
    /// The predicted waypoints (x forward, y left) in the ego frame of the
    /// observation, metres; empty when the policy does not predict any.
    pub waypoints_in_ego_m: Vec<[f32; 2]>,
}

impl Validate for Action {
    fn validate(&self) -> Result<(), Violation> {
        self.header.validate()?;
        self.controls.validate(Controls::FIELD_NAMES)?;
        self.waypoints_in_ego_m
            .iter()
            .try_for_each(|wp| all_finite("waypoints_in_ego_m", wp))
    }
}
