//! `detrive doctor`: is this machine ready to run the agent?

use std::time::Instant;

use serde::Serialize;
use tch::{Device, Kind, Tensor};

/// What `detrive doctor` found.
#[derive(Debug, Serialize)]
pub struct Report {
    /// The crate version of this build.
    pub detrive_version: &'static str,
    /// Protocol version this build speaks.
    pub protocol_version: u16,
    /// Whether CUDA is usable from libtorch.
    pub cuda_available: bool,
    /// Number of CUDA devices libtorch sees.
    pub cuda_devices: i64,
    /// Intra-op threads libtorch uses.
    pub torch_threads: i32,
    /// Sum of a 3x3 convolution over a fixed 1x3x64x64 input: proves the
    /// kernels run (the expected value is printed beside it).
    pub conv_checksum: f64,
    /// The value `conv_checksum` must have.
    pub conv_expected: f64,
    /// Wall time of that convolution, milliseconds.
    pub conv_ms: f64,
}

/// Runs the checks on `device`.
pub fn run(device: Device) -> Report {
    let _guard = tch::no_grad_guard();
    // Input and kernel of ones: every interior output is 27 (3 channels x 3x3),
    // borders with zero padding see fewer taps. The exact sum is computable.
    let input = Tensor::ones([1, 3, 64, 64], (Kind::Float, device));
    let weight = Tensor::ones([1, 3, 3, 3], (Kind::Float, device));
    let start = Instant::now();
    let out = input.conv2d(&weight, None::<Tensor>, [1, 1], [1, 1], [1, 1], 1);
    let conv_checksum = out.sum(Kind::Double).double_value(&[]);
    let conv_ms = start.elapsed().as_secs_f64() * 1e3;
    // Per axis, the taps that land inside: 2 at each border, 3 elsewhere.
    let taps_per_axis = 2.0 * 2.0 + 3.0 * 62.0;
    let conv_expected = 3.0 * taps_per_axis * taps_per_axis;
    Report {
        detrive_version: env!("CARGO_PKG_VERSION"),
        protocol_version: detrive_protocol::PROTOCOL_VERSION,
        cuda_available: tch::Cuda::is_available(),
        cuda_devices: tch::Cuda::device_count(),
        torch_threads: tch::get_num_threads(),
        conv_checksum,
        conv_expected,
        conv_ms,
    }
}

impl Report {
    /// Whether every check passed.
    pub fn ok(&self) -> bool {
        (self.conv_checksum - self.conv_expected).abs() < 1e-6
    }
}
