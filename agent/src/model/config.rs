//! The model's configuration: one serde struct tree, five presets.
//!
//! Every hyper-parameter of the network is here, not in the modules that
//! build it. The presets are written to `agent/configs/<name>.json`, which a
//! test keeps equal to [`ModelConfig::preset`] and which the Python twin
//! and the checkpoint converter read.

use serde::{Deserialize, Serialize};

use crate::control::ControlConfig;
use crate::model::planner::PlannerConfig;

/// A whole agent model: architecture, input and control.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelConfig {
    /// The preset this configuration came from, or a name of the user's.
    pub name: String,
    /// Camera input: size and normalisation.
    pub image: ImageConfig,
    /// The image backbone.
    pub backbone: BackboneConfig,
    /// What is built on the backbone.
    pub architecture: Architecture,
}

/// What the network is, on top of its backbone.
// A config is built once per model; the variants' size difference costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Architecture {
    /// DETR-style detection, feature fusion, GRU waypoints, PID control.
    Detrive {
        /// The DETR perception module.
        detr: DetrConfig,
        /// How detections become one feature vector.
        fusion: FusionConfig,
        /// The GRU waypoint head.
        planner: PlannerConfig,
        /// Waypoints to controls.
        control: ControlConfig,
    },
    /// The classification baseline: pooled backbone features, a speed
    /// encoder, one control branch per navigation command.
    Cilrs(CilrsConfig),
}

/// Camera input of the network.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImageConfig {
    /// Network input height, pixels; frames of another size are resized (bilinear).
    pub height: i64,
    /// Network input width, pixels.
    pub width: i64,
    /// How pixel values are normalised.
    pub normalisation: Normalisation,
}

/// Pixel normalisation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Normalisation {
    /// Pixels scaled to [0, 1], then ImageNet mean and std (torchvision's convention).
    Imagenet,
    /// The released code's convention: ImageNet mean and std applied to
    /// 0..255 values (no division by 255), kept for weight compatibility.
    #[serde(rename = "imagenet_on_255")]
    ImagenetOn255,
}

/// A torchvision-layout ResNet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BackboneConfig {
    /// 18, 34 or 50.
    pub depth: u32,
    /// Channels of the stem and of the first stage (64 in torchvision);
    /// every stage doubles it.
    pub base_width: i64,
}

impl BackboneConfig {
    /// Blocks per stage and whether the blocks are bottlenecks.
    pub fn stages(&self) -> Option<([usize; 4], bool)> {
        match self.depth {
            18 => Some(([2, 2, 2, 2], false)),
            34 => Some(([3, 4, 6, 3], false)),
            50 => Some(([3, 4, 6, 3], true)),
            _ => None,
        }
    }

    /// Channels of the last stage's output (2048 for ResNet-50).
    pub fn out_channels(&self) -> i64 {
        let bottleneck = self.stages().is_some_and(|(_, b)| b);
        self.base_width * 8 * if bottleneck { 4 } else { 1 }
    }
}

/// The DETR perception module.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DetrConfig {
    /// Transformer width (the 1x1 projection of the backbone output).
    pub d_model: i64,
    /// Attention heads.
    pub heads: i64,
    /// Encoder layers.
    pub encoder_layers: usize,
    /// Decoder layers.
    pub decoder_layers: usize,
    /// Feed-forward width.
    pub feedforward_dim: i64,
    /// Dropout in attention and feed-forward (training only).
    pub dropout: f64,
    /// Learned object queries.
    pub queries: i64,
    /// Object classes; the class head has one more output, "no object".
    pub classes: i64,
    /// Where positions enter the transformer.
    pub positional: Positional,
    /// The box regression head.
    pub box_head: BoxHead,
}

/// Positional encoding of the image features.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Positional {
    /// DETR: a fixed sine encoding added to queries and keys in every
    /// attention layer; the decoder starts from zeros with the object
    /// queries as its positions.
    Sine,
    /// The released code: learned row and column embeddings added once at
    /// the input as `pos + feature_scale * features`; the object queries are
    /// the decoder's input.
    Learned {
        /// Rows of the row embedding (at least the feature map's height).
        rows: i64,
        /// Rows of the column embedding (at least the feature map's width).
        cols: i64,
        /// Scale of the features against the embedding (0.1 in the release).
        feature_scale: f64,
    },
}

/// The box head.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoxHead {
    /// One linear layer (the release, DETR's demo model).
    Linear,
    /// DETR's three-layer MLP.
    Mlp,
}

/// How the detections and backbone features become one vector.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FusionConfig {
    /// The per-query label feature.
    pub labels: LabelFeature,
    /// Order of the flattened [b, 5N] detection vector.
    pub layout: DetectionLayout,
    /// The residual path: each transformer input channel pooled over the
    /// feature map by a learned linear map (`linear_map`), concatenated.
    pub residual: bool,
    /// Speed and the navigation command's one-hot through an MLP, added to
    /// the fused vector.
    pub measurements: Option<i64>,
    /// Width of the fused vector (the planner's input).
    pub out_dim: i64,
}

