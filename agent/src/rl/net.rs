//! Roach's policy network: a six-layer CNN over the bird's-eye view and an
//! MLP over the ego state, fused into one feature vector that feeds a Beta
//! policy head over (acceleration, steer) and a value head.
//!
//! The layer sizes follow Roach (Zhang et al. 2021): convolutions of 8, 16,
//! 32, 64, 128 and 256 channels (kernels 5, 5, 5, 3, 3, 3; strides 2 but the
//! last), a 256-256 state MLP, a 512-256 fusion, 256-256 heads. The Beta
//! concentrations are `1 + softplus(...)`, so every distribution is
//! unimodal (no mass piled on the bounds).

use tch::nn::{self, Module};
use tch::{Kind, Tensor};

use super::beta::Beta;

/// Input sizes of the network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct RoachConfig {
    /// Planes of the bird's-eye view (the adapters' 12 Roach channels).
    pub bev_channels: i64,
    /// Side of the square bird's-eye view in pixels.
    pub bev_size: i64,
    /// Length of the ego state vector.
    pub state_dim: i64,
}

impl RoachConfig {
    /// Roach's input: 192 x 192 at 5 px/m.
    pub fn roach() -> Self {
        Self {
            bev_channels: 12,
            bev_size: 192,
            state_dim: 6,
        }
    }

    /// A smaller view for CPU training: 96 x 96 (at 2.5 px/m it covers the
    /// same 38 m as Roach's).
    pub fn cpu() -> Self {
        Self {
            bev_size: 96,
            ..Self::roach()
        }
    }
}

/// The network's outputs for a batch.
#[derive(Debug)]
pub struct RoachOutput {
    /// The action distribution, [N, 2] (acceleration, steer in [0, 1]).
    pub dist: Beta,
    /// The state value, `[N]`.
    pub value: Tensor,
}

/// The actor-critic network.
#[derive(Debug)]
pub struct RoachPolicy {
    cnn: nn::Sequential,
    state: nn::Sequential,
    fuse: nn::Sequential,
    policy: nn::Sequential,
    alpha: nn::Linear,
    beta: nn::Linear,
    value: nn::Sequential,
    config: RoachConfig,
}

fn mlp(vs: &nn::Path, name: &str, sizes: &[i64]) -> nn::Sequential {
    let mut seq = nn::seq();
    for (i, w) in sizes.windows(2).enumerate() {
        seq = seq
            .add(nn::linear(
                vs / format!("{name}{i}"),
                w[0],
                w[1],
                Default::default(),
            ))
            .add_fn(Tensor::relu);
    }
    seq
}

impl RoachPolicy {
    /// The network's variables under `vs`.
    pub fn new(vs: &nn::Path, config: RoachConfig) -> Self {
        let layers: [(i64, i64, i64); 6] = [
            (8, 5, 2),
            (16, 5, 2),
            (32, 5, 2),
            (64, 3, 2),
            (128, 3, 2),
            (256, 3, 1),
        ];
        let mut cnn = nn::seq();
        let mut channels = config.bev_channels;
        for (i, (out, kernel, stride)) in layers.into_iter().enumerate() {
            let conv = nn::ConvConfig {
                stride,
                padding: kernel / 2,
                ..Default::default()
            };
            cnn = cnn
                .add(nn::conv2d(
                    vs / "cnn" / i.to_string(),
                    channels,
                    out,
                    kernel,
                    conv,
                ))
                .add_fn(Tensor::relu);
            channels = out;
        }
        let cnn = cnn.add_fn(|x| x.flatten(1, -1));
        let flat = tch::no_grad(|| {
            let probe = Tensor::zeros(
                [1, config.bev_channels, config.bev_size, config.bev_size],
                (Kind::Float, vs.device()),
            );
            cnn.forward(&probe).size()[1]
        });
        Self {
            cnn,
            state: mlp(&(vs / "state"), "fc", &[config.state_dim, 256, 256]),
            fuse: mlp(&(vs / "fuse"), "fc", &[flat + 256, 512, 256]),
            policy: mlp(&(vs / "policy"), "fc", &[256, 256, 256]),
            alpha: nn::linear(vs / "alpha", 256, 2, Default::default()),
            beta: nn::linear(vs / "beta", 256, 2, Default::default()),
            value: mlp(&(vs / "value"), "fc", &[256, 256, 256]).add(nn::linear(
                vs / "value_out",
                256,
                1,
                Default::default(),
            )),
            config,
        }
    }

