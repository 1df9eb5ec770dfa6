//! PPO as Roach trains its expert: generalised advantage estimation, the
//! clipped surrogate, the value and entropy terms, the KL estimate that
//! stops an update early, and the exploration prior's KL on the states
//! that led to a termination (which steps, and which prior, per action
//! dimension).

use tch::{Kind, Tensor};

use super::beta::Beta;
use super::reward::Termination;

/// Advantages and returns of one environment's rollout, by generalised
/// advantage estimation (Schulman et al. 2016).
///
/// `rewards[t]`, `values[t]` and `terminated[t]` belong to step t; a step
/// that terminated the episode (a collision, reaching the end) is not
/// bootstrapped, and the advantage does not flow back across it. A rollout
/// cut by its length, not by the episode, bootstraps from `last_value`, the
/// value of the state after its last step.
pub fn gae(
    rewards: &[f32],
    values: &[f32],
    terminated: &[bool],
    last_value: f32,
    gamma: f32,
    lambda: f32,
) -> (Vec<f32>, Vec<f32>) {
    let n = rewards.len();
    assert!(
        values.len() == n && terminated.len() == n,
        "gae: {n} rewards, {} values, {} termination flags",
        values.len(),
        terminated.len()
    );
    let mut advantages = vec![0.0; n];
    let mut running = 0.0;
    for t in (0..n).rev() {
        let next_value = if t + 1 < n { values[t + 1] } else { last_value };
        let carry = if terminated[t] { 0.0 } else { 1.0 };
        let delta = rewards[t] + gamma * next_value * carry - values[t];
        running = delta + gamma * lambda * carry * running;
        advantages[t] = running;
    }
    let returns = advantages.iter().zip(values).map(|(a, v)| a + v).collect();
    (advantages, returns)
}

/// The coefficients of the PPO loss.
#[derive(Debug, Clone, Copy)]
pub struct PpoCoefficients {
    /// The ratio clip range (Roach: 0.2).
    pub clip: f64,
    /// Weight of the value loss (Roach: 0.5).
    pub value: f64,
    /// Weight of the entropy bonus (Roach: 0.01).
    pub entropy: f64,
}

impl Default for PpoCoefficients {
    fn default() -> Self {
        Self {
            clip: 0.2,
            value: 0.5,
            entropy: 0.01,
        }
    }
}

/// The terms of one PPO minibatch loss.
#[derive(Debug)]
pub struct PpoLoss {
    /// The clipped surrogate, negated (to minimise).
    pub policy: Tensor,
    /// Mean squared error of the value head against the returns.
    pub value: Tensor,
    /// Mean entropy of the policy (the bonus is `-coef * entropy`).
    pub entropy: Tensor,
    /// policy + value coef * value - entropy coef * entropy.
    pub total: Tensor,
    /// KL(old || new) estimated from the samples, `mean((r - 1) - ln r)`:
    /// the quantity an update stops early on.
    pub approx_kl: f64,
    /// The fraction of samples whose ratio was clipped.
    pub clip_fraction: f64,
}

/// The PPO loss of a minibatch: `new_log_prob`, `entropy` and `value` from
/// the current network, `old_log_prob`, `advantages` and `returns` from the
/// rollout (all 1-D, one entry per sample).
pub fn ppo_loss(
    new_log_prob: &Tensor,
    old_log_prob: &Tensor,
    advantages: &Tensor,
    value: &Tensor,
    returns: &Tensor,
    entropy: &Tensor,
    k: PpoCoefficients,
) -> PpoLoss {
    let log_ratio = new_log_prob - old_log_prob;
    let ratio = log_ratio.exp();
    let surrogate = &ratio * advantages;
    let clipped = ratio.clamp(1.0 - k.clip, 1.0 + k.clip) * advantages;
    let policy = -surrogate.minimum(&clipped).mean(Kind::Float);
    let value_loss = (value - returns).square().mean(Kind::Float);
    let entropy = entropy.mean(Kind::Float);
    let total = &policy + k.value * &value_loss - k.entropy * &entropy;
    let (approx_kl, clip_fraction) = tch::no_grad(|| {
        let kl = ((&ratio - 1.0) - &log_ratio)
            .mean(Kind::Float)
            .double_value(&[]);
        let clipped = (&ratio - 1.0)
            .abs()
            .gt(k.clip)
            .to_kind(Kind::Float)
            .mean(Kind::Float)
            .double_value(&[]);
        (kl, clipped)
    });
    PpoLoss {
        policy,
        value: value_loss,
        entropy,
        total,
        approx_kl,
        clip_fraction,
    }
}

