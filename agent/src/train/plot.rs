//! Loss curves as a self-contained SVG (opens in any browser): the loss of
//! every step, faint, and the per-epoch training and validation means.

use std::fmt::Write;

use crate::train::TrainLog;

const W: f64 = 720.0;
const H: f64 = 360.0;
const PAD: f64 = 48.0;

fn polyline(points: &[(f64, f64)], colour: &str, width: f64, opacity: f64) -> String {
    let mut d = String::new();
    for (x, y) in points {
        let _ = write!(d, "{x:.1},{y:.1} ");
    }
    format!(
        "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"{width}\" stroke-opacity=\"{opacity}\" points=\"{}\"/>\n",
        d.trim_end()
    )
}

/// The SVG of a training log (log-scale loss axis).
pub fn loss_curves(log: &TrainLog) -> String {
    let steps = log.step_losses.len().max(1) as f64;
    let epochs = log.epochs.len().max(1) as f64;
    let values: Vec<f64> = log
        .step_losses
        .iter()
        .copied()
        .chain(log.epochs.iter().filter_map(|e| e.val_loss))
        .filter(|v| v.is_finite() && *v > 0.0)
        .collect();
    let lo = values
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
        .max(1e-6)
        .log10()
        .floor();
    let hi = values
        .iter()
        .copied()
        .fold(0.0f64, f64::max)
        .max(1e-5)
        .log10()
        .ceil()
        .max(lo + 1.0);
    let y = |v: f64| H - PAD - (v.max(1e-6).log10() - lo) / (hi - lo) * (H - 2.0 * PAD);
    let x_step = |i: f64| PAD + i / steps * (W - 2.0 * PAD);
    let x_epoch = |e: f64| PAD + e / epochs * (W - 2.0 * PAD);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" font-family=\"sans-serif\" font-size=\"12\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <text x=\"{PAD}\" y=\"20\" font-size=\"14\">training loss (per step, faint; per epoch: train blue, validation orange)</text>\n"
    );
    for decade in lo as i32..=hi as i32 {
        let yy = y(10f64.powi(decade));
        let _ = writeln!(
            svg,
            "<line x1=\"{PAD}\" x2=\"{}\" y1=\"{yy:.1}\" y2=\"{yy:.1}\" stroke=\"#ddd\"/><text x=\"4\" y=\"{:.1}\">1e{decade}</text>",
            W - PAD,
            yy + 4.0
        );
    }
    let step_points: Vec<(f64, f64)> = log
        .step_losses
        .iter()
        .enumerate()
        .map(|(i, v)| (x_step(i as f64), y(*v)))
        .collect();
    svg += &polyline(&step_points, "#1f77b4", 1.0, 0.25);
    let train: Vec<(f64, f64)> = log
        .epochs
        .iter()
        .map(|e| (x_epoch(e.epoch as f64), y(e.train_loss)))
        .collect();
    svg += &polyline(&train, "#1f77b4", 2.5, 1.0);
    let val: Vec<(f64, f64)> = log
        .epochs
        .iter()
        .filter_map(|e| e.val_loss.map(|v| (x_epoch(e.epoch as f64), y(v))))
        .collect();
    svg += &polyline(&val, "#ff7f0e", 2.5, 1.0);
    let _ = writeln!(
        svg,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">epoch {} of training, {} steps</text>",
        W - PAD,
        H - 12.0,
        log.epochs.len(),
        log.step_losses.len()
    );
    svg + "</svg>\n"
}
