//! One PPO update of the shared learner: GAE over every vehicle's closed
//! transitions, PPO's clipped loss with the exploration prior, and the
//! imitation term over the rollout's labels, the mode episodes' labelled
//! states and the memory of past rollouts.

use super::*;

impl State {
    /// One PPO update over every closed transition.
    pub(super) fn update(&mut self, o: &LearnerOptions) {
        let started = Instant::now();
        let mut missing = Vec::new();
        let mut rows: Vec<Transition> = Vec::new();
        // The mode episodes' transitions: for the imitation term only.
        let mut by_mode: Vec<Transition> = Vec::new();
        let (mut advantages, mut returns) = (Vec::new(), Vec::new());
        let mut priors: Vec<[Option<[f32; 2]>; 2]> = Vec::new();
        for ((world, vehicle), track) in &mut self.tracks {
            if track.closed.len() < o.steps_per_vehicle {
                missing.push(format!("{world}/{vehicle}"));
            }
            let closed = std::mem::take(&mut track.closed);
            // GAE with the chain cut where a trajectory ends (a
            // termination, a truncation or a missing step).
            let n = closed.len();
            let mut adv = vec![0f32; n];
            let mut running = 0f32;
            for t in (0..n).rev() {
                let c = &closed[t];
                let carry = if c.chain_end || t + 1 == n { 0.0 } else { 1.0 };
                let delta = c.reward + o.gamma * c.next_value - c.open.value;
                running = delta + o.gamma * o.lambda * carry * running;
                adv[t] = running;
            }
            let ends: Vec<_> = closed
                .iter()
                .map(|c| (c.termination, c.chain_end))
                .collect();
            let marks = exploration_marks(&ends, o.exploration_steps);
            // Episodes end chains, so no advantage crosses between a mode
            // episode and a sampled one.
            for ((c, a), mark) in closed.into_iter().zip(adv).zip(marks) {
                if c.open.by_mode {
                    by_mode.push(c);
                    continue;
                }
                returns.push(a + c.open.value);
                advantages.push(a);
                priors.push(mark);
                rows.push(c);
            }
        }
        let n = rows.len();
        let mode_steps = by_mode.len();
        by_mode.retain(|c| c.open.expert.is_some());
        let mode_labelled = (o.imitation_weight > 0.0 && !by_mode.is_empty())
            .then(|| LabelledStates::of(&by_mode, o.bev_size));
        let rollout_s = self.rollout_started.elapsed().as_secs_f64();
        let mean_reward = rows.iter().map(|r| f64::from(r.reward)).sum::<f64>() / n.max(1) as f64;
        let s = i64::from(o.bev_size);
        // The rows' views, states and labels (0.5, 0.5 where unlabelled).
        let inputs = LabelledStates::of(&rows, o.bev_size);
        let action = Tensor::from_slice(
            &rows
                .iter()
                .flat_map(|r| r.open.action)
                .collect::<Vec<f32>>(),
        )
        .view([n as i64, 2]);
        let old_log_prob =
            Tensor::from_slice(&rows.iter().map(|r| r.open.log_prob).collect::<Vec<f32>>());
        let advantages = Tensor::from_slice(&advantages);
        let returns = Tensor::from_slice(&returns);
        let prior_tensor = |part: fn(&Option<[f32; 2]>) -> f32| {
            Tensor::from_slice(&priors.iter().flatten().map(part).collect::<Vec<f32>>())
                .view([n as i64, 2])
        };
        let mask = prior_tensor(|p| f32::from(u8::from(p.is_some())));
        let labelled = rows.iter().filter(|r| r.open.expert.is_some()).count();
        // The imitation term's mask of labelled rows, only when it is learnt.
        let imitation = (o.imitation_weight > 0.0 && labelled > 0).then(|| {
            let mask = rows
                .iter()
                .map(|r| f32::from(u8::from(r.open.expert.is_some())))
                .collect::<Vec<f32>>();
            Tensor::from_slice(&mask)
        });
        let prior_alpha = prior_tensor(|p| p.map_or(1.0, |ab| ab[0]));
        let prior_beta = prior_tensor(|p| p.map_or(1.0, |ab| ab[1]));
        let (mut policy_sum, mut value_sum, mut entropy_sum, mut clip_sum) = (0.0, 0.0, 0.0, 0.0);
        let (mut imitation_sum, mut memory_sum, mut mode_sum) = (0.0, 0.0, 0.0);
        let (memory_states, memory_braking_states) = (self.memory.len(), self.memory.braking_len());
        let memory_braking_share =
            self.memory.braking_seen() as f64 / self.memory.seen().max(1) as f64;
        // Keyed apart from the minibatch order ("memory", "offer").
        let mut draws = SplitMix64::keyed(&[o.seed, self.updates + 1, 0x6d65_6d6f_7279]);
        let (mut minibatches, mut approx_kl, mut epochs_run) = (0usize, 0.0, 0);
        let mut order: Vec<i64> = (0..n as i64).collect();
        let mut mode_order: Vec<i64> = (0..by_mode.len() as i64).collect();
        let mb = o.minibatch.max(1);
        // Minibatches per epoch: PPO's; in a rollout of mode episodes only,
        // as many as their states fill.
        let chunks = if n > 0 { n } else { by_mode.len() }.div_ceil(mb);
        'epochs: for epoch in 0..o.epochs {
            epochs_run = epoch + 1;
            let mut g = SplitMix64::keyed(&[o.seed, self.updates + 1, epoch as u64]);
            shuffle(&mut order, &mut g);
            shuffle(&mut mode_order, &mut g);
            for c in 0..chunks {
                let chunk = &order[(c * mb).min(n)..((c + 1) * mb).min(n)];
                // The imitation terms with the number of states each covers.
                let mut parts: Vec<(Tensor, f64)> = Vec::with_capacity(3);
                let mut ppo = None;
                if !chunk.is_empty() {
                    let idx = Tensor::from_slice(chunk);
                    let out = self.net.forward(
                        &inputs.bev.index_select(0, &idx),
                        &inputs.state.index_select(0, &idx),
                    );
                    let adv = advantages.index_select(0, &idx);
                    let adv = if chunk.len() > 1 {
                        (&adv - adv.mean(Kind::Float)) / (adv.std(true) + 1e-8)
                    } else {
                        adv
                    };
                    let a = action.index_select(0, &idx);
                    let loss = ppo_loss(
                        &out.dist.log_prob(&a),
                        &old_log_prob.index_select(0, &idx),
                        &adv,
                        &out.value,
                        &returns.index_select(0, &idx),
                        &out.dist.entropy(),
                        o.ppo,
                    );
                    let prior = Beta::new(
                        prior_alpha.index_select(0, &idx),
                        prior_beta.index_select(0, &idx),
                    );
                    let explore = exploration_loss(&out.dist, &prior, &mask.index_select(0, &idx));
                    if let Some(mask) = &imitation {
                        let mask = mask.index_select(0, &idx);
                        let targets = inputs.expert.index_select(0, &idx);
                        let term = imitation_loss(&out.dist, &targets, &mask);
                        imitation_sum += term.double_value(&[]);
                        parts.push((term, mask.sum(Kind::Float).double_value(&[])));
                    }
                    ppo = Some((&loss.total + o.exploration_weight * explore, loss));
                }
                if o.imitation_weight > 0.0 {
                    // The mean L1 over the minibatch's labelled rows, its
                    // share of the mode episodes' states (each once per
                    // epoch) and as many states of past rollouts as it has
                    // rows (or mode states, in a rollout of those only).
                    let mut recalled = chunk.len();
                    if let Some(states) = &mode_labelled {
                        let m = mode_order.len();
                        let part = &mode_order[c * m / chunks..(c + 1) * m / chunks];
                        if let Some(term) = states.imitation(&self.net, part) {
                            mode_sum += term.double_value(&[]);
                            parts.push((term, part.len() as f64));
                        }
                        if chunk.is_empty() {
                            recalled = part.len();
                        }
                    }
                    if let Some(past) = self.memory.draw(recalled, s, &mut draws) {
                        let term = imitation_on(&self.net, &past.bev, &past.state, &past.expert);
                        memory_sum += term.double_value(&[]);
                        parts.push((term, recalled as f64));
                    }
                }
                let states: f64 = parts.iter().map(|(_, n)| n).sum();
                let mut total = ppo.as_ref().map(|(total, _)| total.shallow_clone());
                if states > 0.0 {
                    for (term, k) in parts {
                        let weighted = term * (o.imitation_weight * k / states);
                        total = Some(match total {
                            Some(t) => t + weighted,
                            None => weighted,
                        });
                    }
                }
                let Some(total) = total else {
                    continue;
                };
                self.adam.zero_grad();
                total.backward();
                self.adam.step();
                minibatches += 1;
                if let Some((_, loss)) = ppo {
                    policy_sum += loss.policy.double_value(&[]);
                    value_sum += loss.value.double_value(&[]);
                    entropy_sum += loss.entropy.double_value(&[]);
                    clip_sum += loss.clip_fraction;
                    approx_kl = loss.approx_kl;
                    if o.target_kl > 0.0 && approx_kl > 1.5 * o.target_kl {
                        break 'epochs;
                    }
                }
            }
        }
        if imitation.is_some() || mode_labelled.is_some() {
            let mut g = SplitMix64::keyed(&[o.seed, self.updates + 1, 0x6f_6666_6572]);
            for r in rows.iter().chain(&by_mode) {
                if let Some(expert) = r.open.expert {
                    self.memory
                        .offer(&r.open.bev, &r.open.state, expert, &mut g);
                }
            }
        }
        self.updates += 1;
        let m = minibatches.max(1) as f64;
        let line = UpdateLog {
            update: self.updates,
            total_steps: self.total_steps,
            samples: n,
            mean_reward,
            trajectory_returns: std::mem::take(&mut self.finished_returns),
            terminations: std::mem::take(&mut self.terminations),
            deviations: std::mem::take(&mut self.deviations),
            policy_loss: policy_sum / m,
            value_loss: value_sum / m,
            entropy: entropy_sum / m,
            approx_kl,
            clip_fraction: clip_sum / m,
            imitation_loss: imitation_sum / m,
            labelled,
            memory_imitation_loss: memory_sum / m,
            memory_states,
            memory_braking_states,
            memory_braking_share,
            mode_steps,
            mode_imitation_loss: mode_sum / m,
            epochs: epochs_run,
            rollout_s,
            update_s: started.elapsed().as_secs_f64(),
            missing_vehicles: missing,
        };
        tracing::info!(
            update = line.update,
            steps = line.total_steps,
            samples = line.samples,
            mean_reward = format!("{:.3}", line.mean_reward),
            finished = line.trajectory_returns.len(),
            kl = format!("{:.4}", line.approx_kl),
            update_s = format!("{:.1}", line.update_s),
            "PPO update"
        );
        self.log.push(line);
        if let Some(mut f) = self.on_update.take() {
            f(&LearnerView {
                vs: &self.vs,
                adam: &self.adam,
                log: &self.log,
                options: o,
                config: self.net.config(),
            });
            self.on_update = Some(f);
        }
        self.rollout_started = Instant::now();
    }
}

