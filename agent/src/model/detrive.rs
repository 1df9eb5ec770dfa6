//! The Detrive network: perception (`image_encoder.features`), the fusion of
//! detections and backbone features (`image_encoder.linear_map`,
//! `image_encoder.linear`), the optional measurement MLP (`measurements`),
//! and the planning head (`join`, `decoder`, `output`).

use tch::{Kind, Tensor, nn, nn::Module};

use crate::model::config::{DetectionLayout, DetrConfig, FusionConfig, LabelFeature};
use crate::model::detr::{Detections, Detr};
use crate::model::planner::{Planner, PlannerConfig};
use crate::model::{COMMANDS, Inputs};

/// `image_encoder`: detections and backbone features to one vector.
#[derive(Debug)]
struct ImageEncoder {
    features: Detr,
    linear_map: Option<nn::Linear>,
    linear: nn::Linear,
    fusion: FusionConfig,
}

impl ImageEncoder {
    fn new(
        p: &nn::Path<'_>,
        config: &crate::model::ModelConfig,
        detr: &DetrConfig,
        fusion: &FusionConfig,
    ) -> Self {
        let (h, w) = config.feature_map();
        let linear_map = fusion
            .residual
            .then(|| nn::linear(p / "linear_map", h * w, 1, Default::default()));
        let residual_dim = if fusion.residual { detr.d_model } else { 0 };
        Self {
            features: Detr::new(&(p / "features"), &config.backbone, detr),
            linear_map,
            linear: nn::linear(
                p / "linear",
                5 * detr.queries + residual_dim,
                fusion.out_dim,
                Default::default(),
            ),
            fusion: *fusion,
        }
    }

    /// `images` normalised -> (fused [b, out_dim], detections).
    fn forward(&self, images: &Tensor, train: bool) -> (Tensor, Detections) {
        let detections = self.features.forward(images, train);
        let probabilities = detections.logits.softmax(-1, Kind::Float); // [b, q, c + 1]
        let classes = probabilities.size()[2] - 1;
        let labels = match self.fusion.labels {
            LabelFeature::Argmax => probabilities
                .narrow(2, 0, classes)
                .argmax(-1, false)
                .to_kind(Kind::Float),
            LabelFeature::Objectness => 1.0 - probabilities.select(2, classes),
        }; // [b, q]
        let detected = match self.fusion.layout {
            DetectionLayout::Blocks => Tensor::cat(&[labels, detections.boxes.flatten(1, 2)], 1),
            DetectionLayout::PerQuery => {
                Tensor::cat(&[labels.unsqueeze(2), detections.boxes.shallow_clone()], 2)
                    .flatten(1, 2)
            }
        }; // [b, 5q]
        let fused_input = match &self.linear_map {
            // [b, d, h'w'] -> [b, d]
            Some(map) => Tensor::cat(
                &[detected, map.forward(&detections.features).flatten(1, 2)],
                1,
            ),
            None => detected,
        };
        (self.linear.forward(&fused_input), detections)
    }
}

/// The whole Detrive network.
#[derive(Debug)]
pub struct DetriveNet {
    image_encoder: ImageEncoder,
    measurements: Option<nn::Sequential>,
    planner: Planner,
}

impl DetriveNet {
    /// Creates the parameters under `p` (the root, for the release's names).
    pub fn new(
        p: &nn::Path<'_>,
        config: &crate::model::ModelConfig,
        detr: &DetrConfig,
        fusion: &FusionConfig,
        planner: &PlannerConfig,
    ) -> Self {
        let measurements = fusion.measurements.map(|hidden| {
            let m = p / "measurements";
            nn::seq()
                .add(nn::linear(&m / 0, 1 + COMMANDS, hidden, Default::default()))
                .add_fn(Tensor::relu)
                .add(nn::linear(
                    &m / 2,
                    hidden,
                    fusion.out_dim,
                    Default::default(),
                ))
        });
        Self {
            image_encoder: ImageEncoder::new(&(p / "image_encoder"), config, detr, fusion),
            measurements,
            planner: Planner::new(p, planner),
        }
    }

    /// See [`crate::model::Model::fold_batch_norms`].
    pub fn fold_batch_norms(&mut self) {
        self.image_encoder.features.fold_batch_norms();
    }

    /// -> (waypoints [b, n, 2] in the reference frame, detections).
    pub fn forward(&self, images: &Tensor, inputs: &Inputs, train: bool) -> (Tensor, Detections) {
        let (mut fused, detections) = self.image_encoder.forward(images, train);
        if let Some(mlp) = &self.measurements {
            let one_hot = inputs.command.one_hot(COMMANDS).to_kind(Kind::Float); // [b, 6]
            let measured = Tensor::cat(&[inputs.speed_mps.unsqueeze(1), one_hot], 1); // [b, 7]
            fused += mlp.forward(&measured);
        }
        (
            self.planner.forward(&fused, &inputs.target_point),
            detections,
        )
    }
}
