//! The Beta distribution of Roach's policy head: one independent Beta per
//! action dimension on [0, 1] (the actions map linearly to acceleration
//! and steer in [-1, 1]). Log-probabilities, entropy, the KL divergence
//! PPO stops on and the exploration prior is measured with, and sampling
//! through two Gamma draws, all batched over leading dimensions.

use tch::{Kind, Tensor};

/// Actions are kept this far inside (0, 1): the log-density is infinite on
/// the boundary.
pub const EPS: f64 = 1e-6;

/// Independent Beta(alpha, beta) distributions, elementwise; the last
/// dimension is the action dimension.
#[derive(Debug)]
pub struct Beta {
    /// Concentration alpha, > 0.
    pub alpha: Tensor,
    /// Concentration beta, > 0.
    pub beta: Tensor,
}

/// ln B(a, b) = ln Γ(a) + ln Γ(b) - ln Γ(a + b).
fn ln_beta_fn(a: &Tensor, b: &Tensor) -> Tensor {
    a.lgamma() + b.lgamma() - (a + b).lgamma()
}

impl Beta {
    /// A distribution from its concentrations (same shapes).
    pub fn new(alpha: Tensor, beta: Tensor) -> Self {
        Self { alpha, beta }
    }

    /// Log-density of `x` (clamped to [EPS, 1 - EPS]), summed over the last
    /// dimension: the log-probability of a whole action.
    pub fn log_prob(&self, x: &Tensor) -> Tensor {
        let x = x.clamp(EPS, 1.0 - EPS);
        let a1: Tensor = &self.alpha - 1.0;
        let b1: Tensor = &self.beta - 1.0;
        let one_minus: Tensor = x.ones_like() - &x;
        let per_dim = a1 * x.log() + b1 * one_minus.log() - ln_beta_fn(&self.alpha, &self.beta);
        per_dim.sum_dim_intlist(-1, false, Kind::Float)
    }

    /// Differential entropy, summed over the last dimension.
    pub fn entropy(&self) -> Tensor {
        let (a, b) = (&self.alpha, &self.beta);
        let ab = a + b;
        let per_dim = ln_beta_fn(a, b) - (a - 1.0) * a.digamma() - (b - 1.0) * b.digamma()
            + (&ab - 2.0) * ab.digamma();
        per_dim.sum_dim_intlist(-1, false, Kind::Float)
    }

    /// KL(self || other), summed over the last dimension.
    pub fn kl(&self, other: &Beta) -> Tensor {
        self.kl_per_dim(other)
            .sum_dim_intlist(-1, false, Kind::Float)
    }

    /// KL(self || other) of each action dimension (the shape of `alpha`).
    pub fn kl_per_dim(&self, other: &Beta) -> Tensor {
        let (a1, b1) = (&self.alpha, &self.beta);
        let (a2, b2) = (&other.alpha, &other.beta);
        let ab1 = a1 + b1;
        ln_beta_fn(a2, b2) - ln_beta_fn(a1, b1)
            + (a1 - a2) * a1.digamma()
            + (b1 - b2) * b1.digamma()
            + (a2 - a1 + b2 - b1) * ab1.digamma()
    }

    /// The mean a / (a + b).
    pub fn mean(&self) -> Tensor {
        &self.alpha / (&self.alpha + &self.beta)
    }

    /// The mode, Roach's deterministic action: (a - 1) / (a + b - 2) when
    /// both concentrations exceed 1; 0 when only b does and 1 when only a
    /// does (the density rises towards that end); the mean when neither
    /// does (U-shaped or flat: no single mode).
    pub fn mode(&self) -> Tensor {
        let _guard = tch::no_grad_guard();
        let (a, b) = (&self.alpha, &self.beta);
        let (a_peaks, b_peaks) = (a.gt(1.0), b.gt(1.0));
        let interior: Tensor = (a - 1.0) / (a + b - 2.0);
        // 1 where a > 1 (and b is not), 0 where b > 1 (and a is not).
        let edge = a.ones_like().where_self(&a_peaks, &a.zeros_like());
        let one_sided = edge.where_self(&a_peaks.logical_xor(&b_peaks), &self.mean());
        interior.where_self(&a_peaks.logical_and(&b_peaks), &one_sided)
    }

    /// The mode as a differentiable function, (a - 1) / (a + b - 2), for
    /// distributions whose concentrations are at least 1 (Roach's head:
    /// `1 + softplus`). There it equals [`Beta::mode`], the one-sided cases
    /// included ((a, 1) peaks at 1, (1, b) at 0), except for the flat
    /// Beta(1, 1), where it gives 0 instead of the mean.
    pub fn mode_of_concentrated(&self) -> Tensor {
        let u: Tensor = (&self.alpha - 1.0).clamp_min(0.0);
        let v: Tensor = (&self.beta - 1.0).clamp_min(0.0);
        &u / (&u + &v).clamp_min(1e-6)
    }