/// Fisher-Yates with the update's generator.
fn shuffle(order: &mut [i64], g: &mut SplitMix64) {
    for i in (1..order.len()).rev() {
        let j = (g.next_u64() % (i as u64 + 1)) as usize;
        order.swap(i, j);
    }
}

/// Transitions as network inputs and imitation targets (an unlabelled
/// row's target is (0.5, 0.5), for a mask to leave out).
struct LabelledStates {
    bev: Tensor,
    state: Tensor,
    expert: Tensor,
}

impl LabelledStates {
    fn of(rows: &[Transition], bev_size: u32) -> Self {
        let (n, s) = (rows.len() as i64, i64::from(bev_size));
        let bev: Vec<u8> = rows
            .iter()
            .flat_map(|r| r.open.bev.iter().copied())
            .collect();
        let state: Vec<f32> = rows.iter().flat_map(|r| r.open.state).collect();
        let expert: Vec<f32> = rows
            .iter()
            .flat_map(|r| r.open.expert.unwrap_or([0.5, 0.5]))
            .collect();
        Self {
            bev: Tensor::from_slice(&bev).view([n, 12, s, s]),
            state: Tensor::from_slice(&state).view([n, STATE_DIM as i64]),
            expert: Tensor::from_slice(&expert).view([n, 2]),
        }
    }

    /// The imitation term on the states `rows` picks; `None` for none.
    fn imitation(&self, net: &RoachPolicy, rows: &[i64]) -> Option<Tensor> {
        if rows.is_empty() {
            return None;
        }
        let idx = Tensor::from_slice(rows);
        Some(imitation_on(
            net,
            &self.bev.index_select(0, &idx),
            &self.state.index_select(0, &idx),
            &self.expert.index_select(0, &idx),
        ))
    }
}

/// The imitation term on states whose every row is labelled.
fn imitation_on(net: &RoachPolicy, bev: &Tensor, state: &Tensor, expert: &Tensor) -> Tensor {
    let ones = Tensor::ones([expert.size()[0]], (Kind::Float, Device::Cpu));
    imitation_loss(&net.forward(bev, state).dist, expert, &ones)
}
