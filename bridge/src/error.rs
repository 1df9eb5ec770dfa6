//! The bridge's errors: each says what was being done and why it failed.

use detrive_protocol::{AgentId, CodecError, VehicleId, WorldId};

/// Why a bridge operation failed.
#[derive(Debug, thiserror::Error)]
pub enum BridgeError {
    /// The Zenoh configuration could not be built.
    #[error("zenoh configuration: {what}: {reason}")]
    ZenohConfig {
        /// What was being configured.
        what: String,
        /// Zenoh's reason.
        reason: String,
    },
    /// A Zenoh operation failed.
    #[error("zenoh: {what}: {reason}")]
    Zenoh {
        /// What was being done.
        what: &'static str,
        /// Zenoh's reason.
        reason: String,
    },
    /// No simulator announced the world in time.
    #[error(
        "no simulator answered for world \"{world}\" within {waited_ms} ms: is it running, and \
         are both sides on the same endpoints (--connect / --listen)?"
    )]
    WorldNotFound {
        /// The world asked for.
        world: WorldId,
        /// How long the agent waited.
        waited_ms: u64,
    },
    /// The world has no vehicle that matches the selection.
    #[error("world \"{world}\" has no vehicle matching \"{selection}\" (it has: {available})")]
    NoVehicles {
        /// The world.
        world: WorldId,
        /// The selection given.
        selection: String,
        /// The vehicles the world announced.
        available: String,
    },
    /// Another agent controls a vehicle this agent asked for.
    #[error(
        "vehicle \"{vehicle}\" of world \"{world}\" is already controlled by agent \"{holder}\"; \
         stop that agent or choose other vehicles"
    )]
    AlreadyClaimed {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
        /// The agent holding the claim.
        holder: AgentId,
    },
    /// The simulator did not say which agent holds a claimed vehicle.
    #[error(
        "the simulator of world \"{world}\" did not answer the claim of vehicle \"{vehicle}\" \
         within {waited_ms} ms (a simulator names the agent it follows with a holder token, \
         PROTOCOL.md section 3; does it speak this version of the protocol?)"
    )]
    ClaimUnanswered {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
        /// How long the agent waited.
        waited_ms: u64,
    },
    /// A recording could not be written, read or replayed.
    #[error("recording: {0}")]
    Recording(String),
    /// A message could not be encoded.
    #[error("encoding: {0}")]
    Codec(#[from] CodecError),
    /// The policy thread is gone.
    #[error("the policy thread stopped: {reason}")]
    PolicyThread {
        /// What happened to it.
        reason: String,
    },
}

/// Maps a Zenoh error to [`BridgeError::Zenoh`], naming what was being done.
pub(crate) fn zenoh_err(what: &'static str) -> impl FnOnce(zenoh::Error) -> BridgeError {
    move |e| BridgeError::Zenoh {
        what,
        reason: e.to_string(),
    }
}
