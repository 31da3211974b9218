// SPDX-License-Identifier: GPL-3.0-or-later
// The host's restitution law (GG_RESTITUTION_HOST): a Rust closure asked
// once per collision, before it happens.

use crate::error::{check, Result};
use crate::observer::{drop_payload, panic_message, CALLBACK_PANICKED, OBSERVER_PANIC};
use crate::sim::Sim;
use crate::sys;
use std::os::raw::c_void;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// What a law answers for one impact: the normal restitution e in [0, 1]
/// and, for rough disks, Some(beta) in [-1, 1] (None keeps the model's).
pub(crate) type LawFn = Box<dyn FnMut(&sys::gg_impact) -> (f64, Option<f64>) + Send>;

extern "C" fn law_trampoline(user: *mut c_void, impact: *const sys::gg_impact, normal: *mut f64,
                             tangential: *mut f64) -> i32 {
    // SAFETY: user is the LawFn the Sim holds while it is set (Sim::law);
    // the C library calls it on the advancing thread only, one at a time.
    let f = unsafe { &mut *(user as *mut LawFn) };
    // SAFETY: impact is valid for the call (the C contract).
    match catch_unwind(AssertUnwindSafe(|| f(unsafe { &*impact }))) {
        Ok((e, beta)) => {
            // SAFETY: both point to the library's doubles for this call.
            unsafe {
                *normal = e;
                if let Some(b) = beta {
                    *tangential = b;
                }
            }
            sys::GG_CONTINUE
        }
        Err(p) => {
            let msg = panic_message(&*p);
            drop_payload(p);
            OBSERVER_PANIC.with(|slot| *slot.borrow_mut() = Some(format!("the restitution law panicked: {msg}")));
            CALLBACK_PANICKED
        }
    }
}

impl Sim {
    /// Sets the restitution law used under `RestitutionLaw::Host`:
    /// `law(impact)` returns `(e, beta)` for one impact (an
    /// [`Impact`](crate::Impact)), before it happens. A panic, NaN or a
    /// value out of range fails the advance with `Status::CallbackFailed`;
    /// that collision has not happened and the state is valid. Replaces a
    /// law set before; not part of checkpoints.
    pub fn set_restitution_law<F>(&mut self, law: F) -> Result<()>
    where
        F: FnMut(&sys::gg_impact) -> (f64, Option<f64>) + Send + 'static,
    {
        let mut boxed: Box<LawFn> = Box::new(Box::new(law));
        let user = &mut *boxed as *mut LawFn as *mut c_void;
        check(unsafe { sys::gg_sim_set_restitution_callback(self.raw, Some(law_trampoline), user) })?;
        self.law = Some(boxed); // the old law is freed once the library holds the new one
        Ok(())
    }

    /// Removes the host's law (an advance under `RestitutionLaw::Host` is
    /// then refused).
    pub fn remove_restitution_law(&mut self) -> Result<()> {
        check(unsafe { sys::gg_sim_set_restitution_callback(self.raw, None, std::ptr::null_mut()) })?;
        self.law = None;
        Ok(())
    }
}
