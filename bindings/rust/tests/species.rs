// SPDX-License-Identifier: GPL-3.0-or-later
// Mixtures and rough disks through the safe layer: the species a mixture
// has, lengths checked before the C call, refusals with the library's
// message, spins carrying (1/2) q m r^2 w^2, elastic perfectly rough disks
// conserving translational + rotational energy, the collision model's 0.3
// fields, and the species measurement: an elastic 1:2 mass mixture started
// at T_1 / T_0 = 4 reaches equipartition; collision records (species,
// spins obeying the rough rule, the disks' own spins).
use granulargas::{
    CollisionDetail, CollisionRecord, CollisionRecordObserver, Config, Control, Drive, Frame, Impact, Kind, MeasureDef,
    Mixture, RestitutionLaw, Sim, SimView, Status,
};
use std::sync::{Arc, Mutex};

fn refused(cfg: &Config, mix: &Mixture) -> granulargas::Error {
    match Sim::new_mixture(cfg, mix) {
        Ok(_) => panic!("{mix:?} was accepted"),
        Err(e) => e,
    }
}

fn binary() -> Mixture {
    Mixture::counts(&[300, 100]).diameters(&[1.0, 2.0]).masses(&[1.0, 4.0])
}

#[test]
fn a_mixture_has_its_species() {
    let cfg = Config::default().particles(400).mass(2.0).area_fraction(0.1);
    let mut sim = Sim::new_mixture(&cfg, &binary().restitution(&[0.9, 0.5, 0.5, f64::NAN])).unwrap();
    assert_eq!(sim.species_count().unwrap(), 2);
    let sp = sim.species().unwrap();
    assert!(sp[..300].iter().all(|&s| s == 0) && sp[300..].iter().all(|&s| s == 1));
    let (small, large) = (sim.species_info(0).unwrap(), sim.species_info(1).unwrap());
    assert_eq!((small.count, large.count), (300, 100));
    assert_eq!((small.mass, large.mass), (2.0, 8.0));
    assert!((large.diameter - 2.0 * small.diameter).abs() < 1e-15 * large.diameter);
    assert_eq!(sim.pair_restitution(1, 0).unwrap(), 0.5);
    assert_eq!(sim.pair_restitution(0, 0).unwrap(), 0.9);
    assert_eq!(sim.pair_restitution(1, 1).unwrap(), sim.config().unwrap().get_restitution());
    sim.set_pair_restitution(0, 1, 0.25).unwrap();
    assert_eq!(sim.pair_restitution(1, 0).unwrap(), 0.25);
    assert!(sim.advance_collisions(2000).unwrap());
    assert!(sim.validate().unwrap() < 1e-9);

    let ids: Vec<i32> = (0..200).map(|k| k % 3).collect();
    let sim = Sim::new_mixture(&Config::default().particles(200), &Mixture::species(&ids)).unwrap();
    assert_eq!(sim.species().unwrap(), ids);
    assert_eq!(sim.species_info(2).unwrap().count, 66);
}

#[test]
fn bad_mixtures_are_refused() {
    let cfg = Config::default().particles(400);
    let e = refused(&cfg, &Mixture::counts(&[300, 100]).masses(&[1.0, 2.0, 3.0]));
    assert_eq!(e.status, Status::ArrayLength);
    assert!(e.message.contains("masses"), "{}", e.message);
    let e = refused(&cfg, &Mixture::counts(&[300, 99]));
    assert!(e.message.contains("counts"), "{}", e.message);
    let e = refused(&cfg, &Mixture::counts(&[300, 100]).restitution(&[0.9, 0.5, 0.4, 0.9]));
    assert!(e.message.contains("restitution"), "{}", e.message);
    let e = refused(&cfg, &Mixture::default());
    assert_eq!(e.status, Status::InvalidArgument);
    let mut sim = Sim::new_mixture(&cfg, &binary()).unwrap();
    assert_eq!(sim.species_info(2).unwrap_err().status, Status::OutOfRange);
    assert_eq!(sim.set_pair_restitution(0, 1, 1.5).unwrap_err().status, Status::OutOfRange);
    assert_eq!(sim.species_info(usize::MAX).unwrap_err().status, Status::OutOfRange);
}

