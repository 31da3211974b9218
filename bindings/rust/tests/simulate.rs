// SPDX-License-Identifier: GPL-3.0-or-later
// The safe layer drives a real simulation: energy balance, observers that
// see every collision and read the state, samples, measurements owned by
// the simulation, errors with the C messages, panics contained, lengths
// checked, a simulation moved to another thread with its observers.
use granulargas::{
    fit_collision_rate, fit_power_law, CollisionEvent, CollisionObserver, Config, Control, Frame, Kind, Measure,
    MeasureDef, RotationDraws, RotationPolicy, Sim, SimView, Status,
};
use std::sync::atomic::{AtomicI64, Ordering};
use std::sync::Arc;

fn small() -> Config {
    Config::default().particles(256).seed(3)
}

#[test]
fn energy_balance_closes() {
    let mut sim = Sim::new(&small()).unwrap();
    assert!(sim.advance_time(2.0).unwrap());
    let s = sim.stats().unwrap();
    assert_eq!(s.kicks, 1000);
    let miss = s.initial_kinetic_energy + s.energy_injected - s.energy_dissipated - s.kinetic_energy;
    assert!(miss.abs() < 1e-12 * s.energy_injected, "balance misses by {miss}");
    assert!(sim.validate().unwrap() < 1e-9);
    assert_eq!(sim.positions().unwrap().len(), 512);
    assert_eq!(sim.config().unwrap().get_particles(), 256);
}

// Keyed rotation draws: read back, another trajectory of the same seed, reproducible.
#[test]
fn keyed_rotation_draws_reach_the_library() {
    assert_eq!(small().get_rotation_draws(), Some(RotationDraws::Stream));
    let run = |draws: RotationDraws| {
        let mut sim = Sim::new(&small().rotation_draws(draws)).unwrap();
        assert_eq!(sim.config().unwrap().get_rotation_draws(), Some(draws));
        assert!(sim.advance_time(1.0).unwrap());
        sim.positions().unwrap()
    };
    let keyed = run(RotationDraws::Keyed);
    assert_ne!(run(RotationDraws::Stream), keyed);
    assert_eq!(run(RotationDraws::Keyed), keyed);
}

// A struct observer: what it gathers is read back through its typed id.
#[derive(Debug, Default)]
struct Tally {
    count: i64,
    last_time: f64,
    state_checked: bool,
}

impl CollisionObserver for Tally {
    fn on_collisions(&mut self, sim: &SimView<'_>, events: &[CollisionEvent]) -> Control {
        self.count += events.len() as i64;
        self.last_time = events[events.len() - 1].time;
        // The view reads the state at delivery: a per-event observer sees the
        // time of the event it is given, and the pair touching.
        let now = sim.time().unwrap();
        assert_eq!(now, self.last_time);
        let ev = events[0];
        let (xy, _) = sim.disks(ev.i as usize, 1, Frame::Lab).unwrap();
        assert!(xy[0] >= 0.0 && xy[0] < 1.0);
        self.state_checked = true;
        Control::Continue
    }
}

#[test]
fn observers_see_every_collision_read_the_state_and_come_back() {
    let mut sim = Sim::new(&small()).unwrap();
    let tally = sim.observe_collisions_with(1, Tally::default()).unwrap();
    let batched = Arc::new(AtomicI64::new(0));
    let b = batched.clone();
    let closure = sim
        .observe_collisions(64, move |_, ev| {
            b.fetch_add(ev.len() as i64, Ordering::Relaxed);
            Control::Continue
        })
        .unwrap();
    sim.advance_time(0.5).unwrap();
    let collisions = sim.stats().unwrap().collisions;
    assert!(collisions > 0);
    assert_eq!(sim.observer(tally).unwrap().count, collisions);
    assert!(sim.observer(tally).unwrap().state_checked);
    assert_eq!(batched.load(Ordering::Relaxed), collisions);
    // Removal hands the observer back; it is no longer called.
    let t = sim.remove_observer(tally).unwrap();
    assert_eq!(t.count, collisions);
    assert_eq!(sim.observer(tally).unwrap_err().status, Status::NotFound);
    assert_eq!(sim.remove_observer(tally).unwrap_err().status, Status::NotFound);
    let f = sim.remove_observer(closure).unwrap();
    drop(f);
    sim.advance_time(0.1).unwrap();
    assert_eq!(batched.load(Ordering::Relaxed), collisions);
}

