//! Imitation losses: L1 on the expert's waypoints for Detrive (the paper,
//! TransFuser's AIM), L1 on the expert's controls plus the speed
//! regulariser for CILRS; and DETR's set loss for the perception module,
//! from ground-truth image boxes (Hungarian matching, class + L1 + GIoU).

use tch::{Device, Kind, Reduction, Tensor};

use crate::model::detr::Detections;
use crate::model::{Outputs, matcher};

/// What the expert did at the sample's state.
#[derive(Debug)]
pub struct Targets {
    /// The expert's future waypoints in the reference frame: [b, n, 2].
    pub waypoints: Tensor,
    /// The expert's steer, throttle, brake: [b, 3].
    pub controls: Tensor,
    /// The measured speed, m/s: `[b]` (CILRS's speed branch predicts it).
    pub speed_mps: Tensor,
    /// Ground-truth image boxes, when the data has them.
    pub detection: Option<DetectionTargets>,
}

/// Weight of CILRS's speed prediction term (Codevilla et al. use 0.05 of the
/// control term's scale; the TransFuser baseline 0.05 too).
pub const CILRS_SPEED_WEIGHT: f64 = 0.05;

/// The scalar imitation loss of one batch.
pub fn imitation_loss(outputs: &Outputs, targets: &Targets) -> Tensor {
    match outputs {
        Outputs::Detrive { waypoints, .. } => {
            waypoints.l1_loss(&targets.waypoints, Reduction::Mean)
        }
        Outputs::Cilrs(out) => {
            out.controls.l1_loss(&targets.controls, Reduction::Mean)
                + out.speed_mps.l1_loss(&targets.speed_mps, Reduction::Mean) * CILRS_SPEED_WEIGHT
        }
    }
}

/// DETR's loss weights (Carion et al. 2020), used both in the matching cost
/// and in the loss: class 1, box L1 5, GIoU 2; "no object" weighs 0.1 in
/// the classification term.
pub const DETR_CLASS_WEIGHT: f64 = 1.0;
/// See [`DETR_CLASS_WEIGHT`].
pub const DETR_L1_WEIGHT: f64 = 5.0;
/// See [`DETR_CLASS_WEIGHT`].
pub const DETR_GIOU_WEIGHT: f64 = 2.0;
/// See [`DETR_CLASS_WEIGHT`].
pub const DETR_NO_OBJECT_WEIGHT: f64 = 0.1;

/// The ground-truth boxes of a batch, padded.
#[derive(Debug)]
pub struct DetectionTargets {
    /// (cx, cy, w, h) relative to the image: [b, m, 4].
    pub boxes: Tensor,
    /// `ObjectClass` index per box, -1 where there is none: [b, m] int64.
    pub classes: Tensor,
}

/// DETR's set loss of one batch and its terms.
#[derive(Debug)]
pub struct DetectionLoss {
    /// class + 5 L1 + 2 GIoU, differentiable.
    pub total: Tensor,
    /// Weighted cross-entropy over every query (matched ones to their box's class, the rest to "no object").
    pub classification: f64,
    /// Mean L1 distance of a matched box's four coordinates, summed (per box).
    pub l1: f64,
    /// Mean 1 - GIoU of the matched boxes.
    pub giou: f64,
    /// Boxes matched in the batch.
    pub matched: usize,
}

/// A tensor's values on the host, converted to `kind` (f64 or i64).
fn host<T: tch::kind::Element + Default + Clone>(t: &Tensor, kind: Kind) -> Vec<T> {
    let t = t.detach().to(Device::Cpu).to_kind(kind).contiguous();
    let n = t.numel();
    let mut out = vec![T::default(); n];
    t.copy_data(&mut out, n);
    out
}

/// (x0, y0, x1, y1) of (cx, cy, w, h).
fn corners(b: &[f64]) -> [f64; 4] {
    [
        b[0] - b[2] / 2.0,
        b[1] - b[3] / 2.0,
        b[0] + b[2] / 2.0,
        b[1] + b[3] / 2.0,
    ]
}

/// Intersection, union and enclosing-box areas of two (cx, cy, w, h) boxes.
fn overlap(a: &[f64], b: &[f64]) -> (f64, f64, f64) {
    let (a, b) = (corners(a), corners(b));
    let area = |c: &[f64; 4]| (c[2] - c[0]).max(0.0) * (c[3] - c[1]).max(0.0);
    let inter =
        (a[2].min(b[2]) - a[0].max(b[0])).max(0.0) * (a[3].min(b[3]) - a[1].max(b[1])).max(0.0);
    let union = area(&a) + area(&b) - inter;
    let hull = (a[2].max(b[2]) - a[0].min(b[0])) * (a[3].max(b[3]) - a[1].min(b[1]));
    (inter, union, hull)
}

/// Generalised IoU of two (cx, cy, w, h) boxes (Rezatofighi et al. 2019).
pub fn giou(a: &[f64], b: &[f64]) -> f64 {
    let (inter, union, hull) = overlap(a, b);
    inter / (union + 1e-9) - (hull - union) / (hull + 1e-9)
}