    /// Starts the policy near a chosen action: the heads' weights shrunk
    /// 100x and their biases set so that the initial distributions have
    /// mean acceleration `acceleration` (clamped to [-0.6, 0.6]) with
    /// concentration alpha + beta = 6, and mean steer 0 with concentration
    /// 4. Roach starts from random heads, whose mean acceleration of about
    /// 0 alternates throttle and brake so that the car hardly moves:
    /// affordable over its 10 M steps, not over an hour on a CPU.
    pub fn set_initial_action(&mut self, acceleration: f64) {
        let mean = (acceleration.clamp(-0.6, 0.6) + 1.0) / 2.0;
        // softplus(x) = c - 1  <=>  x = ln(e^(c - 1) - 1)
        let inverse = |c: f64| ((c - 1.0).exp() - 1.0).ln();
        let _guard = tch::no_grad_guard();
        for (head, concentrations) in [
            (&mut self.alpha, [6.0 * mean, 2.0]),
            (&mut self.beta, [6.0 * (1.0 - mean), 2.0]),
        ] {
            let _ = head.ws.g_mul_scalar_(0.01);
            if let Some(bs) = &mut head.bs {
                let values = Tensor::from_slice(&concentrations.map(|c| inverse(c) as f32));
                bs.copy_(&values);
            }
        }
    }

    /// The input sizes.
    pub fn config(&self) -> RoachConfig {
        self.config
    }

    /// Runs the network: `bev` [N, C, S, S] bytes or floats in 0..255,
    /// `state` [N, state_dim].
    pub fn forward(&self, bev: &Tensor, state: &Tensor) -> RoachOutput {
        let image = bev.to_kind(Kind::Float) / 255.0;
        let features = Tensor::cat(&[self.cnn.forward(&image), self.state.forward(state)], 1);
        let features = self.fuse.forward(&features);
        let hidden = self.policy.forward(&features);
        let dist = Beta::new(
            self.alpha.forward(&hidden).softplus() + 1.0,
            self.beta.forward(&hidden).softplus() + 1.0,
        );
        let value = self.value.forward(&features).squeeze_dim(1);
        RoachOutput { dist, value }
    }

