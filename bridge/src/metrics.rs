//! What the bridge counts and times, per vehicle and per world, printed at
//! a fixed interval and on exit, and readable as JSON.

use std::collections::BTreeMap;
use std::time::Duration;

use serde::Serialize;

use crate::assembly::AssemblyCounts;

/// The last `capacity` samples of a latency, for percentiles with bounded memory.
#[derive(Debug, Clone)]
pub struct LatencyWindow {
    samples_ms: Vec<f32>,
    next: usize,
    capacity: usize,
    total: u64,
}

impl LatencyWindow {
    /// A window of the last `capacity` samples.
    pub fn new(capacity: usize) -> Self {
        Self {
            samples_ms: Vec::with_capacity(capacity),
            next: 0,
            capacity: capacity.max(1),
            total: 0,
        }
    }

    /// Records one sample.
    pub fn record(&mut self, latency: Duration) {
        let ms = latency.as_secs_f32() * 1e3;
        if self.samples_ms.len() < self.capacity {
            self.samples_ms.push(ms);
        } else {
            self.samples_ms[self.next] = ms;
        }
        self.next = (self.next + 1) % self.capacity;
        self.total += 1;
    }

    /// Percentiles of the samples in the window.
    pub fn summary(&self) -> Percentiles {
        let mut sorted = self.samples_ms.clone();
        sorted.sort_by(f32::total_cmp);
        let at = |q: f64| -> f32 {
            if sorted.is_empty() {
                return 0.0;
            }
            let i = ((sorted.len() - 1) as f64 * q).round() as usize;
            sorted[i]
        };
        Percentiles {
            count: self.total,
            p50_ms: at(0.50),
            p99_ms: at(0.99),
            max_ms: sorted.last().copied().unwrap_or(0.0),
        }
    }
}

/// Percentiles of a latency over the most recent samples.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Percentiles {
    /// Samples recorded over the whole run.
    pub count: u64,
    /// Median of the window, milliseconds.
    pub p50_ms: f32,
    /// 99th percentile of the window, milliseconds.
    pub p99_ms: f32,
    /// Largest sample of the window, milliseconds.
    pub max_ms: f32,
}

/// Counters and latencies of one vehicle.
#[derive(Debug, Clone)]
pub struct VehicleMetrics {
    /// Actions published.
    pub steps_served: u64,
    /// Steps answered with the fallback because the policy failed.
    pub policy_fallbacks: u64,
    /// Sensor payloads that did not decode.
    pub decode_errors: u64,
    /// First sensor part to complete observation.
    pub assembly_wait: LatencyWindow,
    /// First sensor part to action published.
    pub end_to_end: LatencyWindow,
}

impl VehicleMetrics {
    /// Empty metrics.
    pub fn new(window: usize) -> Self {
        Self {
            steps_served: 0,
            policy_fallbacks: 0,
            decode_errors: 0,
            assembly_wait: LatencyWindow::new(window),
            end_to_end: LatencyWindow::new(window),
        }
    }
}

/// One vehicle in a [`Report`].
#[derive(Debug, Clone, Serialize)]
pub struct VehicleReport {
    /// Actions published.
    pub steps_served: u64,
    /// Steps answered with the fallback because the policy failed.
    pub policy_fallbacks: u64,
    /// Sensor payloads that did not decode.
    pub decode_errors: u64,
    /// Assembly counters.
    pub assembly: AssemblyCounts,
    /// First sensor part to complete observation.
    pub assembly_wait_ms: Percentiles,
    /// First sensor part to action published.
    pub end_to_end_ms: Percentiles,
}

/// A snapshot of the agent's metrics.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// The world served.
    pub world: String,
    /// This agent's id.
    pub agent: String,
    /// The policy's name.
    pub policy: String,
    /// Seconds since serving started.
    pub uptime_s: f64,
    /// Actions published, all vehicles.
    pub steps_served: u64,
    /// Policy calls.
    pub batches: u64,
    /// Of those, served on the Zenoh callback that completed them (an
    /// instant policy, [`crate::Policy::instant`]); the rest ran on the
    /// policy thread.
    pub batches_on_callbacks: u64,
    /// How many batches had each size.
    pub batch_sizes: BTreeMap<usize, u64>,
    /// Policy call duration.
    pub policy_ms: Percentiles,
    /// Per vehicle.
    pub vehicles: BTreeMap<String, VehicleReport>,
}

impl Report {
    /// A one-line summary for people.
    pub fn line(&self) -> String {
        let fallbacks: u64 = self.vehicles.values().map(|v| v.policy_fallbacks).sum();
        let evicted: u64 = self
            .vehicles
            .values()
            .map(|v| v.assembly.evicted_incomplete + v.assembly.superseded)
            .sum();
        let e2e_p99 = self
            .vehicles
            .values()
            .map(|v| v.end_to_end_ms.p99_ms)
            .fold(0.0, f32::max);
        format!(
            "{} vehicles, {} steps served, {} batches, policy p50 {:.2} ms, end-to-end p99 {:.2} ms, \
             {fallbacks} policy fallbacks, {evicted} observations dropped",
            self.vehicles.len(),
            self.steps_served,
            self.batches,
            self.policy_ms.p50_ms,
            e2e_p99,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_of_a_known_window() {
        let mut w = LatencyWindow::new(100);
        for ms in 1..=100 {
            w.record(Duration::from_millis(ms));
        }
        let s = w.summary();
        assert_eq!(s.count, 100);
        assert!((s.p50_ms - 51.0).abs() < 0.01, "{s:?}");
        assert!((s.p99_ms - 99.0).abs() < 0.01, "{s:?}");
        assert!((s.max_ms - 100.0).abs() < 0.01, "{s:?}");
    }

    #[test]
    fn the_window_is_bounded() {
        let mut w = LatencyWindow::new(10);
        for ms in 0..1_000 {
            w.record(Duration::from_millis(ms));
        }
        assert_eq!(w.samples_ms.len(), 10);
        assert_eq!(w.summary().count, 1_000);
        assert!((w.summary().p50_ms - 995.0).abs() < 1.01);
    }
}
