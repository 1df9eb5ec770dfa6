//! World and episode control: what a simulator announces about itself.

use serde::{Deserialize, Serialize};

use super::Header;
use super::sensors::{ImageFormat, Intrinsics};
use crate::geometry::Pose3;
use crate::ids::{SensorId, VehicleId, WorldId};
use crate::validate::{Validate, Violation, finite, in_range};

/// What the simulator applies when no valid action arrived in time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Fallback {
    /// Full brake, straight wheels.
    Brake,
    /// Repeat the last applied controls.
    Hold,
    /// No throttle, no brake, straight wheels (the vehicle coasts).
    Zero,
}

/// How simulation time relates to agents.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum StepMode {
    /// The simulator waits for the action of step k from every claimed
    /// vehicle, up to the deadline, then applies the fallback.
    Lockstep {
        /// How long the simulator waits for an action, in milliseconds.
        deadline_ms: u32,
        /// What it applies when the deadline passes.
        fallback: Fallback,
    },
    /// The simulator never waits: it applies the newest action and records
    /// its latency.
    RealTime,
}

/// A sensor a vehicle carries: an agent's observation of a step is complete
/// when a message from each declared sensor has arrived.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum SensorSpec {
    /// A camera publishing [`super::CameraFrame`]s on `camera/<sensor>`.
    Camera {
        /// The camera's name.
        sensor: SensorId,
        /// The format of its frames.
        format: ImageFormat,
        /// Its intrinsics.
        intrinsics: Intrinsics,
        /// Its mount pose.
        ego_from_camera: Pose3,
    },
    /// [`super::Speed`] on `speed`.
    Speed,
    /// [`super::Route`] on `route`.
    Route,
}

/// One vehicle of a world and its sensors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleSpec {
    /// The vehicle.
    pub vehicle: VehicleId,
    /// Its sensors.
    pub sensors: Vec<SensorSpec>,
}

/// What a simulator announces about its world (world-level: no vehicle header).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WorldInfo {
    /// The world.
    pub world: WorldId,
    /// Wall-clock time of the announcement, ns since the Unix epoch.
    pub wall_time_ns: u64,
    /// Simulator name and version, for people (for example `mujoco 4.0.1`).
    pub simulator: String,
    /// Control steps per simulated second.
    pub control_rate_hz: f32,
    /// Lockstep or real time.
    pub mode: StepMode,
    /// The vehicles that agents may claim.
    pub vehicles: Vec<VehicleSpec>,
}

impl Validate for WorldInfo {
    fn validate(&self) -> Result<(), Violation> {
        in_range(
            "control_rate_hz",
            f64::from(self.control_rate_hz),
            1e-3,
            1e4,
        )?;
        for vehicle in &self.vehicles {
            for sensor in &vehicle.sensors {
                if let SensorSpec::Camera {
                    format,
                    intrinsics,
                    ego_from_camera,
                    ..
                } = sensor
                {
                    format.check_stride()?;
                    intrinsics.validate("vehicles.sensors.intrinsics")?;
                    ego_from_camera.validate("vehicles.sensors.ego_from_camera")?;
                }
            }
        }
        Ok(())
    }
}

/// Why an episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum EndReason {
    /// The vehicle reached the end of its route.
    RouteCompleted,
    /// It drove more than 30 m away from the route.
    RouteDeviation,
    /// It stood still (below 0.1 m/s) for 180 s.
    AgentBlocked,
    /// The route's time budget (0.8 s/m + 5 s) ran out.
    RouteTimeout,
    /// Stopped by a person or a test.
    Aborted,
    /// The simulator is shutting down.
    SimulatorShutdown,
}

/// The start or end of an episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum EpisodePhase {
    /// Sent before the first observation of the episode.
    Start {
        /// The scenario suite entry, for example `town/val/3`.
        scenario: String,
        /// Length of the planned route in metres.
        route_length_m: f32,
        /// The seed that makes the episode reproducible.
        seed: u64,
    },
    /// Sent after the last observation of the episode.
    End {
        /// Why it ended.
        reason: EndReason,
        /// Share of the route completed, in [0, 1].
        route_completion: f32,
    },
}

/// Episode control for one vehicle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Episode {
    /// Which vehicle, episode and step (0 for a start).
    pub header: Header,
    /// Start or end.
    pub phase: EpisodePhase,
}

impl Validate for Episode {
    fn validate(&self) -> Result<(), Violation> {
        self.header.validate()?;
        match &self.phase {
            EpisodePhase::Start { route_length_m, .. } => {
                finite("phase.route_length_m", f64::from(*route_length_m))
            }
            EpisodePhase::End {
                route_completion, ..
            } => in_range(
                "phase.route_completion",
                f64::from(*route_completion),
                0.0,
                1.0,
            ),
        }
    }
}
