//! DETR's set loss against hand-computed values: GIoU, the matching, the
//! weighted classification term, the box terms, and the box counts.

use detrive_agent::model::detr::Detections;
use detrive_agent::model::loss::{
    BoxCounts, DETR_GIOU_WEIGHT, DETR_L1_WEIGHT, DETR_NO_OBJECT_WEIGHT, DetectionTargets,
    detection_loss, giou, iou,
};
use tch::{Kind, Tensor};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-5
}

/// One image: per query its logits and box.
fn detections(queries: &[([f32; 3], [f32; 4])]) -> Detections {
    let q = queries.len() as i64;
    let logits: Vec<f32> = queries.iter().flat_map(|(l, _)| *l).collect();
    let boxes: Vec<f32> = queries.iter().flat_map(|(_, b)| *b).collect();
    Detections {
        logits: Tensor::from_slice(&logits)
            .view([1, q, 3])
            .set_requires_grad(true),
        boxes: Tensor::from_slice(&boxes)
            .view([1, q, 4])
            .set_requires_grad(true),
        features: Tensor::zeros([1], (Kind::Float, tch::Device::Cpu)),
    }
}

fn targets(boxes: &[(i64, [f32; 4])]) -> DetectionTargets {
    let m = boxes.len() as i64;
    let flat: Vec<f32> = boxes.iter().flat_map(|(_, b)| *b).collect();
    let classes: Vec<i64> = boxes.iter().map(|(c, _)| *c).collect();
    DetectionTargets {
        boxes: Tensor::from_slice(&flat).view([1, m, 4]),
        classes: Tensor::from_slice(&classes).view([1, m]),
    }
}

fn log_softmax(logits: [f64; 3], k: usize) -> f64 {
    let z: f64 = logits.iter().map(|v| v.exp()).sum();
    logits[k] - z.ln()
}

#[test]
fn giou_of_hand_drawn_boxes() {
    // Identical: 1. Side by side, touching nowhere: IoU 0, hull 3, union 2 -> -1/3.
    // Half overlapping 2x1 boxes: intersection 1, union 3, hull 3 -> 1/3.
    assert!(close(
        giou(&[0.5, 0.5, 1.0, 1.0], &[0.5, 0.5, 1.0, 1.0]),
        1.0
    ));
    assert!(close(
        giou(&[0.5, 0.5, 1.0, 1.0], &[2.5, 0.5, 1.0, 1.0]),
        -1.0 / 3.0
    ));
    assert!(close(
        giou(&[1.0, 0.5, 2.0, 1.0], &[2.0, 0.5, 2.0, 1.0]),
        1.0 / 3.0
    ));
    assert!(close(
        iou(&[1.0, 0.5, 2.0, 1.0], &[2.0, 0.5, 2.0, 1.0]),
        1.0 / 3.0
    ));
}

#[test]
fn the_exact_query_is_matched_and_the_rest_learn_no_object() {
    // Query 0 has the box exactly but no class preference; query 1 is sure of
    // the class but far away. Matching cost (class -p, L1 x5, GIoU x-2):
    // query 0: -1/3 + 0 - 2 = -2.33; query 1: -0.79 + 5 x 1.0 + 2 x 0.83 = 5.88.
    let target = [0.5, 0.5, 0.2, 0.2];
    let dets = detections(&[
        ([0.0, 0.0, 0.0], target),
        ([0.0, 2.0, 0.0], [0.1, 0.1, 0.1, 0.1]),
    ]);
    let loss = detection_loss(&dets, &targets(&[(1, target)]));
    assert_eq!(loss.matched, 1);
    // Cross-entropy, PyTorch's weighted mean: query 0 -> class 1 (weight 1),
    // query 1 -> "no object" (weight 0.1).
    let ce0 = -log_softmax([0.0, 0.0, 0.0], 1);
    let ce1 = -log_softmax([0.0, 2.0, 0.0], 2);
    let want = (ce0 + DETR_NO_OBJECT_WEIGHT * ce1) / (1.0 + DETR_NO_OBJECT_WEIGHT);
    assert!(
        close(loss.classification, want),
        "{} vs {want}",
        loss.classification
    );
    assert!(close(loss.l1, 0.0) && close(loss.giou, 0.0));
    assert!(close(loss.total.double_value(&[]), want));
    loss.total.backward();
    assert!(dets.logits.grad().abs().sum(Kind::Float).double_value(&[]) > 0.0);
}

