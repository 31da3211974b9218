// SPDX-License-Identifier: GPL-3.0-or-later
// What a careless program can do to the safe layer, and what it gets
// (issue 25, items 1, 2, 3 and 7): ids that name their simulation, a panic
// payload whose own Drop panics, measurements that stay with their Sim,
// cancel tokens, and a Drop that never ignores a failed destroy. The last
// two tests need `unsafe` (the raw handle on another thread): nothing in
// the safe API can make a destroy fail.
use granulargas::{
    leaked_simulations, sys, CollisionDetail, CollisionEvent, CollisionObserver, Config, Control, Kind, Measure,
    MeasureDef, Sim, SimView, Status,
};
use std::os::raw::c_void;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

fn small() -> Config {
    Config::default().particles(256).seed(3)
}

#[derive(Default)]
struct Count(i64);

impl CollisionObserver for Count {
    fn on_collisions(&mut self, _: &SimView<'_>, events: &[CollisionEvent]) -> Control {
        self.0 += events.len() as i64;
        Control::Continue
    }
}

fn quiet_panics<T>(f: impl FnOnce() -> T) -> T {
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let r = f();
    std::panic::set_hook(prev);
    r
}

#[test]
fn an_observer_id_of_another_simulation_is_refused() {
    let mut a = Sim::new(&small()).unwrap();
    let from_a = a.observe_collisions_with(1, Count::default()).unwrap();
    drop(a);
    let mut b = Sim::new(&small()).unwrap();
    let own = b.observe_collisions_with(1, Count::default()).unwrap();
    assert_eq!(from_a.raw(), own.raw()); // the C ids coincide
    let err = b.remove_observer(from_a).map(|_| ()).unwrap_err();
    assert_eq!(err.status, Status::InvalidArgument);
    assert!(err.message.contains("another simulation"), "{}", err.message);
    assert!(b.observer(from_a).is_err() && b.observer_mut(from_a).is_err());
    b.advance_collisions(10).unwrap();
    assert_eq!(b.observer(own).unwrap().0, 10); // b's own observer is still there
    assert_eq!(b.remove_observer(own).unwrap().0, 10);
}

#[test]
fn a_measurement_id_of_another_simulation_is_refused() {
    let mut c = Sim::new(&small()).unwrap();
    let from_c = c.attach(&MeasureDef::new(Kind::Energy)).unwrap();
    let mut d = Sim::new(&small()).unwrap();
    let own = d.attach(&MeasureDef::new(Kind::Velocity)).unwrap();
    for err in [d.measure(from_c).err(), d.measure_mut(from_c).err(), d.detach_measure(from_c).err()] {
        let err = err.expect("a foreign measurement id must be refused");
        assert_eq!(err.status, Status::InvalidArgument);
    }
    d.advance_time(0.2).unwrap();
    assert!(d.measure(own).unwrap().names().unwrap().iter().any(|n| n == "T_g"));
    assert!(c.measure(from_c).is_ok());
}

struct Bomb;

impl Drop for Bomb {
    fn drop(&mut self) {
        panic!("the payload's own Drop panics");
    }
}

#[test]
fn a_panic_whose_payload_panics_when_dropped_is_an_error_not_an_abort() {
    let mut sim = Sim::new(&small()).unwrap();
    let id = sim.observe_collisions(1, |_, _| std::panic::panic_any(Bomb)).unwrap();
    let err = quiet_panics(|| sim.advance_time(1.0).unwrap_err());
    assert_eq!(err.status, Status::CallbackFailed);
    assert!(err.message.contains("panicked"), "{}", err.message);
    let _panicking_closure = sim.remove_observer(id).unwrap();
    assert!(sim.validate().unwrap() < 1e-9);
    assert!(sim.advance_time(0.1).unwrap());
}

#[test]
fn an_attached_measurement_is_reset_through_its_guard() {
    let mut sim = Sim::new(&small()).unwrap();
    let id = sim.attach(&MeasureDef::new(Kind::Energy).interval(0.05)).unwrap();
    sim.advance_time(0.5).unwrap();
    assert_eq!(sim.measure_mut(id).unwrap().get("energy").unwrap().len(), 11);
    sim.measure_mut(id).unwrap().reset().unwrap();
    assert_eq!(sim.measure(id).unwrap().get("energy").unwrap().len(), 0);
    // A detached one is the caller's to move anywhere.
    let m: Measure = sim.detach_measure(id).unwrap();
    std::thread::spawn(move || m.get("time").unwrap()).join().unwrap();
}

#[test]
fn the_flag_constants_are_in_the_safe_layer() {
    let mut sim = Sim::new(&small()).unwrap();
    let id = sim
        .observe_collision_details(64, |_, d: &[CollisionDetail]| {
            assert!(d.iter().all(|r| !r.has(CollisionDetail::TC_ELASTIC)));
            Control::Continue
        })
        .unwrap();
    sim.advance_collisions(300).unwrap();
    let _ = sim.remove_observer(id).unwrap();
    let repeats = sim.stats().unwrap().repeat_collisions;
    assert_eq!(CollisionDetail::REPEAT, 1);
    assert!(repeats >= 0);
}