/// Element-wise GIoU of matched (cx, cy, w, h) boxes [n, 4] -> [n], differentiable.
fn giou_tensor(a: &Tensor, b: &Tensor) -> Tensor {
    let xyxy = |t: &Tensor| {
        let (c, s) = (t.narrow(1, 0, 2), t.narrow(1, 2, 2) / 2.0);
        (&c - &s, &c + &s)
    };
    let ((a0, a1), (b0, b1)) = (xyxy(a), xyxy(b));
    let area = |lo: &Tensor, hi: &Tensor| {
        let wh = (hi - lo).clamp_min(0.0);
        wh.select(1, 0) * wh.select(1, 1)
    };
    let inter = area(&a0.maximum(&b0), &a1.minimum(&b1));
    let union = area(&a0, &a1) + area(&b0, &b1) - &inter;
    let hull = area(&a0.minimum(&b0), &a1.maximum(&b1));
    &inter / (&union + 1e-9) - (&hull - &union) / (hull + 1e-9)
}

/// DETR's set-prediction loss: each image's boxes are matched to queries by
/// the Hungarian method on class + 5 L1 + 2 GIoU cost, then the matched
/// queries learn their box and class and every other query "no object".
/// Sums are normalised by the number of matched boxes (at least 1), as DETR.
/// An image with more boxes than queries keeps its first `queries` boxes.
pub fn detection_loss(detections: &Detections, targets: &DetectionTargets) -> DetectionLoss {
    let (b, q, c1) = match detections.logits.size()[..] {
        [b, q, c1] => (b, q, c1),
        ref s => panic!("detection logits of shape {s:?}"),
    };
    let no_object = c1 - 1;
    let device = detections.logits.device();
    let (prob, pred, tgt_boxes, tgt_classes): (Vec<f64>, Vec<f64>, Vec<f64>, Vec<i64>) = {
        let _guard = tch::no_grad_guard();
        (
            host(&detections.logits.softmax(-1, Kind::Float), Kind::Double),
            host(&detections.boxes, Kind::Double),
            host(&targets.boxes, Kind::Double),
            host(&targets.classes, Kind::Int64),
        )
    };
    let m = targets.classes.size()[1] as usize;
    let (q_us, c_us) = (q as usize, c1 as usize);
    let mut query_index = Vec::new();
    let mut matched_boxes = Vec::new();
    let mut classes = vec![no_object; (b * q) as usize];
    for image in 0..b as usize {
        let boxes: Vec<(i64, &[f64])> = (0..m)
            .filter(|&k| tgt_classes[image * m + k] >= 0)
            .map(|k| {
                (
                    tgt_classes[image * m + k],
                    &tgt_boxes[(image * m + k) * 4..][..4],
                )
            })
            .take(q_us)
            .collect();
        if boxes.is_empty() {
            continue;
        }
        let mut cost = Vec::with_capacity(boxes.len() * q_us);
        for &(class, target) in &boxes {
            assert!(
                class < no_object,
                "box class {class} outside the model's {no_object} classes"
            );
            for query in 0..q_us {
                let at = image * q_us + query;
                let predicted = &pred[at * 4..][..4];
                let l1: f64 = predicted
                    .iter()
                    .zip(target)
                    .map(|(p, t)| (p - t).abs())
                    .sum();
                cost.push(
                    -DETR_CLASS_WEIGHT * prob[at * c_us + class as usize] + DETR_L1_WEIGHT * l1
                        - DETR_GIOU_WEIGHT * giou(predicted, target),
                );
            }
        }
        for (k, query) in matcher::assign(&cost, boxes.len(), q_us)
            .into_iter()
            .enumerate()
        {
            let at = image * q_us + query;
            query_index.push(at as i64);
            classes[at] = boxes[k].0;
            matched_boxes.extend(boxes[k].1.iter().map(|&v| v as f32));
        }
    }
    let matched = query_index.len();
    let normaliser = matched.max(1) as f64;
    let mut class_weight = vec![1.0f32; c_us];
    class_weight[no_object as usize] = DETR_NO_OBJECT_WEIGHT as f32;
    let classification = detections.logits.view([b * q, c1]).cross_entropy_loss(
        &Tensor::from_slice(&classes).to(device),
        Some(Tensor::from_slice(&class_weight).to(device)),
        Reduction::Mean,
        -100,
        0.0,
    );
    let (l1, giou_loss) = if matched == 0 {
        let zero = detections.boxes.sum(Kind::Float) * 0.0;
        (zero.shallow_clone(), zero)
    } else {
        let index = Tensor::from_slice(&query_index).to(device);
        let src = detections.boxes.view([b * q, 4]).index_select(0, &index);
        let tgt = Tensor::from_slice(&matched_boxes)
            .view([matched as i64, 4])
            .to(device);
        (
            (&src - &tgt).abs().sum(Kind::Float) / normaliser,
            (giou_tensor(&src, &tgt).neg() + 1.0).sum(Kind::Float) / normaliser,
        )
    };
    let value = |t: &Tensor| t.double_value(&[]);
    DetectionLoss {
        classification: value(&classification),
        l1: value(&l1),
        giou: value(&giou_loss),
        matched,
        total: classification * DETR_CLASS_WEIGHT
            + l1 * DETR_L1_WEIGHT
            + giou_loss * DETR_GIOU_WEIGHT,
    }
}

