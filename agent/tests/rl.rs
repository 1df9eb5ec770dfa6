//! Determinism of the RL expert's random parts for a seed: sampling from the
//! Beta head and building the network. libtorch's generator is global to
//! the process, so these live in a test binary of their own and take turns.

use std::sync::Mutex;

use detrive_agent::rl::beta::Beta;
use detrive_agent::rl::net::{RoachConfig, RoachPolicy};
use tch::nn::VarStore;
use tch::{Device, Kind, Tensor};

static GENERATOR: Mutex<()> = Mutex::new(());

#[test]
fn samples_have_the_mean_and_follow_the_seed() {
    let _turn = GENERATOR
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let full = |v| Tensor::full([20_000], v, (Kind::Double, Device::Cpu));
    let d = Beta::new(full(2.0), full(6.0));
    tch::manual_seed(7);
    let a = d.sample();
    tch::manual_seed(7);
    let b = d.sample();
    assert!(a.equal(&b), "the same seed gave other samples");
    let mean = a.mean(Kind::Double).double_value(&[]);
    assert!(
        (mean - 0.25).abs() < 0.01,
        "mean {mean}, Beta(2, 6) has 0.25"
    );
    assert!(a.min().double_value(&[]) > 0.0 && a.max().double_value(&[]) < 1.0);
}

#[test]
fn the_same_seed_builds_the_same_network() {
    let _turn = GENERATOR
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let config = RoachConfig::cpu();
    let build = || {
        tch::manual_seed(42);
        let vs = VarStore::new(Device::Cpu);
        let net = RoachPolicy::new(&vs.root(), config);
        (vs, net)
    };
    let ((_a, net_a), (_b, net_b)) = (build(), build());
    let s = config.bev_size;
    let bev = Tensor::randint(
        256,
        [2, config.bev_channels, s, s],
        (Kind::Uint8, Device::Cpu),
    );
    let state = Tensor::randn([2, config.state_dim], (Kind::Float, Device::Cpu));
    let (x, y) = (net_a.forward(&bev, &state), net_b.forward(&bev, &state));
    assert!(x.value.equal(&y.value) && x.dist.alpha.equal(&y.dist.alpha));
}