    /// One sample per element, X / (X + Y) with X ~ Gamma(a), Y ~ Gamma(b)
    /// (libtorch's generator: seed it with `tch::manual_seed` for a
    /// deterministic run).
    pub fn sample(&self) -> Tensor {
        let _guard = tch::no_grad_guard();
        let x = self.alpha.internal_standard_gamma();
        let y = self.beta.internal_standard_gamma();
        (&x / (&x + &y)).clamp(EPS, 1.0 - EPS)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scalar(t: &Tensor) -> f64 {
        t.double_value(&[])
    }

    fn beta(a: &[f64], b: &[f64]) -> Beta {
        Beta::new(Tensor::from_slice(a), Tensor::from_slice(b))
    }

    #[test]
    fn log_prob_matches_the_density_by_hand() {
        // Beta(2, 3) at 0.4: x (1-x)^2 / B(2, 3), B(2, 3) = 1! 2! / 4! = 1/12,
        // so 12 * 0.4 * 0.36 = 1.728.
        let d = beta(&[2.0], &[3.0]);
        let lp = scalar(&d.log_prob(&Tensor::from_slice(&[0.4])));
        assert!((lp - 1.728_f64.ln()).abs() < 1e-5, "{lp}");
        // Two dimensions add: Beta(1, 1) is uniform (log-density 0).
        let d = beta(&[2.0, 1.0], &[3.0, 1.0]);
        let lp = scalar(&d.log_prob(&Tensor::from_slice(&[0.4, 0.9])));
        assert!((lp - 1.728_f64.ln()).abs() < 1e-5, "{lp}");
    }

    #[test]
    fn the_mode_follows_roach_in_each_case() {
        // Both > 1: (a - 1) / (a + b - 2): Beta(3, 2) peaks at 2/3, Beta(2, 5)
        // at 1/5. Only b > 1: 0; only a > 1: 1; neither: the mean.
        let d = beta(
            &[3.0, 2.0, 1.0, 0.5, 3.0, 2.0, 0.5, 1.0],
            &[2.0, 5.0, 3.0, 2.0, 1.0, 0.5, 0.5, 1.0],
        );
        let mode = Vec::<f64>::try_from(d.mode()).unwrap_or_default();
        let want = [2.0 / 3.0, 0.2, 0.0, 0.0, 1.0, 1.0, 0.5, 0.5];
        assert_eq!(mode.len(), want.len());
        for (i, (got, want)) in mode.iter().zip(want).enumerate() {
            assert!((got - want).abs() < 1e-6, "case {i}: {got} != {want}");
        }
        // An asymmetric U (both < 1) gives its mean, not an end.
        let u = scalar(&beta(&[0.5], &[0.8]).mode());
        assert!((u - 0.5 / 1.3).abs() < 1e-6, "{u}");
    }

    #[test]
    fn the_differentiable_mode_is_the_mode_of_concentrated_distributions() {
        let d = beta(&[3.0, 2.0, 1.0, 3.0, 1.5], &[2.0, 5.0, 3.0, 1.0, 1.5]);
        let got = Vec::<f64>::try_from(d.mode_of_concentrated()).unwrap_or_default();
        let want = Vec::<f64>::try_from(d.mode()).unwrap_or_default();
        assert_eq!(got.len(), 5);
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 1e-6, "{got:?} != {want:?}");
        }
    }

    #[test]
    fn entropy_and_kl_match_known_values() {
        // The uniform distribution has entropy 0; Beta(2, 2): ln B(2,2) = ln(1/6),
        // minus 2 psi(2) plus 2 psi(4): psi(2) = 1 - g, psi(4) = 11/6 - g,
        // entropy = -ln 6 - 2 (1 - g) + 2 (11/6 - g) = -ln 6 + 5/3.
        let e = scalar(&beta(&[1.0], &[1.0]).entropy());
        assert!(e.abs() < 1e-6, "{e}");
        let e = scalar(&beta(&[2.0], &[2.0]).entropy());
        assert!((e - (5.0 / 3.0 - 6_f64.ln())).abs() < 1e-5, "{e}");
        // KL to itself is 0; KL(Beta(2,2) || uniform) = -entropy(Beta(2,2)).
        let d = beta(&[2.0, 0.7], &[2.0, 3.1]);
        assert!(scalar(&d.kl(&beta(&[2.0, 0.7], &[2.0, 3.1]))).abs() < 1e-6);
        let kl = scalar(&beta(&[2.0], &[2.0]).kl(&beta(&[1.0], &[1.0])));
        assert!((kl - (6_f64.ln() - 5.0 / 3.0)).abs() < 1e-5, "{kl}");
    }
}