#[test]
fn removal_frees_the_observer_at_once() {
    let mut sim = Sim::new(&small()).unwrap();
    let alive = Arc::new(());
    let held = alive.clone();
    let id = sim
        .observe_kicks(1, move |_, _| {
            let _ = &held;
            Control::Continue
        })
        .unwrap();
    assert_eq!(Arc::strong_count(&alive), 2);
    let _ = sim.remove_observer(id).unwrap();
    assert_eq!(Arc::strong_count(&alive), 1);
}

#[test]
fn a_stop_from_a_kick_observer_stops_the_run() {
    let mut sim = Sim::new(&small()).unwrap();
    let mut n = 0;
    let id = sim
        .observe_kicks(1, move |_, _| {
            n += 1;
            if n == 3 {
                Control::Stop
            } else {
                Control::Continue
            }
        })
        .unwrap();
    assert!(!sim.advance_time(1.0).unwrap());
    assert_eq!(sim.stats().unwrap().kicks, 3);
    let _ = sim.remove_observer(id).unwrap();
    assert!(sim.advance_time(0.01).unwrap());
}

#[test]
fn samples_come_at_their_times_with_the_state() {
    let mut sim = Sim::new(&small()).unwrap();
    let id = sim
        .observe_samples(0.1, None, |view: &SimView<'_>, s: &granulargas::SampleEvent| {
            assert_eq!(view.time().unwrap(), s.time);
            assert_eq!(view.velocities(Frame::Com).unwrap().len(), 512);
            Control::Continue
        })
        .unwrap();
    let count = Arc::new(AtomicI64::new(0));
    let c = count.clone();
    sim.observe_samples(0.25, Some(0.5), move |_, s| {
        assert!((s.time - (0.5 + 0.25 * s.index as f64)).abs() < 1e-12);
        c.fetch_add(1, Ordering::Relaxed);
        Control::Continue
    })
    .unwrap();
    sim.advance_time(1.0).unwrap();
    assert_eq!(count.load(Ordering::Relaxed), 3); // 0.5, 0.75, 1.0
    let _ = sim.remove_observer(id).unwrap();
    // A bad interval is refused with the library's message.
    let err = sim.observe_samples(0.0, None, |_, _| Control::Continue).unwrap_err();
    assert_eq!(err.status, Status::OutOfRange);
    assert!(err.message.contains("sample_interval"), "{}", err.message);
}

#[test]
fn detailed_records_carry_the_basic_record() {
    let mut sim = Sim::new(&small()).unwrap();
    let basic = Arc::new(std::sync::Mutex::new(Vec::new()));
    let detailed = Arc::new(std::sync::Mutex::new(Vec::new()));
    let (b, d) = (basic.clone(), detailed.clone());
    sim.observe_collisions(16, move |_, ev| {
        b.lock().unwrap().extend_from_slice(ev);
        Control::Continue
    })
    .unwrap();
    sim.observe_collision_details(7, move |_, ev| {
        d.lock().unwrap().extend(ev.iter().map(|r| r.event));
        Control::Continue
    })
    .unwrap();
    sim.advance_collisions(500).unwrap();
    assert_eq!(basic.lock().unwrap().len(), 500);
    assert_eq!(*basic.lock().unwrap(), *detailed.lock().unwrap());
}

#[test]
fn a_panic_in_an_observer_is_an_error_with_its_message() {
    let mut sim = Sim::new(&small()).unwrap();
    sim.observe_collisions(1, |_, _| panic!("observer bug")).unwrap();
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let err = sim.advance_time(1.0).unwrap_err();
    std::panic::set_hook(prev);
    assert_eq!(err.status, Status::CallbackFailed);
    assert!(err.message.contains("observer bug"), "{}", err.message);
}

#[test]
fn a_simulation_moves_to_another_thread_with_its_observers() {
    let mut sim = Sim::new(&small()).unwrap();
    let seen = Arc::new(AtomicI64::new(0));
    let s = seen.clone();
    sim.observe_collisions(8, move |_, ev| {
        s.fetch_add(ev.len() as i64, Ordering::Relaxed);
        Control::Continue
    })
    .unwrap();
    let v = sim.attach(&MeasureDef::new(Kind::Velocity).interval(0.05)).unwrap();
    let sim = std::thread::spawn(move || {
        sim.advance_time(0.5).unwrap();
        sim
    })
    .join()
    .unwrap();
    assert_eq!(seen.load(Ordering::Relaxed), sim.stats().unwrap().collisions);
    assert!(sim.measure(v).unwrap().scalar("T_g").unwrap() > 0.0);
}