#[test]
fn elastic_rough_disks_conserve_energy_with_their_spins() {
    let cfg = Config::default()
        .particles(256)
        .restitution(1.0)
        .tangential_restitution(1.0)
        .rotation_max(0.0)
        .drive(Drive::None)
        .seed(5);
    let mut sim = Sim::new(&cfg).unwrap();
    let c = sim.config().unwrap();
    let w = sim.angular_velocities().unwrap();
    assert_eq!(w.len(), 256);
    let inertia = c.get_inertia() * c.get_mass() * (c.get_diameter() / 2.0).powi(2);
    let spin_energy: f64 = w.iter().map(|w| 0.5 * inertia * w * w).sum();
    let st = sim.stats().unwrap();
    assert!(spin_energy > 0.0 && (st.rotational_energy - spin_energy).abs() < 1e-12 * spin_energy);
    let total = st.kinetic_energy + st.rotational_energy;
    assert!(sim.advance_collisions(5000).unwrap());
    let st = sim.stats().unwrap();
    assert!((st.kinetic_energy + st.rotational_energy - total).abs() < 1e-12 * total);
    assert!((st.rotational_energy - spin_energy).abs() > 1e-6 * spin_energy, "the spins took part");
    sim.set_angular_velocities(&[0.0; 256]).unwrap();
    assert_eq!(sim.stats().unwrap().rotational_energy, 0.0);
    assert_eq!(sim.set_angular_velocities(&[0.0; 255]).unwrap_err().status, Status::ArrayLength);
    assert_eq!(sim.set_angular_velocities(&[f64::NAN; 256]).unwrap_err().status, Status::NotFinite);
    assert!(sim.angular_velocities().unwrap().iter().all(|&w| w == 0.0));
}

#[test]
fn the_collision_model_has_the_new_fields() {
    let mut sim = Sim::new(&Config::default().particles(64).tangential_restitution(0.5)).unwrap();
    let mut m = sim.collision_model().unwrap();
    assert_eq!(m.tangential_restitution, 0.5);
    assert_eq!(m.restitution_law, Some(RestitutionLaw::Constant));
    m.restitution_law = Some(RestitutionLaw::Viscoelastic);
    m.viscoelastic_delta = 0.1;
    sim.set_collision_model(&m).unwrap();
    assert_eq!(sim.collision_model().unwrap(), m);
    m.tangential_restitution = 2.0;
    let e = sim.set_collision_model(&m).unwrap_err();
    assert!(e.message.contains("tangential_restitution"), "{}", e.message);
}

#[test]
fn an_elastic_mixture_reaches_equipartition() {
    let mut ratios = Vec::new();
    for seed in 1..=4u64 {
        let cfg = Config::default()
            .particles(500)
            .area_fraction(0.1)
            .restitution(1.0)
            .rotation_max(0.0)
            .drive(Drive::None)
            .seed(seed);
        let mut sim = Sim::new_mixture(&cfg, &Mixture::counts(&[250, 250]).masses(&[1.0, 2.0])).unwrap();
        let sp = sim.species().unwrap();
        let mut v = sim.velocities(Frame::Lab).unwrap();
        for (k, x) in v.iter_mut().enumerate() {
            if sp[k / 2] == 1 {
                *x *= 2.0;
            }
        }
        sim.set_velocities(&v).unwrap();
        let id = sim.attach(&MeasureDef::new(Kind::Species).interval(0.5).fit_min(5.0)).unwrap();
        assert!(sim.advance_time(20.0).unwrap());
        let m = sim.measure(id).unwrap();
        let t = m.get("T").unwrap();
        assert!((t[1] / t[0] - 4.0).abs() < 0.4, "started at T_1/T_0 = {}", t[1] / t[0]);
        ratios.push(m.get("T_ratio").unwrap()[1]);
    }
    let n = ratios.len() as f64;
    let mean = ratios.iter().sum::<f64>() / n;
    let err = (ratios.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (n - 1.0) / n).sqrt();
    assert!((mean - 1.0).abs() < (3.0 * err).max(0.01), "T_1/T_0 = {mean} +- {err}");
}

fn free_gas() -> Config {
    Config::default()
        .particles(256)
        .drive(Drive::None)
        .rotation_max(0.0)
        .restitution_law(RestitutionLaw::Host)
        .seed(9)
}

