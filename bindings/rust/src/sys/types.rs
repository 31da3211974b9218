// SPDX-License-Identifier: GPL-3.0-or-later
//! The C interface's structs and callback types, field for field.
use std::os::raw::c_void;

#[allow(unused_imports)]
use super::*;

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
    pub vibration_path: i32,
    pub vibration_amplitude: f64,
    pub vibration_frequency: f64,
    pub vibration_phase: f64,
    pub threads: i32,
    pub rotation_draws: i32,
    pub shear_rate: f64,
    pub wall_tangential_restitution: f64,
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

/// The stress of a sheared gas (`gg_shear_stress`, 0.4): components in the
/// order xx, xy, yx, yy (x the flow, y the gradient), mass / time^2.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct gg_shear_stress {
    pub struct_size: u32,
    pub reserved0: u32,
    pub time: f64,
    pub shear_rate: f64,
    pub offset: f64,
    pub temperature: f64,
    pub kinetic: [f64; 4],
    pub collisional: [f64; 4],
    pub since: f64,
    pub collisions: i64,
    pub work: f64,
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
    pub axis: i32,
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
/// `GG_WALL_EVENT_*` bits, energies with the disk's mass; then (the
/// 128-byte record of rough walls) the velocity along the wall's tangent
/// and the spin before and after, and the tangential restitution applied.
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
    pub tangential_velocity_before: f64,
    pub tangential_velocity_after: f64,
    pub spin_before: f64,
    pub spin_after: f64,
    pub tangential_restitution: f64,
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