    /// [`forward`](Self::forward) one sample at a time. A batched
    /// convolution rounds otherwise than a single one, so a sample's output
    /// would depend on which vehicles the batcher served with it; this way a
    /// rollout (or a drive) is the same however they were grouped.
    pub fn forward_each(&self, bev: &Tensor, state: &Tensor) -> RoachOutput {
        let outs: Vec<RoachOutput> = (0..bev.size()[0])
            .map(|i| self.forward(&bev.narrow(0, i, 1), &state.narrow(0, i, 1)))
            .collect();
        let cat = |part: fn(&RoachOutput) -> &Tensor| {
            Tensor::cat(&outs.iter().map(part).collect::<Vec<_>>(), 0)
        };
        RoachOutput {
            dist: Beta::new(cat(|o| &o.dist.alpha), cat(|o| &o.dist.beta)),
            value: cat(|o| &o.value),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::ppo::{PpoCoefficients, ppo_loss};
    use super::*;
    use tch::nn::OptimizerConfig;
    use tch::{Device, nn::VarStore};

    #[test]
    fn one_at_a_time_each_sample_gives_what_it_gives_alone() {
        let vs = VarStore::new(Device::Cpu);
        let config = RoachConfig {
            bev_size: 48,
            ..RoachConfig::roach()
        };
        let net = RoachPolicy::new(&vs.root(), config);
        tch::manual_seed(3);
        let (bev, state) = inputs(config, 5);
        let each = tch::no_grad(|| net.forward_each(&bev, &state));
        assert_eq!(each.value.size(), [5]);
        assert_eq!(each.dist.alpha.size(), [5, 2]);
        for i in [0, 3] {
            let alone = tch::no_grad(|| net.forward(&bev.narrow(0, i, 1), &state.narrow(0, i, 1)));
            assert!(each.value.narrow(0, i, 1).equal(&alone.value));
            assert!(each.dist.alpha.narrow(0, i, 1).equal(&alone.dist.alpha));
            assert!(each.dist.beta.narrow(0, i, 1).equal(&alone.dist.beta));
        }
    }

    fn inputs(config: RoachConfig, n: i64) -> (Tensor, Tensor) {
        let s = config.bev_size;
        let bev = Tensor::randint(
            256,
            [n, config.bev_channels, s, s],
            (Kind::Uint8, Device::Cpu),
        );
        let state = Tensor::randn([n, config.state_dim], (Kind::Float, Device::Cpu));
        (bev, state)
    }

    #[test]
    fn both_sizes_give_a_distribution_and_a_value_per_sample() {
        for config in [RoachConfig::roach(), RoachConfig::cpu()] {
            tch::manual_seed(0);
            let vs = VarStore::new(Device::Cpu);
            let net = RoachPolicy::new(&vs.root(), config);
            let (bev, state) = inputs(config, 3);
            let out = net.forward(&bev, &state);
            assert_eq!(out.dist.alpha.size(), [3, 2]);
            assert_eq!(out.value.size(), [3]);
            assert!(out.dist.alpha.min().double_value(&[]) > 1.0);
            let a = out.dist.sample();
            assert_eq!(out.dist.log_prob(&a).size(), [3]);
        }
    }

    #[test]
    fn ppo_steps_raise_the_probability_of_an_advantaged_action() {
        // One batch, one action with a positive advantage per sample: a few
        // PPO updates must make those actions more likely.
        tch::manual_seed(3);
        let config = RoachConfig::cpu();
        let vs = VarStore::new(Device::Cpu);
        let net = RoachPolicy::new(&vs.root(), config);
        let mut opt = nn::Adam::default().build(&vs, 1e-4).unwrap();
        let (bev, state) = inputs(config, 8);
        let first = net.forward(&bev, &state);
        let actions = first.dist.sample();
        let old = first.dist.log_prob(&actions).detach();
        let advantages = Tensor::ones([8], (Kind::Float, Device::Cpu));
        let returns = Tensor::zeros([8], (Kind::Float, Device::Cpu));
        for _ in 0..5 {
            let out = net.forward(&bev, &state);
            let lp = out.dist.log_prob(&actions);
            let entropy = out.dist.entropy();
            let loss = ppo_loss(
                &lp,
                &old,
                &advantages,
                &out.value,
                &returns,
                &entropy,
                PpoCoefficients::default(),
            );
            opt.backward_step(&loss.total);
        }
        let after = net.forward(&bev, &state).dist.log_prob(&actions);
        let gain = (after - &old).mean(Kind::Float).double_value(&[]);
        assert!(
            gain > 0.0,
            "log-probability of the advantaged actions changed by {gain}"
        );
    }

    #[test]
    fn the_initial_action_is_where_it_was_set() {
        let vs = VarStore::new(Device::Cpu);
        let mut net = RoachPolicy::new(&vs.root(), RoachConfig::cpu());
        net.set_initial_action(0.5);
        let (bev, state) = inputs(RoachConfig::cpu(), 4);
        let mean = tch::no_grad(|| net.forward(&bev, &state).dist.mean());
        let mean: Vec<f32> = Vec::try_from(mean.flatten(0, -1)).unwrap();
        for m in mean.chunks(2) {
            assert!((2.0 * m[0] - 1.0 - 0.5).abs() < 0.05, "{m:?}");
            assert!((2.0 * m[1] - 1.0).abs() < 0.05, "{m:?}");
        }
    }
}