/// The label feature of one query.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LabelFeature {
    /// The index of the most likely class (no-object excluded), as a float:
    /// the release and the paper. It carries no gradient.
    Argmax,
    /// One minus the no-object probability: differentiable, so the
    /// waypoint loss also trains the class head.
    Objectness,
}

/// Order of the detection vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DetectionLayout {
    /// All N labels, then all N boxes (the release).
    Blocks,
    /// Label and box of each query together, [b, N, 5] flattened (the paper).
    PerQuery,
}

/// The CILRS baseline's heads.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CilrsConfig {
    /// Width of the speed encoder.
    pub speed_dim: i64,
    /// Width of the joint layer and of each branch's hidden layers.
    pub hidden_dim: i64,
    /// Dropout in the branches (training only).
    pub dropout: f64,
}

/// Why a configuration cannot build a model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// There is no preset of that name.
    #[error("no model preset named {name:?}; the presets are {}", ModelConfig::PRESETS.join(", "))]
    UnknownPreset {
        /// The name asked for.
        name: String,
    },
    /// A field has a value the model cannot be built with.
    #[error("model config {name:?}: {field} {problem}")]
    Invalid {
        /// The config's name.
        name: String,
        /// The field.
        field: &'static str,
        /// What is wrong with it.
        problem: String,
    },
}

const IMAGE_256: ImageConfig = ImageConfig {
    height: 256,
    width: 256,
    normalisation: Normalisation::Imagenet,
};

const COMPACT_IMAGE: ImageConfig = ImageConfig {
    height: 128,
    width: 128,
    normalisation: Normalisation::Imagenet,
};

const RESNET_50: BackboneConfig = BackboneConfig {
    depth: 50,
    base_width: 64,
};

/// DETR's own sizes, shared by the paper and the release.
const DETR_BASE: DetrConfig = DetrConfig {
    d_model: 256,
    heads: 8,
    encoder_layers: 6,
    decoder_layers: 6,
    feedforward_dim: 2048,
    dropout: 0.1,
    queries: 100,
    classes: crate::model::OBJECT_CLASSES,
    positional: Positional::Sine,
    box_head: BoxHead::Mlp,
};

const COMPACT_BACKBONE: BackboneConfig = BackboneConfig {
    depth: 18,
    base_width: 32,
};

