//! The Detrive model in tch, one file per sub-network, parameter paths equal
//! to the PyTorch `state_dict` names so that converted checkpoints load 1:1.
//!
//! Built so far: the planning head ([`planner`]). Perception (DETR-style
//! backbone, transformer, heads), fusion and the three configurations are
//! the agent-model issue's remaining work.

pub mod planner;

use std::path::Path;

use tch::{Tensor, nn};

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
