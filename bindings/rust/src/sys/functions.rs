// SPDX-License-Identifier: GPL-3.0-or-later
//! The C interface's functions, declaration for declaration.
use std::os::raw::{c_char, c_void};

use super::*;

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
    pub fn gg_shear_stress_init(stress: *mut gg_shear_stress, struct_size: u32) -> gg_status;
    pub fn gg_sim_get_shear_stress(sim: *const gg_sim, out: *mut gg_shear_stress) -> gg_status;
    pub fn gg_sim_reset_shear_stress(sim: *mut gg_sim) -> gg_status;
    pub fn gg_sim_get_velocity_profile(sim: *const gg_sim, bins: i32, u: *mut f64, counts: *mut i64, length: i64)
        -> gg_status;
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
