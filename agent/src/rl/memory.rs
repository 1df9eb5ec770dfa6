//! DAgger's aggregated dataset for the imitation term (`expert train
//! --imitate W --imitate-memory N`): the labelled states of past rollouts,
//! kept as a uniform sample of every labelled state the learner has seen.
//!
//! PPO learns from its current rollout only, so without it the imitation
//! term pulls on the states the last 1,024 steps happened to visit: a turn
//! the policy drove well ten updates ago, and does not visit now, is
//! labelled nowhere in the update. DAgger keeps every labelled state; this
//! keeps a reservoir of `N` of them (Vitter's algorithm R: after `n`
//! offers each offered state is in the memory with probability `N / n`),
//! because a 96 x 96 view is 110 KB.
//!
//! Braking is a minority of those labels (the training log counts the
//! share), so a uniform sample teaches it less than driving on. With a
//! braking share (`--imitate-braking S`) the states the expert brakes in
//! are also kept in a reservoir of their own, of the same capacity, and
//! that share of every draw comes from it.
//!
//! The memory is not written into the checkpoint (8,192 states are about
//! 0.9 GB): a resumed run starts with an empty one.

use tch::Tensor;

use super::observe::STATE_DIM;
use super::rng::SplitMix64;

/// A uniform reservoir of labelled states, stored flat.
struct Reservoir {
    capacity: usize,
    bev_len: usize,
    bev: Vec<u8>,
    state: Vec<f32>,
    expert: Vec<f32>,
    seen: u64,
}

impl Reservoir {
    fn new(capacity: usize, bev_len: usize) -> Self {
        Self {
            capacity,
            bev_len,
            bev: Vec::new(),
            state: Vec::new(),
            expert: Vec::new(),
            seen: 0,
        }
    }

    fn len(&self) -> usize {
        self.expert.len() / 2
    }

    /// Kept while there is room, then in place of a random one with
    /// probability capacity / seen.
    fn offer(
        &mut self,
        bev: &[u8],
        state: &[f32; STATE_DIM],
        expert: [f32; 2],
        g: &mut SplitMix64,
    ) {
        self.seen += 1;
        if self.capacity == 0 {
            return;
        }
        if self.len() < self.capacity {
            self.bev.extend_from_slice(bev);
            self.state.extend_from_slice(state);
            self.expert.extend_from_slice(&expert);
            return;
        }
        let j = g.next_u64() % self.seen;
        let Some(slot) = usize::try_from(j).ok().filter(|&j| j < self.capacity) else {
            return;
        };
        self.bev[slot * self.bev_len..(slot + 1) * self.bev_len].copy_from_slice(bev);
        self.state[slot * STATE_DIM..(slot + 1) * STATE_DIM].copy_from_slice(state);
        self.expert[slot * 2..slot * 2 + 2].copy_from_slice(&expert);
    }

    /// Appends `k` rows drawn uniformly with replacement (none when empty).
    fn draw_into(&self, k: usize, rows: &mut Rows, g: &mut SplitMix64) {
        let n = self.len() as u64;
        if n == 0 {
            return;
        }
        for _ in 0..k {
            let i = (g.next_u64() % n) as usize;
            rows.bev
                .extend_from_slice(&self.bev[i * self.bev_len..(i + 1) * self.bev_len]);
            rows.state
                .extend_from_slice(&self.state[i * STATE_DIM..(i + 1) * STATE_DIM]);
            rows.expert
                .extend_from_slice(&self.expert[i * 2..i * 2 + 2]);
        }
    }
}

/// Rows being drawn, flat.
struct Rows {
    bev: Vec<u8>,
    state: Vec<f32>,
    expert: Vec<f32>,
}

/// Labelled states of past rollouts: a uniform reservoir of all of them
/// and, with a braking share, one of the states the expert brakes in.
pub struct ImitationMemory {
    all: Reservoir,
    braking: Reservoir,
    braking_share: f64,
    /// Braking states offered so far (counted with or without a share).
    braking_seen: u64,
}

/// States drawn from the memory, as the network's inputs and the labels.
pub struct Drawn {
    /// Bird's-eye views, `[k, 12, s, s]` bytes.
    pub bev: Tensor,
    /// State vectors, `[k, STATE_DIM]`.
    pub state: Tensor,
    /// The rule-based expert's actions, `[k, 2]`.
    pub expert: Tensor,
}

/// Whether an expert action (acceleration mapped to [0, 1], 0.5 coasting)
/// brakes.
fn brakes(expert: [f32; 2]) -> bool {
    expert[0] < 0.5
}

