// SPDX-License-Identifier: GPL-3.0-or-later
//! The raw layer: every declaration of the C interface
//! (include/granulargas/granulargas.h and measure.h), field for field and
//! function for function, with nothing added. Everything here is `unsafe`
//! to call and follows the C rules; the safe layer is the crate root.
//! `tests/layout.rs` checks the sizes and offsets that tests/test_api.c pins
//! on the C side.
#![allow(non_camel_case_types, non_snake_case)]

use std::os::raw::{c_char, c_void};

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

#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct gg_config {
    pub struct_size: u32,
    pub reserved0: u32,
    pub n_particles: i64,
    pub box_length: f64,
    pub diameter: f64,
    pub area_fraction: f64,
    pub mass: f64,
    pub restitution: f64,
    pub rotation_max: f64,
    pub rotation_policy: i32,
    pub drive: i32,
    pub kick_period: f64,
    pub kick_amplitude: f64,
    pub kick_distribution: i32,
    pub com_policy: i32,
    pub init_positions: i32,
    pub init_velocities: i32,
    pub init_kT: f64,
    pub seed: u64,
    pub tc_time: f64,
    pub tangential_restitution: f64,
    pub restitution_law: i32,
    pub reserved1: i32,
    pub viscoelastic_delta: f64,
    pub inertia: f64,
    pub boundary_x: i32,
    pub boundary_y: i32,
    pub wall_restitution: f64,
    pub wall_elastic_speed: f64,
    pub gravity_x: f64,
    pub gravity_y: f64,
    pub vibrating_wall: i32,
    pub reserved2: i32,
    pub vibration_amplitude: f64,
    pub vibration_frequency: f64,
    pub vibration_phase: f64,
    pub threads: i32,
    pub reserved3: i32,
    pub shear_rate: f64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct gg_stats {
    pub struct_size: u32,
    pub reserved0: u32,
    pub time: f64,
    pub n_particles: i64,
    pub collisions: i64,
    pub kicks: i64,
    pub events: i64,
    pub cell_crossings: i64,
    pub stale_events: i64,
    pub kinetic_energy: f64,
    pub kinetic_energy_com: f64,
    pub energy_injected: f64,
    pub energy_dissipated: f64,
    pub initial_kinetic_energy: f64,
    pub roundoff_contacts: i64,
    pub repeat_collisions: i64,
    pub rotational_energy: f64,
    pub wall_collisions: i64,
    pub energy_dissipated_walls: f64,
    pub energy_injected_walls: f64,
    pub potential_energy: f64,
    pub energy_injected_shear: f64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct gg_observer_def {
    pub struct_size: u32,
    pub reserved0: u32,
    pub user_data: *mut c_void,
    pub batch_size: i64,
    pub sample_interval: f64,
    pub sample_start: f64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct gg_collision_event {
    pub time: f64,
    pub i: i64,
    pub j: i64,
    pub x: f64,
    pub y: f64,
    pub normal_speed: f64,
    pub energy_dissipated: f64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct gg_kick_event {
    pub time: f64,
    pub index: i64,
    pub energy_injected: f64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct gg_sample_event {
    pub time: f64,
    pub index: i64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct gg_measure_def {
    pub struct_size: u32,
    pub kind: i32,
    pub interval: f64,
    pub start: f64,
    pub stop: f64,
    pub frame: i32,
    pub window: i32,
    pub bins: i64,
    pub range_min: f64,
    pub range_max: f64,
    pub cell_size: f64,
    pub segment_length: i64,
    pub capacity: i64,
    pub blocks: i64,
    pub particles: *const i64,
    pub particle_count: i64,
    pub fit_min: f64,
    pub fit_max: f64,
    pub fit2_min: f64,
    pub fit2_max: f64,
    pub repeat_window: f64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct gg_fit {
    pub struct_size: u32,
    pub n_params: i32,
    pub params: [f64; 4],
    pub errors: [f64; 4],
    pub chi2_dof: f64,
    pub dof: i64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct gg_collision_detail {
    pub event: gg_collision_event,
    pub vi_before: [f64; 2],
    pub vj_before: [f64; 2],
    pub vi_after: [f64; 2],
    pub vj_after: [f64; 2],
    pub normal: [f64; 2],
    pub tangential_speed: f64,
    pub rotation_angle: f64,
    pub restitution: f64,
    pub flags: u32,
    pub reserved0: u32,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct gg_collision_model {
    pub struct_size: u32,
    pub reserved0: u32,
    pub restitution: f64,
    pub rotation_max: f64,
    pub rotation_policy: i32,
    pub reserved1: i32,
    pub tc_time: f64,
    pub tangential_restitution: f64,
    pub restitution_law: i32,
    pub reserved2: i32,
    pub viscoelastic_delta: f64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct gg_mixture {
    pub struct_size: u32,
    pub species_count: i32,
    pub counts: *const i64,
    pub diameters: *const f64,
    pub masses: *const f64,
    pub inertia: *const f64,
    pub kick_amplitudes: *const f64,
    pub restitution: *const f64,
    pub species: *const i32,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct gg_species_info {
    pub struct_size: u32,
    pub reserved0: u32,
    pub count: i64,
    pub diameter: f64,
    pub mass: f64,
    pub inertia: f64,
    pub kick_amplitude: f64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct gg_impact {
    pub struct_size: u32,
    pub reserved0: i32,
    pub time: f64,
    pub i: i64,
    pub j: i64,
    pub species_i: i32,
    pub species_j: i32,
    pub normal_speed: f64,
    pub tangential_speed: f64,
    pub normal: [f64; 2],
    pub vi: [f64; 2],
    pub vj: [f64; 2],
    pub wi: f64,
    pub wj: f64,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct gg_collision_record {
    pub detail: gg_collision_detail,
    pub species_i: i32,
    pub species_j: i32,
    pub wi_before: f64,
    pub wj_before: f64,
    pub wi_after: f64,
    pub wj_after: f64,
    pub tangential_restitution: f64,
    pub contact_tangential_speed: f64,
}

/// One collision of a disk with a wall (`gg_wall_event`, 0.4): velocities
/// along the wall's inward normal, `wall` a `GG_WALL_*`, `flags`
/// `GG_WALL_EVENT_*` bits, energies with the disk's mass.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct gg_wall_event {
    pub time: f64,
    pub disk: i64,
    pub wall: i32,
    pub flags: u32,
    pub x: f64,
    pub y: f64,
    pub wall_velocity: f64,
    pub normal_velocity_before: f64,
    pub normal_velocity_after: f64,
    pub restitution: f64,
    pub energy_dissipated: f64,
    pub energy_injected: f64,
}

/// Opaque C handle (`gg_sim`).
#[repr(C)]
pub struct gg_sim {
    _private: [u8; 0],
}
/// Opaque C handle (`gg_measure`).
#[repr(C)]
pub struct gg_measure {
    _private: [u8; 0],
}

pub type gg_collision_callback =
    extern "C" fn(*mut c_void, *const gg_sim, *const gg_collision_event, i64) -> i32;
pub type gg_kick_callback = extern "C" fn(*mut c_void, *const gg_sim, *const gg_kick_event, i64) -> i32;
pub type gg_sample_callback = extern "C" fn(*mut c_void, *const gg_sim, *const gg_sample_event) -> i32;
pub type gg_collision_detail_callback =
    extern "C" fn(*mut c_void, *const gg_sim, *const gg_collision_detail, i64) -> i32;
pub type gg_collision_record_callback =
    extern "C" fn(*mut c_void, *const gg_sim, *const gg_collision_record, i64) -> i32;
pub type gg_wall_callback = extern "C" fn(*mut c_void, *const gg_sim, *const gg_wall_event, i64) -> i32;
pub type gg_restitution_callback = extern "C" fn(*mut c_void, *const gg_impact, *mut f64, *mut f64) -> i32;

extern "C" {
    pub fn gg_status_string(status: gg_status) -> *const c_char;
    pub fn gg_last_error() -> *const c_char;
    pub fn gg_last_error_field() -> *const c_char;
    pub fn gg_version() -> u32;
    pub fn gg_version_string() -> *const c_char;

    pub fn gg_config_default(config: *mut gg_config, struct_size: u32) -> gg_status;
    pub fn gg_sim_create(config: *const gg_config, out: *mut *mut gg_sim) -> gg_status;
    pub fn gg_sim_destroy(sim: *mut gg_sim) -> gg_status;
    pub fn gg_sim_last_error(sim: *const gg_sim) -> *const c_char;
    pub fn gg_sim_get_config(sim: *const gg_sim, out: *mut gg_config) -> gg_status;
    pub fn gg_sim_advance_until(sim: *mut gg_sim, t_end: f64) -> gg_status;
    pub fn gg_sim_advance_time(sim: *mut gg_sim, duration: f64) -> gg_status;
    pub fn gg_sim_advance_collisions(sim: *mut gg_sim, count: i64) -> gg_status;
    pub fn gg_sim_advance_events(sim: *mut gg_sim, count: i64) -> gg_status;
    pub fn gg_sim_request_stop(sim: *mut gg_sim) -> gg_status;
    pub fn gg_sim_withdraw_stop_request(sim: *mut gg_sim, pending: *mut i32) -> gg_status;
    pub fn gg_stats_init(stats: *mut gg_stats, struct_size: u32) -> gg_status;
    pub fn gg_sim_get_stats(sim: *const gg_sim, out: *mut gg_stats) -> gg_status;
    pub fn gg_sim_get_positions(sim: *const gg_sim, xy: *mut f64, length: i64) -> gg_status;
    pub fn gg_sim_get_velocities(sim: *const gg_sim, frame: i32, v: *mut f64, length: i64) -> gg_status;
    pub fn gg_sim_get_disks(
        sim: *const gg_sim,
        first: i64,
        count: i64,
        frame: i32,
        xy: *mut f64,
        v: *mut f64,
        length: i64,
    ) -> gg_status;
    pub fn gg_sim_set_positions(sim: *mut gg_sim, xy: *const f64, length: i64) -> gg_status;
    pub fn gg_sim_set_velocities(sim: *mut gg_sim, v: *const f64, length: i64) -> gg_status;
    pub fn gg_sim_validate(sim: *const gg_sim, worst_overlap: *mut f64) -> gg_status;
    pub fn gg_collision_model_default(model: *mut gg_collision_model, struct_size: u32) -> gg_status;
    pub fn gg_sim_get_collision_model(sim: *const gg_sim, out: *mut gg_collision_model) -> gg_status;
    pub fn gg_sim_set_collision_model(sim: *mut gg_sim, model: *const gg_collision_model) -> gg_status;
    pub fn gg_sim_set_threads(sim: *mut gg_sim, threads: i32) -> gg_status;
    pub fn gg_mixture_default(mixture: *mut gg_mixture, struct_size: u32) -> gg_status;
    pub fn gg_sim_create_mixture(config: *const gg_config, mixture: *const gg_mixture, out: *mut *mut gg_sim)
        -> gg_status;
    pub fn gg_sim_get_species_count(sim: *const gg_sim, count: *mut i32) -> gg_status;
    pub fn gg_sim_get_species(sim: *const gg_sim, species: *mut i32, length: i64) -> gg_status;
    pub fn gg_species_info_init(info: *mut gg_species_info, struct_size: u32) -> gg_status;
    pub fn gg_sim_get_species_info(sim: *const gg_sim, s: i32, out: *mut gg_species_info) -> gg_status;
    pub fn gg_sim_get_pair_restitution(sim: *const gg_sim, a: i32, b: i32, restitution: *mut f64) -> gg_status;
    pub fn gg_sim_set_pair_restitution(sim: *mut gg_sim, a: i32, b: i32, restitution: f64) -> gg_status;
    pub fn gg_sim_get_angular_velocities(sim: *const gg_sim, w: *mut f64, length: i64) -> gg_status;
    pub fn gg_sim_set_angular_velocities(sim: *mut gg_sim, w: *const f64, length: i64) -> gg_status;
    pub fn gg_sim_set_restitution_callback(
        sim: *mut gg_sim,
        callback: Option<gg_restitution_callback>,
        user_data: *mut c_void,
    ) -> gg_status;
    pub fn gg_viscoelastic_restitution(normal_speed: f64, delta: f64) -> f64;
    pub fn gg_sim_checkpoint_size(sim: *const gg_sim, size: *mut i64) -> gg_status;
    pub fn gg_sim_save_buffer(sim: *const gg_sim, buffer: *mut c_void, capacity: i64, written: *mut i64)
        -> gg_status;
    pub fn gg_sim_create_from_buffer(buffer: *const c_void, size: i64, out: *mut *mut gg_sim) -> gg_status;
    pub fn gg_sim_create_from_file(path: *const c_char, out: *mut *mut gg_sim) -> gg_status;
    pub fn gg_sim_load_buffer(buffer: *const c_void, size: i64, out: *mut *mut gg_sim) -> gg_status;
    pub fn gg_sim_save_file(sim: *const gg_sim, path: *const c_char) -> gg_status;
    pub fn gg_sim_load_file(path: *const c_char, out: *mut *mut gg_sim) -> gg_status;

    pub fn gg_observer_def_default(def: *mut gg_observer_def, struct_size: u32) -> gg_status;
    pub fn gg_sim_observe_collisions(
        sim: *mut gg_sim,
        def: *const gg_observer_def,
        callback: gg_collision_callback,
        id: *mut gg_observer_id,
    ) -> gg_status;
    pub fn gg_sim_observe_collision_details(
        sim: *mut gg_sim,
        def: *const gg_observer_def,
        callback: gg_collision_detail_callback,
        id: *mut gg_observer_id,
    ) -> gg_status;
    pub fn gg_sim_observe_collision_records(
        sim: *mut gg_sim,
        def: *const gg_observer_def,
        record_size: u32,
        callback: gg_collision_record_callback,
        id: *mut gg_observer_id,
    ) -> gg_status;
    pub fn gg_sim_observe_wall_collisions(
        sim: *mut gg_sim,
        def: *const gg_observer_def,
        record_size: u32,
        callback: gg_wall_callback,
        id: *mut gg_observer_id,
    ) -> gg_status;
    pub fn gg_sim_observe_kicks(
        sim: *mut gg_sim,
        def: *const gg_observer_def,
        callback: gg_kick_callback,
        id: *mut gg_observer_id,
    ) -> gg_status;
    pub fn gg_sim_observe_samples(
        sim: *mut gg_sim,
        def: *const gg_observer_def,
        callback: gg_sample_callback,
        id: *mut gg_observer_id,
    ) -> gg_status;
    pub fn gg_sim_remove_observer(sim: *mut gg_sim, id: gg_observer_id) -> gg_status;

    pub fn gg_measure_def_default(def: *mut gg_measure_def, kind: i32, struct_size: u32) -> gg_status;
    pub fn gg_measure_create(sim: *mut gg_sim, def: *const gg_measure_def, out: *mut *mut gg_measure) -> gg_status;
    pub fn gg_measure_destroy(measure: *mut gg_measure) -> gg_status;
    pub fn gg_measure_detach(measure: *mut gg_measure) -> gg_status;
    pub fn gg_measure_reset(measure: *mut gg_measure) -> gg_status;
    pub fn gg_measure_result_count(measure: *const gg_measure, count: *mut i64) -> gg_status;
    pub fn gg_measure_result_name(measure: *const gg_measure, index: i64) -> *const c_char;
    pub fn gg_measure_get_result_name(measure: *const gg_measure, index: i64, name: *mut *const c_char)
        -> gg_status;
    pub fn gg_measure_get(
        measure: *const gg_measure,
        name: *const c_char,
        out: *mut f64,
        capacity: i64,
        length: *mut i64,
    ) -> gg_status;
    pub fn gg_measure_get_scalar(measure: *const gg_measure, name: *const c_char, value: *mut f64) -> gg_status;
    pub fn gg_measure_create_detached(
        config: *const gg_config,
        def: *const gg_measure_def,
        out: *mut *mut gg_measure,
    ) -> gg_status;
    pub fn gg_measure_feed_collisions(measure: *mut gg_measure, events: *const gg_collision_event, count: i64)
        -> gg_status;
    pub fn gg_measure_feed_kicks(measure: *mut gg_measure, events: *const gg_kick_event, count: i64) -> gg_status;
    pub fn gg_measure_feed_sample(
        measure: *mut gg_measure,
        time: f64,
        positions: *const f64,
        velocities: *const f64,
        length: i64,
    ) -> gg_status;
    pub fn gg_measure_set_baseline(measure: *mut gg_measure, baseline: *const gg_measure) -> gg_status;
    pub fn gg_fit_init(fit: *mut gg_fit, struct_size: u32) -> gg_status;
    pub fn gg_fit_collision_rate(
        eps: *const f64,
        gamma: *const f64,
        gamma_err: *const f64,
        n: i64,
        out: *mut gg_fit,
    ) -> gg_status;
    pub fn gg_fit_power_law(x: *const f64, y: *const f64, y_err: *const f64, n: i64, out: *mut gg_fit) -> gg_status;
}
