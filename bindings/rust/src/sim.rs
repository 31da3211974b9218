// SPDX-License-Identifier: GPL-3.0-or-later
// The simulation.

use crate::config::{CollisionModel, Config, Frame};
use crate::error::{check, cstring, error, last_error, len_i64, size_of_u32, Result, Status};
use crate::measure::{Measure, MeasureDef, MeasureId};
use crate::observer::*;
use crate::sys;
use crate::view::*;
use crate::{CollisionDetail, CollisionEvent, KickEvent, SampleEvent, Stats};
use std::any::TypeId;
use std::ffi::CStr;
use std::marker::PhantomData;
use std::os::raw::c_void;

// ---------------------------------------------------------------------------
// The simulation

/// One simulation. `Send`, not `Sync`: see the crate documentation.
pub struct Sim {
    raw: *mut sys::gg_sim,
    observers: Vec<Slot>,
    measures: Vec<(u64, Measure)>,
    next_measure: u64,
}

// SAFETY: the C handle may be used from any thread, one at a time; &mut Sim
// or ownership gives exactly that. Everything the handle calls back into
// (the observers) is Send by the bounds of the observe_* calls, and the
// attached measurements move with it.
unsafe impl Send for Sim {}

impl Sim {
    fn wrap(raw: *mut sys::gg_sim) -> Sim {
        Sim { raw, observers: Vec::new(), measures: Vec::new(), next_measure: 1 }
    }

    /// Creates a simulation (places the disks, draws the velocities).
    pub fn new(config: &Config) -> Result<Sim> {
        let mut raw = std::ptr::null_mut();
        check(unsafe { sys::gg_sim_create(&config.raw, &mut raw) })?;
        Ok(Sim::wrap(raw))
    }

    /// Loads a checkpoint file written by [`Sim::save`].
    pub fn load(path: &str) -> Result<Sim> {
        let c = cstring(path, "path")?;
        let mut raw = std::ptr::null_mut();
        check(unsafe { sys::gg_sim_create_from_file(c.as_ptr(), &mut raw) })?;
        Ok(Sim::wrap(raw))
    }

    /// Creates a simulation from checkpoint bytes ([`Sim::save_buffer`]).
    pub fn from_checkpoint(bytes: &[u8]) -> Result<Sim> {
        let mut raw = std::ptr::null_mut();
        check(unsafe {
            sys::gg_sim_create_from_buffer(bytes.as_ptr() as *const c_void, len_i64(bytes.len()), &mut raw)
        })?;
        Ok(Sim::wrap(raw))
    }

    /// Writes a checkpoint file (atomically). Observers and measurements are not saved.
    pub fn save(&self, path: &str) -> Result<()> {
        let c = cstring(path, "path")?;
        check(unsafe { sys::gg_sim_save_file(self.raw, c.as_ptr()) })
    }

    /// The checkpoint as bytes.
    pub fn save_buffer(&self) -> Result<Vec<u8>> {
        let mut size = 0;
        check(unsafe { sys::gg_sim_checkpoint_size(self.raw, &mut size) })?;
        let mut buf = vec![0u8; size as usize];
        let mut written = 0;
        check(unsafe { sys::gg_sim_save_buffer(self.raw, buf.as_mut_ptr() as *mut c_void, size, &mut written) })?;
        buf.truncate(written as usize);
        Ok(buf)
    }

    /// The raw handle, for the [`sys`] layer (the caller keeps the C rules).
    pub fn as_ptr(&self) -> *mut sys::gg_sim {
        self.raw
    }

    /// The effective configuration (diameter and area fraction both filled in).
    pub fn config(&self) -> Result<Config> {
        get_config(self.raw)
    }

    /// The message of the last failing call on this handle.
    pub fn last_error(&self) -> String {
        // SAFETY: never NULL; copied before the next call.
        unsafe { CStr::from_ptr(sys::gg_sim_last_error(self.raw)) }.to_string_lossy().into_owned()
    }

