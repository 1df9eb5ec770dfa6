//! Ground truth for experts, recorders and evaluators. These messages travel
//! on `privileged/*` keys so that access control can deny them to an agent
//! under evaluation.

use serde::{Deserialize, Serialize};

use super::Header;
use super::control::Controls;
use crate::geometry::{Box2, Box3, Pose3};
use crate::ids::SensorId;
use crate::pixels::{Pixels, SharedBuffer};
use crate::validate::{Validate, Violation, all_finite, finite};

/// The ego vehicle's true state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EgoState {
    /// Which vehicle, episode and step.
    pub header: Header,
    /// Pose of the vehicle in the world.
    pub world_from_ego: Pose3,
    /// Velocity in the ego frame, m/s.
    pub velocity_in_ego_mps: [f32; 3],
    /// Acceleration in the ego frame, m/s^2.
    pub acceleration_in_ego_mps2: [f32; 3],
    /// Yaw rate about the ego z axis, rad/s.
    pub yaw_rate_rps: f32,
    /// The controls the simulator applied during the previous step.
    pub applied: Controls,
}

impl Validate for EgoState {
    fn validate(&self) -> Result<(), Violation> {
        self.header.validate()?;
        self.world_from_ego.validate("world_from_ego")?;
        all_finite("velocity_in_ego_mps", &self.velocity_in_ego_mps)?;
        all_finite("acceleration_in_ego_mps2", &self.acceleration_in_ego_mps2)?;
        finite("yaw_rate_rps", f64::from(self.yaw_rate_rps))?;
        self.applied
            .validate(["applied.steer", "applied.throttle", "applied.brake"])
    }
}

/// Object classes of the detection ground truth. The wire tag is the
/// declaration index, which is also the detector's class index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ObjectClass {
    /// A car, van, truck or bus.
    Vehicle,
    /// A person on foot.
    Pedestrian,
    /// A bicycle or motorbike with its rider.
    Cyclist,
    /// A traffic light head.
    TrafficLight,
    /// A stop sign.
    StopSign,
    /// Any other obstacle.
    Static,
}

/// State of a traffic light.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum TrafficLightState {
    /// Stop.
    Red,
    /// Stop if you can.
    Yellow,
    /// Go.
    Green,
    /// Dark or flashing.
    Off,
}

/// One object of the ground truth.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GroundTruthObject {
    /// The simulator's id of the object, stable within an episode.
    pub id: u64,
    /// Its class.
    pub class: ObjectClass,
    /// Its box in the ego frame.
    pub box_in_ego: Box3,
    /// Its velocity (x, y) in the ego frame, m/s.
    pub velocity_in_ego_mps: [f32; 2],
    /// Its box in the image of [`GroundTruthObjects::camera`], where visible.
    pub box_in_image: Option<Box2>,
    /// The light's state, for traffic lights.
    pub light_state: Option<TrafficLightState>,
}

/// Every relevant object around the ego vehicle at one step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GroundTruthObjects {
    /// Which vehicle, episode and step.
    pub header: Header,
    /// The camera whose image the 2D boxes refer to.
    pub camera: SensorId,
    /// The objects.
    pub objects: Vec<GroundTruthObject>,
}

impl Validate for GroundTruthObjects {
    fn validate(&self) -> Result<(), Violation> {
        self.header.validate()?;
        for object in &self.objects {
            object.box_in_ego.validate("objects.box_in_ego")?;
            all_finite("objects.velocity_in_ego_mps", &object.velocity_in_ego_mps)?;
            if let Some(b) = &object.box_in_image {
                b.validate("objects.box_in_image")?;
            }
        }
        Ok(())
    }
}

/// A bird's-eye-view raster centred on the ego vehicle, ego x pointing up.
/// `data` is planar: `channels.len()` planes of `height` rows of `width`
/// bytes, each byte an occupancy or intensity in 0..=255.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BirdsEyeView<'a> {
    /// Which vehicle, episode and step.
    pub header: Header,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Resolution in pixels per metre.
    pub pixels_per_m: f32,
    /// Pixel position (column, row) of the ego origin.
    pub ego_px: [f32; 2],
    /// One name per plane, for example `road`, `route`, `vehicles`.
    pub channels: Vec<String>,
    /// The planes, as one byte string.
    #[serde(borrow)]
    pub data: Pixels<'a>,
}

impl<'a> BirdsEyeView<'a> {
    /// A raster that owns its planes (a copy, if they were borrowed).
    pub fn into_owned(self) -> BirdsEyeView<'static> {
        self.map_data(Pixels::into_owned)
    }

    /// A raster that holds its planes without copying them, when they were
    /// decoded from `buffer` ([`Pixels::into_shared`]).
    pub fn into_shared(self, buffer: &SharedBuffer) -> BirdsEyeView<'static> {
        self.map_data(|data| data.into_shared(buffer))
    }

    fn map_data<'b>(self, f: impl FnOnce(Pixels<'a>) -> Pixels<'b>) -> BirdsEyeView<'b> {
        // Only `data` holds the lifetime: the other fields move as they are.
        BirdsEyeView {
            data: f(self.data),
            ..self
        }
    }
}

impl Validate for BirdsEyeView<'_> {
    fn validate(&self) -> Result<(), Violation> {
        self.header.validate()?;
        finite("pixels_per_m", f64::from(self.pixels_per_m))?;
        all_finite("ego_px", &self.ego_px)?;
        // In u64 and saturating: a hostile header must not overflow (found by the fuzzer).
        let planes = self.channels.len() as u64;
        let expected = u64::from(self.width)
            .saturating_mul(u64::from(self.height))
            .saturating_mul(planes);
        if self.data.len() as u64 != expected {
            return Err(Violation::RasterSize {
                field: "data",
                planes,
                width: self.width,
                height: self.height,
                expected,
                got: self.data.len() as u64,
            });
        }
        Ok(())
    }
}

/// What the privileged expert would do in the state of this step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExpertLabel {
    /// Which vehicle, episode and step.
    pub header: Header,
    /// Which expert labelled it, for example `autopilot` or `roach`.
    pub expert: String,
    /// The expert's controls.
    pub controls: Controls,
    /// The expert's future waypoints (x forward, y left) in the ego frame, metres.
    pub waypoints_in_ego_m: Vec<[f32; 2]>,
    /// Time between consecutive waypoints, seconds.
    pub waypoint_spacing_s: f32,
    /// The speed the expert aims for, m/s.
    pub target_speed_mps: f32,
}

impl Validate for ExpertLabel {
    fn validate(&self) -> Result<(), Violation> {
        self.header.validate()?;
        self.controls.validate(Controls::FIELD_NAMES)?;
        self.waypoints_in_ego_m
            .iter()
            .try_for_each(|wp| all_finite("waypoints_in_ego_m", wp))?;
        finite("waypoint_spacing_s", f64::from(self.waypoint_spacing_s))?;
        finite("target_speed_mps", f64::from(self.target_speed_mps))
    }
}
