//! The RL expert's checkpoint format (network, Adam's moments, options and
//! log in one safetensors file) and the trained expert as a driving policy.

use std::path::Path;

use detrive_bridge::{Decision, Observation, Policy, PolicyError};
use tch::Tensor;
use tch::nn::VarStore;

use super::beta::Beta;
use super::learner::{Learner, LearnerOptions, LearnerView, controls, floats};
use super::net::RoachPolicy;
use super::observe::{inputs, prepare};
use crate::model::checkpoint::{self, CheckpointError};

/// Metadata keys of an expert checkpoint.
pub const FORMAT_VALUE: &str = "detrive-expert/1";
pub(super) const ADAM_T_KEY: &str = "detrive.expert.adam_t";
pub(super) const LOG_KEY: &str = "detrive.expert.log";
const OPTIONS_KEY: &str = "detrive.expert.options";
const CONFIG_KEY: &str = "detrive.expert.config";

impl LearnerView<'_> {
    /// Writes the network, the optimiser's moments, the options and the
    /// log to `path` (atomically).
    pub fn save(&self, path: &Path) -> Result<(), CheckpointError> {
        let mut tensors: Vec<(String, Tensor)> = self
            .vs
            .variables()
            .into_iter()
            .map(|(name, t)| (format!("net/{name}"), t))
            .collect();
        tensors.extend(self.adam.state());
        let json = |r: serde_json::Result<String>| {
            r.map_err(|e| CheckpointError::Content {
                path: path.to_owned(),
                reason: e.to_string(),
            })
        };
        let metadata = [
            (checkpoint::FORMAT_KEY.to_owned(), FORMAT_VALUE.to_owned()),
            (ADAM_T_KEY.to_owned(), self.adam.t.to_string()),
            (LOG_KEY.to_owned(), json(serde_json::to_string(self.log))?),
            (
                OPTIONS_KEY.to_owned(),
                json(serde_json::to_string(self.options))?,
            ),
            (
                CONFIG_KEY.to_owned(),
                json(serde_json::to_string(&self.config))?,
            ),
        ]
        .into_iter()
        .collect();
        checkpoint::write_tensors(path, &tensors, metadata)
    }
}

/// Writes the network of the expert checkpoint `from` to `to`, with its
/// options, config and training log but without the optimiser's moments
/// (a third of the size): what `eval --policy` and `expert collect` load,
/// not what `expert train --resume` continues from. Returns the tensors
/// written.
pub fn export(from: &Path, to: &Path) -> Result<usize, CheckpointError> {
    read_options(from)?;
    let (tensors, mut metadata) = checkpoint::read_tensors(from)?;
    metadata.remove(ADAM_T_KEY);
    let mut network: Vec<(String, Tensor)> = tensors
        .into_iter()
        .filter(|(name, _)| name.starts_with("net/"))
        .collect();
    network.sort_by(|a, b| a.0.cmp(&b.0));
    checkpoint::write_tensors(to, &network, metadata)?;
    Ok(network.len())
}

/// The options a checkpoint was trained with.
pub fn read_options(path: &Path) -> Result<LearnerOptions, CheckpointError> {
    let metadata = checkpoint::read_metadata(path)?;
    let bad = |reason: String| CheckpointError::Content {
        path: path.to_owned(),
        reason,
    };
    if metadata.get(checkpoint::FORMAT_KEY).map(String::as_str) != Some(FORMAT_VALUE) {
        return Err(bad(format!("not an expert checkpoint ({FORMAT_VALUE})")));
    }
    let text = metadata
        .get(OPTIONS_KEY)
        .ok_or_else(|| bad(format!("no {OPTIONS_KEY}")))?;
    serde_json::from_str(text).map_err(|e| bad(format!("{OPTIONS_KEY}: {e}")))
}

/// Which point of its action distribution the trained expert drives with
/// (it never samples).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ExpertAction {
    /// The Beta distributions' modes, as Roach drives: a skewed
    /// distribution's mean lies nearer the middle than its peak, so a full
    /// steering lock or a full brake comes out softer.
    #[default]
    Mode,
    /// The Beta distributions' means (this project's rule until the modes).
    Mean,
}

