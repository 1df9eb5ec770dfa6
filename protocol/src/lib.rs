//! The Detrive wire schema: every message a simulator adapter and an agent
//! exchange, the codec that turns them into bytes, and the key expressions
//! they travel on.
//!
//! This crate is the contract third parties implement, so it depends on
//! neither Zenoh nor libtorch: only `serde`, the pinned serialiser (in
//! [`codec`] alone) and `nalgebra` for pose conversions.
//!
//! Layout:
//! * [`ids`]: validated world, vehicle, agent and sensor ids;
//! * [`messages`]: the message types, one per key family, each with a
//!   [`Header`] (world, vehicle, episode, step, times);
//! * [`geometry`]: poses and boxes, with frames in their names;
//! * [`pixels`]: image bytes, borrowed from a payload, owned, or sharing
//!   the buffer they arrived in;
//! * [`validate`]: the rules a value must keep (ranges, image sizes);
//! * [`codec`]: preamble (magic, version, kind) + bincode 1.3 body; decoding
//!   borrows image bytes and rejects truncation, trailing bytes, oversize
//!   payloads, other versions and invalid values with a typed [`CodecError`];
//! * [`keys`]: the `detrive/v1/...` key table and wildcard patterns.
//!
//! PROTOCOL.md at the repository root describes the same for implementers in
//! other languages; `protocol/tests/vectors/` pins the bytes.
//!
//! ```
//! use detrive_protocol::{codec, Header, Speed, VehicleId, WorldId};
//!
//! let speed = Speed {
//!     header: Header {
//!         world: WorldId::new("town01")?,
//!         vehicle: VehicleId::new("ego0")?,
//!         episode: 0,
//!         step: 42,
//!         sim_time_s: 2.1,
//!         wall_time_ns: 0,
//!     },
//!     speed_mps: 7.5,
//! };
//! let bytes = codec::encode(&speed)?;
//! assert_eq!(codec::decode::<Speed>(&bytes)?, speed);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod codec;
pub mod geometry;
pub mod ids;
pub mod keys;
pub mod messages;
pub mod pixels;
pub mod validate;

pub use codec::{CodecError, PROTOCOL_VERSION};
pub use geometry::{Box2, Box3, Pose3};
pub use ids::{AgentId, IdError, SensorId, VehicleId, WorldId};
pub use keys::{Key, KeyError, Pattern, Privileged};
pub use messages::*;
pub use pixels::{Pixels, SharedBuffer};
pub use validate::{Validate, Violation};
