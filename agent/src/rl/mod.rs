//! The paper's teacher, a Roach-style reinforcement-learning expert on the
//! bird's-eye view (issue #10):
//!
//! * [`beta`]: the Beta distributions of the policy head (log-probability,
//!   entropy, KL, mode, seeded sampling);
//! * [`ppo`]: generalised advantage estimation, the clipped PPO loss with
//!   its value and entropy terms, the KL estimate for early stopping, the
//!   exploration prior's term, the imitation term;
//! * [`memory`]: the labelled states of past rollouts that the imitation
//!   term also learns (DAgger's aggregated dataset);
//! * [`net`]: Roach's actor-critic network (BEV CNN, state MLP, Beta and
//!   value heads), at Roach's 192 x 192 or a 96 x 96 view for CPU;
//! * [`reward`]: Roach's reward terms (speed towards a hazard-dependent
//!   target, lateral and heading errors, steering change, terminations);
//! * [`observe`]: the network's and the reward's inputs from an
//!   observation's ground truth and events;
//! * [`learner`]: the PPO learner that serves every world's vehicles over
//!   the bridge (`detrive expert train`), with its [`options`] and log;
//! * [`expert`]: the checkpoint format and the trained expert as a policy;
//! * [`adam`], [`rng`]: Adam with its moments in the open, keyed generators.

pub mod adam;
pub mod beta;
pub mod expert;
pub mod learner;
pub mod memory;
pub mod net;
pub mod observe;
pub mod options;
pub mod ppo;
pub mod reward;
pub mod rng;
