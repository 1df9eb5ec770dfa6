//! A post-norm transformer with PyTorch's `nn.Transformer` parameter paths
//! (`encoder.layers.N.self_attn.in_proj_weight`, `...linear1`, `...norm1`,
//! `encoder.norm`, `decoder.layers.N.multihead_attn`, `decoder.norm`).
//!
//! Positions are optional: DETR adds them to queries and keys in every
//! attention layer; the released model adds them once to its input and
//! passes none here. Tensors are batch-first, [b, sequence, d].

use tch::{Tensor, nn, nn::Module};

use crate::model::config::DetrConfig;

/// `nn.MultiheadAttention`: packed input projection, output projection.
#[derive(Debug)]
struct Attention {
    in_proj_weight: Tensor,
    in_proj_bias: Tensor,
    out_proj: nn::Linear,
    heads: i64,
    dropout: f64,
}

impl Attention {
    fn new(p: nn::Path<'_>, d: i64, heads: i64, dropout: f64) -> Self {
        let bound = (6.0 / (4.0 * d as f64)).sqrt(); // xavier_uniform of [3d, d]
        Self {
            in_proj_weight: p.var(
                "in_proj_weight",
                &[3 * d, d],
                nn::Init::Uniform {
                    lo: -bound,
                    up: bound,
                },
            ),
            in_proj_bias: p.zeros("in_proj_bias", &[3 * d]),
            out_proj: nn::linear(&p / "out_proj", d, d, Default::default()),
            heads,
            dropout,
        }
    }

    /// Projects `x` [b, n, d] with the `index`-th third of the packed weights
    /// and splits heads: [b, heads, n, d / heads].
    fn project(&self, x: &Tensor, index: i64) -> Tensor {
        let d = self.in_proj_weight.size()[1];
        let weight = self.in_proj_weight.narrow(0, index * d, d);
        let bias = self.in_proj_bias.narrow(0, index * d, d);
        let (b, n) = (x.size()[0], x.size()[1]);
        x.linear(&weight, Some(&bias))
            .view([b, n, self.heads, d / self.heads])
            .transpose(1, 2)
    }

    /// query [b, nq, d], key and value [b, nk, d] -> [b, nq, d].
    fn forward(&self, query: &Tensor, key: &Tensor, value: &Tensor, train: bool) -> Tensor {
        let (b, nq, d) = (query.size()[0], query.size()[1], query.size()[2]);
        let q = self.project(query, 0);
        let k = self.project(key, 1);
        let v = self.project(value, 2);
        let p = if train { self.dropout } else { 0.0 };
        let attended =
            Tensor::scaled_dot_product_attention(&q, &k, &v, None::<Tensor>, p, false, None, false); // [b, heads, nq, d / heads]
        attended
            .transpose(1, 2)
            .contiguous()
            .view([b, nq, d])
            .apply(&self.out_proj)
    }
}

fn with_position(x: &Tensor, position: Option<&Tensor>) -> Tensor {
    match position {
        Some(position) => x + position,
        None => x.shallow_clone(),
    }
}

/// The feed-forward sub-layer: linear1, ReLU, dropout, linear2.
#[derive(Debug)]
struct FeedForward {
    linear1: nn::Linear,
    linear2: nn::Linear,
}

impl FeedForward {
    fn new(p: &nn::Path<'_>, config: &DetrConfig) -> Self {
        let (d, ff) = (config.d_model, config.feedforward_dim);
        Self {
            linear1: nn::linear(p / "linear1", d, ff, Default::default()),
            linear2: nn::linear(p / "linear2", ff, d, Default::default()),
        }
    }

    fn forward(&self, x: &Tensor, dropout: f64, train: bool) -> Tensor {
        self.linear1
            .forward(x)
            .relu()
            .dropout(dropout, train)
            .apply(&self.linear2)
    }
}

fn layer_norm(p: nn::Path<'_>, d: i64) -> nn::LayerNorm {
    nn::layer_norm(p, vec![d], Default::default())
}

#[derive(Debug)]
struct EncoderLayer {
    self_attn: Attention,
    ff: FeedForward,
    norm1: nn::LayerNorm,
    norm2: nn::LayerNorm,
    dropout: f64,
}