impl ModelConfig {
    /// The names [`ModelConfig::preset`] knows.
    pub const PRESETS: [&'static str; 5] =
        ["paper", "released-i", "released-ii", "compact", "cilrs"];

    /// A preset by name (`released` is `released-ii`, the paper's final model).
    pub fn preset(name: &str) -> Result<Self, ConfigError> {
        match name {
            "paper" => Ok(Self::paper()),
            "released-i" => Ok(Self::released(false)),
            "released" | "released-ii" => Ok(Self::released(true)),
            "compact" => Ok(Self::compact()),
            "cilrs" => Ok(Self::cilrs()),
            _ => Err(ConfigError::UnknownPreset {
                name: name.to_owned(),
            }),
        }
    }

    /// The paper's model: ResNet-50 at 256x256, DETR with sine encodings in
    /// every attention layer, 6 + 6 layers, 100 queries, a three-layer box
    /// MLP, per-query fusion with the residual path and the measurement MLP.
    pub fn paper() -> Self {
        Self {
            name: "paper".into(),
            image: IMAGE_256,
            backbone: RESNET_50,
            architecture: Architecture::Detrive {
                detr: DETR_BASE,
                fusion: FusionConfig {
                    labels: LabelFeature::Argmax,
                    layout: DetectionLayout::PerQuery,
                    residual: true,
                    measurements: Some(128),
                    out_dim: 512,
                },
                planner: PlannerConfig::RELEASED,
                control: ControlConfig::PAPER,
            },
        }
    }

    /// The public code: Detrive-I (`residual: false`) or Detrive-II with
    /// the residual path. Parameter names equal its `state_dict`.
    pub fn released(residual: bool) -> Self {
        Self {
            name: if residual {
                "released-ii"
            } else {
                "released-i"
            }
            .into(),
            image: ImageConfig {
                normalisation: Normalisation::ImagenetOn255,
                ..IMAGE_256
            },
            backbone: RESNET_50,
            architecture: Architecture::Detrive {
                detr: DetrConfig {
                    // COCO's 91 ids: the release starts from DETR's demo weights.
                    classes: 91,
                    positional: Positional::Learned {
                        rows: 50,
                        cols: 50,
                        feature_scale: 0.1,
                    },
                    box_head: BoxHead::Linear,
                    ..DETR_BASE
                },
                fusion: FusionConfig {
                    labels: LabelFeature::Argmax,
                    layout: DetectionLayout::Blocks,
                    residual,
                    measurements: None,
                    out_dim: 512,
                },
                planner: PlannerConfig::RELEASED,
                control: ControlConfig::RELEASED,
            },
        }
    }

    /// The model this project trains and ships: the paper's structure sized
    /// for two CPU cores (ResNet-18 at half width, 128x128, 2 + 2 layers,
    /// d 128, 16 queries).
    pub fn compact() -> Self {
        Self {
            name: "compact".into(),
            image: COMPACT_IMAGE,
            backbone: COMPACT_BACKBONE,
            architecture: Architecture::Detrive {
                detr: DetrConfig {
                    d_model: 128,
                    heads: 4,
                    encoder_layers: 2,
                    decoder_layers: 2,
                    feedforward_dim: 512,
                    queries: 16,
                    ..DETR_BASE
                },
                fusion: FusionConfig {
                    labels: LabelFeature::Objectness,
                    layout: DetectionLayout::PerQuery,
                    residual: true,
                    measurements: Some(64),
                    out_dim: 256,
                },
                planner: PlannerConfig {
                    input_dim: 256,
                    join_dims: [256, 128, 64],
                    waypoints: 4,
                },
                control: ControlConfig::PAPER,
            },
        }
    }

    /// The classification baseline on the compact backbone, so that the
    /// comparison with `compact` differs only in the perception.
    pub fn cilrs() -> Self {
        Self {
            name: "cilrs".into(),
            image: COMPACT_IMAGE,
            backbone: COMPACT_BACKBONE,
            architecture: Architecture::Cilrs(CilrsConfig {
                speed_dim: 128,
                hidden_dim: 256,
                dropout: 0.5,
            }),
        }
    }

    /// Height and width of the backbone's output map (stride 32).
    pub fn feature_map(&self) -> (i64, i64) {
        ((self.image.height + 31) / 32, (self.image.width + 31) / 32)
    }

    /// Checks everything the builders assume.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let invalid = |field: &'static str, problem: String| ConfigError::Invalid {
            name: self.name.clone(),
            field,
            problem,
        };
        if self.image.height < 32 || self.image.width < 32 {
            return Err(invalid(
                "image",
                format!(
                    "is {}x{}; the backbone needs at least 32x32",
                    self.image.width, self.image.height
                ),
            ));
        }
        if self.backbone.stages().is_none() {
            return Err(invalid(
                "backbone.depth",
                format!("is {}; supported: 18, 34, 50", self.backbone.depth),
            ));
        }
        if self.backbone.base_width < 1 {
            return Err(invalid("backbone.base_width", "must be positive".into()));
        }
        let Architecture::Detrive {
            detr,
            fusion,
            planner,
            ..
        } = &self.architecture
        else {
            return Ok(());
        };
        if detr.d_model < 2 || detr.d_model % detr.heads.max(1) != 0 || detr.heads < 1 {
            return Err(invalid(
                "detr.d_model",
                format!("{} is not a multiple of {} heads", detr.d_model, detr.heads),
            ));
        }
        if matches!(detr.positional, Positional::Sine) && detr.d_model % 4 != 0 {
            return Err(invalid(
                "detr.d_model",
                "must be a multiple of 4 for the sine encoding".into(),
            ));
        }
        if let Positional::Learned { rows, cols, .. } = detr.positional {
            let (h, w) = self.feature_map();
            if rows < h || cols < w || detr.d_model % 2 != 0 {
                return Err(invalid(
                    "detr.positional",
                    format!("{rows}x{cols} embeddings cannot cover a {h}x{w} feature map"),
                ));
            }
        }
        if detr.queries < 1 || detr.classes < 1 {
            return Err(invalid(
                "detr",
                "needs at least one query and one class".into(),
            ));
        }
        if planner.input_dim != fusion.out_dim {
            return Err(invalid(
                "planner.input_dim",
                format!(
                    "is {}, the fusion produces {}",
                    planner.input_dim, fusion.out_dim
                ),
            ));
        }
        Ok(())
    }

    /// The Detrive parts, if this is a Detrive model.
    pub fn detrive(&self) -> Option<(&DetrConfig, &FusionConfig, &PlannerConfig, &ControlConfig)> {
        match &self.architecture {
            Architecture::Detrive {
                detr,
                fusion,
                planner,
                control,
            } => Some((detr, fusion, planner, control)),
            Architecture::Cilrs(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_is_valid_and_round_trips_through_json() {
        for name in ModelConfig::PRESETS {
            let config = ModelConfig::preset(name).unwrap();
            config.validate().unwrap();
            let json = serde_json::to_string(&config).unwrap();
            assert_eq!(serde_json::from_str::<ModelConfig>(&json).unwrap(), config);
        }
    }

    #[test]
    fn unknown_fields_and_presets_are_refused() {
        let mut json = serde_json::to_value(ModelConfig::compact()).unwrap();
        json["image"]["colour"] = serde_json::json!(true);
        let err = serde_json::from_value::<ModelConfig>(json).unwrap_err();
        assert!(err.to_string().contains("colour"), "{err}");
        let err = ModelConfig::preset("huge").unwrap_err();
        assert!(err.to_string().contains("compact"), "{err}");
    }

    #[test]
    fn invalid_sizes_are_named() {
        let mut config = ModelConfig::compact();
        config.backbone.depth = 101;
        assert!(config.validate().unwrap_err().to_string().contains("101"));
        let mut config = ModelConfig::released(true);
        config.image.width = 2048;
        let err = config.validate().unwrap_err().to_string();
        assert!(err.contains("positional"), "{err}");
    }
}
