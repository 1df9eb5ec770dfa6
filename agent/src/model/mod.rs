//! The Detrive model in tch, one file per sub-network, parameter paths equal
//! to the PyTorch `state_dict` names so that converted checkpoints load 1:1.
//!
//! * [`config`]: every hyper-parameter, five presets (`paper`, `released-i`,
//!   `released-ii`, `compact`, `cilrs`);
//! * [`resnet`], [`transformer`], [`detr`]: the perception module;
//! * [`detrive`]: fusion, measurements and the [`planner`] (GRU waypoints);
//! * [`cilrs`]: the classification baseline;
//! * [`checkpoint`]: safetensors files with the config embedded;
//! * [`loss`]: the imitation losses and DETR's set loss, with the
//!   Hungarian [`matcher`].
//!
//! [`Model`] ties them together: one forward pass for a batch of
//! [`Inputs`], in training or inference mode.

pub mod checkpoint;
pub mod cilrs;
pub mod config;
pub mod detr;
pub mod detrive;
pub mod loss;
pub mod matcher;
pub mod planner;
pub mod resnet;
pub mod transformer;

use std::path::Path;

use tch::{Device, Kind, Tensor, nn};

pub use config::{Architecture, ConfigError, ModelConfig, Normalisation};

/// The six navigation commands of the protocol, in its order (the index of
/// the one-hot and of the CILRS branch is `NavCommand as i64`).
pub const COMMANDS: i64 = 6;

/// Object classes of the protocol's ground truth (`ObjectClass`, in order),
/// the class count of the models this project trains.
pub const OBJECT_CLASSES: i64 = 6;

/// One batch of network inputs.
#[derive(Debug)]
pub struct Inputs {
    /// RGB images as floats in 0..255, [b, 3, h, w] at the config's size.
    pub images: Tensor,
    /// Speed, m/s: `[b]`.
    pub speed_mps: Tensor,
    /// Navigation command index (`NavCommand as i64`): `[b]`, int64.
    pub command: Tensor,
    /// Target point in the reference frame (x right, y backwards), m: [b, 2].
    pub target_point: Tensor,
}

/// What one forward pass predicts.
#[derive(Debug)]
pub enum Outputs {
    /// A Detrive model's waypoints and detections.
    Detrive {
        /// Waypoints in the reference frame: [b, n, 2].
        waypoints: Tensor,
        /// The perception module's detections.
        detections: detr::Detections,
    },
    /// CILRS's controls and speed.
    Cilrs(cilrs::CilrsOutput),
}

#[derive(Debug)]
enum Net {
    Detrive(Box<detrive::DetriveNet>),
    Cilrs(Box<cilrs::CilrsNet>),
}

/// A model: its config, its variables and the network built on them.
#[derive(Debug)]
pub struct Model {
    config: ModelConfig,
    vs: nn::VarStore,
    net: Net,
}

impl Model {
    /// Builds a freshly initialised model.
    pub fn new(config: ModelConfig, device: Device) -> Result<Self, ConfigError> {
        config.validate()?;
        let vs = nn::VarStore::new(device);
        let root = vs.root();
        let net = match &config.architecture {
            Architecture::Detrive {
                detr,
                fusion,
                planner,
                ..
            } => Net::Detrive(Box::new(detrive::DetriveNet::new(
                &root, &config, detr, fusion, planner,
            ))),
            Architecture::Cilrs(cilrs) => {
                Net::Cilrs(Box::new(cilrs::CilrsNet::new(&root, &config, cilrs)))
            }
        };
        Ok(Self { config, vs, net })
    }

    /// The configuration the model was built from.
    pub fn config(&self) -> &ModelConfig {
        &self.config
    }

    /// The variables (parameters and buffers), for optimisers and checkpoints.
    pub fn var_store(&self) -> &nn::VarStore {
        &self.vs
    }

    /// Mutable variables, for loading.
    pub fn var_store_mut(&mut self) -> &mut nn::VarStore {
        &mut self.vs
    }

