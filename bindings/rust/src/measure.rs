// SPDX-License-Identifier: GPL-3.0-or-later
// Built-in measurements: definitions and handles.

use crate::config::{Config, Frame, Kind, Window};
use crate::error::{check, cstring, error, len_i64, size_of_u32, Result, Status};
use crate::sys;
use crate::{CollisionEvent, KickEvent};
use std::ffi::CStr;

// ---------------------------------------------------------------------------
// Measurements

/// Parameters of a measurement, from the defaults of its kind:
///
/// ```
/// use granulargas::{Kind, MeasureDef};
/// let def = MeasureDef::new(Kind::Tracers).interval(0.01).particles(&[0, 5, 9]);
/// assert_eq!(def.get_interval(), 0.01);
/// ```
///
/// docs/measurements_kinds.md says which fields each kind reads.
#[derive(Clone, Debug)]
pub struct MeasureDef {
    raw: sys::gg_measure_def,
    particles: Option<Vec<i64>>,
}

macro_rules! def_setters {
    ($($(#[$m:meta])* $set:ident, $get:ident, $field:ident: $t:ty;)+) => {
        $(
            $(#[$m])*
            pub fn $set(mut self, value: $t) -> Self { self.raw.$field = value; self }
            #[doc = concat!("The `", stringify!($field), "` field.")]
            pub fn $get(&self) -> $t { self.raw.$field }
        )+
    };
}

impl MeasureDef {
    /// The defaults of `kind`.
    pub fn new(kind: Kind) -> MeasureDef {
        // SAFETY: plain data (the pointer field zeroed is NULL); filled by the library.
        let mut raw: sys::gg_measure_def = unsafe { std::mem::zeroed() };
        let st = unsafe { sys::gg_measure_def_default(&mut raw, kind.raw(), size_of_u32::<sys::gg_measure_def>()) };
        // Every kind of this enum is known to every 0.x library.
        debug_assert_eq!(st, sys::GG_OK);
        raw.particles = std::ptr::null();
        MeasureDef { raw, particles: None }
    }

    def_setters! {
        /// Sampling interval > 0.
        interval, get_interval, interval: f64;
        /// Record from this time on (NaN = now).
        start, get_start, start: f64;
        /// Record until this time (+inf = no end).
        stop, get_stop, stop: f64;
        /// Histogram or radial bins.
        bins, get_bins, bins: i64;
        /// Lower end of a histogram range (0 = automatic).
        range_min, get_range_min, range_min: f64;
        /// Upper end of a histogram or k range (0 = automatic).
        range_max, get_range_max, range_max: f64;
        /// Coarse-graining cell, in sigma.
        cell_size, get_cell_size, cell_size: f64;
        /// Welch segment length.
        segment_length, get_segment_length, segment_length: i64;
        /// Most items stored.
        capacity, get_capacity, capacity: i64;
        /// Blocks for error bars, in [2, 1000].
        blocks, get_blocks, blocks: i64;
        /// Number of evenly spaced marked disks (tracers) when no list is given.
        particle_count, get_particle_count, particle_count: i64;
        /// Fit range lower end (NaN = automatic).
        fit_min, get_fit_min, fit_min: f64;
        /// Fit range upper end.
        fit_max, get_fit_max, fit_max: f64;
        /// Second fit range lower end.
        fit2_min, get_fit2_min, fit2_min: f64;
        /// Second fit range upper end.
        fit2_max, get_fit2_max, fit2_max: f64;
        /// Kinds that take collisions leave out immediate same-pair repeats at
        /// most this much time apart (0 keeps every collision).
        repeat_window, get_repeat_window, repeat_window: f64;
        /// The profile's axis: 0 = x, 1 = y, -1 (the default) the scene's own
        /// (gravity's, else the walled one, else the shear's gradient).
        axis, get_axis, axis: i32;
    }

    /// The frame of velocities.
    pub fn frame(mut self, frame: Frame) -> Self {
        self.raw.frame = frame.raw();
        self
    }

    /// The window of spectra.
    pub fn window(mut self, window: Window) -> Self {
        self.raw.window = window.raw();
        self
    }

    /// The marked disks (tracers); the count follows the list.
    pub fn particles(mut self, indices: &[i64]) -> Self {
        self.particles = Some(indices.to_vec());
        self.raw.particle_count = len_i64(indices.len());
        self
    }

    /// The kind.
    pub fn kind(&self) -> Option<Kind> {
        Kind::from_raw(self.raw.kind)
    }

    // The C struct with the particle pointer set, valid while `self` lives.
    pub(crate) fn to_raw(&self) -> sys::gg_measure_def {
        let mut raw = self.raw;
        raw.particles = self.particles.as_ref().map_or(std::ptr::null(), |p| p.as_ptr());
        raw
    }
}

/// A built-in measurement that observes no simulation: detached from one
/// ([`Sim::detach_measure`](crate::Sim::detach_measure)) or fed recorded data ([`Measure::detached`]).
/// Attached measurements are read through [`Sim::measure`](crate::Sim::measure).
pub struct Measure {
    pub(crate) raw: *mut sys::gg_measure,
}

// SAFETY: a measurement outside a Sim observes no simulation (it was
// detached or created detached), so no other handle shares its state; the
// library keeps nothing thread-local about it. Not Sync: calls take no lock.
unsafe impl Send for Measure {}

impl Measure {
    /// A measurement fed by the caller with data of the system `config`.
    pub fn detached(config: &Config, def: &MeasureDef) -> Result<Measure> {
        let d = def.to_raw();
        let mut raw = std::ptr::null_mut();
        check(unsafe { sys::gg_measure_create_detached(&config.raw, &d, &mut raw) })?;
        Ok(Measure { raw })
    }

    /// The names of all results.
    pub fn names(&self) -> Result<Vec<String>> {
        let mut n = 0;
        check(unsafe { sys::gg_measure_result_count(self.raw, &mut n) })?;
        (0..n)
            .map(|k| {
                let mut p = std::ptr::null();
                check(unsafe { sys::gg_measure_get_result_name(self.raw, k, &mut p) })?;
                // SAFETY: owned by the handle, valid while it lives; copied now.
                Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
            })
            .collect()
    }

    /// The name of result `index` through the 0.1 call (NULL becomes an error).
    pub fn name(&self, index: usize) -> Result<String> {
        let index = i64::try_from(index).map_err(|_| error(Status::OutOfRange, "index is too large"))?;
        let p = unsafe { sys::gg_measure_result_name(self.raw, index) };
        if p.is_null() {
            return Err(error(Status::OutOfRange, format!("no result {index}")));
        }
        Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }

    /// A result array by name (computed now, fits included).
    pub fn get(&self, name: &str) -> Result<Vec<f64>> {
        let c = cstring(name, "name")?;
        let mut len = 0;
        check(unsafe { sys::gg_measure_get(self.raw, c.as_ptr(), std::ptr::null_mut(), 0, &mut len) })?;
        let mut v = vec![0.0; len as usize];
        check(unsafe { sys::gg_measure_get(self.raw, c.as_ptr(), v.as_mut_ptr(), len, &mut len) })?;
        v.truncate(len as usize);
        Ok(v)
    }

    /// A scalar result by name.
    pub fn scalar(&self, name: &str) -> Result<f64> {
        let c = cstring(name, "name")?;
        let mut v = 0.0;
        check(unsafe { sys::gg_measure_get_scalar(self.raw, c.as_ptr(), &mut v) })?;
        Ok(v)
    }

    /// Discards everything recorded so far.
    pub fn reset(&mut self) -> Result<()> {
        check(unsafe { sys::gg_measure_reset(self.raw) })
    }

    /// Feeds collisions (in time order).
    pub fn feed_collisions(&mut self, events: &[CollisionEvent]) -> Result<()> {
        check(unsafe { sys::gg_measure_feed_collisions(self.raw, events.as_ptr(), len_i64(events.len())) })
    }

    /// Feeds kicks (in time order).
    pub fn feed_kicks(&mut self, events: &[KickEvent]) -> Result<()> {
        check(unsafe { sys::gg_measure_feed_kicks(self.raw, events.as_ptr(), len_i64(events.len())) })
    }

    /// Feeds one sample: positions and velocities, 2 N values each.
    pub fn feed_sample(&mut self, time: f64, positions: &[f64], velocities: &[f64]) -> Result<()> {
        if positions.len() != velocities.len() {
            return Err(error(
                Status::ArrayLength,
                format!("{} positions but {} velocities", positions.len(), velocities.len()),
            ));
        }
        check(unsafe {
            sys::gg_measure_feed_sample(
                self.raw,
                time,
                positions.as_ptr(),
                velocities.as_ptr(),
                len_i64(positions.len()),
            )
        })
    }

    /// Subtracts a baseline structure factor (None removes it).
    pub fn set_baseline(&mut self, baseline: Option<&Measure>) -> Result<()> {
        let b = baseline.map_or(std::ptr::null(), |m| m.raw as *const sys::gg_measure);
        check(unsafe { sys::gg_measure_set_baseline(self.raw, b) })
    }
}

impl Drop for Measure {
    fn drop(&mut self) {
        // Cannot fail here: it is not called from a callback.
        unsafe { sys::gg_measure_destroy(self.raw) };
    }
}

/// An attached measurement of a [`Sim`](crate::Sim) ([`Sim::attach`](crate::Sim::attach)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeasureId {
    pub(crate) sim: u64,
    pub(crate) k: u64,
}