    fn run(&mut self, st: sys::gg_status) -> Result<bool> {
        let panicked = OBSERVER_PANIC.with(|slot| slot.borrow_mut().take());
        match (st, panicked) {
            (sys::GG_OK, _) => Ok(true),
            (sys::GG_STOPPED, _) => Ok(false),
            (sys::GG_ERR_CALLBACK_FAILED, Some(msg)) => {
                Err(error(Status::CallbackFailed, format!("an observer panicked: {msg} ({})", last_error())))
            }
            (st, _) => check(st).map(|_| true),
        }
    }

    /// Runs to time `t_end`. Ok(true) when done, Ok(false) if an observer stopped it.
    pub fn advance_until(&mut self, t_end: f64) -> Result<bool> {
        let st = unsafe { sys::gg_sim_advance_until(self.raw, t_end) };
        self.run(st)
    }

    /// Runs for `duration` time units.
    pub fn advance_time(&mut self, duration: f64) -> Result<bool> {
        let st = unsafe { sys::gg_sim_advance_time(self.raw, duration) };
        self.run(st)
    }

    /// Runs for `count` more collisions.
    pub fn advance_collisions(&mut self, count: i64) -> Result<bool> {
        let st = unsafe { sys::gg_sim_advance_collisions(self.raw, count) };
        self.run(st)
    }

    /// Runs for `count` more events (collisions plus kicks).
    pub fn advance_events(&mut self, count: i64) -> Result<bool> {
        let st = unsafe { sys::gg_sim_advance_events(self.raw, count) };
        self.run(st)
    }

    /// Counters and energies.
    pub fn stats(&self) -> Result<Stats> {
        get_stats(self.raw)
    }

    /// Positions, x and y per disk, in [0, L).
    pub fn positions(&self) -> Result<Vec<f64>> {
        get_positions(self.raw)
    }

    /// Velocities, x and y per disk.
    pub fn velocities(&self, frame: Frame) -> Result<Vec<f64>> {
        get_velocities(self.raw, frame)
    }

    /// Positions and velocities of disks first .. first + count - 1.
    pub fn disks(&self, first: usize, count: usize, frame: Frame) -> Result<(Vec<f64>, Vec<f64>)> {
        get_disks(self.raw, first, count, frame)
    }

    /// Replaces the positions (2 N values in [0, L)).
    pub fn set_positions(&mut self, xy: &[f64]) -> Result<()> {
        check(unsafe { sys::gg_sim_set_positions(self.raw, xy.as_ptr(), len_i64(xy.len())) })
    }

    /// Replaces the velocities (2 N values).
    pub fn set_velocities(&mut self, v: &[f64]) -> Result<()> {
        check(unsafe { sys::gg_sim_set_velocities(self.raw, v.as_ptr(), len_i64(v.len())) })
    }

    /// Checks the state; the worst relative overlap (0 if none).
    pub fn validate(&self) -> Result<f64> {
        validate(self.raw)
    }

    /// The current collision rule.
    pub fn collision_model(&self) -> Result<CollisionModel> {
        // SAFETY: plain data, struct_size set by the default call.
        let mut raw: sys::gg_collision_model = unsafe { std::mem::zeroed() };
        check(unsafe { sys::gg_collision_model_default(&mut raw, size_of_u32::<sys::gg_collision_model>()) })?;
        check(unsafe { sys::gg_sim_get_collision_model(self.raw, &mut raw) })?;
        Ok(CollisionModel::from_raw(&raw))
    }

    /// Changes the collision rule for the rest of the run.
    pub fn set_collision_model(&mut self, model: &CollisionModel) -> Result<()> {
        let policy = model
            .rotation_policy
            .ok_or_else(|| error(Status::OutOfRange, "rotation_policy is not set"))?;
        let raw = sys::gg_collision_model {
            struct_size: size_of_u32::<sys::gg_collision_model>(),
            reserved0: 0,
            restitution: model.restitution,
            rotation_max: model.rotation_max,
            rotation_policy: policy.raw(),
            reserved1: 0,
            tc_time: model.tc_time,
        };
        check(unsafe { sys::gg_sim_set_collision_model(self.raw, &raw) })
    }

