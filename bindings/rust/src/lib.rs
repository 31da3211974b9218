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
//! sim.remove_observer(seen).unwrap();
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
//! [`CollisionDetailObserver`], [`KickObserver`] or [`SampleObserver`]). It
//! runs inside the advance call and receives a [`SimView`]: the read-only
//! calls the C interface allows from a callback (time, counters, state,
//! validation), and nothing else. The registration returns a typed
//! [`ObserverId`]; [`Sim::observer`] reads the observer back and
//! [`Sim::remove_observer`] unregisters it and hands it back (it is freed
//! when the caller drops it, not kept until the simulation ends).
//!
//! A panic in an observer is caught at the C boundary: the advance call
//! returns an [`Error`] with [`Status::CallbackFailed`] and the panic's
//! message, instead of unwinding into C.
//!
//! # Measurements
//!
//! Attached measurements belong to their simulation ([`Sim::attach`],
//! [`Sim::measure`]), because the C library ties them to the simulation's
//! thread; [`Sim::detach_measure`] turns one into an independent
//! [`Measure`] that keeps its results. [`Measure::detached`] builds one that
//! is fed recorded data.

pub mod sys;

use std::any::{Any, TypeId};
use std::cell::RefCell;
use std::ffi::{CStr, CString};
use std::fmt;
use std::marker::PhantomData;
use std::os::raw::c_void;
use std::panic::{catch_unwind, AssertUnwindSafe};

pub use sys::gg_collision_detail as CollisionDetail;
pub use sys::gg_collision_event as CollisionEvent;
pub use sys::gg_kick_event as KickEvent;
pub use sys::gg_sample_event as SampleEvent;
pub use sys::gg_stats as Stats;

// ---------------------------------------------------------------------------
// Errors

/// A status code of the C interface (`gg_status_code`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Status {
    NullPointer,
    StructSize,
    NotFinite,
    OutOfRange,
    InvalidArgument,
    ArrayLength,
    Overlap,
    OutsideBox,
    PlacementFailed,
    OutOfMemory,
    InCallback,
    NotFound,
    CallbackFailed,
    Internal,
    NoEvents,
    Collapse,
    Checkpoint,
    Io,
    NotEnoughData,
    FitFailed,
    Busy,
    /// A code this version of the bindings does not know (a newer library).
    Other(i32),
}

impl Status {
    /// The status of a C error code (GG_OK and GG_STOPPED are not errors).
    pub fn from_code(code: i32) -> Status {
        use Status::*;
        match code {
            2 => NullPointer,
            3 => StructSize,
            4 => NotFinite,
            5 => OutOfRange,
            6 => InvalidArgument,
            7 => ArrayLength,
            8 => Overlap,
            9 => OutsideBox,
            10 => PlacementFailed,
            11 => OutOfMemory,
            12 => InCallback,
            13 => NotFound,
            14 => CallbackFailed,
            15 => Internal,
            16 => NoEvents,
            17 => Collapse,
            18 => Checkpoint,
            19 => Io,
            20 => NotEnoughData,
            21 => FitFailed,
            22 => Busy,
            c => Other(c),
        }
    }

    /// The C code.
    pub fn code(self) -> i32 {
        use Status::*;
        match self {
            NullPointer => 2,
            StructSize => 3,
            NotFinite => 4,
            OutOfRange => 5,
            InvalidArgument => 6,
            ArrayLength => 7,
            Overlap => 8,
            OutsideBox => 9,
            PlacementFailed => 10,
            OutOfMemory => 11,
            InCallback => 12,
            NotFound => 13,
            CallbackFailed => 14,
            Internal => 15,
            NoEvents => 16,
            Collapse => 17,
            Checkpoint => 18,
            Io => 19,
            NotEnoughData => 20,
            FitFailed => 21,
            Busy => 22,
            Other(c) => c,
        }
    }
}