#[test]
fn a_host_law_sets_each_collisions_restitution() {
    let mut sim = Sim::new(&free_gas()).unwrap();
    assert_eq!(sim.advance_collisions(10).unwrap_err().status, Status::InvalidArgument); // no law yet
    let speeds = Arc::new(Mutex::new(Vec::new()));
    let seen = speeds.clone();
    sim.set_restitution_law(move |impact: &Impact| {
        seen.lock().unwrap().push(impact.normal_speed);
        (0.7, None)
    })
    .unwrap();
    assert!(sim.advance_collisions(3000).unwrap());
    let st = sim.stats().unwrap();
    let speeds = speeds.lock().unwrap();
    assert_eq!(speeds.len() as i64, st.collisions);
    // Each collision of equal disks m dissipates (1 - e^2) (m / 4) v_n^2.
    let m = sim.config().unwrap().get_mass();
    let expected: f64 = speeds.iter().map(|v| (1.0 - 0.49) * m / 4.0 * v * v).sum();
    assert!((st.energy_dissipated - expected).abs() < 1e-9 * expected);
    sim.remove_restitution_law().unwrap();
    assert!(sim.advance_collisions(10).is_err());
}

#[test]
fn a_failing_law_leaves_the_state_as_it_was() {
    let mut sim = Sim::new(&free_gas()).unwrap();
    let mut calls = 0;
    sim.set_restitution_law(move |_: &Impact| {
        calls += 1;
        if calls == 50 {
            panic!("law failed on purpose");
        }
        (0.9, None)
    })
    .unwrap();
    // The panic is caught in the trampoline (its message still printed).
    let e = sim.advance_collisions(100).unwrap_err();
    assert_eq!(e.status, Status::CallbackFailed);
    assert!(e.message.contains("on purpose"), "{}", e.message);
    assert_eq!(sim.stats().unwrap().collisions, 49);
    sim.set_restitution_law(|_: &Impact| (f64::NAN, None)).unwrap();
    assert_eq!(sim.advance_collisions(100).unwrap_err().status, Status::CallbackFailed);
    assert_eq!(sim.stats().unwrap().collisions, 49);
    sim.set_restitution_law(|_: &Impact| (0.9, None)).unwrap();
    assert!(sim.advance_collisions(100).unwrap());
    assert_eq!(sim.stats().unwrap().collisions, 149);
}

#[test]
fn a_host_law_gives_rough_disks_their_tangential_restitution() {
    // The model's beta = 0 would dissipate; the law's beta = +1 conserves.
    let mut sim = Sim::new(&free_gas().restitution(1.0).tangential_restitution(0.0)).unwrap();
    sim.set_angular_velocities(&[0.0; 256]).unwrap();
    sim.set_restitution_law(|_: &Impact| (1.0, Some(1.0))).unwrap();
    let total = sim.stats().unwrap().kinetic_energy;
    assert!(sim.advance_collisions(2000).unwrap());
    let st = sim.stats().unwrap();
    assert!(st.rotational_energy > 1e-3 * total);
    assert!((st.kinetic_energy + st.rotational_energy - total).abs() < 1e-12 * total);
}

// Keeps every record it receives.
#[derive(Default)]
struct Keep(Vec<CollisionRecord>);

impl CollisionRecordObserver for Keep {
    fn on_collision_records(&mut self, _sim: &SimView<'_>, records: &[CollisionRecord]) -> Control {
        self.0.extend_from_slice(records);
        Control::Continue
    }
}

const BETA: f64 = 0.5;

fn rough_binary() -> Sim {
    let cfg = Config::default()
        .particles(64)
        .area_fraction(0.2)
        .rotation_max(0.0)
        .tangential_restitution(BETA)
        .seed(3);
    let mix = Mixture::counts(&[40, 24])
        .diameters(&[1.0, 1.4])
        .masses(&[1.0, 2.0])
        .inertia(&[0.4, 0.5])
        .kick_amplitudes(&[0.01, 0.008])
        .restitution(&[0.9, 0.8, 0.8, 0.7]);
    Sim::new_mixture(&cfg, &mix).unwrap()
}