#[test]
fn bad_configuration_is_an_error_with_a_message() {
    let err = Sim::new(&small().restitution(1.5)).err().expect("R = 1.5 must be refused");
    assert_eq!(err.status, Status::OutOfRange);
    assert!(err.message.contains("restitution"), "message: {}", err.message);
    assert!(err.to_string().contains("restitution"));
}

#[test]
fn lengths_are_checked() {
    let mut sim = Sim::new(&small()).unwrap();
    assert_eq!(sim.set_velocities(&[0.0; 3]).unwrap_err().status, Status::ArrayLength);
    assert_eq!(sim.set_positions(&[]).unwrap_err().status, Status::ArrayLength);
    assert_eq!(sim.disks(250, 7, Frame::Lab).unwrap_err().status, Status::OutOfRange);
    assert_eq!(sim.disks(usize::MAX, 2, Frame::Lab).unwrap_err().status, Status::OutOfRange);
    let x = [1.0, 2.0, 4.0, 8.0];
    assert_eq!(fit_power_law(&x, &x[..3], None).unwrap_err().status, Status::ArrayLength);
    assert_eq!(fit_power_law(&x, &x, Some(&[1.0])).unwrap_err().status, Status::ArrayLength);
    assert_eq!(fit_collision_rate(&x, &x, Some(&[1.0; 5])).unwrap_err().status, Status::ArrayLength);
}

#[test]
fn measurements_belong_to_the_simulation_and_detach_with_their_results() {
    // Started 50 times hotter than its steady state, so that the energy
    // relaxes over the record and its time is a number the fit must find
    // (about 0.7 over seeds; from the default start it is noise).
    let mut sim = Sim::new(&small().init_kt(0.05)).unwrap();
    let energy = sim.attach(&MeasureDef::new(Kind::Energy).interval(0.02)).unwrap();
    sim.advance_time(2.0).unwrap();
    let m = sim.measure(energy).unwrap();
    assert_eq!(m.get("energy").unwrap().len(), 101);
    let tau = m.scalar("tau").unwrap();
    assert!(tau > 0.3 && tau < 1.5, "tau = {}", tau);
    assert!(m.names().unwrap().iter().any(|n| n == "callback_seconds"));
    assert_eq!(m.name(0).unwrap(), m.names().unwrap()[0]);
    assert_eq!(m.scalar("nonsense").unwrap_err().status, Status::NotFound);
    let m = sim.detach_measure(energy).unwrap();
    assert!(sim.measure(energy).is_err());
    drop(sim);
    assert_eq!(m.get("time").unwrap().len(), 101);
    // Tracers with a list of disks (copied by the library).
    let mut sim = Sim::new(&small()).unwrap();
    let t = sim.attach(&MeasureDef::new(Kind::Tracers).particles(&[1, 7, 200])).unwrap();
    sim.advance_time(0.2).unwrap();
    assert_eq!(sim.measure(t).unwrap().get("x").unwrap().len() % 3, 0);
    let err = sim.attach(&MeasureDef::new(Kind::Tracers).particles(&[1, 256])).unwrap_err();
    assert_eq!(err.status, Status::OutOfRange, "{}", err.message);
}

#[test]
fn a_detached_measurement_fed_the_events_agrees_with_the_attached_one() {
    let cfg = small();
    let mut live = Sim::new(&cfg).unwrap();
    let def = MeasureDef::new(Kind::DissipatedEnergy);
    let attached = live.attach(&def).unwrap();
    let events = Arc::new(std::sync::Mutex::new(Vec::new()));
    let e = events.clone();
    live.observe_collisions(64, move |_, ev| {
        e.lock().unwrap().extend_from_slice(ev);
        Control::Continue
    })
    .unwrap();
    live.advance_collisions(3000).unwrap();
    let mut fed = Measure::detached(&cfg, &def).unwrap();
    fed.feed_collisions(&events.lock().unwrap()).unwrap();
    let live_m = live.measure(attached).unwrap();
    assert_eq!(fed.scalar("collisions").unwrap(), 3000.0);
    assert_eq!(live_m.scalar("collisions").unwrap(), 3000.0);
    assert_eq!(fed.get("counts").unwrap(), live_m.get("counts").unwrap());
    assert_eq!(fed.feed_sample(0.0, &[0.5; 4], &[0.0; 6]).unwrap_err().status, Status::ArrayLength);
    // Feeding is for detached measurements only: an attached one is reached
    // through a guard that has no feed_* calls (they would not compile).
}

