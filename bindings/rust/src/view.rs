// SPDX-License-Identifier: GPL-3.0-or-later
// What an observer may read of its simulation, and the getters the Sim shares.

use crate::config::{Config, Frame};
use crate::error::{check, error, len_i64, size_of_u32, Result, Status};
use crate::sys;
use crate::Stats;
use std::marker::PhantomData;

// ---------------------------------------------------------------------------
// The read-only view observers get

pub(crate) fn get_stats(raw: *const sys::gg_sim) -> Result<Stats> {
    // SAFETY: plain data; gg_stats_init sets struct_size; the handle is live.
    let mut s: Stats = unsafe { std::mem::zeroed() };
    check(unsafe { sys::gg_stats_init(&mut s, size_of_u32::<Stats>()) })?;
    check(unsafe { sys::gg_sim_get_stats(raw, &mut s) })?;
    Ok(s)
}

pub(crate) fn n_particles(raw: *const sys::gg_sim) -> Result<usize> {
    Ok(get_stats(raw)?.n_particles as usize)
}

pub(crate) fn get_positions(raw: *const sys::gg_sim) -> Result<Vec<f64>> {
    let mut v = vec![0.0; 2 * n_particles(raw)?];
    // SAFETY: v holds exactly `length` doubles.
    check(unsafe { sys::gg_sim_get_positions(raw, v.as_mut_ptr(), len_i64(v.len())) })?;
    Ok(v)
}

pub(crate) fn get_velocities(raw: *const sys::gg_sim, frame: Frame) -> Result<Vec<f64>> {
    let mut v = vec![0.0; 2 * n_particles(raw)?];
    // SAFETY: v holds exactly `length` doubles.
    check(unsafe { sys::gg_sim_get_velocities(raw, frame.raw(), v.as_mut_ptr(), len_i64(v.len())) })?;
    Ok(v)
}

pub(crate) fn get_disks(raw: *const sys::gg_sim, first: usize, count: usize, frame: Frame) -> Result<(Vec<f64>, Vec<f64>)> {
    let n = count.checked_mul(2).ok_or_else(|| error(Status::OutOfRange, "count is too large"))?;
    let (first, count) = match (i64::try_from(first), i64::try_from(count)) {
        (Ok(f), Ok(c)) => (f, c),
        _ => return Err(error(Status::OutOfRange, "first or count is too large")),
    };
    // Checked by the library before anything is written; a huge count is
    // refused here so that no huge buffer is allocated for nothing.
    let total = get_stats(raw)?.n_particles;
    if first > total || count > total - first {
        return Err(error(
            Status::OutOfRange,
            format!("disks {first} .. {first} + {count} are not within the {total} disks"),
        ));
    }
    let mut xy = vec![0.0; n];
    let mut v = vec![0.0; n];
    // SAFETY: both arrays hold `length` doubles.
    check(unsafe {
        sys::gg_sim_get_disks(raw, first, count, frame.raw(), xy.as_mut_ptr(), v.as_mut_ptr(), len_i64(n))
    })?;
    Ok((xy, v))
}

pub(crate) fn get_config(raw: *const sys::gg_sim) -> Result<Config> {
    let mut c = Config::default();
    check(unsafe { sys::gg_sim_get_config(raw, &mut c.raw) })?;
    Ok(c)
}

pub(crate) fn validate(raw: *const sys::gg_sim) -> Result<f64> {
    let mut worst = 0.0;
    check(unsafe { sys::gg_sim_validate(raw, &mut worst) })?;
    Ok(worst)
}

/// What an observer may see of its simulation during a callback: the
/// read-only calls the C interface allows there. The state is the one just
/// after the delivered event (per-event observers), at the sample time
/// (sample observers), or when the batch was delivered (batches).
pub struct SimView<'a> {
    pub(crate) raw: *const sys::gg_sim,
    pub(crate) _borrow: PhantomData<&'a sys::gg_sim>,
}

impl SimView<'_> {
    /// Counters and energies (O(N)).
    pub fn stats(&self) -> Result<Stats> {
        get_stats(self.raw)
    }
    /// The current simulated time.
    pub fn time(&self) -> Result<f64> {
        Ok(get_stats(self.raw)?.time)
    }
    /// The effective configuration.
    pub fn config(&self) -> Result<Config> {
        get_config(self.raw)
    }
    /// Positions, x and y per disk, in [0, L).
    pub fn positions(&self) -> Result<Vec<f64>> {
        get_positions(self.raw)
    }
    /// Velocities, x and y per disk.
    pub fn velocities(&self, frame: Frame) -> Result<Vec<f64>> {
        get_velocities(self.raw, frame)
    }
    /// Positions and velocities of disks first .. first + count - 1 (O(count) in the lab frame).
    pub fn disks(&self, first: usize, count: usize, frame: Frame) -> Result<(Vec<f64>, Vec<f64>)> {
        get_disks(self.raw, first, count, frame)
    }
    /// Checks the state; the worst relative overlap.
    pub fn validate(&self) -> Result<f64> {
        validate(self.raw)
    }
}