#[test]
fn a_cancel_token_stops_an_advance_from_another_thread_and_the_run_goes_on_bitwise() {
    let cfg = Config::default().particles(512).mass(2.0).seed(5);
    let mut sim = Sim::new(&cfg).unwrap();
    let token = sim.cancel_token();
    let stopper = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(50));
        let asked = Instant::now();
        assert!(token.cancel());
        asked
    });
    assert!(!sim.advance_until(1e9).unwrap());
    let returned = Instant::now();
    let asked = stopper.join().unwrap();
    let latency = returned.saturating_duration_since(asked);
    println!("stopped {latency:?} after the cancel");
    assert!(latency < Duration::from_secs(1));
    let t = sim.stats().unwrap().time;
    assert!(t > 0.0 && t < 1e9 && sim.validate().unwrap() < 1e-9);
    sim.advance_until(t + 0.3).unwrap();
    let mut reference = Sim::new(&cfg).unwrap();
    reference.advance_until(t + 0.3).unwrap();
    assert_eq!(sim.positions().unwrap(), reference.positions().unwrap());
    assert_eq!(sim.save_buffer().unwrap(), reference.save_buffer().unwrap());
}

#[test]
fn a_cancel_between_advances_stops_the_next_one_unless_withdrawn() {
    let mut sim = Sim::new(&small()).unwrap();
    let token = sim.cancel_token();
    assert!(!token.withdraw());
    assert!(token.cancel());
    assert!(!sim.advance_time(1.0).unwrap());
    assert_eq!(sim.stats().unwrap().time, 0.0);
    assert!(token.cancel());
    assert!(token.withdraw());
    assert!(sim.advance_time(0.1).unwrap());
    fn send_sync<T: Send + Sync + Clone>(_: &T) {}
    send_sync(&token);
}

#[test]
fn a_token_outlives_its_simulation_harmlessly() {
    let sim = Sim::new(&small()).unwrap();
    let token = sim.cancel_token();
    let copy = token.clone();
    assert!(token.is_alive());
    drop(sim);
    assert!(!token.cancel() && !copy.withdraw() && !copy.is_alive());
    let sim = Sim::new(&small()).unwrap();
    let closed = sim.cancel_token();
    sim.close().map_err(|(_, e)| e).unwrap();
    assert!(!closed.cancel());
}

// ---- unsafe code: the raw handle on another thread ---------------------------------

struct Raw(*mut sys::gg_sim);
// SAFETY (test): the C handle allows calls from any thread, one at a time;
// these tests synchronise by hand.
unsafe impl Send for Raw {}

static ENTERED_A: AtomicBool = AtomicBool::new(false);
static ENTERED_B: AtomicBool = AtomicBool::new(false);
static HOLD_B: AtomicBool = AtomicBool::new(true);

extern "C" fn note_a(_: *mut c_void, _: *const sys::gg_sim, _: *const sys::gg_kick_event, _: i64) -> i32 {
    ENTERED_A.store(true, Ordering::SeqCst);
    sys::GG_CONTINUE
}

extern "C" fn hold_b(_: *mut c_void, _: *const sys::gg_sim, _: *const sys::gg_kick_event, _: i64) -> i32 {
    ENTERED_B.store(true, Ordering::SeqCst);
    while HOLD_B.load(Ordering::SeqCst) {
        std::thread::sleep(Duration::from_millis(1));
    }
    sys::GG_CONTINUE
}

fn observe_raw(sim: &Sim, cb: sys::gg_kick_callback) {
    unsafe {
        let mut def: sys::gg_observer_def = std::mem::zeroed();
        assert_eq!(sys::gg_observer_def_default(&mut def, std::mem::size_of::<sys::gg_observer_def>() as u32), 0);
        let mut id = 0;
        assert_eq!(sys::gg_sim_observe_kicks(sim.as_ptr(), &def, cb, &mut id), 0);
    }
}

fn advance_elsewhere(sim: &Sim, entered: &'static AtomicBool) -> std::thread::JoinHandle<i32> {
    let raw = Raw(sim.as_ptr());
    let t = std::thread::spawn(move || {
        let raw = raw;
        unsafe { sys::gg_sim_advance_time(raw.0, 1e9) }
    });
    while !entered.load(Ordering::SeqCst) {
        std::thread::yield_now();
    }
    t
}

#[test]
fn dropping_a_sim_another_thread_advances_stops_that_advance_first() {
    let sim = Sim::new(&small()).unwrap();
    observe_raw(&sim, note_a);
    let before = leaked_simulations();
    let other = advance_elsewhere(&sim, &ENTERED_A);
    drop(sim); // BUSY at first: Drop asks the advance to stop, then destroys
    assert_eq!(other.join().unwrap(), sys::GG_STOPPED);
    assert_eq!(leaked_simulations(), before);
}

#[test]
fn a_sim_that_cannot_be_destroyed_is_leaked_loudly_never_freed() {
    let mut sim = Sim::new(&small()).unwrap();
    sim.set_drop_timeout(Duration::from_millis(100));
    observe_raw(&sim, hold_b);
    let raw = sim.as_ptr() as usize;
    let before = leaked_simulations();
    let other = advance_elsewhere(&sim, &ENTERED_B);
    drop(sim); // the other thread stays inside a callback: BUSY until the timeout
    assert_eq!(leaked_simulations(), before + 1);
    HOLD_B.store(false, Ordering::SeqCst);
    assert_eq!(other.join().unwrap(), sys::GG_STOPPED); // Drop's stop request
    // Not freed: the handle still answers, and its owner here may destroy it.
    let raw = raw as *mut sys::gg_sim;
    unsafe {
        assert_eq!(sys::gg_sim_validate(raw, std::ptr::null_mut()), sys::GG_OK);
        assert_eq!(sys::gg_sim_destroy(raw), sys::GG_OK);
    }
}

#[test]
fn close_reports_what_drop_cannot() {
    let sim = Sim::new(&small()).unwrap();
    assert!(sim.close().is_ok());
}