    fn observer_def(batch: i64, user: *mut c_void) -> Result<sys::gg_observer_def> {
        // SAFETY: plain data filled by the library.
        let mut def: sys::gg_observer_def = unsafe { std::mem::zeroed() };
        check(unsafe { sys::gg_observer_def_default(&mut def, size_of_u32::<sys::gg_observer_def>()) })?;
        def.user_data = user;
        def.batch_size = batch;
        Ok(def)
    }

    fn register<O: Send + 'static>(
        &mut self,
        obs: O,
        register: impl FnOnce(*mut sys::gg_sim, *mut c_void) -> Result<i64>,
    ) -> Result<ObserverId<O>> {
        let ptr = Box::into_raw(Box::new(obs)) as *mut c_void;
        match register(self.raw, ptr) {
            Ok(id) => {
                self.observers.push(Slot { id, ptr, type_id: TypeId::of::<O>(), drop: drop_boxed::<O> });
                Ok(ObserverId { id, _type: PhantomData })
            }
            Err(e) => {
                // SAFETY: the C side refused it and holds no pointer to it.
                unsafe { drop_boxed::<O>(ptr) };
                Err(e)
            }
        }
    }

    /// Observes collisions, `batch` per call (1 = each) with a closure.
    pub fn observe_collisions<F>(&mut self, batch: i64, f: F) -> Result<ObserverId<F>>
    where
        F: FnMut(&SimView<'_>, &[CollisionEvent]) -> Control + Send + 'static,
    {
        self.observe_collisions_with(batch, f)
    }

    /// Observes collisions with any [`CollisionObserver`].
    pub fn observe_collisions_with<O: CollisionObserver>(&mut self, batch: i64, obs: O) -> Result<ObserverId<O>> {
        self.register(obs, |sim, user| {
            let def = Self::observer_def(batch, user)?;
            let mut id = 0;
            check(unsafe { sys::gg_sim_observe_collisions(sim, &def, collision_trampoline::<O>, &mut id) })?;
            Ok(id)
        })
    }

    /// Observes detailed collision records with a closure.
    pub fn observe_collision_details<F>(&mut self, batch: i64, f: F) -> Result<ObserverId<F>>
    where
        F: FnMut(&SimView<'_>, &[CollisionDetail]) -> Control + Send + 'static,
    {
        self.observe_collision_details_with(batch, f)
    }

    /// Observes detailed collision records with any [`CollisionDetailObserver`].
    pub fn observe_collision_details_with<O: CollisionDetailObserver>(
        &mut self,
        batch: i64,
        obs: O,
    ) -> Result<ObserverId<O>> {
        self.register(obs, |sim, user| {
            let def = Self::observer_def(batch, user)?;
            let mut id = 0;
            check(unsafe { sys::gg_sim_observe_collision_details(sim, &def, detail_trampoline::<O>, &mut id) })?;
            Ok(id)
        })
    }

    /// Observes kicks, `batch` per call, with a closure.
    pub fn observe_kicks<F>(&mut self, batch: i64, f: F) -> Result<ObserverId<F>>
    where
        F: FnMut(&SimView<'_>, &[KickEvent]) -> Control + Send + 'static,
    {
        self.observe_kicks_with(batch, f)
    }

    /// Observes kicks with any [`KickObserver`].
    pub fn observe_kicks_with<O: KickObserver>(&mut self, batch: i64, obs: O) -> Result<ObserverId<O>> {
        self.register(obs, |sim, user| {
            let def = Self::observer_def(batch, user)?;
            let mut id = 0;
            check(unsafe { sys::gg_sim_observe_kicks(sim, &def, kick_trampoline::<O>, &mut id) })?;
            Ok(id)
        })
    }

    /// Observes samples every `interval` from `start` (None = now) with a closure.
    pub fn observe_samples<F>(&mut self, interval: f64, start: Option<f64>, f: F) -> Result<ObserverId<F>>
    where
        F: FnMut(&SimView<'_>, &SampleEvent) -> Control + Send + 'static,
    {
        self.observe_samples_with(interval, start, f)
    }

    /// Observes samples with any [`SampleObserver`].
    pub fn observe_samples_with<O: SampleObserver>(
        &mut self,
        interval: f64,
        start: Option<f64>,
        obs: O,
    ) -> Result<ObserverId<O>> {
        self.register(obs, |sim, user| {
            let mut def = Self::observer_def(1, user)?;
            def.sample_interval = interval;
            def.sample_start = start.unwrap_or(f64::NAN);
            let mut id = 0;
            check(unsafe { sys::gg_sim_observe_samples(sim, &def, sample_trampoline::<O>, &mut id) })?;
            Ok(id)
        })
    }

    fn slot<O: 'static>(&self, id: ObserverId<O>) -> Result<usize> {
        self.observers
            .iter()
            .position(|s| s.id == id.id && s.type_id == TypeId::of::<O>())
            .ok_or_else(|| error(Status::NotFound, format!("no observer {} of this type on this simulation", id.id)))
    }

    /// The observer registered as `id`, to read what it gathered.
    pub fn observer<O: 'static>(&self, id: ObserverId<O>) -> Result<&O> {
        let k = self.slot(id)?;
        // SAFETY: the slot holds a Box<O> (same TypeId); &self excludes a
        // running advance call, the only other user of the pointer.
        Ok(unsafe { &*(self.observers[k].ptr as *const O) })
    }

    /// The observer registered as `id`, mutably.
    pub fn observer_mut<O: 'static>(&mut self, id: ObserverId<O>) -> Result<&mut O> {
        let k = self.slot(id)?;
        // SAFETY: as for observer(), and &mut self makes the borrow unique.
        Ok(unsafe { &mut *(self.observers[k].ptr as *mut O) })
    }

    /// Unregisters an observer and hands it back.
    pub fn remove_observer<O: 'static>(&mut self, id: ObserverId<O>) -> Result<O> {
        let k = self.slot(id)?;
        check(unsafe { sys::gg_sim_remove_observer(self.raw, id.id) })?;
        let slot = self.observers.swap_remove(k);
        // SAFETY: the C side no longer calls it; the slot held a Box<O>.
        Ok(*unsafe { Box::from_raw(slot.ptr as *mut O) })
    }

    /// Creates a built-in measurement attached to this simulation.
    pub fn attach(&mut self, def: &MeasureDef) -> Result<MeasureId> {
        let d = def.to_raw();
        let mut raw = std::ptr::null_mut();
        check(unsafe { sys::gg_measure_create(self.raw, &d, &mut raw) })?;
        let id = self.next_measure;
        self.next_measure += 1;
        self.measures.push((id, Measure { raw }));
        Ok(MeasureId(id))
    }

    fn measure_index(&self, id: MeasureId) -> Result<usize> {
        self.measures
            .iter()
            .position(|(k, _)| *k == id.0)
            .ok_or_else(|| error(Status::NotFound, "no such measurement on this simulation"))
    }

    /// An attached measurement, to read its results.
    pub fn measure(&self, id: MeasureId) -> Result<&Measure> {
        Ok(&self.measures[self.measure_index(id)?].1)
    }

    /// An attached measurement, to reset it.
    pub fn measure_mut(&mut self, id: MeasureId) -> Result<&mut Measure> {
        let k = self.measure_index(id)?;
        Ok(&mut self.measures[k].1)
    }

    /// Stops a measurement observing and hands it over with its results.
    pub fn detach_measure(&mut self, id: MeasureId) -> Result<Measure> {
        let k = self.measure_index(id)?;
        check(unsafe { sys::gg_measure_detach(self.measures[k].1.raw) })?;
        Ok(self.measures.swap_remove(k).1)
    }
}

impl Drop for Sim {
    fn drop(&mut self) {
        // Measurements first (they unregister their own observers), then the
        // handle, then the observers: no callback can run after that.
        self.measures.clear();
        unsafe { sys::gg_sim_destroy(self.raw) };
        for slot in self.observers.drain(..) {
            // SAFETY: each slot holds the Box its drop function expects.
            unsafe { (slot.drop)(slot.ptr) };
        }
    }
}
