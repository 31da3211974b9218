// SPDX-License-Identifier: GPL-3.0-or-later
//! The raw layer: every declaration of the C interface
//! (include/granulargas/granulargas.h and measure.h), field for field and
//! function for function, with nothing added. Everything here is `unsafe`
//! to call and follows the C rules; the safe layer is the crate root.
//! `tests/layout.rs` checks the sizes and offsets that tests/test_api.c pins
//! on the C side. The constants are here, the structs and callback types in
//! `types`, the functions in `functions`; all are re-exported from here.
#![allow(non_camel_case_types, non_snake_case)]

mod functions;
mod types;
pub use functions::*;
pub use types::*;

pub type gg_status = i32;
pub type gg_observer_id = i64;

pub const GG_OK: gg_status = 0;
pub const GG_STOPPED: gg_status = 1;
pub const GG_ERR_NULL_POINTER: gg_status = 2;
pub const GG_ERR_STRUCT_SIZE: gg_status = 3;
pub const GG_ERR_NOT_FINITE: gg_status = 4;
pub const GG_ERR_OUT_OF_RANGE: gg_status = 5;
pub const GG_ERR_INVALID_ARGUMENT: gg_status = 6;
pub const GG_ERR_ARRAY_LENGTH: gg_status = 7;
pub const GG_ERR_OVERLAP: gg_status = 8;
pub const GG_ERR_OUTSIDE_BOX: gg_status = 9;
pub const GG_ERR_PLACEMENT_FAILED: gg_status = 10;
pub const GG_ERR_OUT_OF_MEMORY: gg_status = 11;
pub const GG_ERR_IN_CALLBACK: gg_status = 12;
pub const GG_ERR_NOT_FOUND: gg_status = 13;
pub const GG_ERR_CALLBACK_FAILED: gg_status = 14;
pub const GG_ERR_INTERNAL: gg_status = 15;
pub const GG_ERR_NO_EVENTS: gg_status = 16;
pub const GG_ERR_COLLAPSE: gg_status = 17;
pub const GG_ERR_CHECKPOINT: gg_status = 18;
pub const GG_ERR_IO: gg_status = 19;
pub const GG_ERR_NOT_ENOUGH_DATA: gg_status = 20;
pub const GG_ERR_FIT_FAILED: gg_status = 21;
pub const GG_ERR_BUSY: gg_status = 22;

pub const GG_CONTINUE: i32 = 0;
pub const GG_STOP: i32 = 1;

pub const GG_MAGNITUDE_LIMIT: f64 = 1e280;
pub const GG_MIN_SAMPLE_FRACTION: f64 = 1e-6;
pub const GG_MIN_KICK_PERIOD_FRACTION: f64 = 1e-7;
pub const GG_OVERLAP_TOLERANCE: f64 = 1e-9;

pub const GG_ROTATION_ROTATE_ANYWAY: i32 = 0;
pub const GG_ROTATION_RESAMPLE: i32 = 1;
pub const GG_ROTATION_SKIP: i32 = 2;
pub const GG_ROTATION_DRAWS_STREAM: i32 = 0;
pub const GG_ROTATION_DRAWS_KEYED: i32 = 1;
pub const GG_DRIVE_NONE: i32 = 0;
pub const GG_DRIVE_PERIODIC: i32 = 1;
pub const GG_DRIVE_POISSON: i32 = 2;
pub const GG_DRIVE_THERMOSTAT: i32 = 3;
pub const GG_KICK_UNIFORM: i32 = 0;
pub const GG_KICK_GAUSSIAN: i32 = 1;
pub const GG_COM_SUBTRACT: i32 = 0;
pub const GG_COM_FREE: i32 = 1;
pub const GG_INIT_RANDOM: i32 = 0;
pub const GG_INIT_SQUARE_LATTICE: i32 = 1;
pub const GG_INIT_HEX_LATTICE: i32 = 2;
pub const GG_INIT_COMPRESSED: i32 = 3;
pub const GG_RESTITUTION_CONSTANT: i32 = 0;
pub const GG_RESTITUTION_VISCOELASTIC: i32 = 1;
pub const GG_RESTITUTION_HOST: i32 = 2;
pub const GG_MAX_SPECIES: i32 = 64;
pub const GG_MAX_THREADS: i32 = 256;
pub const GG_BOUNDARY_PERIODIC: i32 = 0;
pub const GG_BOUNDARY_WALLS: i32 = 1;
pub const GG_WALL_NONE: i32 = 0;
pub const GG_WALL_X_LOW: i32 = 1;
pub const GG_WALL_X_HIGH: i32 = 2;
pub const GG_WALL_Y_LOW: i32 = 3;
pub const GG_WALL_Y_HIGH: i32 = 4;
pub const GG_VIBRATION_SINE: i32 = 0;
pub const GG_VIBRATION_SAWTOOTH: i32 = 1;
pub const GG_WALL_EVENT_ELASTIC: u32 = 1;
pub const GG_WALL_EVENT_MOVING: u32 = 2;
pub const GG_INIT_MAXWELL: i32 = 0;
pub const GG_INIT_AT_REST: i32 = 1;
pub const GG_FRAME_LAB: i32 = 0;
pub const GG_FRAME_COM: i32 = 1;
pub const GG_WINDOW_HANN: i32 = 0;
pub const GG_WINDOW_RECTANGULAR: i32 = 1;
pub const GG_COLLISION_REPEAT: u32 = 1;
pub const GG_COLLISION_LEAVES_APPROACHING: u32 = 2;
pub const GG_COLLISION_TC_ELASTIC: u32 = 4;
pub const GG_COLLISION_ANGLE_REDRAWN: u32 = 8;
pub const GG_MEASURE_ENERGY: i32 = 1;
pub const GG_MEASURE_COLLISION_RATE: i32 = 2;
pub const GG_MEASURE_SNAPSHOTS: i32 = 3;
pub const GG_MEASURE_DISSIPATION_PLACES: i32 = 4;
pub const GG_MEASURE_VELOCITY: i32 = 5;
pub const GG_MEASURE_CORRELATIONS: i32 = 6;
pub const GG_MEASURE_STRUCTURE: i32 = 7;
pub const GG_MEASURE_DISSIPATED_ENERGY: i32 = 8;
pub const GG_MEASURE_TRACERS: i32 = 9;
pub const GG_MEASURE_REPEATS: i32 = 10;
pub const GG_MEASURE_PLACE_WINDOWS: i32 = 11;
pub const GG_MEASURE_SPECIES: i32 = 12;
pub const GG_MEASURE_PROFILE: i32 = 13;
