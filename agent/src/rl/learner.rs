//! The PPO learner that serves many vehicles, in many worlds, at once: each
//! world's bridge calls [`LearnerPolicy::act`] from its own policy thread;
//! all of them share one network, one rollout buffer and one optimiser.
//!
//! Rollouts are synchronous, as in a vectorised environment: every vehicle
//! contributes at least `steps_per_vehicle` transitions to an update. A
//! world whose vehicles' shares are all full waits (its simulator waits
//! with it, in lockstep) until the last one fills its share and runs the
//! update; then all go on with the new network. A full vehicle whose
//! world-mate is not full goes on (they share the simulator), and its
//! extra transitions are learnt too. A vehicle that sends nothing for
//! `wait_timeout` does not hold the others up: the update runs without it
//! (logged).
//!
//! Determinism: a vehicle's action sample depends only on the seed, its
//! world, its id, the episode and the step (see [`super::rng`]), and so
//! does whether an episode is driven with the mode ([`drives_with_mode`]);
//! an update
//! sees the transitions in (world, vehicle, step) order and shuffles them
//! with a generator keyed by the seed and the update's number. With the
//! simulators deterministic, one thread for libtorch and every vehicle's
//! share full at each update, a seed gives the same run.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::{Condvar, Mutex, MutexGuard};
use std::time::Instant;

use detrive_bridge::{Decision, Observation, Policy, PolicyError};
use detrive_protocol::Controls;
use tch::nn::VarStore;
use tch::{Device, Kind, Tensor};

use super::adam::Adam;
use super::beta::Beta;
use super::expert::{ADAM_T_KEY, LOG_KEY};
use super::memory::ImitationMemory;
use super::net::{RoachConfig, RoachPolicy};
use super::observe::{Outcome, Prepared, STATE_DIM, inputs, prepare};
pub use super::options::{LearnerOptions, UpdateLog};
use super::ppo::{expert_action, exploration_loss, exploration_marks, imitation_loss, ppo_loss};
use super::reward::{StepState, Termination};
use super::rng::SplitMix64;
use crate::model::checkpoint::{self, CheckpointError};

mod update;

/// The network's action in [0, 1]^2 (acceleration, steer) as controls:
/// acceleration 2a - 1 is throttle when positive and brake when negative,
/// steer is 2s - 1 (Roach's mapping).
pub fn controls(action: [f32; 2]) -> Controls {
    let acc = 2.0 * action[0] - 1.0;
    Controls {
        steer: (2.0 * action[1] - 1.0).clamp(-1.0, 1.0),
        throttle: acc.clamp(0.0, 1.0),
        brake: (-acc).clamp(0.0, 1.0),
    }
}

/// The action taken at a step, waiting for the next observation's reward.
struct Open {
    bev: Vec<u8>,
    state: [f32; STATE_DIM],
    /// The reward's state terms at this step: a termination reported with
    /// the next episode's first observation is scored with these (the new
    /// episode's speed and position say nothing of how this one ended).
    terms: StepState,
    action: [f32; 2],
    /// The rule-based expert's action at this step, if the simulator
    /// labelled it (the imitation term's target).
    expert: Option<[f32; 2]>,
    log_prob: f32,
    value: f32,
    episode: u64,
    step: u64,
    /// Driven with the policy's mode (a mode episode): learnt by the
    /// imitation term only, not by PPO, whose ratios need sampled actions.
    by_mode: bool,
}

/// A finished step.
struct Transition {
    open: Open,
    reward: f32,
    /// The value of the state it led to (0 after a termination).
    next_value: f32,
    /// The advantage does not flow back across this step.
    chain_end: bool,
    termination: Option<Termination>,
}

#[derive(Default)]
struct Track {
    closed: Vec<Transition>,
    open: Option<Open>,
    previous_steer: f32,
    still_steps: u32,
    trajectory_return: f32,
    last_seen: Option<Instant>,
}

impl Track {
    /// The trajectory stops here without a termination (truncated, or a
    /// step missing): its last transition keeps its bootstrapped next value
    /// but ends the chain, so that no advantage flows back into it from the
    /// next trajectory's first step.
    fn cut(&mut self) {
        self.trajectory_return = 0.0;
        if let Some(last) = self.closed.last_mut() {
            last.chain_end = true;
        }
    }
}

