//! A ResNet with torchvision's parameter paths (`conv1`, `bn1`,
//! `layer1.0.conv1`, `layer1.0.downsample.{0,1}`, ...) and without the
//! classifier, returning the last stage's feature map. Batch norms carry
//! `num_batches_tracked` like PyTorch's, so a torchvision `state_dict`
//! loads name for name.
//!
//! For serving, [`ResNet::fold_batch_norms`] folds each batch norm into its
//! convolution and stores the weights channels-last: the evaluation-mode
//! forward then runs one oneDNN convolution per layer instead of a
//! convolution and a normalisation, in the memory layout those kernels
//! prefer on a CPU (about 1.3x at batch 8 on the compact config; `make
//! bench`).

use tch::{Kind, Tensor, nn, nn::ModuleT};

use crate::model::config::BackboneConfig;

/// A batch norm with PyTorch's buffers, `num_batches_tracked` included.
fn batch_norm(p: nn::Path<'_>, channels: i64) -> nn::BatchNorm {
    let _tracked = p.add(
        "num_batches_tracked",
        Tensor::zeros([], (Kind::Int64, p.device())),
        false,
    );
    nn::batch_norm2d(p, channels, Default::default())
}

fn conv(p: nn::Path<'_>, c_in: i64, c_out: i64, kernel: i64, stride: i64) -> nn::Conv2D {
    let config = nn::ConvConfig {
        stride,
        padding: kernel / 2,
        bias: false,
        ..Default::default()
    };
    nn::conv2d(p, c_in, c_out, kernel, config)
}

/// A convolution with its batch norm folded in, for evaluation only:
/// weights scaled by gamma / sqrt(var + eps) per output channel, bias
/// beta - mean * gamma / sqrt(var + eps), weights channels-last.
#[derive(Debug)]
struct Folded {
    ws: Tensor,
    bs: Tensor,
    stride: i64,
    padding: i64,
}

impl Folded {
    fn new(conv: &nn::Conv2D, bn: &nn::BatchNorm, stride: i64) -> Self {
        let _guard = tch::no_grad_guard();
        let (gamma, beta) = match (&bn.ws, &bn.bs) {
            (Some(gamma), Some(beta)) => (gamma.shallow_clone(), beta.shallow_clone()),
            _ => (bn.running_var.ones_like(), bn.running_var.zeros_like()),
        };
        let scale = gamma / (&bn.running_var + BATCH_NORM_EPS).sqrt();
        let bs = beta - &bn.running_mean * &scale;
        let ws = channels_last(&(&conv.ws * scale.view([-1, 1, 1, 1])));
        let kernel = conv.ws.size()[2];
        Self {
            ws,
            bs,
            stride,
            padding: kernel / 2,
        }
    }

    fn forward(&self, x: &Tensor) -> Tensor {
        x.conv2d(
            &self.ws,
            Some(&self.bs),
            [self.stride; 2],
            [self.padding; 2],
            [1, 1],
            1,
        )
    }
}

/// `x` [n, c, h, w] with NHWC strides (PyTorch's `channels_last`): the
/// same values, laid out the way oneDNN's CPU convolutions read them.
fn channels_last(x: &Tensor) -> Tensor {
    x.permute([0, 2, 3, 1]).contiguous().permute([0, 3, 1, 2])
}

/// tch's default batch-norm epsilon, which [`batch_norm`] uses.
const BATCH_NORM_EPS: f64 = 1e-5;

/// One residual block (basic or bottleneck).
#[derive(Debug)]
struct Block {
    convs: Vec<(nn::Conv2D, nn::BatchNorm)>,
    downsample: Option<(nn::Conv2D, nn::BatchNorm)>,
    /// The block's stride (on its 3x3 convolution and its downsample).
    stride: i64,
    /// Set by [`ResNet::fold_batch_norms`]: `convs` then `downsample`.
    folded: Option<(Vec<Folded>, Option<Folded>)>,
}

impl Block {
    fn new(p: nn::Path<'_>, c_in: i64, width: i64, stride: i64, bottleneck: bool) -> Self {
        // torchvision v1.5: the stride sits on the 3x3 convolution.
        let (convs, c_out) = if bottleneck {
            let c_out = width * 4;
            let convs = vec![
                (
                    conv(&p / "conv1", c_in, width, 1, 1),
                    batch_norm(&p / "bn1", width),
                ),
                (
                    conv(&p / "conv2", width, width, 3, stride),
                    batch_norm(&p / "bn2", width),
                ),
                (
                    conv(&p / "conv3", width, c_out, 1, 1),
                    batch_norm(&p / "bn3", c_out),
                ),
            ];
            (convs, c_out)
        } else {
            let convs = vec![
                (
                    conv(&p / "conv1", c_in, width, 3, stride),
                    batch_norm(&p / "bn1", width),
                ),
                (
                    conv(&p / "conv2", width, width, 3, 1),
                    batch_norm(&p / "bn2", width),
                ),
            ];
            (convs, width)
        };
        let downsample = (stride != 1 || c_in != c_out).then(|| {
            (
                conv(&p / "downsample" / 0, c_in, c_out, 1, stride),
                batch_norm(&p / "downsample" / 1, c_out),
            )
        });
        Self {
            convs,
            downsample,
            stride,
            folded: None,
        }
    }

