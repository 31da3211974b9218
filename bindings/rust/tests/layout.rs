// SPDX-License-Identifier: GPL-3.0-or-later
// The #[repr(C)] mirrors must match the C layouts that tests/test_api.c pins.
use granulargas::sys::*;
use std::mem::{offset_of, size_of};

#[test]
fn struct_layouts_match_the_c_header() {
    assert_eq!(size_of::<gg_config>(), 256);
    assert_eq!(offset_of!(gg_config, wall_tangential_restitution), 248);
    assert_eq!(offset_of!(gg_config, threads), 232);
    assert_eq!(offset_of!(gg_config, shear_rate), 240);
    assert_eq!(offset_of!(gg_config, vibration_phase), 224);
    assert_eq!(offset_of!(gg_config, boundary_x), 160);
    assert_eq!(offset_of!(gg_config, gravity_y), 192);
    assert_eq!(offset_of!(gg_config, tangential_restitution), 128);
    assert_eq!(offset_of!(gg_config, inertia), 152);
    assert_eq!(offset_of!(gg_config, n_particles), 8);
    assert_eq!(offset_of!(gg_config, rotation_policy), 64);
    assert_eq!(offset_of!(gg_config, kick_distribution), 88);
    assert_eq!(offset_of!(gg_config, seed), 112);
    assert_eq!(offset_of!(gg_config, tc_time), 120);
    assert_eq!(size_of::<gg_stats>(), 168);
    assert_eq!(offset_of!(gg_stats, energy_injected_shear), 160);
    assert_eq!(offset_of!(gg_stats, wall_collisions), 128);
    assert_eq!(offset_of!(gg_stats, potential_energy), 152);
    assert_eq!(offset_of!(gg_stats, rotational_energy), 120);
    assert_eq!(offset_of!(gg_stats, kinetic_energy), 64);
    assert_eq!(offset_of!(gg_stats, roundoff_contacts), 104);
    assert_eq!(offset_of!(gg_stats, repeat_collisions), 112);
    assert_eq!(size_of::<gg_shear_stress>(), 128);
    assert_eq!(offset_of!(gg_shear_stress, kinetic), 40);
    assert_eq!(offset_of!(gg_shear_stress, collisional), 72);
    assert_eq!(offset_of!(gg_shear_stress, collisions), 112);
    assert_eq!(offset_of!(gg_shear_stress, work), 120);
    assert_eq!(size_of::<gg_observer_def>(), 40);
    assert_eq!(size_of::<gg_collision_event>(), 56);
    assert_eq!(size_of::<gg_kick_event>(), 24);
    assert_eq!(size_of::<gg_sample_event>(), 16);
    assert_eq!(size_of::<gg_collision_detail>(), 168);
    assert_eq!(offset_of!(gg_collision_detail, vi_before), 56);
    assert_eq!(offset_of!(gg_collision_detail, normal), 120);
    assert_eq!(offset_of!(gg_collision_detail, tangential_speed), 136);
    assert_eq!(offset_of!(gg_collision_detail, flags), 160);
    assert_eq!(size_of::<gg_collision_model>(), 64);
    assert_eq!(offset_of!(gg_collision_model, viscoelastic_delta), 56);
    assert_eq!(size_of::<gg_mixture>(), 64);
    assert_eq!(offset_of!(gg_mixture, species), 56);
    assert_eq!(size_of::<gg_species_info>(), 48);
    assert_eq!(size_of::<gg_impact>(), 120);
    assert_eq!(offset_of!(gg_impact, wj), 112);
    assert_eq!(size_of::<gg_collision_record>(), 224);
    assert_eq!(offset_of!(gg_collision_record, contact_tangential_speed), 216);
    assert_eq!(offset_of!(gg_collision_record, species_i), 168);
    assert_eq!(offset_of!(gg_collision_record, species_j), 172);
    assert_eq!(offset_of!(gg_collision_record, wi_before), 176);
    assert_eq!(offset_of!(gg_collision_record, wj_before), 184);
    assert_eq!(offset_of!(gg_collision_record, wi_after), 192);
    assert_eq!(offset_of!(gg_collision_record, wj_after), 200);
    assert_eq!(offset_of!(gg_collision_record, tangential_restitution), 208);
    assert_eq!(size_of::<granulargas::CollisionRecord>(), 224); // the record_size the safe layer registers
    // The 0.4 record without the rough walls' part: the library delivers that stride.
    assert_eq!(size_of::<gg_wall_event>(), 128);
    assert_eq!(offset_of!(gg_wall_event, tangential_velocity_before), 88);
    assert_eq!(offset_of!(gg_wall_event, tangential_restitution), 120);
    assert_eq!(offset_of!(gg_wall_event, disk), 8);
    assert_eq!(offset_of!(gg_wall_event, wall), 16);
    assert_eq!(offset_of!(gg_wall_event, flags), 20);
    assert_eq!(offset_of!(gg_wall_event, x), 24);
    assert_eq!(offset_of!(gg_wall_event, wall_velocity), 40);
    assert_eq!(offset_of!(gg_wall_event, normal_velocity_before), 48);
    assert_eq!(offset_of!(gg_wall_event, normal_velocity_after), 56);
    assert_eq!(offset_of!(gg_wall_event, restitution), 64);
    assert_eq!(offset_of!(gg_wall_event, energy_dissipated), 72);
    assert_eq!(offset_of!(gg_wall_event, energy_injected), 80);
    assert_eq!(offset_of!(gg_collision_model, rotation_policy), 24);
    assert_eq!(offset_of!(gg_collision_model, tc_time), 32);
    assert_eq!(size_of::<gg_measure_def>(), 160);
    assert_eq!(offset_of!(gg_measure_def, frame), 32);
    assert_eq!(offset_of!(gg_measure_def, particles), 96);
    assert_eq!(offset_of!(gg_measure_def, fit2_max), 136);
    assert_eq!(offset_of!(gg_measure_def, repeat_window), 144);
    assert_eq!(offset_of!(gg_measure_def, axis), 152);
    assert_eq!(size_of::<gg_fit>(), 88);
    assert_eq!(offset_of!(gg_fit, chi2_dof), 72);
}
