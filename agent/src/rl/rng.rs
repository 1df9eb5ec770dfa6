//! A small seeded generator for the expert's action samples, so that a
//! vehicle's sample depends only on (seed, world, vehicle, episode, step),
//! not on which other vehicles shared its batch or in which order batches
//! of several worlds arrived: libtorch's generator is one per process and
//! its draws would follow the arrival order.

/// SplitMix64 (Steele, Lea and Flood 2014): 64 bits of state, passes
/// BigCrush, and any seed is a good one.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// A generator keyed by several values (each mixed in turn).
    pub fn keyed(parts: &[u64]) -> Self {
        let mut g = Self(0x9E37_79B9_7F4A_7C15);
        for &p in parts {
            g.0 ^= p;
            g.0 = g.next_u64();
        }
        g
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in (0, 1), never exactly 0 or 1.
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Standard normal (Box-Muller; one of the pair is used).
    pub fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }

    /// Gamma(shape, 1) by Marsaglia and Tsang (2000); shapes below 1 by
    /// the boost Gamma(a) = Gamma(a + 1) U^(1/a).
    pub fn gamma(&mut self, shape: f64) -> f64 {
        if shape < 1.0 {
            let u = self.uniform();
            return self.gamma(shape + 1.0) * u.powf(1.0 / shape);
        }
        let d = shape - 1.0 / 3.0;
        let c = 1.0 / (9.0 * d).sqrt();
        loop {
            let x = self.normal();
            let v = (1.0 + c * x).powi(3);
            if v <= 0.0 {
                continue;
            }
            let u = self.uniform();
            if u.ln() < 0.5 * x * x + d - d * v + d * v.ln() {
                return d * v;
            }
        }
    }

    /// Beta(a, b) as X / (X + Y) with X ~ Gamma(a), Y ~ Gamma(b).
    pub fn beta(&mut self, a: f64, b: f64) -> f64 {
        let x = self.gamma(a);
        let y = self.gamma(b);
        x / (x + y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn beta_samples_have_the_right_mean_and_variance() {
        let mut g = SplitMix64::new(7);
        let (a, b) = (2.0, 5.0);
        let n = 50_000;
        let xs: Vec<f64> = (0..n).map(|_| g.beta(a, b)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        // Beta(2, 5): mean 2/7, variance ab / ((a+b)^2 (a+b+1)) = 10 / 392.
        assert!((mean - 2.0 / 7.0).abs() < 0.005, "{mean}");
        assert!((var - 10.0 / 392.0).abs() < 0.001, "{var}");
        assert!(xs.iter().all(|x| (0.0..=1.0).contains(x)));
        // A shape below one goes through the boost.
        let small: f64 = (0..n).map(|_| g.gamma(0.5)).sum::<f64>() / n as f64;
        assert!((small - 0.5).abs() < 0.02, "{small}");
    }

    #[test]
    fn keyed_generators_depend_on_every_key_part() {
        let a = SplitMix64::keyed(&[1, 2, 3]).next_u64();
        assert_eq!(a, SplitMix64::keyed(&[1, 2, 3]).next_u64());
        assert_ne!(a, SplitMix64::keyed(&[1, 2, 4]).next_u64());
        assert_ne!(a, SplitMix64::keyed(&[2, 1, 3]).next_u64());
    }
}