    fn fold(&mut self) {
        let bottleneck = self.convs.len() == 3;
        let convs = self
            .convs
            .iter()
            .enumerate()
            .map(|(i, (conv, bn))| {
                let on_3x3 = if bottleneck { i == 1 } else { i == 0 };
                Folded::new(conv, bn, if on_3x3 { self.stride } else { 1 })
            })
            .collect();
        let downsample = self
            .downsample
            .as_ref()
            .map(|(conv, bn)| Folded::new(conv, bn, self.stride));
        self.folded = Some((convs, downsample));
    }

    fn forward_folded(x: &Tensor, convs: &[Folded], downsample: Option<&Folded>) -> Tensor {
        let last = convs.len() - 1;
        let mut y = x.shallow_clone();
        for (i, conv) in convs.iter().enumerate() {
            y = conv.forward(&y);
            if i != last {
                y = y.relu();
            }
        }
        let identity = downsample.map_or_else(|| x.shallow_clone(), |d| d.forward(x));
        (y + identity).relu()
    }

    fn forward(&self, x: &Tensor, train: bool) -> Tensor {
        if let (false, Some((convs, downsample))) = (train, &self.folded) {
            return Self::forward_folded(x, convs, downsample.as_ref());
        }
        let last = self.convs.len() - 1;
        let mut y = x.shallow_clone();
        for (i, (conv, bn)) in self.convs.iter().enumerate() {
            y = bn.forward_t(&y.apply(conv), train);
            if i != last {
                y = y.relu();
            }
        }
        let identity = match &self.downsample {
            Some((conv, bn)) => bn.forward_t(&x.apply(conv), train),
            None => x.shallow_clone(),
        };
        (y + identity).relu()
    }
}

/// The backbone.
#[derive(Debug)]
pub struct ResNet {
    conv1: nn::Conv2D,
    bn1: nn::BatchNorm,
    stages: Vec<Vec<Block>>,
    /// The stem with its batch norm folded in, once folded.
    folded_stem: Option<Folded>,
}

impl ResNet {
    /// Creates the parameters under `p`. `config` must have passed
    /// [`crate::model::ModelConfig::validate`]; an unsupported depth builds
    /// a ResNet-18.
    pub fn new(p: &nn::Path<'_>, config: &BackboneConfig) -> Self {
        let (blocks, bottleneck) = config.stages().unwrap_or(([2, 2, 2, 2], false));
        let base = config.base_width;
        let stem = nn::ConvConfig {
            stride: 2,
            padding: 3,
            bias: false,
            ..Default::default()
        };
        let conv1 = nn::conv2d(p / "conv1", 3, base, 7, stem);
        let bn1 = batch_norm(p / "bn1", base);
        let mut c_in = base;
        let mut stages = Vec::with_capacity(4);
        for (stage, &count) in blocks.iter().enumerate() {
            let width = base << stage;
            let stride = if stage == 0 { 1 } else { 2 };
            let layer = p / format!("layer{}", stage + 1);
            let mut stage_blocks = Vec::with_capacity(count);
            for i in 0..count {
                let block = Block::new(
                    &layer / i,
                    c_in,
                    width,
                    if i == 0 { stride } else { 1 },
                    bottleneck,
                );
                c_in = if bottleneck { width * 4 } else { width };
                stage_blocks.push(block);
            }
            stages.push(stage_blocks);
        }
        Self {
            conv1,
            bn1,
            stages,
            folded_stem: None,
        }
    }

    /// Folds every batch norm into its convolution for the evaluation-mode
    /// forward, from the weights and running statistics as they are now.
    /// For a network that is only evaluated from here on (serving): the
    /// variables are untouched, so a checkpoint saved later holds the
    /// unfolded weights, but the evaluation-mode forward does not see
    /// changes made to them after this call, and a training-mode forward
    /// refuses to run.
    pub fn fold_batch_norms(&mut self) {
        self.folded_stem = Some(Folded::new(&self.conv1, &self.bn1, 2));
        for block in self.stages.iter_mut().flatten() {
            block.fold();
        }
    }

    /// `images` [b, 3, h, w], normalised -> [b, c, h/32, w/32].
    ///
    /// # Panics
    /// In training mode after [`ResNet::fold_batch_norms`].
    pub fn forward(&self, images: &Tensor, train: bool) -> Tensor {
        assert!(
            !(train && self.folded_stem.is_some()),
            "a ResNet with folded batch norms is for evaluation only"
        );
        let stem = match &self.folded_stem {
            Some(stem) => stem.forward(&channels_last(images)),
            None => self.bn1.forward_t(&images.apply(&self.conv1), train),
        };
        let mut x = stem
            .relu()
            .max_pool2d([3, 3], [2, 2], [1, 1], [1, 1], false);
        for stage in &self.stages {
            for block in stage {
                x = block.forward(&x, train);
            }
        }
        // The heads view the map as [b, c, h * w]: back to NCHW (a small copy).
        x.contiguous()
    }
}
