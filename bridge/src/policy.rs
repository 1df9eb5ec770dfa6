//! The `Policy` trait (batch of observations in, one decision per
//! observation out) and the scripted policies of the conformance kit.

use std::time::Duration;

use detrive_protocol::{
    BirdsEyeView, CameraFrame, Controls, EgoState, Episode, Event, ExpertLabel, Header, Route,
    Speed,
};

/// Everything an agent sees of one vehicle at one step: one message from
/// each sensor its world declared, all with the same episode and step.
#[derive(Debug, Clone, PartialEq)]
pub struct Observation {
    /// World, vehicle, episode, step (of the first sensor message that arrived).
    pub header: Header,
    /// One frame per declared camera, in the order of the world's sensor list.
    /// Its pixels share the buffer they arrived in (with shared memory, one
    /// of the simulator's pool): a policy that keeps a frame past
    /// [`Policy::act`] should copy them (`frame.data.to_vec()`).
    pub cameras: Vec<CameraFrame<'static>>,
    /// The speed message.
    pub speed: Speed,
    /// The route message (command and target point).
    pub route: Route,
    /// Ground truth, only for an agent that asked for it
    /// ([`crate::ServeConfig::ground_truth`]): a learner or an expert, never
    /// an agent under evaluation (a lab's access control denies it these
    /// keys). Empty otherwise.
    pub ground_truth: GroundTruth,
}

/// The ground truth that came with an observation.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GroundTruth {
    /// The bird's-eye view of the same step, when asked for.
    pub bev: Option<BirdsEyeView<'static>>,
    /// The true ego state of the same step, when asked for.
    pub ego: Option<EgoState>,
    /// The expert's label of the same step (its controls, and waypoints if
    /// the simulator rolled it out), when asked for: for a learner that
    /// imitates the expert.
    pub expert: Option<ExpertLabel>,
    /// The vehicle's events since its previous observation, in arrival
    /// order: what happened during the previous step (collisions, red
    /// lights, progress), when asked for.
    pub events: Vec<Event>,
    /// Episode starts and ends since the previous observation (an episode's
    /// end arrives before the next episode's first observation).
    pub episodes: Vec<Episode>,
}

/// What a policy decided for one observation.
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    /// The controls to apply.
    pub controls: Controls,
    /// Predicted waypoints in the ego frame (empty if the policy has none).
    pub waypoints_in_ego_m: Vec<[f32; 2]>,
}

impl From<Controls> for Decision {
    fn from(controls: Controls) -> Self {
        Self {
            controls,
            waypoints_in_ego_m: Vec::new(),
        }
    }
}

/// Why a policy could not decide.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct PolicyError(pub String);

/// A driving policy. The bridge calls [`Policy::act`] on a dedicated thread
/// with every observation that is ready for the same step, so one forward
/// pass serves many vehicles.
///
/// An error, or a result of the wrong length, becomes the fallback action
/// (full brake) for every vehicle of the batch, logged and counted.
pub trait Policy: Send + 'static {
    /// A short name for logs and metrics.
    fn name(&self) -> &str;

    /// One decision per observation, in the same order.
    fn act(&mut self, batch: &[Observation]) -> Result<Vec<Decision>, PolicyError>;

    /// Whether [`Policy::act`] answers in microseconds and never blocks (no
    /// inference, no I/O, no sleep). The bridge then serves the batch on the
    /// Zenoh callback whose sample completes it, which takes the wake-up of
    /// the policy thread off the step ([`crate::ServeConfig::inline_instant`]).
    /// A policy that runs a network must say no: it would hold up the
    /// callback's link for the length of a forward pass.
    fn instant(&self) -> bool {
        false
    }
}

/// The scripted policies of the conformance kit, for testing an adapter
/// without a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ScriptedKind {
    /// The same controls every step.
    Constant,
    /// Controls that encode the step they answer (see [`echo_step_controls`]),
    /// so the simulator can check every applied action.
    EchoStep,
    /// Like echo-step, after sleeping `--slow-ms` per batch.
    Slow,
    /// Fails every batch (the bridge must fall back, log and count).
    Failing,
}

/// The controls the echo-step policy answers to `step`: steer cycles through
/// [-0.99, 0.99] and throttle through [0, 0.99] so that consecutive steps
/// differ; brake is 0.
pub fn echo_step_controls(step: u64) -> Controls {
    Controls {
        steer: ((step % 199) as f32 - 99.0) / 100.0,
        throttle: (step % 100) as f32 / 100.0,
        brake: 0.0,
    }
}

/// A scripted policy.
#[derive(Debug, Clone)]
pub struct Scripted {
    kind: ScriptedKind,
    delay: Duration,
    constant: Controls,
}

impl Scripted {
    /// A scripted policy of `kind`; `delay` is used by [`ScriptedKind::Slow`].
    pub fn new(kind: ScriptedKind, delay: Duration) -> Self {
        Self {
            kind,
            delay,
            constant: Controls {
                steer: 0.0,
                throttle: 0.5,
                brake: 0.0,
            },
        }
    }
}

impl Policy for Scripted {
    fn name(&self) -> &str {
        match self.kind {
            ScriptedKind::Constant => "constant",
            ScriptedKind::EchoStep => "echo-step",
            ScriptedKind::Slow => "slow",
            ScriptedKind::Failing => "failing",
        }
    }

    fn instant(&self) -> bool {
        self.kind != ScriptedKind::Slow
    }

    fn act(&mut self, batch: &[Observation]) -> Result<Vec<Decision>, PolicyError> {
        match self.kind {
            ScriptedKind::Constant => Ok(batch.iter().map(|_| self.constant.into()).collect()),
            ScriptedKind::EchoStep | ScriptedKind::Slow => {
                if self.kind == ScriptedKind::Slow {
                    std::thread::sleep(self.delay);
                }
                Ok(batch
                    .iter()
                    .map(|o| echo_step_controls(o.header.step).into())
                    .collect())
            }
            ScriptedKind::Failing => Err(PolicyError(format!(
                "the failing policy fails on purpose (batch of {})",
                batch.len()
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn echo_step_controls_are_valid_and_distinct_for_neighbours() {
        for step in 0..1_000 {
            let c = echo_step_controls(step);
            assert!((-1.0..=1.0).contains(&c.steer));
            assert!((0.0..=1.0).contains(&c.throttle));
            assert_ne!(c, echo_step_controls(step + 1));
        }
    }
}