#[test]
fn checkpoints_resume_bit_for_bit() {
    let mut a = Sim::new(&small()).unwrap();
    a.advance_time(0.3).unwrap();
    let bytes = a.save_buffer().unwrap();
    let mut b = Sim::from_checkpoint(&bytes).unwrap();
    a.advance_time(0.3).unwrap();
    b.advance_time(0.3).unwrap();
    assert_eq!(a.positions().unwrap(), b.positions().unwrap());
    let err = Sim::from_checkpoint(&bytes[..bytes.len() / 2]).err().unwrap();
    assert_eq!(err.status, Status::Checkpoint);
    let dir = std::env::temp_dir().join(format!("gg_rust_ckpt_{}", std::process::id()));
    let path = dir.to_str().unwrap().to_string();
    a.save(&path).unwrap();
    let c = Sim::load(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    assert_eq!(a.velocities(Frame::Lab).unwrap(), c.velocities(Frame::Lab).unwrap());
    assert_eq!(Sim::load("/nonexistent/x").err().unwrap().status, Status::Io);
}

#[test]
fn the_collision_model_changes_live() {
    let mut sim = Sim::new(&small()).unwrap();
    let mut m = sim.collision_model().unwrap();
    assert_eq!(m.restitution, 0.8);
    m.restitution = 0.5;
    m.rotation_policy = Some(RotationPolicy::Resample);
    sim.set_collision_model(&m).unwrap();
    assert_eq!(sim.config().unwrap().get_restitution(), 0.5);
    m.restitution = -1.0;
    assert_eq!(sim.set_collision_model(&m).unwrap_err().status, Status::OutOfRange);
}

#[test]
fn power_law_fit_is_exact_on_exact_data() {
    let x = [1.0, 2.0, 4.0, 8.0];
    let y: Vec<f64> = x.iter().map(|v: &f64| 4.97e-3 * v.powf(0.65)).collect();
    let fit = fit_power_law(&x, &y, None).unwrap();
    assert!((fit.params[1] - 0.65).abs() < 1e-12);
    assert!((fit.params[0] / 4.97e-3 - 1.0).abs() < 1e-12);
    let err = vec![1e-4; 4];
    assert_eq!(fit_power_law(&x, &y, Some(&err)).unwrap().params.len(), 2);
}

// The binding's set_threads: 20000 disks on 2 threads from the start and on
// 3 from midway give the one thread's state bit for bit; counts outside
// [1, 256] are refused with the library's status. (20000 disks are below the
// library's floor of 2^15 disks per thread: CTest's environment sets
// GRANULARGAS_SPLIT_THRESHOLD=4096, so that the passes split here; without
// it they run serial. The split passes' bits are also tested in C,
// test_threads, test_threads_engine and checksum_split.)
// With keyed angles the windows' events also run by groups
// (docs/parallel_events.md).
#[test]
fn set_threads_keeps_the_trajectory() {
    for draws in [RotationDraws::Stream, RotationDraws::Keyed] {
        threads_alike(&Config::default().particles(20000).box_length(4.42).seed(5).rotation_draws(draws));
    }
}

fn threads_alike(cfg: &Config) {
    let cfg = *cfg;
    let mut one = Sim::new(&cfg).unwrap();
    let mut two = Sim::new(&cfg).unwrap();
    let mut switched = Sim::new(&cfg).unwrap();
    two.set_threads(2).unwrap();
    for s in [&mut one, &mut two, &mut switched] {
        s.advance_time(0.05).unwrap();
    }
    switched.set_threads(3).unwrap();
    assert_eq!(switched.config().unwrap().get_threads(), 3);
    assert_eq!(two.config().unwrap().get_threads(), 2);
    for s in [&mut one, &mut two, &mut switched] {
        s.advance_time(0.05).unwrap();
    }
    let bits = |v: Vec<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<u64>>();
    for s in [&two, &switched] {
        assert_eq!(bits(s.positions().unwrap()), bits(one.positions().unwrap()));
        assert_eq!(s.stats().unwrap().energy_injected.to_bits(), one.stats().unwrap().energy_injected.to_bits());
    }
    assert_eq!(one.stats().unwrap().kicks, 50);
    for bad in [0, -1, 257] {
        assert_eq!(one.set_threads(bad).unwrap_err().status, Status::OutOfRange);
    }
}
