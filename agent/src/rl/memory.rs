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
//! The memory is not written into the checkpoint (8,192 states are about
//! 0.9 GB): a resumed run starts with an empty one.

use tch::Tensor;

use super::observe::STATE_DIM;
use super::rng::SplitMix64;

/// A uniform reservoir of labelled states, stored flat.
pub struct ImitationMemory {
    capacity: usize,
    bev_len: usize,
    bev: Vec<u8>,
    state: Vec<f32>,
    expert: Vec<f32>,
    seen: u64,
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

impl ImitationMemory {
    /// An empty memory of `capacity` states whose views are `bev_len`
    /// bytes; it allocates as it fills.
    pub fn new(capacity: usize, bev_len: usize) -> Self {
        Self {
            capacity,
            bev_len,
            bev: Vec::new(),
            state: Vec::new(),
            expert: Vec::new(),
            seen: 0,
        }
    }

    /// States held.
    pub fn len(&self) -> usize {
        self.expert.len() / 2
    }

    /// Whether it holds nothing.
    pub fn is_empty(&self) -> bool {
        self.expert.is_empty()
    }

    /// States offered so far.
    pub fn seen(&self) -> u64 {
        self.seen
    }

    /// Offers one labelled state: kept while the memory has room, then in
    /// place of a random one with probability capacity / seen.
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
        assert_eq!(bev.len(), self.bev_len, "a view of another size");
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

    /// `k` states drawn uniformly with replacement, or `None` when empty.
    /// `side` is the view's side (`bev_len` is 12 side^2).
    pub fn draw(&self, k: usize, side: i64, g: &mut SplitMix64) -> Option<Drawn> {
        let n = self.len();
        if n == 0 || k == 0 {
            return None;
        }
        let mut bev = Vec::with_capacity(k * self.bev_len);
        let mut state = Vec::with_capacity(k * STATE_DIM);
        let mut expert = Vec::with_capacity(k * 2);
        for _ in 0..k {
            let i = (g.next_u64() % n as u64) as usize;
            bev.extend_from_slice(&self.bev[i * self.bev_len..(i + 1) * self.bev_len]);
            state.extend_from_slice(&self.state[i * STATE_DIM..(i + 1) * STATE_DIM]);
            expert.extend_from_slice(&self.expert[i * 2..i * 2 + 2]);
        }
        let k = k as i64;
        Some(Drawn {
            bev: Tensor::from_slice(&bev).view([k, 12, side, side]),
            state: Tensor::from_slice(&state).view([k, STATE_DIM as i64]),
            expert: Tensor::from_slice(&expert).view([k, 2]),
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
        let mut m = ImitationMemory::new(10, BEV);
        assert!(m.draw(4, SIDE, &mut g).is_none());
        offer(&mut m, 0..7, &mut g);
        assert_eq!((m.len(), m.seen()), (7, 7));
        offer(&mut m, 7..100, &mut g);
        assert_eq!((m.len(), m.seen()), (10, 100));
        assert_eq!(m.bev.len(), 10 * BEV);
    }

    #[test]
    fn drawn_rows_hang_together() {
        let mut g = SplitMix64::new(2);
        let mut m = ImitationMemory::new(50, BEV);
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
        let mut m = ImitationMemory::new(1000, BEV);
        offer(&mut m, 0..10_000, &mut g);
        let early = m.expert.chunks(2).filter(|e| e[0] < 5000.0).count();
        assert!(
            (430..=570).contains(&early),
            "{early} of 1000 from the first half"
        );
        let first_tenth = m.expert.chunks(2).filter(|e| e[0] < 1000.0).count();
        assert!(
            (60..=140).contains(&first_tenth),
            "{first_tenth} from the first tenth"
        );
    }

    #[test]
    fn a_memory_of_nothing_keeps_nothing() {
        let mut g = SplitMix64::new(4);
        let mut m = ImitationMemory::new(0, BEV);
        offer(&mut m, 0..10, &mut g);
        assert!(m.is_empty());
        assert_eq!(m.seen(), 10);
    }
}