impl ImitationMemory {
    /// An empty memory of `capacity` states whose views are `bev_len`
    /// bytes, drawing `braking_share` (0 to 1) of every draw from the
    /// braking states; it allocates as it fills.
    pub fn new(capacity: usize, bev_len: usize, braking_share: f64) -> Self {
        let braking = if braking_share > 0.0 { capacity } else { 0 };
        Self {
            all: Reservoir::new(capacity, bev_len),
            braking: Reservoir::new(braking, bev_len),
            braking_share,
            braking_seen: 0,
        }
    }

    /// States held (the braking reservoir's copies not counted).
    pub fn len(&self) -> usize {
        self.all.len()
    }

    /// Braking states held in their own reservoir (0 without a share).
    pub fn braking_len(&self) -> usize {
        self.braking.len()
    }

    /// Whether it holds nothing.
    pub fn is_empty(&self) -> bool {
        self.all.len() == 0
    }

    /// States offered so far.
    pub fn seen(&self) -> u64 {
        self.all.seen
    }

    /// Of the states offered so far, those the expert brakes in.
    pub fn braking_seen(&self) -> u64 {
        self.braking_seen
    }

    /// Offers one labelled state: to the uniform reservoir, and to the
    /// braking one if the expert brakes there.
    ///
    /// # Panics
    /// If the view is not `bev_len` bytes.
    pub fn offer(
        &mut self,
        bev: &[u8],
        state: &[f32; STATE_DIM],
        expert: [f32; 2],
        g: &mut SplitMix64,
    ) {
        assert_eq!(bev.len(), self.all.bev_len, "a view of another size");
        self.all.offer(bev, state, expert, g);
        if brakes(expert) {
            self.braking_seen += 1;
            if self.braking.capacity > 0 {
                self.braking.offer(bev, state, expert, g);
            }
        }
    }

    /// Of `k` rows drawn, those taken from the braking states: the share of
    /// them, rounded, while there are any.
    fn braking_rows(&self, k: usize) -> usize {
        if self.braking.len() == 0 {
            return 0;
        }
        ((k as f64 * self.braking_share).round() as usize).min(k)
    }

    /// `k` states drawn with replacement, the braking share of them
    /// (rounded) from the braking states while there are any, the rest
    /// uniformly; `None` when empty. `side` is the view's side (`bev_len`
    /// is 12 side^2).
    pub fn draw(&self, k: usize, side: i64, g: &mut SplitMix64) -> Option<Drawn> {
        if self.is_empty() || k == 0 {
            return None;
        }
        let braking = self.braking_rows(k);
        let mut rows = Rows {
            bev: Vec::with_capacity(k * self.all.bev_len),
            state: Vec::with_capacity(k * STATE_DIM),
            expert: Vec::with_capacity(k * 2),
        };
        self.braking.draw_into(braking, &mut rows, g);
        self.all.draw_into(k - braking, &mut rows, g);
        let k = k as i64;
        Some(Drawn {
            bev: Tensor::from_slice(&rows.bev).view([k, 12, side, side]),
            state: Tensor::from_slice(&rows.state).view([k, STATE_DIM as i64]),
            expert: Tensor::from_slice(&rows.expert).view([k, 2]),
        })
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used)]
mod tests {
    use super::*;

    const SIDE: i64 = 2;
    const BEV: usize = 12 * 4;

    /// A state whose every field encodes `i`, so that a drawn row can be
    /// checked to hang together.
    fn row(i: u32) -> (Vec<u8>, [f32; STATE_DIM], [f32; 2]) {
        let b = (i % 251) as u8;
        (vec![b; BEV], [i as f32; STATE_DIM], [i as f32, -(i as f32)])
    }

    fn offer(m: &mut ImitationMemory, range: std::ops::Range<u32>, g: &mut SplitMix64) {
        for i in range {
            let (bev, state, expert) = row(i);
            m.offer(&bev, &state, expert, g);
        }
    }

    #[test]
    fn it_fills_then_holds_its_capacity() {
        let mut g = SplitMix64::new(1);
        let mut m = ImitationMemory::new(10, BEV, 0.0);
        assert!(m.draw(4, SIDE, &mut g).is_none());
        offer(&mut m, 0..7, &mut g);
        assert_eq!((m.len(), m.seen()), (7, 7));
        offer(&mut m, 7..100, &mut g);
        assert_eq!((m.len(), m.seen()), (10, 100));
        assert_eq!(m.all.bev.len(), 10 * BEV);
    }

    #[test]
    fn drawn_rows_hang_together() {
        let mut g = SplitMix64::new(2);
        let mut m = ImitationMemory::new(50, BEV, 0.0);
        offer(&mut m, 0..400, &mut g);
        let d = m.draw(64, SIDE, &mut g).unwrap();
        assert_eq!(d.bev.size(), [64, 12, SIDE, SIDE]);
        let bev: Vec<u8> = Vec::try_from(d.bev.flatten(0, -1)).unwrap();
        let state: Vec<f32> = Vec::try_from(d.state.flatten(0, -1)).unwrap();
        let expert: Vec<f32> = Vec::try_from(d.expert.flatten(0, -1)).unwrap();
        for r in 0..64 {
            let i = expert[2 * r];
            assert_eq!(expert[2 * r + 1], -i);
            assert!(
                state[r * STATE_DIM..(r + 1) * STATE_DIM]
                    .iter()
                    .all(|&s| s == i)
            );
            let b = (i as u32 % 251) as u8;
            assert!(
                bev[r * BEV..(r + 1) * BEV].iter().all(|&v| v == b),
                "row {r}"
            );
        }
    }