/// Intersection over union of two (cx, cy, w, h) boxes.
pub fn iou(a: &[f64], b: &[f64]) -> f64 {
    let (inter, union, _) = overlap(a, b);
    inter / (union + 1e-9)
}

/// A detection the model reports: a query whose most likely class is an
/// object with probability of at least `threshold`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Detected {
    /// `ObjectClass` index.
    pub class: i64,
    /// Its probability.
    pub score: f64,
    /// (cx, cy, w, h) relative to the image.
    pub bbox: [f64; 4],
}

/// Each image's detections at `threshold` (DETR's inference: softmax, drop "no object").
pub fn detected(detections: &Detections, threshold: f64) -> Vec<Vec<Detected>> {
    let _guard = tch::no_grad_guard();
    let size = detections.logits.size();
    let (b, q, c1) = (size[0], size[1], size[2]);
    let prob: Vec<f64> = host(&detections.logits.softmax(-1, Kind::Double), Kind::Double);
    let boxes: Vec<f64> = host(&detections.boxes, Kind::Double);
    (0..b as usize)
        .map(|image| {
            (0..q as usize)
                .filter_map(|query| {
                    let at = image * q as usize + query;
                    let row = &prob[at * c1 as usize..][..c1 as usize - 1];
                    let (class, &score) =
                        row.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1))?;
                    (score >= threshold).then(|| Detected {
                        class: class as i64,
                        score,
                        bbox: [0, 1, 2, 3].map(|k| boxes[at * 4 + k]),
                    })
                })
                .collect()
        })
        .collect()
}

/// Detection quality at IoU 0.5: ground-truth boxes found by a detection
/// of their class, and detections that overlap a box of their class.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BoxCounts {
    /// Ground-truth boxes.
    pub targets: usize,
    /// Of those, found.
    pub found: usize,
    /// Detections at the threshold.
    pub detections: usize,
    /// Of those, on a ground-truth box.
    pub correct: usize,
}

impl BoxCounts {
    /// Counts one batch (detections at `threshold`).
    pub fn add(&mut self, detections: &Detections, targets: &DetectionTargets, threshold: f64) {
        let found = detected(detections, threshold);
        let m = targets.classes.size()[1] as usize;
        let classes: Vec<i64> = host(&targets.classes, Kind::Int64);
        let boxes: Vec<f64> = host(&targets.boxes, Kind::Double);
        for (image, dets) in found.iter().enumerate() {
            let truth: Vec<(i64, &[f64])> = (0..m)
                .filter(|&k| classes[image * m + k] >= 0)
                .map(|k| (classes[image * m + k], &boxes[(image * m + k) * 4..][..4]))
                .collect();
            let hit = |d: &Detected, (class, bbox): &(i64, &[f64])| {
                d.class == *class && iou(&d.bbox, bbox) >= 0.5
            };
            self.targets += truth.len();
            self.found += truth
                .iter()
                .filter(|t| dets.iter().any(|d| hit(d, t)))
                .count();
            self.detections += dets.len();
            self.correct += dets
                .iter()
                .filter(|d| truth.iter().any(|t| hit(d, t)))
                .count();
        }
    }

    /// found / targets (None without targets).
    pub fn recall(&self) -> Option<f64> {
        (self.targets > 0).then(|| self.found as f64 / self.targets as f64)
    }

    /// correct / detections (None without detections).
    pub fn precision(&self) -> Option<f64> {
        (self.detections > 0).then(|| self.correct as f64 / self.detections as f64)
    }
}

/// The loss of one training step and its parts.
#[derive(Debug)]
pub struct StepLoss {
    /// What the optimiser minimises.
    pub total: Tensor,
    /// The imitation term's value.
    pub imitation: f64,
    /// DETR's set loss, when it is part of the total.
    pub detection: Option<DetectionLoss>,
}

/// The loss a training step minimises: the imitation loss, plus
/// `detection_weight` times DETR's set loss when it is above 0 (Detrive
/// outputs and targets with boxes only).
pub fn training_loss(outputs: &Outputs, targets: &Targets, detection_weight: f64) -> StepLoss {
    let imitation = imitation_loss(outputs, targets);
    let value = imitation.double_value(&[]);
    match (outputs, &targets.detection) {
        (Outputs::Detrive { detections, .. }, Some(boxes)) if detection_weight > 0.0 => {
            let detection = detection_loss(detections, boxes);
            StepLoss {
                total: imitation + &detection.total * detection_weight,
                imitation: value,
                detection: Some(detection),
            }
        }
        _ => StepLoss {
            total: imitation,
            imitation: value,
            detection: None,
        },
    }
}
