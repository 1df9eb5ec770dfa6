//! The Detrive driving agent: what runs on the agent's machine.
//!
//! This crate links libtorch (through `tch`) and is the only one that does:
//! `protocol` and `bridge` never see it. It will hold the model (DETR-style
//! perception, fusion MLP, GRU waypoint decoder), the PID controllers, the
//! `Policy` implementation for the bridge, training and the `detrive`
//! command line. What exists today:
//!
//! * [`control`]: the PID controllers and the waypoint-to-control mapping;
//! * [`doctor`]: checks that libtorch loads and runs on this machine;
//! * [`inspect`]: decodes protocol payloads to JSON, for adapter authors;
//! * [`model`]: the network, sub-network by sub-network, its configs and checkpoints;
//! * [`policy`]: the model as the bridge's `Policy` (preprocessing, batching, PID per vehicle);
//! * [`rl`]: the reinforcement-learning expert's PPO pieces (Beta policy head, GAE, PPO loss);
//! * [`train`]: imitation training from collected shards.

pub mod control;
pub mod doctor;
pub mod inspect;
pub mod model;
pub mod policy;
pub mod rl;
pub mod train;
pub mod video;
