//! The Detrive runtime over Zenoh, agent side: session set-up, discovery and
//! claims, per-vehicle observation assembly, batching, the [`Policy`] trait
//! and the scripted policies of the conformance kit.
//!
//! Depends on `detrive-protocol`, zenoh and tokio; it never links libtorch,
//! so simulators, recorders and evaluators can use it without the model.
//!
//! Layout:
//! * [`session`]: the Zenoh flags every binary shares and the session they open;
//! * [`discovery`]: waiting for a world, selecting and claiming its vehicles;
//! * [`assembly`]: one observation per (vehicle, episode, step), bounded;
//! * [`policy`]: the [`Policy`] trait, [`Observation`], scripted policies;
//! * [`serve`](mod@serve): the loop that ties them together;
//! * [`metrics`]: counters and latency percentiles, as JSON;
//! * [`cli`]: the serving flags of an agent binary;
//! * [`raw_echo`]: the bare-Zenoh baseline the bridge benchmark compares with;
//! * [`record`]: MCAP recordings of a world's keys, and their replay;
//! * [`certs`]: a lab's CA and certificates for Zenoh's (mutual) TLS;
//! * [`acl`]: Zenoh access control from a roster of who drives which vehicles.
//!
//! The simulator side of the same protocol is `detrive_sim.runtime`: in
//! Python, or in Rust behind the same Python calls (`sim_adapters/native`).

pub mod acl;
pub mod assembly;
mod batcher;
pub mod certs;
pub mod cli;
pub mod discovery;
pub mod error;
pub mod metrics;
pub mod policy;
pub mod raw_echo;
pub mod record;
pub mod serve;
pub mod session;
mod wake;

pub use error::BridgeError;
pub use policy::{Decision, Observation, Policy, PolicyError};
pub use serve::{ServeConfig, serve};
pub use session::ZenohArgs;
