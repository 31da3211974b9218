// SPDX-License-Identifier: GPL-3.0-or-later
//! Safe Rust bindings to granulargas, the exact event-driven simulation of
//! Peng & Ohta's randomly driven granular gas, over its C interface.
//!
//! Two layers, as in git2 / libgit2-sys: [`sys`] declares the whole C
//! interface as it is (every call `unsafe`), and the crate root is a safe
//! layer in which user code needs no `unsafe`:
//!
//! ```no_run
//! use granulargas::{Config, Control, Kind, MeasureDef, Sim};
//! let cfg = Config::default().mass(2.0).restitution(0.5).seed(7);
//! let mut sim = Sim::new(&cfg).unwrap();
//! let energy = sim.attach(&MeasureDef::new(Kind::Energy).interval(0.05)).unwrap();
//! let seen = sim
//!     .observe_collisions(64, |_sim, events| {
//!         let _ = events.len();
//!         Control::Continue
//!     })
//!     .unwrap();
//! sim.advance_time(20.0).unwrap();
//! println!("tau = {}", sim.measure(energy).unwrap().scalar("tau").unwrap());
//! let _closure = sim.remove_observer(seen).unwrap(); // handed back
//! ```
//!
//! # Threads
//!
//! A [`Sim`] is `Send` (it may move to another thread, and different
//! simulations run in parallel) but not `Sync` (the C interface allows one
//! thread per handle at a time). Because the observers travel with the
//! simulation they must be `Send` too: a closure that captures an `Rc` is
//! refused at compile time.
//!
//! ```compile_fail
//! use granulargas::{Config, Control, Sim};
//! use std::rc::Rc;
//! let mut sim = Sim::new(&Config::default()).unwrap();
//! let count = Rc::new(std::cell::Cell::new(0usize));
//! let c = count.clone();
//! // Rc is not Send: this does not compile.
//! sim.observe_collisions(1, move |_sim, ev| { c.set(c.get() + ev.len()); Control::Continue }).unwrap();
//! std::thread::spawn(move || sim.advance_time(1.0)).join().unwrap().unwrap();
//! ```
//!
//! A [`Sim`] cannot be shared between threads either:
//!
//! ```compile_fail
//! use granulargas::{Config, Sim};
//! let sim = Sim::new(&Config::default()).unwrap();
//! let r = &sim;
//! std::thread::scope(|s| { s.spawn(move || r.stats().unwrap()); });
//! ```
//!
//! # Observers
//!
//! An observer is a closure (or a type implementing [`CollisionObserver`],
//! [`CollisionDetailObserver`], [`CollisionRecordObserver`], [`WallObserver`], [`KickObserver`]
//! or [`SampleObserver`]). It
//! runs inside the advance call and receives a [`SimView`]: the read-only
//! calls the C interface allows from a callback (time, counters, state,
//! validation), and nothing else. The registration returns a typed
//! [`ObserverId`]; [`Sim::observer`] reads the observer back and
//! [`Sim::remove_observer`] unregisters it and hands it back (it is freed
//! when the caller drops it, not kept until the simulation ends).
//!
//! An id names the simulation that issued it: another simulation refuses
//! it ([`Status::InvalidArgument`]) instead of acting on its own observer
//! of the same number.
//!
//! A panic in an observer is caught at the C boundary: the advance call
//! returns an [`Error`] with [`Status::CallbackFailed`] and the panic's
//! message, instead of unwinding into C; also a panic whose payload panics
//! again when dropped. Detailed records carry their flags as
//! [`CollisionDetail::REPEAT`], [`CollisionDetail::TC_ELASTIC`], ... and
//! [`CollisionDetail::has`].
//!
//! # Cancelling
//!
//! [`Sim::cancel_token`] gives a [`CancelToken`] (`Send`, `Sync`, `Clone`,
//! async-signal-safe) that makes the running advance return `Ok(false)`
//! before its next event, from another thread or a signal handler; the run
//! continued afterwards is bitwise the one never stopped.
//!
//! # Measurements
//!
//! Attached measurements belong to their simulation ([`Sim::attach`],
//! [`Sim::measure`]), because the C library ties them to the simulation's
//! thread: [`Sim::measure_mut`] hands out an [`AttachedMeasure`] guard, never
//! a `&mut Measure` that could be swapped out of the simulation.
//! [`Sim::detach_measure`] turns one into an independent [`Measure`] that
//! keeps its results. [`Measure::detached`] builds one that is fed recorded
//! data.
//!
//! # Dropping
//!
//! Dropping a [`Sim`] destroys everything it owns. A failed destroy (only
//! `unsafe` code using [`Sim::as_ptr`] on another thread can cause one) is
//! never ignored: see [`Sim`] for the wait, the stop request and the loud
//! leak, and [`Sim::close`] for the error as a value.

pub mod sys;

mod cancel;
mod config;
mod error;
mod fit;
mod law;
mod lifetime;
mod measure;
mod observer;
mod shear;
mod sim;
mod sim_measures;
mod sim_observers;
mod species;
mod view;

pub use cancel::CancelToken;
pub use lifetime::leaked_simulations;
pub use sim_measures::AttachedMeasure;

pub use config::{
    Boundary, CollisionModel, ComPolicy, Config, Drive, Frame, InitPositions, InitVelocities, KickDistribution, Kind,
    RestitutionLaw, RotationDraws, RotationPolicy, VibrationPath, Wall, Window,
};
pub use error::{status_string, version, version_number, Error, Result, Status};
pub use fit::{fit_collision_rate, fit_power_law, Fit};
pub use measure::{Measure, MeasureDef, MeasureId};
pub use observer::{
    CollisionDetailObserver, CollisionObserver, CollisionRecordObserver, Control, KickObserver, ObserverId,
    SampleObserver, WallObserver,
};
pub use shear::ShearStress;
pub use sim::Sim;
pub use species::{Mixture, SpeciesInfo};
pub use view::SimView;

pub use sys::gg_collision_detail as CollisionDetail;
pub use sys::gg_collision_event as CollisionEvent;
pub use sys::gg_collision_record as CollisionRecord;
pub use sys::gg_impact as Impact;
pub use sys::gg_kick_event as KickEvent;
pub use sys::gg_sample_event as SampleEvent;
pub use sys::gg_stats as Stats;
pub use sys::gg_wall_event as WallEvent;
