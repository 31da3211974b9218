// SPDX-License-Identifier: GPL-3.0-or-later
// The Rust side of the bindings' cost per event (bench/bindings_cost.py):
// the same run as bench/bench_binding_cost.c, through the safe layer.
// Usage: observer_cost bare|BATCH COLLISIONS
use granulargas::{Config, Control, Sim};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

#[repr(C)]
struct Timespec {
    tv_sec: i64,
    tv_nsec: i64,
}
extern "C" {
    fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
}
const CLOCK_PROCESS_CPUTIME_ID: i32 = 2;

fn cpu_seconds() -> f64 {
    let mut ts = Timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: a valid timespec for the call (std has no process CPU clock).
    unsafe { clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + 1e-9 * ts.tv_nsec as f64
}

fn main() -> granulargas::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: observer_cost bare|BATCH COLLISIONS");
        std::process::exit(2);
    }
    let collisions: i64 = args[2].parse().expect("COLLISIONS");
    let mut sim = Sim::new(&Config::default().mass(2.0))?;
    sim.advance_time(2.0)?;
    // The sum stays with the observer; the bits go out through an atomic.
    let out = Arc::new(AtomicU64::new(0));
    if args[1] != "bare" {
        let batch: i64 = args[1].parse().expect("BATCH");
        let o = out.clone();
        let mut total = 0.0f64;
        sim.observe_collisions(batch, move |_, ev| {
            for e in ev {
                total += e.energy_dissipated;
            }
            o.store(total.to_bits(), Ordering::Relaxed);
            Control::Continue
        })?;
    }
    let t0 = cpu_seconds();
    sim.advance_collisions(collisions)?;
    let t1 = cpu_seconds();
    println!("{:.9}\t{}\t{:e}", t1 - t0, collisions, f64::from_bits(out.load(Ordering::Relaxed)));
    Ok(())
}