fn termination_index(t: Termination) -> usize {
    match t {
        Termination::Collision => 0,
        Termination::RedLight => 1,
        Termination::Blocked => 2,
        Termination::Deviation | Termination::Other => 3,
        Termination::Completed => 4,
    }
}

/// The function [`Learner::on_update`] sets.
type UpdateHook = Box<dyn FnMut(&LearnerView<'_>) + Send>;

struct State {
    net: RoachPolicy,
    vs: VarStore,
    adam: Adam,
    tracks: BTreeMap<(String, String), Track>,
    updates: u64,
    total_steps: u64,
    rollout_started: Instant,
    finished_returns: Vec<f64>,
    terminations: [u32; 5],
    deviations: u32,
    log: Vec<UpdateLog>,
    /// Labelled states of past rollouts (empty without `imitation_memory`).
    memory: ImitationMemory,
    /// Called after each update with the new log line (checkpoints, plots).
    on_update: Option<UpdateHook>,
}

/// The learner as its update callback sees it.
pub struct LearnerView<'a> {
    /// The network's variables.
    pub vs: &'a VarStore,
    /// The optimiser.
    pub adam: &'a Adam,
    /// Every update so far.
    pub log: &'a [UpdateLog],
    /// The settings.
    pub options: &'a LearnerOptions,
    /// The network's input sizes.
    pub config: RoachConfig,
}

/// The shared learner.
pub struct Learner {
    state: Mutex<State>,
    updated: Condvar,
    options: LearnerOptions,
}

fn roach_config(options: &LearnerOptions) -> RoachConfig {
    RoachConfig {
        bev_size: i64::from(options.bev_size),
        ..RoachConfig::roach()
    }
}

impl Learner {
    /// A fresh learner: the network initialised from the seed.
    pub fn new(options: LearnerOptions) -> Self {
        tch::manual_seed(options.seed as i64);
        let vs = VarStore::new(Device::Cpu);
        let mut net = RoachPolicy::new(&vs.root(), roach_config(&options));
        net.set_initial_action(options.initial_acceleration);
        let params = vs.variables().into_iter().collect();
        let adam = Adam::new(params, options.learning_rate, Some(options.max_grad_norm));
        Self {
            state: Mutex::new(State {
                net,
                vs,
                adam,
                tracks: BTreeMap::new(),
                updates: 0,
                total_steps: 0,
                rollout_started: Instant::now(),
                finished_returns: Vec::new(),
                terminations: [0; 5],
                deviations: 0,
                log: Vec::new(),
                memory: ImitationMemory::new(
                    options.imitation_memory,
                    12 * (options.bev_size as usize).pow(2),
                    options.imitation_braking,
                ),
                on_update: None,
            }),
            updated: Condvar::new(),
            options,
        }
    }

    /// A learner that continues from a checkpoint written by
    /// [`LearnerView::save`] (its network, optimiser moments, update count
    /// and log; `options` should be the checkpoint's, see
    /// [`super::expert::read_options`]).
    /// An exported checkpoint (the network only, [`super::expert::export`]) is refused.
    pub fn resume(options: LearnerOptions, path: &Path) -> Result<Self, CheckpointError> {
        Self::load(options, path, true)
    }

    /// A learner with the network of a full or an exported checkpoint and
    /// a fresh optimiser: for driving, not for training on.
    pub fn from_weights(options: LearnerOptions, path: &Path) -> Result<Self, CheckpointError> {
        Self::load(options, path, false)
    }