/// A failed call: the status and the library's message (or, for a check
/// these bindings make before calling C, theirs).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    pub status: Status,
    pub message: String,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // SAFETY: gg_status_string accepts any value and returns a static string.
        let name = unsafe { CStr::from_ptr(sys::gg_status_string(self.status.code())) };
        write!(f, "{}: {}", name.to_string_lossy(), self.message)
    }
}

impl std::error::Error for Error {}

pub type Result<T> = std::result::Result<T, Error>;

fn error(status: Status, message: impl Into<String>) -> Error {
    Error { status, message: message.into() }
}

fn last_error() -> String {
    // SAFETY: never NULL, thread-local, valid until the next failing call.
    unsafe { CStr::from_ptr(sys::gg_last_error()) }.to_string_lossy().into_owned()
}

/// Ok for GG_OK; Err with the thread's message otherwise (GG_STOPPED is
/// handled by the advance calls, which are the only ones returning it).
fn check(status: sys::gg_status) -> Result<()> {
    if status == sys::GG_OK {
        Ok(())
    } else {
        Err(error(Status::from_code(status), last_error()))
    }
}

fn cstring(s: &str, what: &str) -> Result<CString> {
    CString::new(s).map_err(|_| error(Status::InvalidArgument, format!("{what} contains a NUL byte")))
}

fn len_i64(n: usize) -> i64 {
    // Slices never exceed isize::MAX elements.
    n as i64
}

fn size_of_u32<T>() -> u32 {
    std::mem::size_of::<T>() as u32
}

/// The library's run-time version string, e.g. "0.2.0".
pub fn version() -> String {
    // SAFETY: a static string.
    unsafe { CStr::from_ptr(sys::gg_version_string()) }.to_string_lossy().into_owned()
}

/// The library's run-time version number, MAJOR * 10000 + MINOR * 100 + PATCH.
pub fn version_number() -> u32 {
    // SAFETY: no arguments, cannot fail.
    unsafe { sys::gg_version() }
}

/// The library's short description of a status.
pub fn status_string(status: Status) -> String {
    // SAFETY: any value is accepted; a static string comes back.
    unsafe { CStr::from_ptr(sys::gg_status_string(status.code())) }.to_string_lossy().into_owned()
}

// ---------------------------------------------------------------------------
// Configuration

macro_rules! c_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $variant:ident = $value:expr),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($(#[$vm])* $variant = $value),+ }
        impl $name {
            /// The C value.
            pub fn raw(self) -> i32 { self as i32 }
            /// The variant of a C value, if this version knows it.
            pub fn from_raw(v: i32) -> Option<Self> {
                match v { $(x if x == $value => Some($name::$variant),)+ _ => None }
            }
        }
    };
}

c_enum!(
    /// `gg_rotation_policy`: what the Deltour-Barrat rotation does when the
    /// rotated relative velocity would make the pair approach again.
    RotationPolicy { RotateAnyway = 0, Resample = 1, Skip = 2 }
);
c_enum!(
    /// `gg_drive_kind`: when energy is injected.
    Drive { None = 0, Periodic = 1, Poisson = 2 }
);
c_enum!(
    /// `gg_kick_distribution`: the random velocity increment of a kick.
    KickDistribution { Uniform = 0, Gaussian = 1 }
);
c_enum!(
    /// `gg_com_policy`: what happens to the centre-of-mass velocity.
    ComPolicy { Subtract = 0, Free = 1 }
);
c_enum!(
    /// `gg_init_positions`.
    InitPositions { Random = 0, SquareLattice = 1, HexLattice = 2 }
);
c_enum!(
    /// `gg_init_velocities`.
    InitVelocities { Maxwell = 0, AtRest = 1 }
);
c_enum!(
    /// `gg_frame`: the frame velocities are reported in.
    Frame { Lab = 0, Com = 1 }
);
c_enum!(
    /// `gg_window`: window of spectra.
    Window { Hann = 0, Rectangular = 1 }
);
c_enum!(
    /// `gg_measure_kind`: the built-in measurements, one per figure of the paper.
    Kind {
        Energy = 1,
        CollisionRate = 2,
        Snapshots = 3,
        DissipationPlaces = 4,
        Velocity = 5,
        Correlations = 6,
        Structure = 7,
        DissipatedEnergy = 8,
        Tracers = 9,
    }
);

