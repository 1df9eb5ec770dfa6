//! Checkpoints: one safetensors file per model, the config embedded as JSON
//! in the file's metadata (`detrive.config`), every variable (parameters and
//! batch-norm buffers) under its PyTorch name.
//!
//! Loading checks the file against the config both ways: every variable of
//! the model must be in the file with its shape and dtype, and every tensor
//! of the file must be a variable of the model. The Python side
//! (`agent/tools/twin.py`, `agent/tools/convert_pth.py`) reads and writes
//! the same layout with the `safetensors` package.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use safetensors::tensor::{Dtype, SafeTensors, View};
use tch::{Device, Kind, Tensor};

use crate::model::{ConfigError, Model, ModelConfig};

/// Metadata key of the embedded config.
pub const CONFIG_KEY: &str = "detrive.config";
/// Metadata key of the format marker.
pub const FORMAT_KEY: &str = "detrive.format";
/// The format marker's value.
pub const FORMAT: &str = "detrive-checkpoint/1";

/// Why a checkpoint could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    /// Reading or writing the file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The file is not a safetensors file.
    #[error("{path} is not a safetensors file: {reason}")]
    Format {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        reason: String,
    },
    /// A safetensors file that is not the checkpoint asked for (its
    /// metadata or tensors say otherwise).
    #[error("{path}: {reason}")]
    Content {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
    /// The file has no embedded config and none was given.
    #[error("{path} carries no model config; pass one (--config <preset or file>)")]
    NoConfig {
        /// The file.
        path: PathBuf,
    },
    /// The embedded config does not parse.
    #[error("{path}: embedded config: {source}")]
    BadConfig {
        /// The file.
        path: PathBuf,
        /// Why.
        source: serde_json::Error,
    },
    /// The config cannot build a model.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A variable of the model is not in the file.
    #[error("{path}: config {config:?} needs {name} {shape:?}, the file has no such tensor")]
    Missing {
        /// The file.
        path: PathBuf,
        /// The config's name.
        config: String,
        /// The variable.
        name: String,
        /// Its shape in the model.
        shape: Vec<i64>,
    },
    /// A tensor of the file is not a variable of the model.
    #[error("{path}: tensor {name} is not a parameter of config {config:?} (wrong config?)")]
    Unexpected {
        /// The file.
        path: PathBuf,
        /// The config's name.
        config: String,
        /// The tensor.
        name: String,
    },
    /// Shape or dtype differ.
    #[error("{path}: {name} is {got} in the file, config {config:?} needs {expected}")]
    Mismatch {
        /// The file.
        path: PathBuf,
        /// The config's name.
        config: String,
        /// The variable.
        name: String,
        /// What the file has.
        got: String,
        /// What the model has.
        expected: String,
    },
    /// A dtype this format does not carry.
    #[error("{name} has dtype {kind:?}, which checkpoints do not carry")]
    Dtype {
        /// The variable.
        name: String,
        /// Its kind.
        kind: Kind,
    },
}

fn dtype_of(kind: Kind) -> Option<Dtype> {
    match kind {
        Kind::Float => Some(Dtype::F32),
        Kind::Double => Some(Dtype::F64),
        Kind::Half => Some(Dtype::F16),
        Kind::BFloat16 => Some(Dtype::BF16),
        Kind::Int64 => Some(Dtype::I64),
        Kind::Int => Some(Dtype::I32),
        Kind::Uint8 => Some(Dtype::U8),
        _ => None,
    }
}

fn kind_of(dtype: Dtype) -> Option<Kind> {
    [
        Kind::Float,
        Kind::Double,
        Kind::Half,
        Kind::BFloat16,
        Kind::Int64,
        Kind::Int,
        Kind::Uint8,
    ]
    .into_iter()
    .find(|&kind| dtype_of(kind) == Some(dtype))
}

/// A tensor's bytes, owned, in the form `safetensors` serialises.
struct Bytes {
    dtype: Dtype,
    shape: Vec<usize>,
    data: Vec<u8>,
}

impl View for &Bytes {
    fn dtype(&self) -> Dtype {
        self.dtype
    }
    fn shape(&self) -> &[usize] {
        &self.shape
    }
    fn data(&self) -> std::borrow::Cow<'_, [u8]> {
        std::borrow::Cow::Borrowed(&self.data)
    }
    fn data_len(&self) -> usize {
        self.data.len()
    }
}

fn bytes_of(name: &str, tensor: &Tensor) -> Result<Bytes, CheckpointError> {
    let kind = tensor.kind();
    let dtype = dtype_of(kind).ok_or_else(|| CheckpointError::Dtype {
        name: name.to_owned(),
        kind,
    })?;
    let tensor = tensor.to_device(Device::Cpu).contiguous();
    let numel = tensor.numel();
    let mut data = vec![0u8; numel * kind.elt_size_in_bytes()];
    tensor.copy_data_u8(&mut data, numel);
    Ok(Bytes {
        dtype,
        shape: tensor.size().iter().map(|&d| d as usize).collect(),
        data,
    })
}

/// Writes `model` to `path` (through a temporary file, so a crash never
/// leaves a half-written checkpoint), with `extra` metadata beside the config.
pub fn save(model: &Model, path: &Path, extra: &[(&str, String)]) -> Result<(), CheckpointError> {
    let config = serde_json::to_string(model.config()).map_err(|e| CheckpointError::Io {
        path: path.to_owned(),
        source: std::io::Error::other(e),
    })?;
    let mut metadata: HashMap<String, String> = extra
        .iter()
        .map(|(k, v)| ((*k).to_owned(), v.clone()))
        .collect();
    metadata.insert(FORMAT_KEY.into(), FORMAT.into());
    metadata.insert(CONFIG_KEY.into(), config);
    let variables: Vec<(String, Tensor)> = model.var_store().variables().into_iter().collect();
    write_tensors(path, &variables, metadata)
}

