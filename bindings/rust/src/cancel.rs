// SPDX-License-Identifier: GPL-3.0-or-later
// Cancelling an advance from another thread or a signal handler.

use crate::sys;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

// The state shared by a Sim and its tokens: the count of cancel() calls in
// flight, and a bit set when the Sim is about to destroy its handle. A Sim
// sets the bit and waits for the calls in flight before destroying, so no
// token ever touches a freed handle; atomics only, so cancel() stays
// async-signal-safe.
const DEAD: usize = 1 << (usize::BITS - 1);

pub(crate) struct TokenState {
    raw: *mut sys::gg_sim,
    state: AtomicUsize,
}

// SAFETY: the pointer is only passed to gg_sim_request_stop and
// gg_sim_withdraw_stop_request, which any thread (and a signal handler) may
// call while the handle lives; DEAD and the in-flight count keep them from
// running once the Sim has begun to destroy it.
unsafe impl Send for TokenState {}
unsafe impl Sync for TokenState {}

impl TokenState {
    pub(crate) fn new(raw: *mut sys::gg_sim) -> Arc<TokenState> {
        Arc::new(TokenState { raw, state: AtomicUsize::new(0) })
    }

    fn with_live(&self, f: impl FnOnce(*mut sys::gg_sim)) -> bool {
        if self.state.fetch_add(1, Ordering::Acquire) & DEAD != 0 {
            self.state.fetch_sub(1, Ordering::Release);
            return false;
        }
        f(self.raw);
        self.state.fetch_sub(1, Ordering::Release);
        true
    }

    /// Called by the Sim before it destroys the handle: no token call
    /// starts after this, and the ones in flight have ended when it returns.
    pub(crate) fn retire(&self) {
        self.state.fetch_or(DEAD, Ordering::AcqRel);
        while self.state.load(Ordering::Acquire) & !DEAD != 0 {
            std::hint::spin_loop();
        }
    }

    /// Undoes retire() when the handle turned out not to be destroyed.
    pub(crate) fn revive(&self) {
        self.state.fetch_and(!DEAD, Ordering::AcqRel);
    }
}

/// Stops an advance from another thread or from a signal handler: a Ctrl-C
/// handler, a cancel button, a deadline. Made by [`Sim::cancel_token`](crate::Sim::cancel_token);
/// `Clone`, `Send` and `Sync`, and it may outlive its simulation (its calls
/// then do nothing and return `false`).
///
/// [`cancel`](CancelToken::cancel) makes the advance running on the
/// simulation return `Ok(false)` before its next event, the state
/// consistent: continued, the run is bitwise the one that was never
/// stopped. A cancel while no advance runs stops the next advance before
/// its first event, unless [`withdraw`](CancelToken::withdraw) takes it
/// back first. Both are lock-free (two atomic operations around the C
/// call) and async-signal-safe.
///
/// ```
/// use granulargas::{Config, Sim};
/// let mut sim = Sim::new(&Config::default().particles(256)).unwrap();
/// let token = sim.cancel_token();
/// let stopper = std::thread::spawn(move || {
///     std::thread::sleep(std::time::Duration::from_millis(20));
///     token.cancel()
/// });
/// assert!(!sim.advance_time(1e9).unwrap()); // stopped, not finished
/// assert!(stopper.join().unwrap());
/// assert!(sim.validate().unwrap() < 1e-9);
/// ```
#[derive(Clone)]
pub struct CancelToken {
    pub(crate) state: Arc<TokenState>,
}

impl CancelToken {
    /// Asks the running (or next) advance to stop. `false` if the
    /// simulation no longer exists.
    pub fn cancel(&self) -> bool {
        // SAFETY: with_live runs this only while the handle lives.
        self.state.with_live(|raw| unsafe {
            sys::gg_sim_request_stop(raw);
        })
    }

    /// Withdraws a cancel that no advance has taken yet (it came after the
    /// advance it was meant for had ended); `true` if there was one.
    pub fn withdraw(&self) -> bool {
        let mut pending = 0;
        // SAFETY: as for cancel(); `pending` outlives the call.
        let live = self.state.with_live(|raw| unsafe {
            sys::gg_sim_withdraw_stop_request(raw, &mut pending);
        });
        live && pending != 0
    }

    /// Whether the simulation still exists.
    pub fn is_alive(&self) -> bool {
        self.state.state.load(Ordering::Acquire) & DEAD == 0
    }
}

impl std::fmt::Debug for CancelToken {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "CancelToken {{ alive: {} }}", self.is_alive())
    }
}
