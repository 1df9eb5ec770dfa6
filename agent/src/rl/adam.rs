//! Adam (Kingma and Ba 2015) with its moments in the open, so that a
//! checkpoint can hold them and a resumed run continues with the same
//! optimiser state (libtorch's optimiser, through tch, does not expose
//! them). Gradients are clipped by their global norm first, as Roach's PPO
//! does (0.5).

use std::collections::HashMap;

use tch::{Kind, Tensor};

/// Adam over a fixed, named list of parameters.
#[derive(Debug)]
pub struct Adam {
    params: Vec<(String, Tensor)>,
    m: Vec<Tensor>,
    v: Vec<Tensor>,
    /// Steps taken.
    pub t: i64,
    /// Learning rate.
    pub lr: f64,
    /// Clip the gradients' global norm to this (`None`: no clipping).
    pub max_grad_norm: Option<f64>,
}

const B1: f64 = 0.9;
const B2: f64 = 0.999;
const EPS: f64 = 1e-8;

impl Adam {
    /// An optimiser for `params` (name, tensor), moments at zero.
    pub fn new(mut params: Vec<(String, Tensor)>, lr: f64, max_grad_norm: Option<f64>) -> Self {
        params.sort_by(|a, b| a.0.cmp(&b.0));
        let zeros = |p: &(String, Tensor)| p.1.zeros_like().detach();
        Self {
            m: params.iter().map(zeros).collect(),
            v: params.iter().map(zeros).collect(),
            params,
            t: 0,
            lr,
            max_grad_norm,
        }
    }

    /// Zeroes every parameter's gradient.
    pub fn zero_grad(&mut self) {
        for (_, p) in &mut self.params {
            p.zero_grad();
        }
    }

    /// The global norm of the gradients before clipping, then one step.
    pub fn step(&mut self) -> f64 {
        let _guard = tch::no_grad_guard();
        let grads: Vec<Option<Tensor>> = self
            .params
            .iter()
            .map(|(_, p)| {
                let g = p.grad();
                g.defined().then_some(g)
            })
            .collect();
        let norm = grads
            .iter()
            .flatten()
            .map(|g| g.square().sum(Kind::Double).double_value(&[]))
            .sum::<f64>()
            .sqrt();
        let scale = match self.max_grad_norm {
            Some(max) if norm > max => max / (norm + 1e-6),
            _ => 1.0,
        };
        self.t += 1;
        let step = self.lr * (1.0 - B2.powi(self.t as i32)).sqrt() / (1.0 - B1.powi(self.t as i32));
        for (i, g) in grads.into_iter().enumerate() {
            let Some(g) = g else { continue };
            let g = g * scale;
            let m = &self.m[i] * B1 + &g * (1.0 - B1);
            let v = &self.v[i] * B2 + g.square() * (1.0 - B2);
            let update = &m / (v.sqrt() + EPS) * step;
            self.m[i].copy_(&m);
            self.v[i].copy_(&v);
            let _ = self.params[i].1.g_sub_(&update);
        }
        norm
    }

    /// The moments by parameter name (`adam.m/<name>`, `adam.v/<name>`).
    pub fn state(&self) -> Vec<(String, Tensor)> {
        let mut out = Vec::new();
        for ((name, _), (m, v)) in self.params.iter().zip(self.m.iter().zip(&self.v)) {
            out.push((format!("adam.m/{name}"), m.shallow_clone()));
            out.push((format!("adam.v/{name}"), v.shallow_clone()));
        }
        out
    }

    /// Restores the moments written by [`Adam::state`]; names it lacks are
    /// reported.
    pub fn load_state(&mut self, tensors: &HashMap<String, Tensor>, t: i64) -> Result<(), String> {
        let _guard = tch::no_grad_guard();
        for (i, (name, p)) in self.params.iter().enumerate() {
            for (prefix, slot) in [("adam.m", &mut self.m[i]), ("adam.v", &mut self.v[i])] {
                let key = format!("{prefix}/{name}");
                let saved = tensors.get(&key).ok_or_else(|| format!("no {key}"))?;
                if saved.size() != p.size() {
                    return Err(format!(
                        "{key} has shape {:?}, not {:?}",
                        saved.size(),
                        p.size()
                    ));
                }
                slot.copy_(saved);
            }
        }
        self.t = t;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_step_moves_each_parameter_by_the_learning_rate() {
        // Adam's first step is lr * g / |g| per element (bias-corrected).
        let p = Tensor::from_slice(&[1.0f32, -2.0]).set_requires_grad(true);
        let mut adam = Adam::new(vec![("p".into(), p.shallow_clone())], 0.1, None);
        adam.zero_grad();
        (&p * Tensor::from_slice(&[3.0f32, -0.5]))
            .sum(Kind::Float)
            .backward();
        adam.step();
        let got: Vec<f32> = Vec::try_from(p.detach()).unwrap();
        assert!(
            (got[0] - 0.9).abs() < 1e-5 && (got[1] + 1.9).abs() < 1e-5,
            "{got:?}"
        );
    }

    #[test]
    fn clipping_and_a_restored_state_reproduce_the_next_step() {
        let make = || Tensor::from_slice(&[0.5f32, 0.25, -1.0]).set_requires_grad(true);
        let loss = |p: &Tensor| (p.square() * 40.0).sum(Kind::Float);
        let (p1, mut p2) = (make(), make());
        let mut a = Adam::new(vec![("w".into(), p1.shallow_clone())], 0.01, Some(0.5));
        for _ in 0..3 {
            a.zero_grad();
            loss(&p1).backward();
            let norm = a.step();
            assert!(
                norm > 0.5,
                "the gradient is large enough to be clipped: {norm}"
            );
        }
        // A second optimiser with the first one's parameters and moments
        // takes exactly the same next step.
        tch::no_grad(|| p2.copy_(&p1));
        let mut b = Adam::new(vec![("w".into(), p2.shallow_clone())], 0.01, Some(0.5));
        let saved: HashMap<String, Tensor> = a.state().into_iter().collect();
        b.load_state(&saved, a.t).unwrap();
        for (opt, p) in [(&mut a, &p1), (&mut b, &p2)] {
            opt.zero_grad();
            loss(p).backward();
            opt.step();
        }
        assert!(p1.allclose(&p2, 0.0, 0.0, false));
        assert!(b.load_state(&HashMap::new(), 0).is_err());
    }
}