/// Writes named tensors and metadata to a safetensors file at `path`
/// (sorted by name; through a temporary file, renamed into place).
pub fn write_tensors(
    path: &Path,
    tensors: &[(String, Tensor)],
    metadata: HashMap<String, String>,
) -> Result<(), CheckpointError> {
    let io = |source| CheckpointError::Io {
        path: path.to_owned(),
        source,
    };
    let mut bytes = tensors
        .iter()
        .map(|(name, tensor)| Ok((name.clone(), bytes_of(name, tensor)?)))
        .collect::<Result<Vec<_>, CheckpointError>>()?;
    bytes.sort_by(|a, b| a.0.cmp(&b.0));
    let serialised =
        safetensors::tensor::serialize(bytes.iter().map(|(n, b)| (n.as_str(), b)), &Some(metadata))
            .map_err(|e| io(std::io::Error::other(e.to_string())))?;
    let partial = path.with_extension("safetensors.partial");
    std::fs::write(&partial, serialised).map_err(io)?;
    std::fs::rename(&partial, path).map_err(io)
}

fn read_file(path: &Path) -> Result<Vec<u8>, CheckpointError> {
    std::fs::read(path).map_err(|source| CheckpointError::Io {
        path: path.to_owned(),
        source,
    })
}

fn format_error(path: &Path) -> impl Fn(safetensors::SafeTensorError) -> CheckpointError + '_ {
    move |e| CheckpointError::Format {
        path: path.to_owned(),
        reason: format!("{e:?}"),
    }
}

/// A safetensors file's tensors by name, and its metadata.
pub type TensorFile = (HashMap<String, Tensor>, HashMap<String, String>);

/// Every tensor of a safetensors file (on the CPU) and its metadata.
pub fn read_tensors(path: &Path) -> Result<TensorFile, CheckpointError> {
    let buffer = read_file(path)?;
    let (_, metadata) = SafeTensors::read_metadata(&buffer).map_err(format_error(path))?;
    let metadata = metadata.metadata().clone().unwrap_or_default();
    let file = SafeTensors::deserialize(&buffer).map_err(format_error(path))?;
    let mut tensors = HashMap::new();
    for (name, view) in file.tensors() {
        let kind = kind_of(view.dtype()).ok_or_else(|| CheckpointError::Format {
            path: path.to_owned(),
            reason: format!("tensor {name} has dtype {:?}", view.dtype()),
        })?;
        let shape: Vec<i64> = view.shape().iter().map(|&d| d as i64).collect();
        tensors.insert(name, Tensor::from_data_size(view.data(), &shape, kind));
    }
    Ok((tensors, metadata))
}

/// The metadata of a checkpoint (config and extras), without its tensors.
pub fn read_metadata(path: &Path) -> Result<HashMap<String, String>, CheckpointError> {
    let buffer = read_file(path)?;
    let (_, metadata) = SafeTensors::read_metadata(&buffer).map_err(format_error(path))?;
    Ok(metadata.metadata().clone().unwrap_or_default())
}

/// Loads a checkpoint onto `device`. `config` overrides the embedded one
/// (needed for files without it, such as converted ones written elsewhere).
pub fn load(
    path: &Path,
    device: Device,
    config: Option<ModelConfig>,
) -> Result<Model, CheckpointError> {
    let buffer = read_file(path)?;
    let format = &format_error(path);
    let (_, metadata) = SafeTensors::read_metadata(&buffer).map_err(format)?;
    let config = match config {
        Some(config) => config,
        None => {
            let json = metadata
                .metadata()
                .as_ref()
                .and_then(|m| m.get(CONFIG_KEY))
                .ok_or_else(|| CheckpointError::NoConfig {
                    path: path.to_owned(),
                })?;
            serde_json::from_str(json).map_err(|source| CheckpointError::BadConfig {
                path: path.to_owned(),
                source,
            })?
        }
    };
    let name = config.name.clone();
    let model = Model::new(config, device)?;
    let file = SafeTensors::deserialize(&buffer).map_err(format)?;
    let mut variables = model.var_store().variables();
    for tensor_name in file.names() {
        if !variables.contains_key(tensor_name) {
            return Err(CheckpointError::Unexpected {
                path: path.to_owned(),
                config: name,
                name: tensor_name.clone(),
            });
        }
    }
    let _guard = tch::no_grad_guard();
    let mut names: Vec<String> = variables.keys().cloned().collect();
    names.sort();
    for var_name in names {
        let Some(var) = variables.get_mut(&var_name) else {
            continue;
        };
        let view = file
            .tensor(&var_name)
            .map_err(|_| CheckpointError::Missing {
                path: path.to_owned(),
                config: name.clone(),
                name: var_name.clone(),
                shape: var.size(),
            })?;
        let shape: Vec<i64> = view.shape().iter().map(|&d| d as i64).collect();
        let kind = kind_of(view.dtype());
        if shape != var.size() || kind != Some(var.kind()) {
            return Err(CheckpointError::Mismatch {
                path: path.to_owned(),
                config: name,
                name: var_name,
                got: format!("{:?} {:?}", view.dtype(), shape),
                expected: format!("{:?} {:?}", var.kind(), var.size()),
            });
        }
        let data = Tensor::from_data_size(view.data(), &shape, var.kind());
        var.copy_(&data);
    }
    Ok(model)
}