    fn load(options: LearnerOptions, path: &Path, adam: bool) -> Result<Self, CheckpointError> {
        let learner = Self::new(options);
        let (tensors, metadata) = checkpoint::read_tensors(path)?;
        let bad = |reason: String| CheckpointError::Content {
            path: path.to_owned(),
            reason,
        };
        {
            let mut st = learner.lock();
            let _guard = tch::no_grad_guard();
            for (name, mut var) in st.vs.variables() {
                let saved = tensors
                    .get(&format!("net/{name}"))
                    .ok_or_else(|| bad(format!("no net/{name}")))?;
                if saved.size() != var.size() {
                    return Err(bad(format!("net/{name} has shape {:?}", saved.size())));
                }
                var.copy_(saved);
            }
            if adam {
                let t = metadata.get(ADAM_T_KEY).and_then(|t| t.parse().ok());
                let only = "the network only (expert export): it drives, training cannot resume";
                let t = t.ok_or_else(|| bad(format!("no {ADAM_T_KEY}, {only}")))?;
                st.adam.load_state(&tensors, t).map_err(bad)?;
            }
            let log: Vec<UpdateLog> = metadata
                .get(LOG_KEY)
                .map(|l| serde_json::from_str(l))
                .transpose()
                .map_err(|e| bad(format!("{LOG_KEY}: {e}")))?
                .unwrap_or_default();
            st.updates = log.last().map_or(0, |l| l.update);
            st.total_steps = log.last().map_or(0, |l| l.total_steps);
            st.log = log;
        }
        Ok(learner)
    }

    fn lock(&self) -> MutexGuard<'_, State> {
        self.state
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// The network and its variables, for driving without learning.
    pub(super) fn into_network(self) -> (RoachPolicy, VarStore) {
        let st = self
            .state
            .into_inner()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        (st.net, st.vs)
    }