/// The exploration prior's term: the KL(policy || prior) of the action
/// dimensions `mask` marks ([n, 2], 1.0 where Roach pulls that dimension
/// towards its prior within the last steps before a termination: braking
/// before a collision, accelerating before being blocked, uniform steering
/// before leaving the route), summed over the dimensions and averaged over
/// the samples with any mark; zero when none is marked.
pub fn exploration_loss(policy: &Beta, prior: &Beta, mask: &Tensor) -> Tensor {
    let kl = policy.kl_per_dim(prior);
    let marked = mask.amax(-1, false).sum(Kind::Float).clamp_min(1.0);
    (kl * mask).sum(Kind::Float) / marked
}

/// Expert actions are kept this far inside (0, 1): the policy's mode
/// reaches an end only as a concentration reaches 1 (the softplus of minus
/// infinity), so a target on the end would drive the head into the
/// softplus's flat tail, where its gradient vanishes.
pub const IMITATION_MARGIN: f32 = 0.01;

/// The policy's action for the controls an expert applied: the inverse of
/// Roach's mapping ([`super::learner::controls`]) with the acceleration
/// throttle - brake, kept [`IMITATION_MARGIN`] inside (0, 1).
pub fn expert_action(throttle: f32, brake: f32, steer: f32) -> [f32; 2] {
    let inside = |x: f32| x.clamp(IMITATION_MARGIN, 1.0 - IMITATION_MARGIN);
    let acceleration = (throttle - brake).clamp(-1.0, 1.0);
    [
        inside((acceleration + 1.0) / 2.0),
        inside((steer.clamp(-1.0, 1.0) + 1.0) / 2.0),
    ]
}

/// The imitation term: the L1 distance between the policy's mode (the
/// action it drives with at evaluation, Roach's rule) and the expert's
/// action (`expert`, [n, 2]), summed over the two dimensions and averaged
/// over the samples `mask` marks (`[n]`, 1.0 where the simulator labelled
/// the step); zero when none is marked. Behaviour cloning on the states
/// the policy itself visits (DAgger's rule with the learner driving).
///
/// Not the expert actions' log-likelihood: the expert's labels are points,
/// often at an end (a full brake, throttle or coasting), and a Beta's
/// log-density at an end pulls its concentrations to 1 without bound;
/// in a run with that term the acceleration head went flat (1 + softplus
/// of a large negative number, whose gradient vanishes) and never came
/// back, while the steering concentrated to about 1,200. The L1 of the mode
/// leaves the spread to PPO and its entropy bonus.
pub fn imitation_loss(policy: &Beta, expert: &Tensor, mask: &Tensor) -> Tensor {
    let distance = (policy.mode_of_concentrated() - expert)
        .abs()
        .sum_dim_intlist(-1, false, Kind::Float);
    let marked = mask.sum(Kind::Float).clamp_min(1.0);
    (distance * mask).sum(Kind::Float) / marked
}

/// Roach's exploration prior of a termination, per action dimension
/// (acceleration, steer): the Beta parameters the steps before it are
/// pulled towards, `None` for a dimension it says nothing of. Brake before
/// a collision or a red light, accelerate before being blocked, steer
/// anywhere (uniform) before leaving the route.
fn exploration_prior(t: Termination) -> [Option<[f32; 2]>; 2] {
    match t {
        Termination::Collision | Termination::RedLight => [Some([1.0, 2.5]), None],
        Termination::Blocked => [Some([2.5, 1.0]), None],
        Termination::Deviation => [None, Some([1.0, 1.0])],
        Termination::Other | Termination::Completed => [None, None],
    }
}