#[test]
fn box_terms_are_normalised_by_the_matched_boxes() {
    // Two boxes, two queries, each query near one box: L1 per box 0.1 and 0.2
    // (summed over coordinates), so the mean is 0.15; GIoU by hand.
    let (a, b) = ([0.3f32, 0.3, 0.2, 0.2], [0.7f32, 0.7, 0.2, 0.2]);
    let pa = [0.35f32, 0.3, 0.2, 0.15]; // L1 0.05 + 0.05
    let pb = [0.7f32, 0.6, 0.2, 0.3]; // L1 0.1 + 0.1
    let dets = detections(&[([0.0, 1.0, 0.0], pb), ([1.0, 0.0, 0.0], pa)]);
    let loss = detection_loss(&dets, &targets(&[(0, a), (-1, [0.0; 4]), (1, b)]));
    assert_eq!(loss.matched, 2, "the padding row (-1) is not a box");
    assert!(close(loss.l1, 0.15), "{}", loss.l1);
    let f = |v: [f32; 4]| v.map(f64::from);
    let want_giou = ((1.0 - giou(&f(pa), &f(a))) + (1.0 - giou(&f(pb), &f(b)))) / 2.0;
    assert!(close(loss.giou, want_giou));
    // Both queries take their own box's class: class 0 for query 1, class 1 for query 0.
    let want_ce = (-log_softmax([0.0, 1.0, 0.0], 1) - log_softmax([1.0, 0.0, 0.0], 0)) / 2.0;
    assert!(close(loss.classification, want_ce));
    assert!(close(
        loss.total.double_value(&[]),
        want_ce + DETR_L1_WEIGHT * 0.15 + DETR_GIOU_WEIGHT * want_giou
    ));
}

#[test]
fn an_image_without_boxes_teaches_no_object_only() {
    let dets = detections(&[([0.0, 0.0, 1.0], [0.5; 4]), ([2.0, 0.0, 0.0], [0.2; 4])]);
    let loss = detection_loss(&dets, &targets(&[(-1, [0.0; 4])]));
    assert_eq!(loss.matched, 0);
    let want = -(log_softmax([0.0, 0.0, 1.0], 2) + log_softmax([2.0, 0.0, 0.0], 2)) / 2.0;
    assert!(close(loss.classification, want));
    assert_eq!((loss.l1, loss.giou), (0.0, 0.0));
    loss.total.backward(); // still differentiable
}

#[test]
fn box_counts_need_the_class_and_half_overlap() {
    // Query 0: class 0 at 0.9 on the box (found, correct). Query 1: class 1
    // at 0.88 on nothing (a false detection). Query 2: "no object" (ignored).
    let truth = [0.3f32, 0.3, 0.2, 0.2];
    let dets = detections(&[
        ([4.0, 0.0, 0.0], truth),
        ([0.0, 4.0, 0.0], [0.8, 0.8, 0.1, 0.1]),
        ([0.0, 0.0, 4.0], truth),
    ]);
    let mut counts = BoxCounts::default();
    counts.add(
        &dets,
        &targets(&[(0, truth), (1, [0.6, 0.3, 0.1, 0.1])]),
        0.5,
    );
    assert_eq!(
        counts,
        BoxCounts {
            targets: 2,
            found: 1,
            detections: 2,
            correct: 1
        }
    );
    assert_eq!(
        (counts.recall(), counts.precision()),
        (Some(0.5), Some(0.5))
    );
}
