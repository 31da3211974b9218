// SPDX-License-Identifier: GPL-3.0-or-later
// The end of a Sim: destroying the handle, retrying while unsafe code uses
// it on another thread, and leaking it loudly when that never ends.

use crate::error::{error, last_error, Error, Status};
use crate::measure::Measure;
use crate::observer::Slot;
use crate::sim::Sim;
use crate::sys;
use std::io::Write;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

// What a Sim that could not be destroyed leaves behind: kept reachable here
// (never freed: another thread may still be inside the handle and call the
// observers), and counted.
struct Leaked {
    _raw: usize,
    _observers: Vec<Slot>,
    _measures: Vec<(u64, Measure)>,
}
// SAFETY: nothing in a Leaked is ever used again; it is only kept.
unsafe impl Send for Leaked {}

static LEAKED: Mutex<Vec<Leaked>> = Mutex::new(Vec::new());
static LEAKED_COUNT: AtomicUsize = AtomicUsize::new(0);

/// How many simulations `Drop` could not destroy in this process (each
/// also reported on stderr). Only `unsafe` code using a handle on another
/// thread can make one; see [`Sim`].
pub fn leaked_simulations() -> usize {
    LEAKED_COUNT.load(Ordering::Relaxed)
}

impl Sim {
    // Measurements first (they unregister their own observers), then the
    // handle; each call is refused with BUSY, and nothing is destroyed by
    // it, while another thread is inside the handle.
    fn try_destroy(&mut self) -> sys::gg_status {
        while let Some((_, m)) = self.measures.last() {
            // SAFETY: the measurement is alive and ours; on success it is gone.
            let st = unsafe { sys::gg_measure_destroy(m.raw) };
            if st != sys::GG_OK {
                return st;
            }
            let (_, m) = self.measures.pop().expect("not empty");
            std::mem::forget(m); // destroyed above
        }
        // SAFETY: the handle is alive; no token call can start now (retired).
        unsafe { sys::gg_sim_destroy(self.raw) }
    }

    // Destroys the handle, waiting up to `wait` for another thread's call
    // (whose advance it asks to stop); the observers are freed only after
    // the handle is gone, when nothing can call them any more.
    pub(crate) fn destroy_within(&mut self, wait: Duration) -> Result<(), Error> {
        if self.raw.is_null() {
            return Ok(());
        }
        self.token.retire();
        let deadline = Instant::now() + wait;
        let mut pause = Duration::from_millis(1);
        loop {
            let st = self.try_destroy();
            if st == sys::GG_OK {
                self.raw = std::ptr::null_mut();
                for slot in self.observers.drain(..) {
                    // SAFETY: each slot holds the Box its drop function expects.
                    unsafe { (slot.drop)(slot.ptr) };
                }
                return Ok(());
            }
            if st != sys::GG_ERR_BUSY || Instant::now() >= deadline {
                return Err(error(Status::from_code(st), last_error()));
            }
            // SAFETY: the handle is alive (the destroy was refused).
            unsafe { sys::gg_sim_request_stop(self.raw) };
            std::thread::sleep(pause);
            pause = (pause * 2).min(Duration::from_millis(50));
        }
    }

    fn leak(&mut self, why: &Error) {
        LEAKED_COUNT.fetch_add(1, Ordering::Relaxed);
        let _ = writeln!(
            std::io::stderr(),
            "granulargas: dropping a Sim: {why}; still in use after {:?}, so its handle, {} observers and {} \
             measurements are leaked, not freed",
            self.drop_timeout,
            self.observers.len(),
            self.measures.len()
        );
        let left = Leaked {
            _raw: self.raw as usize,
            _observers: std::mem::take(&mut self.observers),
            _measures: std::mem::take(&mut self.measures),
        };
        if let Ok(mut list) = LEAKED.lock() {
            list.push(left);
        } else {
            std::mem::forget(left);
        }
        self.raw = std::ptr::null_mut();
    }
}

impl Drop for Sim {
    fn drop(&mut self) {
        if let Err(e) = self.destroy_within(self.drop_timeout) {
            self.leak(&e);
        }
    }
}
