// SPDX-License-Identifier: GPL-3.0-or-later
// The reference scenario (bindings/reference/reference_scenario.c) in Rust:
// the Fig. 1 system with m = 2 from seed 20261215, 20000 collisions, a
// host observer (batches of 64) summing the energy dissipated and
// histogramming the normal speed, and the built-in velocity measurement.
// Prints the same "name value" lines as the C program.
use granulargas::{CollisionEvent, CollisionObserver, Config, Control, Kind, MeasureDef, Sim, SimView};

const BINS: usize = 40;
const BIN_WIDTH: f64 = 0.005;

struct Tally {
    collisions: i64,
    dissipated: f64,
    histogram: [i64; BINS + 1], // the last bin counts normal_speed >= BINS * BIN_WIDTH
}

impl CollisionObserver for Tally {
    fn on_collisions(&mut self, _sim: &SimView<'_>, events: &[CollisionEvent]) -> Control {
        for ev in events {
            self.collisions += 1;
            self.dissipated += ev.energy_dissipated;
            let bin = ((ev.normal_speed / BIN_WIDTH) as usize).min(BINS);
            self.histogram[bin] += 1;
        }
        Control::Continue
    }
}

fn main() -> granulargas::Result<()> {
    let mut sim = Sim::new(&Config::default().mass(2.0).seed(20261215))?;
    let tally = Tally { collisions: 0, dissipated: 0.0, histogram: [0; BINS + 1] };
    let tally = sim.observe_collisions_with(64, tally)?;
    let velocity = sim.attach(&MeasureDef::new(Kind::Velocity).interval(0.05))?;
    sim.advance_collisions(20000)?;

    let s = sim.stats()?;
    println!("time {:e}", s.time);
    println!("collisions {}", s.collisions);
    println!("kicks {}", s.kicks);
    println!("kinetic_energy_com {:e}", s.kinetic_energy_com);
    println!("energy_injected {:e}", s.energy_injected);
    println!("energy_dissipated {:e}", s.energy_dissipated);
    let t = sim.observer(tally)?;
    println!("observed_collisions {}", t.collisions);
    println!("mean_dissipated_per_collision {:e}", t.dissipated / t.collisions as f64);
    for (b, n) in t.histogram.iter().enumerate() {
        println!("normal_speed_hist_{b} {n}");
    }
    let v = sim.measure(velocity)?;
    for name in ["T_g", "T_g_error", "a2", "a2_error", "kurtosis", "kurtosis_error"] {
        println!("{name} {:e}", v.scalar(name)?);
    }
    Ok(())
}
