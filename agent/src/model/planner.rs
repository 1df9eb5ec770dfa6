//! The planning head: an MLP (`join`) from the fused feature to the GRU's
//! hidden state, then a GRU cell that predicts the waypoints one at a time,
//! each as an offset from the previous one, conditioned on the target point.
//! Parameter paths are the PyTorch ones: `join.{0,2,4}`, `decoder.*`
//! (GRUCell, gate order r, z, n), `output`.

use serde::{Deserialize, Serialize};
use tch::{Tensor, nn, nn::Module};

/// Sizes of the planning head.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlannerConfig {
    /// Width of the fused feature the head reads (512 in the released model).
    pub input_dim: i64,
    /// Widths of the three `join` layers; the last is the GRU's hidden size.
    pub join_dims: [i64; 3],
    /// Number of waypoints predicted.
    pub waypoints: i64,
}

impl PlannerConfig {
    /// The released model's head: 512 -> 256 -> 128 -> 64, 4 waypoints.
    pub const RELEASED: Self = Self {
        input_dim: 512,
        join_dims: [256, 128, 64],
        waypoints: 4,
    };
}

/// A GRU cell with PyTorch's `nn.GRUCell` parameters.
#[derive(Debug)]
struct GruCell {
    weight_ih: Tensor,
    weight_hh: Tensor,
    bias_ih: Tensor,
    bias_hh: Tensor,
}

impl GruCell {
    fn new(p: nn::Path<'_>, input: i64, hidden: i64) -> Self {
        let bound = 1.0 / (hidden as f64).sqrt();
        let init = nn::Init::Uniform {
            lo: -bound,
            up: bound,
        };
        Self {
            weight_ih: p.var("weight_ih", &[3 * hidden, input], init),
            weight_hh: p.var("weight_hh", &[3 * hidden, hidden], init),
            bias_ih: p.var("bias_ih", &[3 * hidden], init),
            bias_hh: p.var("bias_hh", &[3 * hidden], init),
        }
    }

    /// One step: `x` [b, input], `h` [b, hidden] -> [b, hidden].
    fn step(&self, x: &Tensor, h: &Tensor) -> Tensor {
        x.gru_cell(
            h,
            &self.weight_ih,
            &self.weight_hh,
            Some(&self.bias_ih),
            Some(&self.bias_hh),
        )
    }
}

/// The planning head.
#[derive(Debug)]
pub struct Planner {
    join: nn::Sequential,
    decoder: GruCell,
    output: nn::Linear,
    waypoints: i64,
}

impl Planner {
    /// Creates the head's parameters under `p`.
    pub fn new(p: &nn::Path<'_>, config: &PlannerConfig) -> Self {
        let [d0, d1, d2] = config.join_dims;
        let join = nn::seq()
            .add(nn::linear(
                p / "join" / 0,
                config.input_dim,
                d0,
                Default::default(),
            ))
            .add_fn(Tensor::relu)
            .add(nn::linear(p / "join" / 2, d0, d1, Default::default()))
            .add_fn(Tensor::relu)
            .add(nn::linear(p / "join" / 4, d1, d2, Default::default()))
            .add_fn(Tensor::relu);
        Self {
            join,
            // The GRU reads the current waypoint and the target point: 2 + 2.
            decoder: GruCell::new(p / "decoder", 4, d2),
            output: nn::linear(p / "output", d2, 2, Default::default()),
            waypoints: config.waypoints,
        }
    }

    /// `features` [b, input_dim] and `target_point` [b, 2] (reference frame)
    /// -> waypoints [b, waypoints, 2].
    pub fn forward(&self, features: &Tensor, target_point: &Tensor) -> Tensor {
        let mut hidden = self.join.forward(features); // [b, hidden]
        let mut x = Tensor::zeros_like(target_point); // [b, 2]
        let mut out = Vec::with_capacity(self.waypoints as usize);
        for _ in 0..self.waypoints {
            let x_in = Tensor::cat(&[&x, target_point], 1); // [b, 4]
            hidden = self.decoder.step(&x_in, &hidden);
            x = self.output.forward(&hidden) + &x;
            out.push(x.shallow_clone());
        }
        Tensor::stack(&out, 1) // [b, waypoints, 2]
    }
}
