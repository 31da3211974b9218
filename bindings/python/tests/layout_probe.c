/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Prints the size of every public struct and the offset of every field, as
 * the C compiler lays them out ("struct size N", "struct.field offset"):
 * the Python binding's ctypes structures and numpy dtypes are checked
 * against these lines. */
#include <stddef.h>
#include <stdio.h>

#include "granulargas/granulargas.h"
#include "granulargas/measure.h"

#define SIZE(s) printf(#s " size %zu\n", sizeof(s))
#define FIELD(s, f) printf(#s "." #f " %zu\n", offsetof(s, f))

int main(void) {
    SIZE(gg_config);
    FIELD(gg_config, struct_size); FIELD(gg_config, reserved0); FIELD(gg_config, n_particles);
    FIELD(gg_config, box_length); FIELD(gg_config, diameter); FIELD(gg_config, area_fraction);
    FIELD(gg_config, mass); FIELD(gg_config, restitution); FIELD(gg_config, rotation_max);
    FIELD(gg_config, rotation_policy); FIELD(gg_config, drive); FIELD(gg_config, kick_period);
    FIELD(gg_config, kick_amplitude); FIELD(gg_config, kick_distribution); FIELD(gg_config, com_policy);
    FIELD(gg_config, init_positions); FIELD(gg_config, init_velocities); FIELD(gg_config, init_kT);
    FIELD(gg_config, seed); FIELD(gg_config, tc_time); FIELD(gg_config, tangential_restitution);
    FIELD(gg_config, restitution_law); FIELD(gg_config, reserved1); FIELD(gg_config, viscoelastic_delta);
    FIELD(gg_config, inertia); FIELD(gg_config, boundary_x); FIELD(gg_config, boundary_y);
    FIELD(gg_config, wall_restitution); FIELD(gg_config, wall_elastic_speed); FIELD(gg_config, gravity_x);
    FIELD(gg_config, gravity_y); FIELD(gg_config, vibrating_wall); FIELD(gg_config, vibration_path);
    FIELD(gg_config, vibration_amplitude); FIELD(gg_config, vibration_frequency); FIELD(gg_config, vibration_phase);
    FIELD(gg_config, threads); FIELD(gg_config, rotation_draws);
    FIELD(gg_config, shear_rate);
    FIELD(gg_config, wall_tangential_restitution);
    SIZE(gg_stats);
    FIELD(gg_stats, struct_size); FIELD(gg_stats, reserved0); FIELD(gg_stats, time);
    FIELD(gg_stats, n_particles); FIELD(gg_stats, collisions); FIELD(gg_stats, kicks);
    FIELD(gg_stats, events); FIELD(gg_stats, cell_crossings); FIELD(gg_stats, stale_events);
    FIELD(gg_stats, kinetic_energy); FIELD(gg_stats, kinetic_energy_com); FIELD(gg_stats, energy_injected);
    FIELD(gg_stats, energy_dissipated); FIELD(gg_stats, initial_kinetic_energy);
    FIELD(gg_stats, roundoff_contacts); FIELD(gg_stats, repeat_collisions); FIELD(gg_stats, rotational_energy);
    FIELD(gg_stats, wall_collisions); FIELD(gg_stats, energy_dissipated_walls); FIELD(gg_stats, energy_injected_walls); FIELD(gg_stats, potential_energy);
    FIELD(gg_stats, energy_injected_shear);
    SIZE(gg_shear_stress);
    FIELD(gg_shear_stress, struct_size); FIELD(gg_shear_stress, reserved0); FIELD(gg_shear_stress, time);
    FIELD(gg_shear_stress, shear_rate); FIELD(gg_shear_stress, offset); FIELD(gg_shear_stress, temperature);
    FIELD(gg_shear_stress, kinetic); FIELD(gg_shear_stress, collisional); FIELD(gg_shear_stress, since);
    FIELD(gg_shear_stress, collisions); FIELD(gg_shear_stress, work);
    SIZE(gg_collision_model);
    FIELD(gg_collision_model, struct_size); FIELD(gg_collision_model, reserved0);
    FIELD(gg_collision_model, restitution); FIELD(gg_collision_model, rotation_max);
    FIELD(gg_collision_model, rotation_policy); FIELD(gg_collision_model, reserved1);
    FIELD(gg_collision_model, tc_time); FIELD(gg_collision_model, tangential_restitution);
    FIELD(gg_collision_model, restitution_law); FIELD(gg_collision_model, reserved2);
    FIELD(gg_collision_model, viscoelastic_delta);
    SIZE(gg_mixture);
    FIELD(gg_mixture, struct_size); FIELD(gg_mixture, species_count); FIELD(gg_mixture, counts);
    FIELD(gg_mixture, diameters); FIELD(gg_mixture, masses); FIELD(gg_mixture, inertia);
    FIELD(gg_mixture, kick_amplitudes); FIELD(gg_mixture, restitution); FIELD(gg_mixture, species);
    SIZE(gg_species_info);
    FIELD(gg_species_info, struct_size); FIELD(gg_species_info, reserved0); FIELD(gg_species_info, count);
    FIELD(gg_species_info, diameter); FIELD(gg_species_info, mass); FIELD(gg_species_info, inertia);
    FIELD(gg_species_info, kick_amplitude);
    SIZE(gg_impact);
    FIELD(gg_impact, struct_size); FIELD(gg_impact, reserved0); FIELD(gg_impact, time); FIELD(gg_impact, i);
    FIELD(gg_impact, j); FIELD(gg_impact, species_i); FIELD(gg_impact, species_j); FIELD(gg_impact, normal_speed);
    FIELD(gg_impact, tangential_speed); FIELD(gg_impact, normal); FIELD(gg_impact, vi); FIELD(gg_impact, vj);
    FIELD(gg_impact, wi); FIELD(gg_impact, wj);
    SIZE(gg_collision_record);
    FIELD(gg_collision_record, detail); FIELD(gg_collision_record, species_i); FIELD(gg_collision_record, species_j);
    FIELD(gg_collision_record, wi_before); FIELD(gg_collision_record, wj_before);
    FIELD(gg_collision_record, wi_after); FIELD(gg_collision_record, wj_after);
    FIELD(gg_collision_record, tangential_restitution); FIELD(gg_collision_record, contact_tangential_speed);
    SIZE(gg_wall_event);
    FIELD(gg_wall_event, time); FIELD(gg_wall_event, disk); FIELD(gg_wall_event, wall); FIELD(gg_wall_event, flags);
    FIELD(gg_wall_event, x); FIELD(gg_wall_event, y); FIELD(gg_wall_event, wall_velocity);
    FIELD(gg_wall_event, normal_velocity_before); FIELD(gg_wall_event, normal_velocity_after);
    FIELD(gg_wall_event, restitution); FIELD(gg_wall_event, energy_dissipated); FIELD(gg_wall_event, energy_injected);
    FIELD(gg_wall_event, tangential_velocity_before); FIELD(gg_wall_event, tangential_velocity_after);
    FIELD(gg_wall_event, spin_before); FIELD(gg_wall_event, spin_after); FIELD(gg_wall_event, tangential_restitution);
    SIZE(gg_observer_def);
    FIELD(gg_observer_def, struct_size); FIELD(gg_observer_def, reserved0); FIELD(gg_observer_def, user_data);
    FIELD(gg_observer_def, batch_size); FIELD(gg_observer_def, sample_interval);
    FIELD(gg_observer_def, sample_start);
    SIZE(gg_collision_event);
    FIELD(gg_collision_event, time); FIELD(gg_collision_event, i); FIELD(gg_collision_event, j);
    FIELD(gg_collision_event, x); FIELD(gg_collision_event, y); FIELD(gg_collision_event, normal_speed);
    FIELD(gg_collision_event, energy_dissipated);
    SIZE(gg_kick_event);
    FIELD(gg_kick_event, time); FIELD(gg_kick_event, index); FIELD(gg_kick_event, energy_injected);
    SIZE(gg_sample_event);
    FIELD(gg_sample_event, time); FIELD(gg_sample_event, index);
    SIZE(gg_collision_detail);
    FIELD(gg_collision_detail, event); FIELD(gg_collision_detail, vi_before);
    FIELD(gg_collision_detail, vj_before); FIELD(gg_collision_detail, vi_after);
    FIELD(gg_collision_detail, vj_after); FIELD(gg_collision_detail, normal);
    FIELD(gg_collision_detail, tangential_speed); FIELD(gg_collision_detail, rotation_angle);
    FIELD(gg_collision_detail, restitution); FIELD(gg_collision_detail, flags);
    FIELD(gg_collision_detail, reserved0);
    SIZE(gg_measure_def);
    FIELD(gg_measure_def, struct_size); FIELD(gg_measure_def, kind); FIELD(gg_measure_def, interval);
    FIELD(gg_measure_def, start); FIELD(gg_measure_def, stop); FIELD(gg_measure_def, frame);
    FIELD(gg_measure_def, window); FIELD(gg_measure_def, bins); FIELD(gg_measure_def, range_min);
    FIELD(gg_measure_def, range_max); FIELD(gg_measure_def, cell_size); FIELD(gg_measure_def, segment_length);
    FIELD(gg_measure_def, capacity); FIELD(gg_measure_def, blocks); FIELD(gg_measure_def, particles);
    FIELD(gg_measure_def, particle_count); FIELD(gg_measure_def, fit_min); FIELD(gg_measure_def, fit_max);
    FIELD(gg_measure_def, fit2_min); FIELD(gg_measure_def, fit2_max);
    FIELD(gg_measure_def, repeat_window);
    FIELD(gg_measure_def, axis);
    SIZE(gg_fit);
    FIELD(gg_fit, struct_size); FIELD(gg_fit, n_params); FIELD(gg_fit, params); FIELD(gg_fit, errors);
    FIELD(gg_fit, chi2_dof); FIELD(gg_fit, dof);
    return 0;
}