    /// The device the variables live on.
    pub fn device(&self) -> Device {
        self.vs.device()
    }

    /// Trainable parameters (buffers excluded).
    pub fn parameter_count(&self) -> i64 {
        self.vs
            .trainable_variables()
            .iter()
            .map(Tensor::numel)
            .map(|n| n as i64)
            .sum()
    }

    /// Images in 0..255 -> the network's normalisation.
    pub fn normalise(&self, images: &Tensor) -> Tensor {
        let device = images.device();
        let mean = Tensor::from_slice(&[0.485f32, 0.456, 0.406])
            .to(device)
            .view([1, 3, 1, 1]);
        let std = Tensor::from_slice(&[0.229f32, 0.224, 0.225])
            .to(device)
            .view([1, 3, 1, 1]);
        match self.config.image.normalisation {
            Normalisation::Imagenet => (images / 255.0 - mean) / std,
            Normalisation::ImagenetOn255 => (images - mean) / std,
        }
    }

    /// Folds the backbone's batch norms into its convolutions (channels-last
    /// weights) for a model that is only evaluated from here on, as a
    /// policy serving it: the evaluation-mode forward is faster and agrees
    /// with the unfolded one to float rounding. The variables are left as
    /// they are (a checkpoint saved later is the unfolded model), but later
    /// changes to them do not reach the evaluation-mode forward, and a
    /// training-mode forward panics.
    pub fn fold_batch_norms(&mut self) {
        match &mut self.net {
            Net::Detrive(net) => net.fold_batch_norms(),
            Net::Cilrs(net) => net.fold_batch_norms(),
        }
    }

    /// One forward pass. `train` turns dropout and batch-norm statistics on.
    pub fn forward(&self, inputs: &Inputs, train: bool) -> Outputs {
        let images = self.normalise(&inputs.images.to_kind(Kind::Float));
        match &self.net {
            Net::Detrive(net) => {
                let (waypoints, detections) = net.forward(&images, inputs, train);
                Outputs::Detrive {
                    waypoints,
                    detections,
                }
            }
            Net::Cilrs(net) => Outputs::Cilrs(net.forward(&images, inputs, train)),
        }
    }
}

/// Why weights could not be loaded into a VarStore.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be read.
    #[error("reading {path}: {source}")]
    Read {
        /// The file.
        path: String,
        /// Why.
        source: tch::TchError,
    },
    /// A parameter of the model has no tensor in the file.
    #[error("{path} has no tensor for parameter {name}")]
    Missing {
        /// The file.
        path: String,
        /// The parameter.
        name: String,
    },
    /// A tensor has another shape than the parameter.
    #[error("{path}: {name} has shape {got:?}, the model needs {expected:?}")]
    Shape {
        /// The file.
        path: String,
        /// The parameter.
        name: String,
        /// Shape in the file.
        got: Vec<i64>,
        /// Shape of the parameter.
        expected: Vec<i64>,
    },
}

/// Copies the tensors of an `.npz` file into the variables of `vs` with the
/// same names; every variable must be present with its shape. Tensors the
/// model does not have are ignored (the file may hold inputs too).
pub fn load_npz(vs: &nn::VarStore, path: &Path) -> Result<(), LoadError> {
    let shown = path.display().to_string();
    let tensors: std::collections::HashMap<String, Tensor> = Tensor::read_npz(path)
        .map_err(|source| LoadError::Read {
            path: shown.clone(),
            source,
        })?
        .into_iter()
        .collect();
    let _guard = tch::no_grad_guard();
    for (name, mut var) in vs.variables() {
        let tensor = tensors.get(&name).ok_or_else(|| LoadError::Missing {
            path: shown.clone(),
            name: name.clone(),
        })?;
        if tensor.size() != var.size() {
            return Err(LoadError::Shape {
                path: shown.clone(),
                name,
                got: tensor.size(),
                expected: var.size(),
            });
        }
        var.copy_(tensor);
    }
    Ok(())
}
