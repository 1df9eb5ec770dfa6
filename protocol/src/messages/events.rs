//! What happened during a step: the infractions of the CARLA leaderboard
//! rules, route progress, and the step protocol's own records.

use serde::{Deserialize, Serialize};

use super::Header;
use super::world::Fallback;
use crate::ids::AgentId;
use crate::validate::{Validate, Violation, finite, in_range};

/// What the ego vehicle collided with (each has its own leaderboard penalty).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum CollisionTarget {
    /// A pedestrian (penalty 0.50).
    Pedestrian,
    /// Another vehicle (penalty 0.60).
    Vehicle,
    /// Static layout: kerbs, poles, buildings (penalty 0.65).
    Static,
}

/// Why a simulator refused to apply an action.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum RejectReason {
    /// The action answers a step older than the current one.
    StaleStep {
        /// The step the action answered.
        answered_step: u64,
    },
    /// The action answers another episode.
    WrongEpisode {
        /// The episode the action answered.
        answered_episode: u64,
    },
    /// The agent does not hold the vehicle's claim.
    NotClaimed,
}

/// One thing that happened.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum EventKind {
    /// The ego vehicle hit something.
    Collision {
        /// What it hit.
        target: CollisionTarget,
        /// The simulator's id of the other object, where it has one.
        other_id: Option<u64>,
        /// Impulse of the contact in N s.
        impulse_ns: f32,
    },
    /// Drove through a red light (penalty 0.70).
    RedLight {
        /// The light's id.
        light_id: u64,
    },
    /// Did not stop at a stop sign (penalty 0.80).
    StopSign {
        /// The sign's id.
        sign_id: u64,
    },
    /// Drove outside the route's lanes during this step (penalty: the
    /// episode's score is multiplied by 1 minus the off-route share).
    OutsideRouteLanes {
        /// Distance driven outside the lanes during this step, metres.
        distance_m: f32,
    },
    /// Left the route by more than 30 m; ends the route.
    RouteDeviation {
        /// Distance from the route, metres.
        distance_m: f32,
    },
    /// Stood still for too long; ends the route.
    AgentBlocked {
        /// How long the vehicle stood still, seconds.
        still_s: f32,
    },
    /// The route's time budget ran out; ends the route.
    RouteTimeout {
        /// Simulation time used, seconds.
        elapsed_s: f32,
        /// Time allowed, seconds.
        allowed_s: f32,
    },
    /// How far along the route the vehicle is, sent every step.
    RouteProgress {
        /// Route length completed, metres.
        completed_m: f32,
        /// Route length, metres.
        total_m: f32,
    },
    /// Lockstep: no valid action arrived before the deadline.
    MissedDeadline {
        /// The deadline that passed, milliseconds.
        deadline_ms: u32,
        /// What was applied instead.
        fallback: Fallback,
    },
    /// An action arrived but was not applied.
    ActionRejected {
        /// The agent that sent it.
        agent: AgentId,
        /// Why it was refused.
        reason: RejectReason,
    },
    /// Real time: the applied action was computed for an observation this old.
    ActionLatency {
        /// Time from the observation to the application, milliseconds.
        latency_ms: f32,
    },
}

/// One event of one step of one vehicle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// Which vehicle, episode and step.
    pub header: Header,
    /// What happened.
    pub kind: EventKind,
}

impl Validate for Event {
    fn validate(&self) -> Result<(), Violation> {
        self.header.validate()?;
        match &self.kind {
            EventKind::Collision { impulse_ns, .. } => {
                finite("kind.impulse_ns", f64::from(*impulse_ns))
            }
            EventKind::OutsideRouteLanes { distance_m }
            | EventKind::RouteDeviation { distance_m } => {
                in_range("kind.distance_m", f64::from(*distance_m), 0.0, f64::MAX)
            }
            EventKind::AgentBlocked { still_s } => finite("kind.still_s", f64::from(*still_s)),
            EventKind::RouteTimeout {
                elapsed_s,
                allowed_s,
            } => {
                finite("kind.elapsed_s", f64::from(*elapsed_s))?;
                finite("kind.allowed_s", f64::from(*allowed_s))
            }
            EventKind::RouteProgress {
                completed_m,
                total_m,
            } => {
                finite("kind.total_m", f64::from(*total_m))?;
                in_range(
                    "kind.completed_m",
                    f64::from(*completed_m),
                    0.0,
                    f64::from(*total_m),
                )
            }
            EventKind::ActionLatency { latency_ms } => {
                finite("kind.latency_ms", f64::from(*latency_ms))
            }
            EventKind::RedLight { .. }
            | EventKind::StopSign { .. }
            | EventKind::MissedDeadline { .. }
            | EventKind::ActionRejected { .. } => Ok(()),
        }
    }
}
