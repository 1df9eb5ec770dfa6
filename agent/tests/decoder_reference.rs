//! The GRU waypoint decoder against the reference implementation: seeded
//! weights, features and target points from tests/vectors/decoder_reference.npz
//! give the reference's `expected_pred_wp` within 1e-5.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;

use detrive_agent::model::load_npz;
use detrive_agent::model::planner::{Planner, PlannerConfig};
use tch::{Device, Tensor, nn};

#[test]
fn reproduces_the_reference_waypoints() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/vectors/decoder_reference.npz");
    let vs = nn::VarStore::new(Device::Cpu);
    let planner = Planner::new(&vs.root(), &PlannerConfig::RELEASED);
    load_npz(&vs, &path).unwrap();
    let inputs: std::collections::HashMap<String, Tensor> =
        Tensor::read_npz(&path).unwrap().into_iter().collect();
    let _guard = tch::no_grad_guard();
    let predicted = planner.forward(&inputs["input_feature"], &inputs["input_target_point"]);
    let expected = &inputs["expected_pred_wp"];
    assert_eq!(predicted.size(), vec![3, 4, 2]);
    let max_error = (&predicted - expected).abs().max().double_value(&[]);
    assert!(max_error <= 1e-5, "max |error| = {max_error}");
}

#[test]
fn parameter_names_are_the_pytorch_ones() {
    let vs = nn::VarStore::new(Device::Cpu);
    let _planner = Planner::new(&vs.root(), &PlannerConfig::RELEASED);
    let mut names: Vec<String> = vs.variables().into_keys().collect();
    names.sort();
    let expected = [
        "decoder.bias_hh",
        "decoder.bias_ih",
        "decoder.weight_hh",
        "decoder.weight_ih",
        "join.0.bias",
        "join.0.weight",
        "join.2.bias",
        "join.2.weight",
        "join.4.bias",
        "join.4.weight",
        "output.bias",
        "output.weight",
    ];
    assert_eq!(names, expected);
}

#[test]
fn a_missing_or_misshapen_tensor_is_named() {
    let dir = std::env::temp_dir().join(format!("detrive-npz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.npz");
    Tensor::write_npz(
        &[(
            "join.0.weight",
            Tensor::zeros([3, 3], (tch::Kind::Float, Device::Cpu)),
        )],
        &path,
    )
    .unwrap();
    let vs = nn::VarStore::new(Device::Cpu);
    let _planner = Planner::new(&vs.root(), &PlannerConfig::RELEASED);
    let err = load_npz(&vs, &path).unwrap_err().to_string();
    assert!(
        err.contains("has no tensor for parameter") || err.contains("has shape [3, 3]"),
        "{err}"
    );
}
