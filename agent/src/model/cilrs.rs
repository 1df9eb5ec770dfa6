//! CILRS (Codevilla et al. 2019), the classification-backbone baseline of
//! the paper's comparison: pooled ResNet features and a speed encoder,
//! joined; one control branch per navigation command; a speed prediction
//! branch from the image alone (the regulariser against the inertia problem).

use tch::{Kind, Tensor, nn, nn::Module};

use crate::model::config::{CilrsConfig, ModelConfig};
use crate::model::resnet::ResNet;
use crate::model::{COMMANDS, Inputs};

/// What CILRS predicts.
#[derive(Debug)]
pub struct CilrsOutput {
    /// Steer in [-1, 1], throttle and brake in [0, 1]: [b, 3].
    pub controls: Tensor,
    /// The predicted current speed, m/s: `[b]`.
    pub speed_mps: Tensor,
}

/// The CILRS network.
#[derive(Debug)]
pub struct CilrsNet {
    backbone: ResNet,
    speed_encoder: nn::Sequential,
    join: nn::Linear,
    branches: Vec<nn::SequentialT>,
    speed_branch: nn::SequentialT,
}

fn head(p: nn::Path<'_>, input: i64, hidden: i64, output: i64, dropout: f64) -> nn::SequentialT {
    nn::seq_t()
        .add(nn::linear(&p / 0, input, hidden, Default::default()))
        .add_fn(Tensor::relu)
        .add_fn_t(move |x, train| x.dropout(dropout, train))
        .add(nn::linear(&p / 3, hidden, output, Default::default()))
}

impl CilrsNet {
    /// Creates the parameters under `p`.
    pub fn new(p: &nn::Path<'_>, config: &ModelConfig, cilrs: &CilrsConfig) -> Self {
        let features = config.backbone.out_channels();
        let (s, hidden) = (cilrs.speed_dim, cilrs.hidden_dim);
        let speed = p / "speed_encoder";
        Self {
            backbone: ResNet::new(&(p / "backbone"), &config.backbone),
            speed_encoder: nn::seq()
                .add(nn::linear(&speed / 0, 1, s, Default::default()))
                .add_fn(Tensor::relu)
                .add(nn::linear(&speed / 2, s, s, Default::default()))
                .add_fn(Tensor::relu),
            join: nn::linear(p / "join", features + s, hidden, Default::default()),
            branches: (0..COMMANDS)
                .map(|k| head(p / "branches" / k, hidden, hidden, 3, cilrs.dropout))
                .collect(),
            speed_branch: head(p / "speed_branch", features, hidden, 1, cilrs.dropout),
        }
    }

    /// See [`crate::model::Model::fold_batch_norms`].
    pub fn fold_batch_norms(&mut self) {
        self.backbone.fold_batch_norms();
    }

    /// `images` normalised [b, 3, h, w].
    pub fn forward(&self, images: &Tensor, inputs: &Inputs, train: bool) -> CilrsOutput {
        use nn::ModuleT;
        let pooled = self
            .backbone
            .forward(images, train)
            .adaptive_avg_pool2d([1, 1])
            .flatten(1, 3); // [b, c]
        let speed = self.speed_encoder.forward(&inputs.speed_mps.unsqueeze(1)); // [b, s]
        let joint = self
            .join
            .forward(&Tensor::cat(&[&pooled, &speed], 1))
            .relu(); // [b, hidden]
        let all = Tensor::stack(
            &self
                .branches
                .iter()
                .map(|branch| branch.forward_t(&joint, train))
                .collect::<Vec<_>>(),
            1,
        ); // [b, commands, 3]
        let index = inputs.command.view([-1, 1, 1]).expand([-1, 1, 3], false);
        let raw = all.gather(1, &index, false).squeeze_dim(1); // [b, 3]
        let controls = Tensor::cat(
            &[raw.narrow(1, 0, 1).tanh(), raw.narrow(1, 1, 2).sigmoid()],
            1,
        );
        CilrsOutput {
            controls: controls.to_kind(Kind::Float),
            speed_mps: self.speed_branch.forward_t(&pooled, train).squeeze_dim(1),
        }
    }
}
