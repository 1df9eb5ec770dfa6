//! The complete message set. Each type is the payload of exactly one key
//! family (see [`crate::keys`]); the table in PROTOCOL.md lists them.
//!
//! Field order is wire order: reordering fields, variants or changing a type
//! is a protocol change that the golden vectors in `protocol/tests/vectors/`
//! catch.

mod control;
mod events;
mod privileged;
mod sensors;
mod world;

pub use control::{Action, Controls};
pub use events::{CollisionTarget, Event, EventKind, RejectReason};
pub use privileged::{
    BirdsEyeView, EgoState, ExpertLabel, GroundTruthObject, GroundTruthObjects, ObjectClass,
    TrafficLightState,
};
pub use sensors::{CameraFrame, Encoding, Gnss, ImageFormat, Intrinsics, NavCommand, Route, Speed};
pub use world::{
    EndReason, Episode, EpisodePhase, Fallback, SensorSpec, StepMode, VehicleSpec, WorldInfo,
};

use serde::{Deserialize, Serialize};

use crate::ids::{VehicleId, WorldId};
use crate::validate::{Validate, Violation, finite};

/// Where and when a message belongs: the first field of every per-vehicle
/// message. An [`Action`] copies the header of the observation it answers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// The world the message belongs to.
    pub world: WorldId,
    /// The vehicle the message is about.
    pub vehicle: VehicleId,
    /// Episode number within the world, starting at 0.
    pub episode: u64,
    /// Control step within the episode, starting at 0.
    pub step: u64,
    /// Simulation time of the step in seconds since the episode started.
    pub sim_time_s: f64,
    /// Wall-clock time at which the message was made, in nanoseconds since
    /// the Unix epoch (0 where unknown).
    pub wall_time_ns: u64,
}

impl Header {
    pub(crate) fn validate(&self) -> Result<(), Violation> {
        finite("header.sim_time_s", self.sim_time_s)
    }
}

/// The message type tag carried in every payload's preamble (u16 on the wire).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u16)]
pub enum MessageKind {
    /// [`WorldInfo`].
    WorldInfo = 1,
    /// [`Episode`].
    Episode = 2,
    /// [`CameraFrame`].
    CameraFrame = 3,
    /// [`Speed`].
    Speed = 4,
    /// [`Route`].
    Route = 5,
    /// [`Action`].
    Action = 6,
    /// [`EgoState`].
    EgoState = 7,
    /// [`GroundTruthObjects`].
    GroundTruthObjects = 8,
    /// [`BirdsEyeView`].
    BirdsEyeView = 9,
    /// [`ExpertLabel`].
    ExpertLabel = 10,
    /// [`Event`].
    Event = 11,
}

impl MessageKind {
    /// Every kind, in tag order.
    pub const ALL: [Self; 11] = [
        Self::WorldInfo,
        Self::Episode,
        Self::CameraFrame,
        Self::Speed,
        Self::Route,
        Self::Action,
        Self::EgoState,
        Self::GroundTruthObjects,
        Self::BirdsEyeView,
        Self::ExpertLabel,
        Self::Event,
    ];

    /// The kind with wire tag `tag`, if there is one.
    pub fn from_tag(tag: u16) -> Option<Self> {
        Self::ALL.into_iter().find(|k| *k as u16 == tag)
    }

    /// The type name, as used in PROTOCOL.md and in error messages.
    pub fn name(self) -> &'static str {
        match self {
            Self::WorldInfo => "WorldInfo",
            Self::Episode => "Episode",
            Self::CameraFrame => "CameraFrame",
            Self::Speed => "Speed",
            Self::Route => "Route",
            Self::Action => "Action",
            Self::EgoState => "EgoState",
            Self::GroundTruthObjects => "GroundTruthObjects",
            Self::BirdsEyeView => "BirdsEyeView",
            Self::ExpertLabel => "ExpertLabel",
            Self::Event => "Event",
        }
    }
}

impl std::fmt::Display for MessageKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Any message, as [`crate::codec::decode_any`] returns it: for tools that
/// read payloads of every kind (recorders, inspectors). Serialises as
/// `{"<TypeName>": {...}}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(missing_docs)]
pub enum AnyMessage<'a> {
    WorldInfo(WorldInfo),
    Episode(Episode),
    CameraFrame(CameraFrame<'a>),
    Speed(Speed),
    Route(Route),
    Action(Action),
    EgoState(EgoState),
    GroundTruthObjects(GroundTruthObjects),
    BirdsEyeView(BirdsEyeView<'a>),
    ExpertLabel(ExpertLabel),
    Event(Event),
}

impl AnyMessage<'_> {
    /// Its kind.
    pub fn kind(&self) -> MessageKind {
        match self {
            Self::WorldInfo(_) => MessageKind::WorldInfo,
            Self::Episode(_) => MessageKind::Episode,
            Self::CameraFrame(_) => MessageKind::CameraFrame,
            Self::Speed(_) => MessageKind::Speed,
            Self::Route(_) => MessageKind::Route,
            Self::Action(_) => MessageKind::Action,
            Self::EgoState(_) => MessageKind::EgoState,
            Self::GroundTruthObjects(_) => MessageKind::GroundTruthObjects,
            Self::BirdsEyeView(_) => MessageKind::BirdsEyeView,
            Self::ExpertLabel(_) => MessageKind::ExpertLabel,
            Self::Event(_) => MessageKind::Event,
        }
    }

    /// Its header (every message but [`WorldInfo`] has one).
    pub fn header(&self) -> Option<&Header> {
        match self {
            Self::WorldInfo(_) => None,
            Self::Episode(m) => Some(&m.header),
            Self::CameraFrame(m) => Some(&m.header),
            Self::Speed(m) => Some(&m.header),
            Self::Route(m) => Some(&m.header),
            Self::Action(m) => Some(&m.header),
            Self::EgoState(m) => Some(&m.header),
            Self::GroundTruthObjects(m) => Some(&m.header),
            Self::BirdsEyeView(m) => Some(&m.header),
            Self::ExpertLabel(m) => Some(&m.header),
            Self::Event(m) => Some(&m.header),
        }
    }
}

/// A type that travels on the wire as one payload.
pub trait Message: Serialize + Validate {
    /// The tag written into the payload's preamble.
    const KIND: MessageKind;
}

macro_rules! message {
    ($($ty:ident $(<$lt:lifetime>)?),* $(,)?) => {$(
        impl $(<$lt>)? Message for $ty $(<$lt>)? {
            const KIND: MessageKind = MessageKind::$ty;
        }
    )*};
}

message!(
    WorldInfo,
    Episode,
    CameraFrame<'a>,
    Speed,
    Route,
    Action,
    EgoState,
    GroundTruthObjects,
    BirdsEyeView<'a>,
    ExpertLabel,
    Event,
);
