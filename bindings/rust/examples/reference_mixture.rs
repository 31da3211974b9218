// SPDX-License-Identifier: GPL-3.0-or-later
// The mixture reference scenario (bindings/reference/reference_mixture.c)
// in Rust: a driven binary mixture of 256 + 256 rough disks (diameters
// 1 : 1.4, masses 1 : 2, q = 0.4 and 0.5, kick amplitudes 0.001 and 0.0008,
// pair restitutions 0.9 / 0.8 / 0.7, beta = 0.5, no rotation) from seed
// 20261224, 10000 collisions, a collision-record observer (batches of 64)
// counting the collisions, summing the energy dissipated per pair of
// species and the change of spin per ordered pair, and the built-in species
// measurement. Prints the same "name value" lines as the C program.
use granulargas::{CollisionRecord, CollisionRecordObserver, Config, Control, Kind, MeasureDef, Mixture, Sim, SimView};

const S: usize = 2;

#[derive(Default)]
struct Tally {
    collisions: [[i64; S]; S],  // [a][b], a <= b
    dissipated: [[f64; S]; S],  // [a][b], a <= b, record order
    spin_change: [[f64; S]; S], // [a][b]: w_after - w_before of the species-a disk
}

impl CollisionRecordObserver for Tally {
    fn on_collision_records(&mut self, _sim: &SimView<'_>, records: &[CollisionRecord]) -> Control {
        for r in records {
            let (a, b) = (r.species_i as usize, r.species_j as usize);
            let (lo, hi) = (a.min(b), a.max(b));
            self.collisions[lo][hi] += 1;
            self.dissipated[lo][hi] += r.detail.event.energy_dissipated;
            self.spin_change[a][b] += r.wi_after - r.wi_before;
            self.spin_change[b][a] += r.wj_after - r.wj_before;
        }
        Control::Continue
    }
}

fn main() -> granulargas::Result<()> {
    let cfg = Config::default().particles(512).rotation_max(0.0).tangential_restitution(0.5).seed(20261224);
    let mix = Mixture::counts(&[256, 256])
        .diameters(&[1.0, 1.4])
        .masses(&[1.0, 2.0])
        .inertia(&[0.4, 0.5])
        .kick_amplitudes(&[0.001, 0.0008])
        .restitution(&[0.9, 0.8, 0.8, 0.7]);
    let mut sim = Sim::new_mixture(&cfg, &mix)?;
    let tally = sim.observe_collision_records_with(64, Tally::default())?;
    let species = sim.attach(&MeasureDef::new(Kind::Species).interval(0.05))?;
    sim.advance_collisions(10000)?;

    let s = sim.stats()?;
    println!("time {:e}", s.time);
    println!("collisions {}", s.collisions);
    println!("kicks {}", s.kicks);
    println!("kinetic_energy {:e}", s.kinetic_energy);
    println!("rotational_energy {:e}", s.rotational_energy);
    println!("energy_injected {:e}", s.energy_injected);
    println!("energy_dissipated {:e}", s.energy_dissipated);
    let t = sim.observer(tally)?;
    for a in 0..S {
        for b in a..S {
            println!("collisions_{a}{b} {}", t.collisions[a][b]);
            println!("dissipated_{a}{b} {:e}", t.dissipated[a][b]);
        }
    }
    for a in 0..S {
        for b in 0..S {
            println!("spin_change_{a}{b} {:e}", t.spin_change[a][b]);
        }
    }
    let m = sim.measure(species)?;
    for name in ["T_mean", "T_mean_error", "T_rot_mean", "T_rot_mean_error", "T_ratio", "a2", "collision_rate"] {
        for (k, v) in m.get(name)?.iter().enumerate() {
            println!("{name}_{k} {v:e}");
        }
    }
    Ok(())
}
