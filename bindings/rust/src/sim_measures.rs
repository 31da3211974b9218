// SPDX-License-Identifier: GPL-3.0-or-later
// A simulation's attached measurements: ids that name their simulation,
// and access that never lets one leave it.

use crate::error::{check, error, Result, Status};
use crate::measure::{Measure, MeasureDef, MeasureId};
use crate::sim::Sim;
use crate::sys;

impl Sim {
    /// Creates a built-in measurement attached to this simulation.
    pub fn attach(&mut self, def: &MeasureDef) -> Result<MeasureId> {
        let d = def.to_raw();
        let mut raw = std::ptr::null_mut();
        check(unsafe { sys::gg_measure_create(self.raw, &d, &mut raw) })?;
        let id = self.next_measure;
        self.next_measure += 1;
        self.measures.push((id, Measure { raw }));
        Ok(MeasureId { sim: self.id, k: id })
    }

    fn measure_index(&self, id: MeasureId) -> Result<usize> {
        self.issued("measurement", id.k, id.sim)?;
        self.measures
            .iter()
            .position(|(k, _)| *k == id.k)
            .ok_or_else(|| error(Status::NotFound, "no such measurement on this simulation"))
    }

    /// An attached measurement, to read its results.
    pub fn measure(&self, id: MeasureId) -> Result<&Measure> {
        Ok(&self.measures[self.measure_index(id)?].1)
    }

    /// An attached measurement, to reset it or set its baseline: a guard
    /// that reads as a `&Measure` and cannot be moved out or swapped, so
    /// the measurement stays with its simulation (and its thread):
    ///
    /// ```compile_fail
    /// use granulargas::{Config, Kind, Measure, MeasureDef, Sim};
    /// let mut sim = Sim::new(&Config::default()).unwrap();
    /// let id = sim.attach(&MeasureDef::new(Kind::Energy)).unwrap();
    /// let mut other = Measure::detached(&Config::default(), &MeasureDef::new(Kind::Energy)).unwrap();
    /// // No &mut Measure of an attached measurement: this does not compile.
    /// std::mem::swap(&mut *sim.measure_mut(id).unwrap(), &mut other);
    /// ```
    ///
    /// Nor can a shared one be read on another thread while the simulation
    /// stays here (a `Measure` is not `Sync`):
    ///
    /// ```compile_fail
    /// use granulargas::{Config, Kind, MeasureDef, Sim};
    /// let mut sim = Sim::new(&Config::default()).unwrap();
    /// let id = sim.attach(&MeasureDef::new(Kind::Energy)).unwrap();
    /// let m = sim.measure(id).unwrap();
    /// std::thread::scope(|s| { s.spawn(move || m.get("energy")); });
    /// ```
    pub fn measure_mut(&mut self, id: MeasureId) -> Result<AttachedMeasure<'_>> {
        let k = self.measure_index(id)?;
        Ok(AttachedMeasure { m: &mut self.measures[k].1 })
    }

    /// Stops a measurement observing and hands it over with its results.
    pub fn detach_measure(&mut self, id: MeasureId) -> Result<Measure> {
        let k = self.measure_index(id)?;
        check(unsafe { sys::gg_measure_detach(self.measures[k].1.raw) })?;
        Ok(self.measures.swap_remove(k).1)
    }
}

/// An attached measurement borrowed from its [`Sim`] ([`Sim::measure_mut`]):
/// it dereferences to `&Measure` for reading, and resets or sets a
/// baseline; it never hands out `&mut Measure`, so the measurement cannot
/// be moved out of its simulation.
pub struct AttachedMeasure<'a> {
    m: &'a mut Measure,
}

impl std::ops::Deref for AttachedMeasure<'_> {
    type Target = Measure;
    fn deref(&self) -> &Measure {
        self.m
    }
}

impl AttachedMeasure<'_> {
    /// Discards everything recorded so far (a transient); keeps observing.
    pub fn reset(&mut self) -> Result<()> {
        self.m.reset()
    }

    /// Subtracts a baseline structure factor (None removes it).
    pub fn set_baseline(&mut self, baseline: Option<&Measure>) -> Result<()> {
        self.m.set_baseline(baseline)
    }
}
