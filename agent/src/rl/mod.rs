//! The paper's teacher, a Roach-style reinforcement-learning expert on the
//! bird's-eye view: the pieces that exist so far.
//!
//! * [`beta`]: the Beta distributions of the policy head (log-probability,
//!   entropy, KL, seeded sampling);
//! * [`ppo`]: generalised advantage estimation, the clipped PPO loss with
//!   its value and entropy terms, the KL estimate for early stopping, the
//!   exploration prior's term;
//! * [`net`]: Roach's actor-critic network (BEV CNN, state MLP, Beta and
//!   value heads), at Roach's 192 x 192 or a 96 x 96 view for CPU;
//! * [`reward`]: Roach's reward terms (speed towards a hazard-dependent
//!   target, lateral and heading errors, steering change, terminations).
//!
//! Not yet: computing the reward's inputs from the simulator's ground
//! truth and events, vectorised rollouts over the bridge, `detrive expert
//! train` (issue #10).

pub mod adam;
pub mod beta;
pub mod expert;
pub mod learner;
pub mod net;
pub mod observe;
pub mod ppo;
pub mod reward;
pub mod rng;