/// The exploration prior of each of one vehicle's steps, given each step's
/// termination and whether it ends a chain: the last `steps` steps up to a
/// termination, not reaching back past an earlier chain end, take its
/// prior.
pub fn exploration_marks(
    ends: &[(Option<Termination>, bool)],
    steps: usize,
) -> Vec<[Option<[f32; 2]>; 2]> {
    let mut marks = vec![[None, None]; ends.len()];
    for (t, (termination, _)) in ends.iter().enumerate() {
        let Some(prior) = termination.map(exploration_prior) else {
            continue;
        };
        for back in (0..=t).rev().take(steps) {
            if back < t && ends[back].1 {
                break;
            }
            marks[back] = prior;
        }
    }
    marks
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f32, b: f32) -> bool {
        (a - b).abs() < 1e-5
    }

    #[test]
    fn gae_by_hand() {
        // gamma 0.9, lambda 0.5; values 1, 2, 3; last value 4.
        // deltas: 1 + 0.9*2 - 1 = 1.8; 0 + 0.9*3 - 2 = 0.7; 2 + 0.9*4 - 3 = 2.6
        // advantages from the back: 2.6; 0.7 + 0.45*2.6 = 1.87; 1.8 + 0.45*1.87 = 2.6415
        let (adv, ret) = gae(
            &[1.0, 0.0, 2.0],
            &[1.0, 2.0, 3.0],
            &[false; 3],
            4.0,
            0.9,
            0.5,
        );
        for (got, want) in adv.iter().zip([2.6415, 1.87, 2.6]) {
            assert!(close(*got, want), "{adv:?}");
        }
        for (got, want) in ret.iter().zip([3.6415, 3.87, 5.6]) {
            assert!(close(*got, want), "{ret:?}");
        }
        // A termination at step 1: no bootstrap from step 2, no flow across it.
        // step 2: 2 + 0.9*4 - 3 = 2.6; step 1: 0 - 2 = -2; step 0: 1.8 + 0.45*(-2) = 0.9
        let (adv, _) = gae(
            &[1.0, 0.0, 2.0],
            &[1.0, 2.0, 3.0],
            &[false, true, false],
            4.0,
            0.9,
            0.5,
        );
        for (got, want) in adv.iter().zip([0.9, -2.0, 2.6]) {
            assert!(close(*got, want), "{adv:?}");
        }
    }

    #[test]
    fn ppo_loss_by_hand() {
        // Two samples: ratios e^0.5 = 1.6487 (advantage +1, clipped to 1.2)
        // and e^-0.1 = 0.9048 (advantage -2, inside the clip: -1.8097).
        // policy = -mean(min(1.6487, 1.2), min(-1.8097, -1.8097)) = -(1.2 - 1.8097)/2 = 0.30484
        let new = Tensor::from_slice(&[0.5_f32, -0.1]);
        let old = Tensor::from_slice(&[0.0_f32, 0.0]);
        let adv = Tensor::from_slice(&[1.0_f32, -2.0]);
        let value = Tensor::from_slice(&[1.0_f32, 0.0]);
        let returns = Tensor::from_slice(&[0.0_f32, 2.0]);
        let entropy = Tensor::from_slice(&[0.3_f32, 0.1]);
        let l = ppo_loss(
            &new,
            &old,
            &adv,
            &value,
            &returns,
            &entropy,
            PpoCoefficients::default(),
        );
        let get = |t: &Tensor| t.double_value(&[]) as f32;
        let ratio1 = 0.5_f32.exp();
        let ratio2 = (-0.1_f32).exp();
        assert!(
            close(get(&l.policy), -(1.2 - 2.0 * ratio2) / 2.0),
            "{}",
            get(&l.policy)
        );
        assert!(close(get(&l.value), (1.0 + 4.0) / 2.0));
        assert!(close(get(&l.entropy), 0.2));
        assert!(close(
            get(&l.total),
            get(&l.policy) + 0.5 * 2.5 - 0.01 * 0.2
        ));
        let kl = ((ratio1 - 1.0 - 0.5) + (ratio2 - 1.0 + 0.1)) / 2.0;
        assert!((l.approx_kl as f32 - kl).abs() < 1e-5, "{}", l.approx_kl);
        assert!((l.clip_fraction - 0.5).abs() < 1e-9);
    }

    #[test]
    fn the_surrogate_gradient_stops_outside_the_clip() {
        // A ratio already past 1 + clip with a positive advantage gets no
        // gradient; one inside gets d/dlp (r * A) = r * A.
        let new = Tensor::from_slice(&[0.5_f32, 0.05]).set_requires_grad(true);
        let old = Tensor::from_slice(&[0.0_f32, 0.0]);
        let adv = Tensor::from_slice(&[1.0_f32, 1.0]);
        let zeros = Tensor::zeros([2], (Kind::Float, tch::Device::Cpu));
        let l = ppo_loss(
            &new,
            &old,
            &adv,
            &zeros,
            &zeros,
            &zeros,
            PpoCoefficients::default(),
        );
        l.policy.backward();
        let grad = Vec::<f32>::try_from(new.grad()).unwrap();
        assert!(close(grad[0], 0.0), "{grad:?}");
        assert!(close(grad[1], -0.05_f32.exp() / 2.0), "{grad:?}");
    }

    #[test]
    fn the_exploration_term_averages_the_marked_dimensions_of_marked_samples() {
        // Row 0: acceleration Beta(2, 2), steer uniform; row 1 the other way.
        let p = Tensor::from_slice(&[2.0_f32, 1.0, 1.0, 2.0]).view([2, 2]);
        let policy = Beta::new(p.shallow_clone(), p);
        let prior = Beta::new(
            Tensor::ones([2, 2], (Kind::Float, tch::Device::Cpu)),
            Tensor::ones([2, 2], (Kind::Float, tch::Device::Cpu)),
        );
        // KL(Beta(2,2) || U) = ln 6 - 5/3; KL(U || U) = 0.
        let k = 6_f32.ln() - 5.0 / 3.0;
        let at = |mask: [f32; 4]| {
            let mask = Tensor::from_slice(&mask).view([2, 2]);
            exploration_loss(&policy, &prior, &mask).double_value(&[]) as f32
        };
        // Both dimensions of row 0: its acceleration's KL, over one sample.
        assert!(close(at([1.0, 1.0, 0.0, 0.0]), k));
        // The steer of row 1 only.
        assert!(close(at([0.0, 0.0, 0.0, 1.0]), k));
        // The acceleration of both rows: k and 0 over two samples.
        assert!(close(at([1.0, 0.0, 1.0, 0.0]), k / 2.0));
        // The steer of row 0 (uniform already) and the acceleration of row 1.
        assert!(close(at([0.0, 1.0, 1.0, 0.0]), 0.0));
        assert!(close(at([0.0; 4]), 0.0));
    }

    #[test]
    fn the_imitation_term_is_the_l1_distance_of_the_mode_on_labelled_samples() {
        // Row 0: acceleration Beta(2, 3) (mode 1/3), steer Beta(3, 1)
        // (mode 1); row 1: Beta(3, 2) for both (mode 2/3).
        let alpha = Tensor::from_slice(&[2.0_f32, 3.0, 3.0, 3.0]).view([2, 2]);
        let beta = Tensor::from_slice(&[3.0_f32, 1.0, 2.0, 2.0]).view([2, 2]);
        let policy = Beta::new(alpha, beta);
        let expert = Tensor::from_slice(&[0.5_f32, 0.9, 0.5, 0.5]).view([2, 2]);
        let at = |mask: [f32; 2]| {
            imitation_loss(&policy, &expert, &Tensor::from_slice(&mask)).double_value(&[]) as f32
        };
        let row0 = (0.5 - 1.0 / 3.0) + (1.0 - 0.9);
        let row1 = 2.0 * (2.0 / 3.0 - 0.5);
        assert!(close(at([1.0, 0.0]), row0));
        assert!(close(at([0.0, 1.0]), row1));
        assert!(close(at([1.0, 1.0]), (row0 + row1) / 2.0));
        assert!(close(at([0.0, 0.0]), 0.0));
    }

    #[test]
    fn expert_controls_map_to_actions_as_roach_kept_inside_the_interval() {
        let [a, s] = expert_action(0.5, 0.0, -0.5);
        assert!(close(a, 0.75) && close(s, 0.25), "{a} {s}");
        // Braking is negative acceleration; the ends stay a margin inside.
        let [a, s] = expert_action(0.0, 1.0, 1.0);
        assert!(
            close(a, IMITATION_MARGIN) && close(s, 1.0 - IMITATION_MARGIN),
            "{a} {s}"
        );
        let [a, _] = expert_action(0.0, 0.3, 0.0);
        assert!(close(a, 0.35), "{a}");
        // The round trip through Roach's mapping gives the controls back.
        let c = super::super::learner::controls(expert_action(0.6, 0.0, 0.2));
        assert!(close(c.throttle, 0.6) && close(c.brake, 0.0) && close(c.steer, 0.2));
    }

    #[test]
    fn the_steps_before_a_termination_take_its_prior_per_dimension() {
        use Termination::{Collision, Deviation, Other};
        const BRAKE: Option<[f32; 2]> = Some([1.0, 2.5]);
        const ANY_STEER: Option<[f32; 2]> = Some([1.0, 1.0]);
        // Steps 0-2 end in a collision (a chain end), 3-6 leave the route,
        // 7 times out, 8-9 go on.
        let mut ends = vec![(None, false); 10];
        ends[2] = (Some(Collision), true);
        ends[6] = (Some(Deviation), true);
        ends[7] = (Some(Other), true);
        let marks = exploration_marks(&ends, 5);
        let want = [
            [BRAKE, None],
            [BRAKE, None],
            [BRAKE, None],
            // The deviation's window of 5 stops at the collision's end.
            [None, ANY_STEER],
            [None, ANY_STEER],
            [None, ANY_STEER],
            [None, ANY_STEER],
            // A timeout suggests nothing; nor do steps with no end ahead.
            [None, None],
            [None, None],
            [None, None],
        ];
        assert_eq!(marks, want);
        // A chain cut without a termination (a step that fell back) stops
        // the window too.
        let ends = [
            (None, false),
            (None, true),
            (None, false),
            (Some(Deviation), true),
        ];
        let marks = exploration_marks(&ends, 10);
        assert_eq!(
            marks,
            [
                [None, None],
                [None, None],
                [None, ANY_STEER],
                [None, ANY_STEER]
            ]
        );
    }
}
