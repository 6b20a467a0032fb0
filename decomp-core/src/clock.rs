//! A decomposition's time limit ([`crate::Options::time_limit`]): one deadline shared by every
//! fitter of the run (the coarse copies of `refined`, the movements between rests), which the
//! strategies' loops consult between units of work.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// The deadline of one run, and whether a loop found it passed.
#[derive(Debug, Clone, Default)]
pub(crate) struct Clock {
    deadline: Option<Instant>,
    expired: Arc<AtomicBool>,
}

impl Clock {
    /// A clock that runs out at `deadline` (never, for `None`).
    pub(crate) fn until(deadline: Option<Instant>) -> Self {
        Clock {
            deadline,
            expired: Arc::new(AtomicBool::new(false)),
        }
    }

    /// Whether the deadline has passed; once it has, the answer stays true, and the run is
    /// marked as timed out ([`Clock::expired`]).
    pub(crate) fn out_of_time(&self) -> bool {
        if self.expired.load(Ordering::Relaxed) {
            return true;
        }
        match self.deadline {
            Some(d) if Instant::now() >= d => {
                self.expired.store(true, Ordering::Relaxed);
                true
            }
            _ => false,
        }
    }

    /// Whether a loop stopped because the deadline had passed.
    pub(crate) fn expired(&self) -> bool {
        self.expired.load(Ordering::Relaxed)
    }
}