    /// Sets the function called after every update.
    pub fn on_update(&self, f: impl FnMut(&LearnerView<'_>) + Send + 'static) {
        self.lock().on_update = Some(Box::new(f));
    }

    /// The training log so far.
    pub fn log(&self) -> Vec<UpdateLog> {
        self.lock().log.clone()
    }

    /// The settings it trains with.
    pub fn options(&self) -> &LearnerOptions {
        &self.options
    }

    /// Updates done.
    pub fn updates(&self) -> u64 {
        self.lock().updates
    }

    /// Serves one batch of one world: closes the steps these observations
    /// end, updates when every vehicle's share is full, then samples the
    /// next actions.
    pub fn act(&self, batch: &[Observation]) -> Result<Vec<Decision>, PolicyError> {
        let o = &self.options;
        let prepared = batch
            .iter()
            .map(|obs| {
                prepare(obs, o.bev_size, o.reward.v_max).map_err(|why| {
                    PolicyError(format!("vehicle {}: {why}", obs.header.vehicle.as_str()))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let keys: Vec<(String, String)> = batch
            .iter()
            .map(|obs| {
                (
                    obs.header.world.as_str().to_owned(),
                    obs.header.vehicle.as_str().to_owned(),
                )
            })
            .collect();
        let mut st = self.lock();
        let (bev, state) = inputs(&prepared, o.bev_size);
        let before = tch::no_grad(|| st.net.forward_each(&bev, &state));
        let values = floats(&before.value);
        for ((p, key), (obs, value)) in prepared.iter().zip(&keys).zip(batch.iter().zip(&values)) {
            st.close(key, (obs.header.episode, obs.header.step), p, *value, o);
        }
        let generation = st.updates;
        let deadline = Instant::now() + o.wait_timeout;
        loop {
            if st.updates != generation {
                break; // another world's thread ran the update
            }
            if st.all_full(o) {
                st.update(o);
                self.updated.notify_all();
                break;
            }
            // Wait only when every vehicle of this batch's world is full:
            // they share its simulator, so one that still needs steps would
            // wait with the full ones (until the timeout), whether the
            // batcher served them together or one by one. The full ones'
            // extra steps are learnt too.
            if !st.world_full(&keys, o) {
                break; // a share of this world is not full yet
            }
            let now = Instant::now();
            if now >= deadline {
                tracing::warn!(
                    waited_s = o.wait_timeout.as_secs_f64(),
                    "some vehicles sent nothing in time; updating without them"
                );
                st.update(o);
                self.updated.notify_all();
                break;
            }
            st = self
                .updated
                .wait_timeout(st, deadline - now)
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .0;
        }
        // The actions come from the network as it is now: a second forward
        // pass only when an update changed it.
        let out = if st.updates == generation {
            before
        } else {
            tch::no_grad(|| st.net.forward_each(&bev, &state))
        };
        let alpha = floats(&out.dist.alpha);
        let beta = floats(&out.dist.beta);
        let by_mode: Vec<bool> = batch
            .iter()
            .map(|obs| {
                drives_with_mode(
                    o,
                    obs.header.world.as_str(),
                    obs.header.vehicle.as_str(),
                    obs.header.episode,
                )
            })
            .collect();
        let modes = if by_mode.contains(&true) {
            floats(&out.dist.mode())
        } else {
            Vec::new()
        };
        let mut actions = Vec::with_capacity(2 * batch.len());
        for (i, obs) in batch.iter().enumerate() {
            let mut g = SplitMix64::keyed(&[
                o.seed,
                hash(obs.header.world.as_str()),
                hash(obs.header.vehicle.as_str()),
                obs.header.episode,
                obs.header.step,
            ]);
            for d in 0..2 {
                let x = if by_mode[i] {
                    f64::from(modes[2 * i + d])
                } else {
                    g.beta(f64::from(alpha[2 * i + d]), f64::from(beta[2 * i + d]))
                };
                actions.push(x.clamp(1e-4, 1.0 - 1e-4) as f32);
            }
        }
        let action_t = Tensor::from_slice(&actions).view([batch.len() as i64, 2]);
        let log_probs = floats(&out.dist.log_prob(&action_t));
        let values = floats(&out.value);
        let mut decisions = Vec::with_capacity(batch.len());
        for (i, (p, key)) in prepared.into_iter().zip(keys).enumerate() {
            let action = [actions[2 * i], actions[2 * i + 1]];
            let track = st.tracks.entry(key).or_default();
            track.open = Some(Open {
                bev: p.bev,
                state: p.state,
                terms: p.step,
                action,
                expert: batch[i].ground_truth.expert.as_ref().map(|e| {
                    expert_action(e.controls.throttle, e.controls.brake, e.controls.steer)
                }),
                log_prob: log_probs[i],
                value: values[i],
                episode: batch[i].header.episode,
                step: batch[i].header.step,
                by_mode: by_mode[i],
            });
            track.last_seen = Some(Instant::now());
            decisions.push(controls(action).into());
        }
        Ok(decisions)
    }
}

/// A tensor's values, flattened, as f32.
pub(super) fn floats(t: &Tensor) -> Vec<f32> {
    let t = t.to_kind(Kind::Float).contiguous().flatten(0, -1);
    let n = t.numel();
    let mut out = vec![0f32; n];
    t.copy_data(&mut out, n);
    out
}

/// Whether a vehicle drives an episode with its policy's mode instead of
/// samples (`mode_episodes` of them, drawn from the seed, the world, the
/// vehicle and the episode): the action it is evaluated with, so that the
/// imitation term sees the states that driving visits (DAgger's rule for
/// the deterministic policy; sampled actions keep it slower and elsewhere).
pub fn drives_with_mode(o: &LearnerOptions, world: &str, vehicle: &str, episode: u64) -> bool {
    o.mode_episodes > 0.0
        && SplitMix64::keyed(&[o.seed, hash(world), hash(vehicle), episode, MODE_KEY]).uniform()
            < o.mode_episodes
}

/// Keys the mode episodes' draw apart from the action samples ("mode").
const MODE_KEY: u64 = 0x6d6f_6465;

fn hash(s: &str) -> u64 {
    // FNV-1a: stable across runs and platforms (std's hasher is not).
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for b in s.bytes() {
        h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
    }
    h
}

impl State {
    /// Ends the vehicle's open step with what observation `p` says about it.
    fn close(
        &mut self,
        key: &(String, String),
        (episode, step): (u64, u64),
        p: &Prepared,
        value: f32,
        o: &LearnerOptions,
    ) {
        let track = self.tracks.entry(key.clone()).or_default();
        let Some(open) = track.open.take() else {
            return;
        };
        let mut termination = match p.outcome {
            Outcome::Terminated(t) => Some(t),
            Outcome::Truncated => {
                track.cut();
                return; // not learnt from
            }
            Outcome::Continues if (open.episode, open.step + 1) != (episode, step) => {
                // A new episode without the old one's end, or a step that
                // fell back: cut, not learnt from.
                track.cut();
                return;
            }
            Outcome::Continues => None,
        };
        let terms = if open.episode == episode {
            p.step
        } else {
            open.terms
        };
        let still = terms.speed_mps.abs() < 0.1 && terms.hazard_m.is_none();
        track.still_steps = if still { track.still_steps + 1 } else { 0 };
        if termination.is_none() && track.still_steps >= o.blocked_steps {
            termination = Some(Termination::Blocked);
        }
        let steer = 2.0 * open.action[1] - 1.0;
        let reward = o
            .reward
            .reward(&StepState {
                steer,
                previous_steer: track.previous_steer,
                terminated: termination,
                ..terms
            })
            .total;
        tracing::debug!(
            vehicle = key.1,
            episode,
            speed = terms.speed_mps,
            hazard_m = ?terms.hazard_m,
            lateral_m = terms.lateral_m,
            heading_rad = terms.heading_rad,
            steer,
            reward,
            ?termination,
            "step"
        );
        track.previous_steer = steer;
        track.trajectory_return += reward;
        if let Some(t) = termination {
            self.terminations[termination_index(t)] += 1;
            self.deviations += u32::from(t == Termination::Deviation);
            self.finished_returns
                .push(f64::from(track.trajectory_return));
            track.trajectory_return = 0.0;
            track.still_steps = 0;
        }
        track.closed.push(Transition {
            open,
            reward,
            next_value: if termination.is_some() { 0.0 } else { value },
            chain_end: termination.is_some(),
            termination,
        });
        self.total_steps += 1;
    }

    /// Whether every vehicle seen in the worlds of `keys` has its share.
    fn world_full(&self, keys: &[(String, String)], o: &LearnerOptions) -> bool {
        self.tracks
            .iter()
            .filter(|((world, _), _)| keys.iter().any(|(w, _)| w == world))
            .all(|(_, t)| t.closed.len() >= o.steps_per_vehicle)
    }

    fn all_full(&self, o: &LearnerOptions) -> bool {
        self.tracks.len() >= o.vehicles
            && self
                .tracks
                .values()
                .all(|t| t.closed.len() >= o.steps_per_vehicle)
    }
}

/// A [`Policy`] handle on a shared learner, one per world.
pub struct LearnerPolicy(pub std::sync::Arc<Learner>);

impl Policy for LearnerPolicy {
    fn name(&self) -> &str {
        "ppo-learner"
    }

    fn act(&mut self, batch: &[Observation]) -> Result<Vec<Decision>, PolicyError> {
        self.0.act(batch)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actions_map_to_controls_as_roach() {
        let c = controls([1.0, 0.5]);
        assert_eq!((c.throttle, c.brake, c.steer), (1.0, 0.0, 0.0));
        let c = controls([0.25, 0.0]);
        assert_eq!((c.throttle, c.brake, c.steer), (0.0, 0.5, -1.0));
    }

    #[test]
    fn a_cut_ends_the_chain_but_keeps_the_bootstrap() {
        let mut track = Track::default();
        track.cut(); // nothing closed yet: nothing to end
        track.closed.push(Transition {
            open: Open {
                bev: Vec::new(),
                state: [0.0; STATE_DIM],
                terms: StepState::default(),
                action: [0.5; 2],
                expert: None,
                log_prob: 0.0,
                value: 1.0,
                episode: 0,
                step: 7,
                by_mode: false,
            },
            reward: 0.5,
            next_value: 2.0,
            chain_end: false,
            termination: None,
        });
        track.trajectory_return = 3.0;
        track.cut();
        let last = &track.closed[0];
        assert!(
            last.chain_end,
            "the next trajectory's advantage would flow in"
        );
        assert_eq!((last.next_value, last.termination), (2.0, None));
        assert_eq!(track.trajectory_return, 0.0);
    }

    #[test]
    fn names_hash_stably() {
        // FNV-1a of "a" (a published test vector).
        assert_eq!(hash("a"), 0xaf63_dc4c_8601_ec8c);
    }
}