impl ExpertAction {
    /// The action of `dist`, in [0, 1] per dimension.
    pub fn of(self, dist: &Beta) -> Tensor {
        match self {
            Self::Mode => dist.mode(),
            Self::Mean => dist.mean(),
        }
    }
}

/// The trained expert as a driving policy: a deterministic point of its
/// Beta distributions ([`ExpertAction`]), from the ground truth.
pub struct ExpertPolicy {
    net: RoachPolicy,
    _vs: VarStore,
    options: LearnerOptions,
    action: ExpertAction,
}

impl ExpertPolicy {
    /// Loads an expert checkpoint; it drives with its modes.
    pub fn load(path: &Path) -> Result<Self, CheckpointError> {
        let options = read_options(path)?;
        let (net, vs) = Learner::from_weights(options.clone(), path)?.into_network();
        Ok(Self {
            net,
            _vs: vs,
            options,
            action: ExpertAction::default(),
        })
    }

    /// The same expert driving with `action`.
    pub fn with_action(self, action: ExpertAction) -> Self {
        Self { action, ..self }
    }
}

impl Policy for ExpertPolicy {
    fn name(&self) -> &str {
        "rl-expert"
    }

    fn act(&mut self, batch: &[Observation]) -> Result<Vec<Decision>, PolicyError> {
        let prepared = batch
            .iter()
            .map(|obs| {
                prepare(obs, self.options.bev_size, self.options.reward.v_max).map_err(PolicyError)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let (bev, state) = inputs(&prepared, self.options.bev_size);
        let (out, action) = tch::no_grad(|| {
            let out = self.net.forward_each(&bev, &state);
            let action = self.action.of(&out.dist);
            (out, action)
        });
        if tracing::enabled!(tracing::Level::DEBUG) {
            let (alpha, beta) = (floats(&out.dist.alpha), floats(&out.dist.beta));
            for (i, obs) in batch.iter().enumerate() {
                tracing::debug!(
                    vehicle = obs.header.vehicle.as_str(),
                    step = obs.header.step,
                    state = ?prepared[i].state,
                    acceleration = ?(alpha[2 * i], beta[2 * i]),
                    steer = ?(alpha[2 * i + 1], beta[2 * i + 1]),
                    "the expert's Beta distributions"
                );
            }
        }
        Ok(floats(&action)
            .chunks(2)
            .map(|a| controls([a[0], a[1]]).into())
            .collect())
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::rl::adam::Adam;
    use crate::rl::net::RoachConfig;

    #[test]
    fn an_export_holds_the_network_and_cannot_resume_training() {
        let dir = std::env::temp_dir().join(format!("detrive-export-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (full, small) = (dir.join("full.safetensors"), dir.join("small.safetensors"));
        let options = LearnerOptions::default();
        let vs = VarStore::new(tch::Device::Cpu);
        let config = RoachConfig {
            bev_size: i64::from(options.bev_size),
            ..RoachConfig::roach()
        };
        let net = RoachPolicy::new(&vs.root(), config);
        let adam = Adam::new(vs.variables().into_iter().collect(), 1e-3, None);
        let view = LearnerView {
            vs: &vs,
            adam: &adam,
            log: &[],
            options: &options,
            config: net.config(),
        };
        view.save(&full).unwrap();
        let tensors = export(&full, &small).unwrap();
        assert_eq!(tensors, vs.variables().len());
        let (size, full_size) = (
            std::fs::metadata(&small).unwrap().len(),
            std::fs::metadata(&full).unwrap().len(),
        );
        assert!(size * 5 < full_size * 2, "{size} of {full_size} bytes");

        // It drives with the same weights; training resumes from the full file only.
        let (_, loaded) = Learner::from_weights(read_options(&small).unwrap(), &small)
            .unwrap()
            .into_network();
        let loaded = loaded.variables();
        for (name, var) in vs.variables() {
            assert!(loaded[&name].equal(&var), "{name} differs");
        }
        assert!(Learner::resume(options.clone(), &full).is_ok());
        let refused = Learner::resume(options, &small).err().unwrap().to_string();
        assert!(refused.contains("training cannot resume"), "{refused}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