impl EncoderLayer {
    fn new(p: nn::Path<'_>, config: &DetrConfig) -> Self {
        let d = config.d_model;
        Self {
            self_attn: Attention::new(&p / "self_attn", d, config.heads, config.dropout),
            ff: FeedForward::new(&p, config),
            norm1: layer_norm(&p / "norm1", d),
            norm2: layer_norm(&p / "norm2", d),
            dropout: config.dropout,
        }
    }

    fn forward(&self, src: &Tensor, pos: Option<&Tensor>, train: bool) -> Tensor {
        let qk = with_position(src, pos);
        let attended = self.self_attn.forward(&qk, &qk, src, train);
        let x = self
            .norm1
            .forward(&(src + attended.dropout(self.dropout, train)));
        let fed = self.ff.forward(&x, self.dropout, train);
        self.norm2.forward(&(&x + fed.dropout(self.dropout, train)))
    }
}

#[derive(Debug)]
struct DecoderLayer {
    self_attn: Attention,
    multihead_attn: Attention,
    ff: FeedForward,
    norms: [nn::LayerNorm; 3],
    dropout: f64,
}

impl DecoderLayer {
    fn new(p: nn::Path<'_>, config: &DetrConfig) -> Self {
        let d = config.d_model;
        Self {
            self_attn: Attention::new(&p / "self_attn", d, config.heads, config.dropout),
            multihead_attn: Attention::new(&p / "multihead_attn", d, config.heads, config.dropout),
            ff: FeedForward::new(&p, config),
            norms: [
                layer_norm(&p / "norm1", d),
                layer_norm(&p / "norm2", d),
                layer_norm(&p / "norm3", d),
            ],
            dropout: config.dropout,
        }
    }

    fn forward(
        &self,
        tgt: &Tensor,
        memory: &Tensor,
        positions: &Positions<'_>,
        train: bool,
    ) -> Tensor {
        let qk = with_position(tgt, positions.query);
        let attended = self.self_attn.forward(&qk, &qk, tgt, train);
        let x = self.norms[0].forward(&(tgt + attended.dropout(self.dropout, train)));
        let attended = self.multihead_attn.forward(
            &with_position(&x, positions.query),
            &with_position(memory, positions.memory),
            memory,
            train,
        );
        let x = self.norms[1].forward(&(&x + attended.dropout(self.dropout, train)));
        let fed = self.ff.forward(&x, self.dropout, train);
        self.norms[2].forward(&(&x + fed.dropout(self.dropout, train)))
    }
}

/// Positions added to queries and keys in every attention layer.
#[derive(Debug, Clone, Copy, Default)]
pub struct Positions<'a> {
    /// Of the encoder input and the decoder's memory, [b or 1, n, d].
    pub memory: Option<&'a Tensor>,
    /// Of the decoder's queries, [b or 1, q, d].
    pub query: Option<&'a Tensor>,
}

/// Encoder and decoder stacks, each with a final layer norm.
#[derive(Debug)]
pub struct Transformer {
    encoder: Vec<EncoderLayer>,
    encoder_norm: nn::LayerNorm,
    decoder: Vec<DecoderLayer>,
    decoder_norm: nn::LayerNorm,
}

impl Transformer {
    /// Creates the parameters under `p` (`encoder.*`, `decoder.*`).
    pub fn new(p: &nn::Path<'_>, config: &DetrConfig) -> Self {
        let encoder = (0..config.encoder_layers)
            .map(|i| EncoderLayer::new(p / "encoder" / "layers" / i, config))
            .collect();
        let decoder = (0..config.decoder_layers)
            .map(|i| DecoderLayer::new(p / "decoder" / "layers" / i, config))
            .collect();
        Self {
            encoder,
            encoder_norm: layer_norm(p / "encoder" / "norm", config.d_model),
            decoder,
            decoder_norm: layer_norm(p / "decoder" / "norm", config.d_model),
        }
    }

    /// `src` [b, n, d] and the decoder input `tgt` [b, q, d] -> [b, q, d].
    pub fn forward(
        &self,
        src: &Tensor,
        tgt: &Tensor,
        positions: Positions<'_>,
        train: bool,
    ) -> Tensor {
        let mut memory = src.shallow_clone();
        for layer in &self.encoder {
            memory = layer.forward(&memory, positions.memory, train);
        }
        let memory = self.encoder_norm.forward(&memory);
        let mut x = tgt.shallow_clone();
        for layer in &self.decoder {
            x = layer.forward(&x, &memory, &positions, train);
        }
        self.decoder_norm.forward(&x)
    }
}