#[test]
fn collision_records_carry_the_detail_species_and_spins() {
    let mut sim = rough_binary();
    let w0 = sim.angular_velocities().unwrap();
    let details = Arc::new(Mutex::new(Vec::new()));
    let d = details.clone();
    sim.observe_collision_details(5, move |_, ev: &[CollisionDetail]| {
        d.lock().unwrap().extend_from_slice(ev);
        Control::Continue
    })
    .unwrap();
    let keep = sim.observe_collision_records_with(7, Keep::default()).unwrap();
    assert!(sim.advance_collisions(400).unwrap());
    assert!(sim.stats().unwrap().kicks > 0);
    let records = sim.remove_observer(keep).unwrap().0;
    assert_eq!(records.len(), 400);
    assert!(records.iter().map(|r| r.detail).eq(details.lock().unwrap().iter().copied()));
    let species = sim.species().unwrap();
    let info = [sim.species_info(0).unwrap(), sim.species_info(1).unwrap()];
    let (mut first, mut last) = (vec![None; 64], vec![None; 64]);
    for r in &records {
        let ev = r.detail.event;
        let (si, sj) = (r.species_i as usize, r.species_j as usize);
        assert_eq!((species[ev.i as usize], species[ev.j as usize]), (r.species_i, r.species_j));
        assert_eq!(r.tangential_restitution, BETA);
        assert_eq!(r.detail.restitution, [[0.9, 0.8], [0.8, 0.7]][si][sj]);
        // The tangential impulse's torques balance: q m r dw is the same for both disks.
        let lever = |s: usize| info[s].inertia * info[s].mass * info[s].diameter / 2.0;
        let (li, lj) = (lever(si) * (r.wi_after - r.wi_before), lever(sj) * (r.wj_after - r.wj_before));
        assert!((li - lj).abs() <= 1e-9 * (li.abs() + lj.abs()) + 1e-15, "{li} {lj}");
        // The contact points' tangential speed becomes -beta times itself.
        let n = r.detail.normal;
        let g = [r.detail.vi_after[0] - r.detail.vj_after[0], r.detail.vi_after[1] - r.detail.vj_after[1]];
        let gt = -n[1] * g[0] + n[0] * g[1] + info[si].diameter / 2.0 * r.wi_after + info[sj].diameter / 2.0 * r.wj_after;
        assert!((gt + BETA * r.contact_tangential_speed).abs() <= 1e-9 * r.contact_tangential_speed.abs() + 1e-14);
        for (k, before, after) in [(ev.i, r.wi_before, r.wi_after), (ev.j, r.wj_before, r.wj_after)] {
            first[k as usize].get_or_insert(before);
            last[k as usize] = Some(after);
        }
    }
    assert!(records.iter().any(|r| r.wi_after != r.wi_before));
    // Spins change in collisions only (kicks leave them): each disk's first
    // record starts from its initial spin, its last leaves the one it has.
    let w = sim.angular_velocities().unwrap();
    assert!(last.iter().filter(|x| x.is_some()).count() > 32);
    for k in 0..64 {
        assert!(first[k].is_none_or(|x| x == w0[k]) && last[k].is_none_or(|x| x == w[k]), "disk {k}");
    }
}

#[test]
fn smooth_equal_disks_give_species_zero_and_no_spin() {
    let mut sim = Sim::new(&Config::default().particles(64).seed(2)).unwrap();
    let keep = sim.observe_collision_records_with(16, Keep::default()).unwrap();
    assert!(sim.advance_collisions(100).unwrap());
    let records = &sim.observer(keep).unwrap().0;
    assert_eq!(records.len(), 100);
    for r in records {
        assert_eq!((r.species_i, r.species_j, r.tangential_restitution), (0, 0, -1.0));
        assert_eq!([r.wi_before, r.wj_before, r.wi_after, r.wj_after], [0.0; 4]);
        assert_eq!(r.contact_tangential_speed, r.detail.tangential_speed);
    }
}

#[test]
fn a_record_observer_stops_fails_and_is_handed_back() {
    let mut sim = rough_binary();
    let stop = sim.observe_collision_records(1, |_, _| Control::Stop).unwrap();
    let before = sim.stats().unwrap().collisions;
    assert!(!sim.advance_collisions(50).unwrap());
    assert_eq!(sim.stats().unwrap().collisions, before + 1);
    let _handed_back = sim.remove_observer(stop).unwrap();
    assert_eq!(sim.observe_collision_records(0, |_, _| Control::Continue).unwrap_err().status, Status::OutOfRange);
    let bad = sim.observe_collision_records(1, |_, _| panic!("record observer bug")).unwrap();
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let err = sim.advance_collisions(10).unwrap_err();
    std::panic::set_hook(prev);
    assert_eq!(err.status, Status::CallbackFailed);
    assert!(err.message.contains("record observer bug"), "{}", err.message);
    let _handed_back = sim.remove_observer(bad).unwrap();
    assert!(sim.advance_collisions(10).unwrap());
}
