// SPDX-License-Identifier: GPL-3.0-or-later
// A sheared gas through the safe layer (Config::shear_rate, Sim::shear_stress,
// Sim::reset_shear_stress, Sim::velocity_profile): an elastic gas started in
// the imposed flow gains exactly the boundary's work, its stress is
// symmetric with P_yx < 0, and its velocity profile, averaged over 40
// readings, has the slope gamma_dot to 15 % (measured within 3 %); an
// unsheared gas has no shear stress; bad rates are refused.
use granulargas::{Boundary, Config, Drive, Frame, Sim, Status};

const GAMMA: f64 = 1.0;

fn sheared(restitution: f64) -> Config {
    Config::default()
        .particles(400)
        .area_fraction(0.2)
        .restitution(restitution)
        .rotation_max(0.0)
        .drive(Drive::None)
        .shear_rate(GAMMA)
        .init_kt(0.01)
        .seed(31)
}

// Adds gamma_dot (y - L/2) to every x velocity (the unit box: L = 1).
fn impose_flow(sim: &mut Sim) {
    let r = sim.positions().unwrap();
    let mut v = sim.velocities(Frame::Lab).unwrap();
    for i in 0..r.len() / 2 {
        v[2 * i] += GAMMA * (r[2 * i + 1] - 0.5);
    }
    sim.set_velocities(&v).unwrap();
}

#[test]
fn an_elastic_sheared_gas_gains_the_boundary_work() {
    let mut sim = Sim::new(&sheared(1.0)).unwrap();
    impose_flow(&mut sim);
    let e0 = sim.stats().unwrap().kinetic_energy;
    sim.reset_shear_stress().unwrap();
    const BINS: usize = 8;
    let (mut slope, mut kinetic_yx) = (0.0, 0.0);
    for _ in 0..40 {
        sim.advance_time(0.05).unwrap();
        let (u, counts) = sim.velocity_profile(BINS).unwrap();
        assert_eq!(counts.iter().sum::<i64>(), 400);
        let y: Vec<f64> = (0..BINS).map(|b| (b as f64 + 0.5) / BINS as f64 - 0.5).collect();
        let num: f64 = (0..BINS).map(|b| y[b] * u[2 * b]).sum();
        slope += num / y.iter().map(|v| v * v).sum::<f64>() / 40.0;
        kinetic_yx += sim.shear_stress().unwrap().kinetic[2] / 40.0;
    }
    let s = sim.shear_stress().unwrap();
    let stats = sim.stats().unwrap();
    assert_eq!(s.shear_rate, GAMMA);
    assert_eq!(s.work, stats.energy_injected_shear);
    assert!(s.work > 0.0);
    assert!((stats.kinetic_energy - e0 - s.work).abs() < 1e-9 * stats.kinetic_energy);
    assert!(s.temperature > 0.0 && s.collisions > 0 && s.since == 0.0 && s.time > 1.99);
    assert_eq!(s.kinetic[1], s.kinetic[2]);
    assert!((s.collisional[1] - s.collisional[2]).abs() <= 1e-12 * s.collisional[1].abs());
    assert!(s.pressure()[2] < 0.0 && kinetic_yx + s.collisional[2] < 0.0, "{s:?}");
    assert!((slope / GAMMA - 1.0).abs() < 0.15, "slope {slope}");
    sim.reset_shear_stress().unwrap();
    let r = sim.shear_stress().unwrap();
    assert_eq!((r.since, r.collisions, r.collisional), (r.time, 0, [0.0; 4]));
}

#[test]
fn an_unsheared_gas_has_no_shear_stress() {
    let mut sim = Sim::new(&sheared(0.9).shear_rate(0.0)).unwrap();
    assert_eq!(sim.shear_stress().expect_err("read").status, Status::InvalidArgument);
    assert_eq!(sim.reset_shear_stress().expect_err("reset").status, Status::InvalidArgument);
    assert_eq!(sim.velocity_profile(0).expect_err("0 bins").status, Status::OutOfRange);
}

#[test]
fn bad_shear_rates_are_refused() {
    let refused = |c: Config| Sim::new(&c).err().expect("accepted");
    assert_eq!(refused(sheared(0.9).shear_rate(-1.0)).status, Status::OutOfRange);
    assert_eq!(refused(sheared(0.9).shear_rate(f64::NAN)).status, Status::NotFinite);
    let e = refused(sheared(0.9).boundary_y(Boundary::Walls));
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("shear_rate"), "{}", e.message);
    // Any drive shears; the thermostat needs a temperature.
    assert!(Sim::new(&sheared(0.9).drive(Drive::Periodic)).is_ok());
    assert_eq!(refused(sheared(0.9).drive(Drive::Thermostat).init_kt(0.0)).status, Status::OutOfRange);
}
