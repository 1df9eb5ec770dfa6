//! The wake-up signal between the Zenoh callbacks and the batching loop
//! ([`crate::batcher`]): a ring when an observation is ready, a heads-up
//! when the one a batch waits for starts to arrive, and the stop.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::{Duration, Instant};

use crate::serve::lock;

/// A wake-up signal with a stop flag: callbacks ring it, the loop waits on it.
///
/// Waking a parked thread costs tens of microseconds here (the notifier's
/// futex call and the sleeper's return from it: 12 and 22 us measured on a
/// 2-core VM), more than the rest of the agent's step. So the first part of
/// the one observation a batch still waits for gives the loop a
/// [`Wake::heads_up`]: the loop wakes while the other parts are still on
/// their way, and then spins (yielding the core to any thread that wants it)
/// for the ring, at most `spin_limit` per heads-up; a ring that finds it
/// spinning sets a flag and makes no call at all.
#[derive(Debug, Default)]
pub(crate) struct Wake {
    state: Mutex<WakeState>,
    ring: Condvar,
    /// Mirrors `state.pending`, for the spinning loop to poll without the lock.
    rung: AtomicBool,
    /// The longest spin after a heads-up; zero: no heads-ups, no spins.
    spin_limit: Duration,
}

#[derive(Debug, Default)]
struct WakeState {
    pending: bool,
    stop: bool,
    /// A heads-up not yet taken by the loop.
    early: bool,
    /// The loop is spinning: a ring needs no notification.
    spinning: bool,
}

/// Why [`Wake::wait_until`] returned.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum Woke {
    Rung,
    /// A heads-up: an observation is assembling, the ring is near.
    Early,
    TimedOut,
    Stopped,
}

impl Wake {
    /// A wake whose loop spins at most `spin_limit` after a heads-up.
    pub(crate) fn new(spin_limit: Duration) -> Self {
        Self {
            spin_limit,
            ..Self::default()
        }
    }

    /// Wakes the loop (a complete observation is ready).
    pub(crate) fn ring(&self) {
        let spinning = {
            let mut state = lock(&self.state);
            state.pending = true;
            self.rung.store(true, Ordering::Release);
            state.spinning
        };
        if !spinning {
            self.ring.notify_one();
        }
    }

    /// Tells the loop that an observation has started to arrive, so that it
    /// is awake for the ring. Does nothing if the loop already knows, is
    /// spinning, or has a ring pending, or when spinning is off.
    pub(crate) fn heads_up(&self) {
        if self.spin_limit.is_zero() {
            return;
        }
        let notify = {
            let mut state = lock(&self.state);
            let news = !(state.pending || state.early || state.spinning);
            state.early |= news;
            news
        };
        if notify {
            self.ring.notify_one();
        }
    }

    /// Asks the loop to finish.
    pub(crate) fn stop(&self) {
        lock(&self.state).stop = true;
        self.ring.notify_one();
    }

    /// Whether the loop was asked to finish.
    pub(crate) fn is_stopped(&self) -> bool {
        lock(&self.state).stop
    }

    pub(crate) fn wait_until(&self, deadline: Instant) -> Woke {
        let mut state = lock(&self.state);
        loop {
            if state.stop {
                return Woke::Stopped;
            }
            if state.pending {
                state.pending = false;
                state.early = false;
                self.rung.store(false, Ordering::Relaxed);
                return Woke::Rung;
            }
            if state.early {
                state.early = false;
                return Woke::Early;
            }
            let Some(left) = deadline.checked_duration_since(Instant::now()) else {
                return Woke::TimedOut;
            };
            state = self
                .ring
                .wait_timeout(state, left)
                .map(|(guard, _)| guard)
                .unwrap_or_else(|poisoned| poisoned.into_inner().0);
        }
    }

    /// Spins until a ring, the spin limit or `deadline`, whichever comes
    /// first; the next [`Wake::wait_until`] then takes the ring without
    /// parking.
    pub(crate) fn spin(&self, deadline: Instant) {
        if self.spin_limit.is_zero() {
            return;
        }
        lock(&self.state).spinning = true;
        let until = deadline.min(Instant::now() + self.spin_limit);
        while !self.rung.load(Ordering::Acquire) && Instant::now() < until {
            std::thread::yield_now();
        }
        lock(&self.state).spinning = false;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ring_before_the_wait_is_not_lost() {
        let wake = Wake::default();
        wake.ring();
        assert_eq!(wake.wait_until(Instant::now()), Woke::Rung);
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
        wake.stop();
        assert_eq!(
            wake.wait_until(Instant::now() + Duration::from_secs(60)),
            Woke::Stopped
        );
    }

    #[test]
    fn a_heads_up_wakes_the_wait_early_and_a_ring_then_ends_the_spin() {
        let wake = std::sync::Arc::new(Wake::new(Duration::from_secs(30)));
        wake.heads_up();
        let far = Instant::now() + Duration::from_secs(60);
        assert_eq!(wake.wait_until(far), Woke::Early);
        // Taken: a second wait does not see it again.
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
        let ringer = {
            let wake = wake.clone();
            std::thread::spawn(move || {
                // Ring once the loop spins (a ring before the spin ends it at once).
                while !lock(&wake.state).spinning {
                    std::thread::yield_now();
                }
                wake.ring();
            })
        };
        let spun = Instant::now();
        wake.spin(far);
        assert!(
            spun.elapsed() < Duration::from_secs(30),
            "the ring ended the spin"
        );
        ringer.join().unwrap();
        assert_eq!(wake.wait_until(Instant::now()), Woke::Rung);
        assert!(!lock(&wake.state).spinning);
    }

    #[test]
    fn a_spin_ends_at_its_limit_or_the_deadline_without_a_ring() {
        let wake = Wake::new(Duration::from_millis(20));
        let spun = Instant::now();
        wake.spin(Instant::now() + Duration::from_secs(60));
        assert!(spun.elapsed() >= Duration::from_millis(20));
        let wake = Wake::new(Duration::from_secs(60));
        let spun = Instant::now();
        wake.spin(Instant::now() + Duration::from_millis(20));
        assert!(spun.elapsed() >= Duration::from_millis(20));
        assert!(spun.elapsed() < Duration::from_secs(60));
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
    }

    #[test]
    fn without_spinning_a_heads_up_is_not_given() {
        let wake = Wake::new(Duration::ZERO);
        wake.heads_up();
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
    }

    #[test]
    fn a_heads_up_is_not_given_over_a_pending_ring() {
        let wake = Wake::new(Duration::from_millis(1));
        wake.ring();
        wake.heads_up();
        assert_eq!(wake.wait_until(Instant::now()), Woke::Rung);
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
    }

    #[test]
    fn a_ring_from_another_thread_wakes_the_wait() {
        let wake = std::sync::Arc::new(Wake::default());
        let ringer = {
            let wake = wake.clone();
            std::thread::spawn(move || wake.ring())
        };
        assert_eq!(
            wake.wait_until(Instant::now() + Duration::from_secs(60)),
            Woke::Rung
        );
        ringer.join().unwrap();
    }
}
