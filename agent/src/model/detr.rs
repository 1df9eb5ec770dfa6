//! The DETR-style perception module: ResNet backbone, 1x1 projection,
//! positional encoding, transformer, object queries, class and box heads.
//! Parameter paths are the release's (`backbone.*`, `conv`,
//! `transformer.*`, `query_pos`, `row_embed`, `col_embed`,
//! `linear_class`, `linear_bbox`).

use std::f64::consts::PI;

use tch::{Kind, Tensor, nn, nn::Module};

use crate::model::config::{BackboneConfig, BoxHead, DetrConfig, Positional};
use crate::model::resnet::ResNet;
use crate::model::transformer::{Positions, Transformer};

/// What the perception module returns.
#[derive(Debug)]
pub struct Detections {
    /// Class scores before softmax, the last column "no object": [b, q, classes + 1].
    pub logits: Tensor,
    /// Boxes (cx, cy, w, h) relative to the image, in [0, 1]: [b, q, 4].
    pub boxes: Tensor,
    /// The projected feature map, flattened: [b, d, h/32 * w/32].
    pub features: Tensor,
}

#[derive(Debug)]
enum BoxRegressor {
    Linear(nn::Linear),
    Mlp(nn::Sequential),
}

/// The perception module.
#[derive(Debug)]
pub struct Detr {
    backbone: ResNet,
    conv: nn::Conv2D,
    transformer: Transformer,
    query_pos: Tensor,
    learned: Option<(Tensor, Tensor, f64)>,
    linear_class: nn::Linear,
    linear_bbox: BoxRegressor,
}

impl Detr {
    /// Creates the parameters under `p`.
    pub fn new(p: &nn::Path<'_>, backbone: &BackboneConfig, config: &DetrConfig) -> Self {
        let d = config.d_model;
        let uniform = nn::Init::Uniform { lo: 0.0, up: 1.0 }; // torch.rand, as the release
        let learned = match config.positional {
            Positional::Sine => None,
            Positional::Learned {
                rows,
                cols,
                feature_scale,
            } => Some((
                p.var("row_embed", &[rows, d / 2], uniform),
                p.var("col_embed", &[cols, d / 2], uniform),
                feature_scale,
            )),
        };
        let linear_bbox = match config.box_head {
            BoxHead::Linear => {
                BoxRegressor::Linear(nn::linear(p / "linear_bbox", d, 4, Default::default()))
            }
            BoxHead::Mlp => {
                let layers = p / "linear_bbox" / "layers";
                BoxRegressor::Mlp(
                    nn::seq()
                        .add(nn::linear(&layers / 0, d, d, Default::default()))
                        .add_fn(Tensor::relu)
                        .add(nn::linear(&layers / 1, d, d, Default::default()))
                        .add_fn(Tensor::relu)
                        .add(nn::linear(&layers / 2, d, 4, Default::default())),
                )
            }
        };
        Self {
            backbone: ResNet::new(&(p / "backbone"), backbone),
            conv: nn::conv2d(
                p / "conv",
                backbone.out_channels(),
                d,
                1,
                Default::default(),
            ),
            transformer: Transformer::new(&(p / "transformer"), config),
            query_pos: p.var("query_pos", &[config.queries, d], uniform),
            learned,
            linear_class: nn::linear(
                p / "linear_class",
                d,
                config.classes + 1,
                Default::default(),
            ),
            linear_bbox,
        }
    }

    /// See [`crate::model::Model::fold_batch_norms`].
    pub fn fold_batch_norms(&mut self) {
        self.backbone.fold_batch_norms();
    }

    /// `images` [b, 3, h, w], normalised.
    pub fn forward(&self, images: &Tensor, train: bool) -> Detections {
        let map = self.conv.forward(&self.backbone.forward(images, train)); // [b, d, h', w']
        let (b, d, h, w) = map.size4().unwrap_or_default();
        let tokens = map.flatten(2, 3).transpose(1, 2); // [b, h'w', d]
        let queries = self.query_pos.unsqueeze(0).expand([b, -1, -1], false); // [b, q, d]
        let decoded = match &self.learned {
            Some((row_embed, col_embed, scale)) => {
                let pos = learned_position(row_embed, col_embed, h, w); // [1, h'w', d]
                let src = pos + &tokens * *scale;
                self.transformer
                    .forward(&src, &queries, Positions::default(), train)
            }
            None => {
                let pos = sine_position(h, w, d, images.device()); // [1, h'w', d]
                let tgt = Tensor::zeros_like(&queries);
                let positions = Positions {
                    memory: Some(&pos),
                    query: Some(&queries),
                };
                self.transformer.forward(&tokens, &tgt, positions, train)
            }
        }; // [b, q, d]
        let boxes = match &self.linear_bbox {
            BoxRegressor::Linear(linear) => linear.forward(&decoded),
            BoxRegressor::Mlp(mlp) => mlp.forward(&decoded),
        }
        .sigmoid();
        Detections {
            logits: self.linear_class.forward(&decoded),
            boxes,
            features: map.view([b, d, h * w]),
        }
    }
}

/// The release's positions: column embedding then row embedding for each
/// cell, row-major: [1, h*w, d].
fn learned_position(row_embed: &Tensor, col_embed: &Tensor, h: i64, w: i64) -> Tensor {
    let half = col_embed.size()[1];
    let cols = col_embed
        .narrow(0, 0, w)
        .unsqueeze(0)
        .expand([h, w, half], false);
    let rows = row_embed
        .narrow(0, 0, h)
        .unsqueeze(1)
        .expand([h, w, half], false);
    Tensor::cat(&[cols, rows], -1).view([1, h * w, 2 * half])
}

/// DETR's `PositionEmbeddingSine(d / 2, normalize=True)` without a mask:
/// [pos_y, pos_x] with interleaved sin/cos per axis: [1, h*w, d].
pub fn sine_position(h: i64, w: i64, d: i64, device: tch::Device) -> Tensor {
    let features = d / 2;
    let options = (Kind::Float, device);
    let eps = 1e-6;
    let y = (Tensor::arange(h, options) + 1.0) / (h as f64 + eps) * (2.0 * PI); // [h]
    let x = (Tensor::arange(w, options) + 1.0) / (w as f64 + eps) * (2.0 * PI); // [w]
    let i = Tensor::arange(features, options);
    // temperature ** (2 * floor(i / 2) / features)
    let dim_t = ((i / 2.0).floor() * 2.0 / features as f64 * 10000f64.ln()).exp(); // [f]
    let encode = |t: Tensor| {
        let n = t.size()[0];
        let angles = t.unsqueeze(1) / dim_t.unsqueeze(0); // [n, f]
        let even = angles.slice(1, 0, features, 2).sin();
        let odd = angles.slice(1, 1, features, 2).cos();
        Tensor::stack(&[even, odd], 2).view([n, features]) // interleaved
    };
    let pos_y = encode(y).unsqueeze(1).expand([h, w, features], false);
    let pos_x = encode(x).unsqueeze(0).expand([h, w, features], false);
    Tensor::cat(&[pos_y, pos_x], -1).view([1, h * w, d])
}