/// A configuration, built from the library's defaults (the paper's Fig. 1
/// system with m = 1) by chained setters:
///
/// ```
/// use granulargas::{Config, RotationPolicy};
/// let cfg = Config::default().particles(256).mass(2.0).rotation_policy(RotationPolicy::Resample);
/// assert_eq!(cfg.get_particles(), 256);
/// ```
///
/// The library checks the values when a [`Sim`] is created.
#[derive(Clone, Copy, Debug)]
pub struct Config {
    raw: sys::gg_config,
}

impl Default for Config {
    fn default() -> Self {
        // SAFETY: gg_config is plain data; gg_config_default fills it.
        let mut raw: sys::gg_config = unsafe { std::mem::zeroed() };
        let st = unsafe { sys::gg_config_default(&mut raw, size_of_u32::<sys::gg_config>()) };
        // Cannot fail for our own size, which every 0.x library knows.
        debug_assert_eq!(st, sys::GG_OK);
        Config { raw }
    }
}

macro_rules! setters {
    ($($(#[$m:meta])* $set:ident, $get:ident, $field:ident: $t:ty;)+) => {
        $(
            $(#[$m])*
            pub fn $set(mut self, value: $t) -> Self { self.raw.$field = value; self }
            #[doc = concat!("The `", stringify!($field), "` field.")]
            pub fn $get(&self) -> $t { self.raw.$field }
        )+
    };
}
macro_rules! enum_setters {
    ($($(#[$m:meta])* $set:ident, $get:ident, $field:ident: $t:ident;)+) => {
        $(
            $(#[$m])*
            pub fn $set(mut self, value: $t) -> Self { self.raw.$field = value.raw(); self }
            #[doc = concat!("The `", stringify!($field), "` field (None for a value this version does not know).")]
            pub fn $get(&self) -> Option<$t> { $t::from_raw(self.raw.$field) }
        )+
    };
}

impl Config {
    setters! {
        /// N >= 1.
        particles, get_particles, n_particles: i64;
        /// L > 0, side of the periodic box.
        box_length, get_box_length, box_length: f64;
        /// m > 0, the mass of every disk (the paper's is 2).
        mass, get_mass, mass: f64;
        /// R in [0, 1].
        restitution, get_restitution, restitution: f64;
        /// theta_max in radians, in [0, pi]; 0 turns the rotation off.
        rotation_max, get_rotation_max, rotation_max: f64;
        /// T > 0, the kick period.
        kick_period, get_kick_period, kick_period: f64;
        /// dV >= 0, the kick amplitude.
        kick_amplitude, get_kick_amplitude, kick_amplitude: f64;
        /// kT >= 0 of the initial Maxwellian.
        init_kt, get_init_kt, init_kT: f64;
        /// Seed of all random streams.
        seed, get_seed, seed: u64;
        /// TC model time (0 = off).
        tc_time, get_tc_time, tc_time: f64;
    }
    enum_setters! {
        /// The rotation policy.
        rotation_policy, get_rotation_policy, rotation_policy: RotationPolicy;
        /// The drive.
        drive, get_drive, drive: Drive;
        /// The kick distribution.
        kick_distribution, get_kick_distribution, kick_distribution: KickDistribution;
        /// The centre-of-mass policy.
        com_policy, get_com_policy, com_policy: ComPolicy;
        /// How the disks are placed initially.
        init_positions, get_init_positions, init_positions: InitPositions;
        /// The initial velocities.
        init_velocities, get_init_velocities, init_velocities: InitVelocities;
    }

    /// The disk diameter sigma > 0 (the area fraction is then derived).
    pub fn diameter(mut self, sigma: f64) -> Self {
        self.raw.diameter = sigma;
        self.raw.area_fraction = 0.0;
        self
    }

    /// The area fraction phi (the diameter is then derived).
    pub fn area_fraction(mut self, phi: f64) -> Self {
        self.raw.area_fraction = phi;
        self.raw.diameter = 0.0;
        self
    }

    /// The diameter (0 if it is to be derived from the area fraction).
    pub fn get_diameter(&self) -> f64 {
        self.raw.diameter
    }

    /// The area fraction (0 if it is to be derived from the diameter).
    pub fn get_area_fraction(&self) -> f64 {
        self.raw.area_fraction
    }

    /// The C struct, for the [`sys`] layer.
    pub fn as_raw(&self) -> &sys::gg_config {
        &self.raw
    }
}

/// The collision rule of a live simulation ([`Sim::collision_model`],
/// [`Sim::set_collision_model`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollisionModel {
    pub restitution: f64,
    pub rotation_max: f64,
    /// None for a policy this version does not know.
    pub rotation_policy: Option<RotationPolicy>,
    pub tc_time: f64,
}

impl Default for CollisionModel {
    fn default() -> Self {
        // SAFETY: plain data filled by the library.
        let mut raw: sys::gg_collision_model = unsafe { std::mem::zeroed() };
        let st = unsafe { sys::gg_collision_model_default(&mut raw, size_of_u32::<sys::gg_collision_model>()) };
        debug_assert_eq!(st, sys::GG_OK);
        CollisionModel::from_raw(&raw)
    }
}

impl CollisionModel {
    fn from_raw(raw: &sys::gg_collision_model) -> Self {
        CollisionModel {
            restitution: raw.restitution,
            rotation_max: raw.rotation_max,
            rotation_policy: RotationPolicy::from_raw(raw.rotation_policy),
            tc_time: raw.tc_time,
        }
    }
}

// ---------------------------------------------------------------------------
// The read-only view observers get

fn get_stats(raw: *const sys::gg_sim) -> Result<Stats> {
    // SAFETY: plain data; gg_stats_init sets struct_size; the handle is live.
    let mut s: Stats = unsafe { std::mem::zeroed() };
    check(unsafe { sys::gg_stats_init(&mut s, size_of_u32::<Stats>()) })?;
    check(unsafe { sys::gg_sim_get_stats(raw, &mut s) })?;
    Ok(s)
}

fn n_particles(raw: *const sys::gg_sim) -> Result<usize> {
    Ok(get_stats(raw)?.n_particles as usize)
}

fn get_positions(raw: *const sys::gg_sim) -> Result<Vec<f64>> {
    let mut v = vec![0.0; 2 * n_particles(raw)?];
    // SAFETY: v holds exactly `length` doubles.
    check(unsafe { sys::gg_sim_get_positions(raw, v.as_mut_ptr(), len_i64(v.len())) })?;
    Ok(v)
}

fn get_velocities(raw: *const sys::gg_sim, frame: Frame) -> Result<Vec<f64>> {
    let mut v = vec![0.0; 2 * n_particles(raw)?];
    // SAFETY: v holds exactly `length` doubles.
    check(unsafe { sys::gg_sim_get_velocities(raw, frame.raw(), v.as_mut_ptr(), len_i64(v.len())) })?;
    Ok(v)
}

fn get_disks(raw: *const sys::gg_sim, first: usize, count: usize, frame: Frame) -> Result<(Vec<f64>, Vec<f64>)> {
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

fn get_config(raw: *const sys::gg_sim) -> Result<Config> {
    let mut c = Config::default();
    check(unsafe { sys::gg_sim_get_config(raw, &mut c.raw) })?;
    Ok(c)
}

fn validate(raw: *const sys::gg_sim) -> Result<f64> {
    let mut worst = 0.0;
    check(unsafe { sys::gg_sim_validate(raw, &mut worst) })?;
    Ok(worst)
}

/// What an observer may see of its simulation during a callback: the
/// read-only calls the C interface allows there. The state is the one just
/// after the delivered event (per-event observers), at the sample time
/// (sample observers), or when the batch was delivered (batches).
pub struct SimView<'a> {
    raw: *const sys::gg_sim,
    _borrow: PhantomData<&'a sys::gg_sim>,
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

// ---------------------------------------------------------------------------
// Observers

/// What an observer returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    Continue,
    Stop,
}

macro_rules! observer_trait {
    ($(#[$m:meta])* $trait:ident, $method:ident, $arg:ty) => {
        $(#[$m])*
        pub trait $trait: Send + 'static {
            /// Called inside the advance call.
            fn $method(&mut self, sim: &SimView<'_>, events: $arg) -> Control;
        }
        impl<F> $trait for F
        where
            F: FnMut(&SimView<'_>, $arg) -> Control + Send + 'static,
        {
            fn $method(&mut self, sim: &SimView<'_>, events: $arg) -> Control {
                self(sim, events)
            }
        }
    };
}

observer_trait!(
    /// Receives collisions, one or a batch at a time, in time order.
    CollisionObserver, on_collisions, &[CollisionEvent]
);
observer_trait!(
    /// Receives detailed collision records (velocities, normal, rotation).
    CollisionDetailObserver, on_collision_details, &[CollisionDetail]
);
observer_trait!(
    /// Receives kicks, one or a batch at a time.
    KickObserver, on_kicks, &[KickEvent]
);
observer_trait!(
    /// Receives samples of the state at t0, t0 + dt, ...
    SampleObserver, on_sample, &SampleEvent
);

/// A registered observer of type `O`, as returned by the `observe_*` calls.
pub struct ObserverId<O> {
    id: i64,
    _type: PhantomData<fn() -> O>,
}

impl<O> Clone for ObserverId<O> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<O> Copy for ObserverId<O> {}
impl<O> fmt::Debug for ObserverId<O> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "ObserverId({})", self.id)
    }
}

impl<O> ObserverId<O> {
    /// The C id (`gg_observer_id`).
    pub fn raw(&self) -> i64 {
        self.id
    }
}

// The panic of the observer running on this thread, taken back by the
// advance call that ran it.
thread_local! {
    static OBSERVER_PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

const CALLBACK_PANICKED: i32 = -2;

fn panic_message(p: &(dyn Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "(a non-string panic payload)".to_string()
    }
}

fn deliver(sim: *const sys::gg_sim, f: impl FnOnce(&SimView<'_>) -> Control) -> i32 {
    let view = SimView { raw: sim, _borrow: PhantomData };
    match catch_unwind(AssertUnwindSafe(|| f(&view))) {
        Ok(Control::Continue) => sys::GG_CONTINUE,
        Ok(Control::Stop) => sys::GG_STOP,
        Err(p) => {
            let msg = panic_message(&*p);
            OBSERVER_PANIC.with(|slot| *slot.borrow_mut() = Some(msg));
            CALLBACK_PANICKED
        }
    }
}

/// # Safety
/// `events` points to `count` records valid for the call (the C contract).
unsafe fn records<'a, T>(events: *const T, count: i64) -> &'a [T] {
    if events.is_null() || count <= 0 {
        &[]
    } else {
        std::slice::from_raw_parts(events, count as usize)
    }
}

macro_rules! batch_trampoline {
    ($name:ident, $trait:ident, $method:ident, $rec:ty) => {
        extern "C" fn $name<O: $trait>(user: *mut c_void, sim: *const sys::gg_sim, events: *const $rec, count: i64) -> i32 {
            // SAFETY: user is the Box<O> registered with this trampoline,
            // alive until it is unregistered, and only this callback touches
            // it while the advance call (which holds &mut Sim) runs.
            let obs = unsafe { &mut *(user as *mut O) };
            let events = unsafe { records(events, count) };
            deliver(sim, |view| obs.$method(view, events))
        }
    };
}
batch_trampoline!(collision_trampoline, CollisionObserver, on_collisions, sys::gg_collision_event);
batch_trampoline!(detail_trampoline, CollisionDetailObserver, on_collision_details, sys::gg_collision_detail);
batch_trampoline!(kick_trampoline, KickObserver, on_kicks, sys::gg_kick_event);

extern "C" fn sample_trampoline<O: SampleObserver>(
    user: *mut c_void,
    sim: *const sys::gg_sim,
    sample: *const sys::gg_sample_event,
) -> i32 {
    // SAFETY: as for the batch trampolines; `sample` is valid for the call.
    let obs = unsafe { &mut *(user as *mut O) };
    let sample = unsafe { *sample };
    deliver(sim, |view| obs.on_sample(view, &sample))
}

// A registered observer, owned through a raw pointer (Box::into_raw) so
// that the pointer the C side holds stays the only path to it while it runs.
struct Slot {
    id: i64,
    ptr: *mut c_void,
    type_id: TypeId,
    drop: unsafe fn(*mut c_void),
}

unsafe fn drop_boxed<O>(p: *mut c_void) {
    drop(Box::from_raw(p as *mut O));
}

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
/// docs/measurements.md says which fields each kind reads.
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
    fn to_raw(&self) -> sys::gg_measure_def {
        let mut raw = self.raw;
        raw.particles = self.particles.as_ref().map_or(std::ptr::null(), |p| p.as_ptr());
        raw
    }
}

/// A built-in measurement that observes no simulation: detached from one
/// ([`Sim::detach_measure`]) or fed recorded data ([`Measure::detached`]).
/// Attached measurements are read through [`Sim::measure`].
pub struct Measure {
    raw: *mut sys::gg_measure,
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

/// An attached measurement of a [`Sim`] ([`Sim::attach`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeasureId(u64);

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
            // The fields of 0.3 at their defaults (smooth, constant
            // restitution) until the safe layer learns them.
            tangential_restitution: -1.0,
            restitution_law: sys::GG_RESTITUTION_CONSTANT,
            reserved2: 0,
            viscoelastic_delta: 0.0,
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

// ---------------------------------------------------------------------------
// Fits

/// Parameters with standard errors, from a fit over runs.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    pub params: Vec<f64>,
    pub errors: Vec<f64>,
    pub chi2_dof: f64,
    pub dof: i64,
}

fn fit_with(
    x: &[f64],
    y: &[f64],
    y_err: Option<&[f64]>,
    call: unsafe extern "C" fn(*const f64, *const f64, *const f64, i64, *mut sys::gg_fit) -> sys::gg_status,
) -> Result<Fit> {
    if x.len() != y.len() {
        return Err(error(Status::ArrayLength, format!("{} abscissae but {} ordinates", x.len(), y.len())));
    }
    if let Some(e) = y_err {
        if e.len() != y.len() {
            return Err(error(Status::ArrayLength, format!("{} errors for {} points", e.len(), y.len())));
        }
    }
    // SAFETY: plain data, set up by gg_fit_init.
    let mut raw: sys::gg_fit = unsafe { std::mem::zeroed() };
    check(unsafe { sys::gg_fit_init(&mut raw, size_of_u32::<sys::gg_fit>()) })?;
    let e = y_err.map_or(std::ptr::null(), |e| e.as_ptr());
    check(unsafe { call(x.as_ptr(), y.as_ptr(), e, len_i64(x.len()), &mut raw) })?;
    let n = (raw.n_params.clamp(0, 4)) as usize;
    Ok(Fit { params: raw.params[..n].to_vec(), errors: raw.errors[..n].to_vec(), chi2_dof: raw.chi2_dof, dof: raw.dof })
}

/// y = c0 x^lambda (the paper's T_g against zeta): params [c0, lambda].
/// All slices must have the same length.
pub fn fit_power_law(x: &[f64], y: &[f64], y_err: Option<&[f64]>) -> Result<Fit> {
    fit_with(x, y, y_err, sys::gg_fit_power_law)
}

/// gamma(eps) = gamma0 + gamma1 / (1 - eps)^c (the paper's eq. 8):
/// params [gamma0, gamma1, c]. All slices must have the same length.
pub fn fit_collision_rate(eps: &[f64], gamma: &[f64], gamma_err: Option<&[f64]>) -> Result<Fit> {
    fit_with(eps, gamma, gamma_err, sys::gg_fit_collision_rate)
}