    /// Algorithm R keeps every offered state with the same probability: of
    /// 10,000 offers into 1,000 places, the first half's share is about a
    /// half (a first-in-first-out memory would keep none of it; keeping the
    /// first ones, all).
    #[test]
    fn the_sample_is_uniform_over_everything_offered() {
        let mut g = SplitMix64::new(3);
        let mut m = ImitationMemory::new(1000, BEV, 0.0);
        offer(&mut m, 0..10_000, &mut g);
        let early = m.all.expert.chunks(2).filter(|e| e[0] < 5000.0).count();
        assert!(
            (430..=570).contains(&early),
            "{early} of 1000 from the first half"
        );
        let first_tenth = m.all.expert.chunks(2).filter(|e| e[0] < 1000.0).count();
        assert!(
            (60..=140).contains(&first_tenth),
            "{first_tenth} from the first tenth"
        );
    }

    #[test]
    fn a_memory_of_nothing_keeps_nothing() {
        let mut g = SplitMix64::new(4);
        let mut m = ImitationMemory::new(0, BEV, 0.0);
        offer(&mut m, 0..10, &mut g);
        assert!(m.is_empty());
        assert_eq!(m.seen(), 10);
    }

    /// One state in a hundred brakes (its label's acceleration under
    /// 0.5): uniform draws hold as many as the uniform reservoir does
    /// (about 1 %), a braking share of a quarter holds a quarter of every
    /// draw, and the uniform reservoir is the same as without the share.
    #[test]
    fn a_braking_share_draws_that_share_from_the_braking_states() {
        let label = |i: u32| {
            if i.is_multiple_of(100) {
                [0.2, 0.5]
            } else {
                [0.9, 0.5]
            }
        };
        let fill = |share: f64| {
            let mut g = SplitMix64::new(5);
            let mut m = ImitationMemory::new(1_000, BEV, share);
            for i in 0..2_000 {
                let (bev, state, _) = row(i);
                m.offer(&bev, &state, label(i), &mut g);
            }
            m
        };
        let braking_in = |m: &ImitationMemory, k: usize| {
            let mut g = SplitMix64::new(6);
            let d = m.draw(k, SIDE, &mut g).unwrap();
            let expert: Vec<f32> = Vec::try_from(d.expert.flatten(0, -1)).unwrap();
            expert.chunks(2).filter(|e| brakes([e[0], e[1]])).count()
        };
        let (plain, shared) = (fill(0.0), fill(0.25));
        assert_eq!((plain.braking_len(), plain.braking_seen()), (0, 20));
        assert_eq!((shared.braking_len(), shared.braking_seen()), (20, 20)); // all fit
        assert_eq!((shared.len(), shared.seen()), (1_000, 2_000));
        assert_eq!(plain.all.expert, shared.all.expert);
        let held = plain
            .all
            .expert
            .chunks(2)
            .filter(|e| brakes([e[0], e[1]]))
            .count();
        let uniform = braking_in(&plain, 4_000);
        println!("uniform: {held} of 1000 held, {uniform} of 4000 drawn brake");
        assert!((5..=20).contains(&held), "{held}");
        let expected = 4.0 * held as f64;
        assert!(
            (uniform as f64 - expected).abs() < 0.4 * expected,
            "{uniform}, {expected}"
        );
        // A quarter from the braking states, and the uniform rest's 1 %.
        let drawn = braking_in(&shared, 4_000) as f64;
        let expected = 1_000.0 + 3.0 * held as f64;
        assert!(
            (drawn - expected).abs() < 0.4 * 3.0 * held as f64,
            "{drawn}, {expected}"
        );
        assert_eq!(
            [0, 1, 6, 8].map(|k| shared.braking_rows(k)),
            [0, 0, 2, 2] // 0.25 rounds down, 1.5 up
        );
        // An empty braking reservoir takes nothing from the draw.
        let mut g = SplitMix64::new(7);
        let mut none = ImitationMemory::new(10, BEV, 0.5);
        offer(&mut none, 1..11, &mut g); // accelerations of 1 and more
        assert_eq!((none.braking_len(), none.braking_rows(8)), (0, 0));
        assert_eq!(none.draw(8, SIDE, &mut g).unwrap().expert.size(), [8, 2]);
    }
}
