//! A ResNet with torchvision's parameter paths (`conv1`, `bn1`,
//! `layer1.0.conv1`, `layer1.0.downsample.{0,1}`, ...) and without the
//! classifier, returning the last stage's feature map. Batch norms carry
//! `num_batches_tracked` like PyTorch's, so a torchvision `state_dict`
//! loads name for name.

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

/// One residual block (basic or bottleneck).
#[derive(Debug)]
struct Block {
    convs: Vec<(nn::Conv2D, nn::BatchNorm)>,
    downsample: Option<(nn::Conv2D, nn::BatchNorm)>,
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
        Self { convs, downsample }
    }

    fn forward(&self, x: &Tensor, train: bool) -> Tensor {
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
        Self { conv1, bn1, stages }
    }

    /// `images` [b, 3, h, w], normalised -> [b, c, h/32, w/32].
    pub fn forward(&self, images: &Tensor, train: bool) -> Tensor {
        let mut x = self
            .bn1
            .forward_t(&images.apply(&self.conv1), train)
            .relu()
            .max_pool2d([3, 3], [2, 2], [1, 1], [1, 1], false);
        for stage in &self.stages {
            for block in stage {
                x = block.forward(&x, train);
            }
        }
        x
    }
}
