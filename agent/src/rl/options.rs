//! The learner's settings, written into every checkpoint, and the line of
//! the training log each update adds.

use std::time::Duration;

use serde::{Deserialize, Serialize};

use super::ppo::PpoCoefficients;
use super::reward::RewardConfig;

/// The learner's settings (written into every checkpoint).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct LearnerOptions {
    /// Seed of the network's initialisation, the action samples and the
    /// minibatch order.
    pub seed: u64,
    /// Transitions each vehicle contributes to an update.
    pub steps_per_vehicle: usize,
    /// Vehicles to wait for before the first update (all worlds' vehicles).
    pub vehicles: usize,
    /// Passes over a rollout (Roach: 20; fewer on a CPU).
    pub epochs: usize,
    /// Minibatch size (Roach: 256).
    pub minibatch: usize,
    /// Adam's learning rate (Roach: 1e-5 over 10 M steps; this project's
    /// default is larger for a budget of hours).
    pub learning_rate: f64,
    /// Discount.
    pub gamma: f32,
    /// GAE's lambda (Roach: 0.9).
    pub lambda: f32,
    /// Stop an update's epochs once the KL estimate passes 1.5 times this
    /// (0: never).
    pub target_kl: f64,
    /// Clip of the gradients' global norm (Roach: 0.5).
    pub max_grad_norm: f64,
    /// Weight of the exploration prior's KL term (Roach: 0.05).
    pub exploration_weight: f64,
    /// Steps before a termination that the prior applies to (Roach: 100).
    pub exploration_steps: usize,
    /// Standing still (under 0.1 m/s) with no hazard for this many steps
    /// ends a trajectory as blocked (10 s at 20 Hz).
    pub blocked_steps: u32,
    /// Side of the network's bird's-eye view.
    pub bev_size: u32,
    /// The initial policy's mean acceleration (see
    /// [`super::net::RoachPolicy::set_initial_action`]).
    pub initial_acceleration: f64,
    /// Weight of the imitation term (the L1 distance of the policy's mode to
    /// the rule-based expert's action on the visited states, from the labels
    /// the simulator publishes beside each observation); 0 is pure PPO,
    /// Roach's rule.
    #[serde(default)]
    pub imitation_weight: f64,
    /// Labelled states of past rollouts kept for the imitation term
    /// (DAgger's aggregated dataset, [`super::memory`]); 0 learns the
    /// current rollout's labels only.
    #[serde(default)]
    pub imitation_memory: usize,
    /// Share (0 to 1) of every memory draw taken from the states the
    /// expert brakes in, kept in a reservoir of their own
    /// ([`super::memory`]); 0: uniform draws.
    #[serde(default)]
    pub imitation_braking: f64,
    /// Share of episodes (0 to 1) each vehicle drives with the policy's
    /// mode, the action it is evaluated with, instead of samples; their
    /// labelled states train the imitation term only (and go to the
    /// memory), never PPO (an update whose rollout is all mode episodes
    /// learns the imitation term alone). 0: every episode sampled, Roach's
    /// rule.
    #[serde(default)]
    pub mode_episodes: f64,
    /// The reward's constants (a checkpoint written before they were
    /// saved has the defaults, which it was trained with).
    #[serde(default)]
    pub reward: RewardConfig,
    /// PPO's clip, value and entropy weights.
    #[serde(skip, default)]
    pub ppo: PpoCoefficients,
    /// How long a vehicle with a full share waits for the others.
    #[serde(skip, default = "default_wait")]
    pub wait_timeout: Duration,
}

fn default_wait() -> Duration {
    Duration::from_secs(60)
}

impl Default for LearnerOptions {
    fn default() -> Self {
        Self {
            seed: 0,
            steps_per_vehicle: 512,
            vehicles: 1,
            epochs: 4,
            minibatch: 256,
            learning_rate: 3e-4,
            gamma: 0.99,
            lambda: 0.9,
            target_kl: 0.03,
            max_grad_norm: 0.5,
            exploration_weight: 0.05,
            exploration_steps: 100,
            blocked_steps: 200,
            bev_size: 96,
            initial_acceleration: 0.5,
            imitation_weight: 0.0,
            imitation_memory: 0,
            imitation_braking: 0.0,
            mode_episodes: 0.0,
            reward: RewardConfig::default(),
            ppo: PpoCoefficients::default(),
            wait_timeout: default_wait(),
        }
    }
}

/// What one update saw and did (a line of the training log).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct UpdateLog {
    /// The update's number (1-based).
    pub update: u64,
    /// Environment steps so far, all vehicles.
    pub total_steps: u64,
    /// Transitions in this update.
    pub samples: usize,
    /// Mean reward per step.
    pub mean_reward: f64,
    /// Returns of the trajectories that ended during this rollout.
    pub trajectory_returns: Vec<f64>,
    /// Terminations by kind: collision, red light, blocked, other (leaving
    /// the route or running out of time), completed.
    pub terminations: [u32; 5],
    /// Of the `other` terminations, those that left the route (0 in logs
    /// written before it was counted).
    #[serde(default)]
    pub deviations: u32,
    /// Policy, value and entropy terms, averaged over the minibatches run.
    pub policy_loss: f64,
    /// Value loss.
    pub value_loss: f64,
    /// Entropy.
    pub entropy: f64,
    /// The last minibatch's KL estimate.
    pub approx_kl: f64,
    /// Mean clip fraction.
    pub clip_fraction: f64,
    /// The imitation term (L1 distance of the mode to the expert's action),
    /// averaged over the minibatches run; 0 with an imitation weight of 0.
    #[serde(default)]
    pub imitation_loss: f64,
    /// Transitions with an expert label (0 when the worlds publish none).
    #[serde(default)]
    pub labelled: usize,
    /// The imitation term on the states drawn from the memory of past
    /// rollouts, averaged over the minibatches run (0 without a memory).
    #[serde(default)]
    pub memory_imitation_loss: f64,
    /// States the memory held during the update.
    #[serde(default)]
    pub memory_states: usize,
    /// Braking states in the memory's own reservoir for them (0 without a
    /// braking share).
    #[serde(default)]
    pub memory_braking_states: usize,
    /// Share of the labelled states offered to the memory so far in which
    /// the expert brakes (0 without a memory).
    #[serde(default)]
    pub memory_braking_share: f64,
    /// Transitions of mode episodes in this rollout (not in `samples`).
    #[serde(default)]
    pub mode_steps: usize,
    /// The imitation term on the mode episodes' labelled states, averaged
    /// over the minibatches run (0 without them).
    #[serde(default)]
    pub mode_imitation_loss: f64,
    /// Epochs run (fewer than asked when the KL stopped it).
    pub epochs: usize,
    /// Seconds the rollout took (since the previous update).
    pub rollout_s: f64,
    /// Seconds the update took.
    pub update_s: f64,
    /// Vehicles that were not in this update (they sent nothing in time).
    pub missing_vehicles: Vec<String>,
}
