! SPDX-License-Identifier: GPL-3.0-or-later
! Every bind(c) type of the module against the C compiler's sizeof and
! offsetof (layout_c.c): sizes and the offset of every field.
program layout
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  interface
    function gg_test_c_layout(name) bind(c) result(r)
      import :: c_char, c_int64_t
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int64_t) :: r
    end function
  end interface
  integer :: failures = 0, checked = 0
  type(gg_config), target :: v_gg_config
  type(gg_stats), target :: v_gg_stats
  type(gg_collision_model), target :: v_gg_collision_model
  type(gg_collision_event), target :: v_gg_collision_event
  type(gg_kick_event), target :: v_gg_kick_event
  type(gg_sample_event), target :: v_gg_sample_event
  type(gg_collision_detail), target :: v_gg_collision_detail
  type(gg_observer_def), target :: v_gg_observer_def
  type(gg_measure_def), target :: v_gg_measure_def
  type(gg_fit), target :: v_gg_fit
  type(gg_mixture), target :: v_gg_mixture
  type(gg_species_info), target :: v_gg_species_info
  type(gg_impact), target :: v_gg_impact
  type(gg_collision_record), target :: v_gg_collision_record
  type(gg_wall_event), target :: v_gg_wall_event
  type(gg_shear_stress), target :: v_gg_shear_stress

  call expect("gg_config", int(c_sizeof(v_gg_config), c_int64_t))
  call expect("gg_config.struct_size", &
    offset(c_loc(v_gg_config%struct_size), c_loc(v_gg_config)))
  call expect("gg_config.reserved0", &
    offset(c_loc(v_gg_config%reserved0), c_loc(v_gg_config)))
  call expect("gg_config.n_particles", &
    offset(c_loc(v_gg_config%n_particles), c_loc(v_gg_config)))
  call expect("gg_config.box_length", &
    offset(c_loc(v_gg_config%box_length), c_loc(v_gg_config)))
  call expect("gg_config.diameter", &
    offset(c_loc(v_gg_config%diameter), c_loc(v_gg_config)))
  call expect("gg_config.area_fraction", &
    offset(c_loc(v_gg_config%area_fraction), c_loc(v_gg_config)))
  call expect("gg_config.mass", &
    offset(c_loc(v_gg_config%mass), c_loc(v_gg_config)))
  call expect("gg_config.restitution", &
    offset(c_loc(v_gg_config%restitution), c_loc(v_gg_config)))
  call expect("gg_config.rotation_max", &
    offset(c_loc(v_gg_config%rotation_max), c_loc(v_gg_config)))
  call expect("gg_config.rotation_policy", &
    offset(c_loc(v_gg_config%rotation_policy), c_loc(v_gg_config)))
  call expect("gg_config.drive", &
    offset(c_loc(v_gg_config%drive), c_loc(v_gg_config)))
  call expect("gg_config.kick_period", &
    offset(c_loc(v_gg_config%kick_period), c_loc(v_gg_config)))
  call expect("gg_config.kick_amplitude", &
    offset(c_loc(v_gg_config%kick_amplitude), c_loc(v_gg_config)))
  call expect("gg_config.kick_distribution", &
    offset(c_loc(v_gg_config%kick_distribution), c_loc(v_gg_config)))
  call expect("gg_config.com_policy", &
    offset(c_loc(v_gg_config%com_policy), c_loc(v_gg_config)))
  call expect("gg_config.init_positions", &
    offset(c_loc(v_gg_config%init_positions), c_loc(v_gg_config)))
  call expect("gg_config.init_velocities", &
    offset(c_loc(v_gg_config%init_velocities), c_loc(v_gg_config)))
  call expect("gg_config.init_kT", &
    offset(c_loc(v_gg_config%init_kT), c_loc(v_gg_config)))
  call expect("gg_config.seed", &
    offset(c_loc(v_gg_config%seed), c_loc(v_gg_config)))
  call expect("gg_config.tc_time", &
    offset(c_loc(v_gg_config%tc_time), c_loc(v_gg_config)))
  call expect("gg_config.tangential_restitution", &
    offset(c_loc(v_gg_config%tangential_restitution), c_loc(v_gg_config)))
  call expect("gg_config.restitution_law", &
    offset(c_loc(v_gg_config%restitution_law), c_loc(v_gg_config)))
  call expect("gg_config.reserved1", &
    offset(c_loc(v_gg_config%reserved1), c_loc(v_gg_config)))
  call expect("gg_config.viscoelastic_delta", &
    offset(c_loc(v_gg_config%viscoelastic_delta), c_loc(v_gg_config)))
  call expect("gg_config.inertia", &
    offset(c_loc(v_gg_config%inertia), c_loc(v_gg_config)))
  call expect("gg_config.boundary_x", &
    offset(c_loc(v_gg_config%boundary_x), c_loc(v_gg_config)))
  call expect("gg_config.boundary_y", &
    offset(c_loc(v_gg_config%boundary_y), c_loc(v_gg_config)))
  call expect("gg_config.wall_restitution", &
    offset(c_loc(v_gg_config%wall_restitution), c_loc(v_gg_config)))
  call expect("gg_config.wall_elastic_speed", &
    offset(c_loc(v_gg_config%wall_elastic_speed), c_loc(v_gg_config)))
  call expect("gg_config.gravity_x", &
    offset(c_loc(v_gg_config%gravity_x), c_loc(v_gg_config)))
  call expect("gg_config.gravity_y", &
    offset(c_loc(v_gg_config%gravity_y), c_loc(v_gg_config)))
  call expect("gg_config.vibrating_wall", &
    offset(c_loc(v_gg_config%vibrating_wall), c_loc(v_gg_config)))
  call expect("gg_config.vibration_path", &
    offset(c_loc(v_gg_config%vibration_path), c_loc(v_gg_config)))
  call expect("gg_config.vibration_amplitude", &
    offset(c_loc(v_gg_config%vibration_amplitude), c_loc(v_gg_config)))
  call expect("gg_config.vibration_frequency", &
    offset(c_loc(v_gg_config%vibration_frequency), c_loc(v_gg_config)))
  call expect("gg_config.vibration_phase", &
    offset(c_loc(v_gg_config%vibration_phase), c_loc(v_gg_config)))
  call expect("gg_config.threads", &
    offset(c_loc(v_gg_config%threads), c_loc(v_gg_config)))
  call expect("gg_config.rotation_draws", &
    offset(c_loc(v_gg_config%rotation_draws), c_loc(v_gg_config)))
  call expect("gg_config.shear_rate", &
    offset(c_loc(v_gg_config%shear_rate), c_loc(v_gg_config)))
  call expect("gg_config.wall_tangential_restitution", &
    offset(c_loc(v_gg_config%wall_tangential_restitution), c_loc(v_gg_config)))
  call expect("gg_stats.energy_injected_walls", &
    offset(c_loc(v_gg_stats%energy_injected_walls), c_loc(v_gg_stats)))
  call expect("gg_stats", int(c_sizeof(v_gg_stats), c_int64_t))
  call expect("gg_stats.struct_size", &
    offset(c_loc(v_gg_stats%struct_size), c_loc(v_gg_stats)))
  call expect("gg_stats.reserved0", &
    offset(c_loc(v_gg_stats%reserved0), c_loc(v_gg_stats)))
  call expect("gg_stats.time", &
    offset(c_loc(v_gg_stats%time), c_loc(v_gg_stats)))
  call expect("gg_stats.n_particles", &
    offset(c_loc(v_gg_stats%n_particles), c_loc(v_gg_stats)))
  call expect("gg_stats.collisions", &
    offset(c_loc(v_gg_stats%collisions), c_loc(v_gg_stats)))
  call expect("gg_stats.kicks", &
    offset(c_loc(v_gg_stats%kicks), c_loc(v_gg_stats)))
  call expect("gg_stats.events", &
    offset(c_loc(v_gg_stats%events), c_loc(v_gg_stats)))
  call expect("gg_stats.cell_crossings", &
    offset(c_loc(v_gg_stats%cell_crossings), c_loc(v_gg_stats)))
  call expect("gg_stats.stale_events", &
    offset(c_loc(v_gg_stats%stale_events), c_loc(v_gg_stats)))
  call expect("gg_stats.kinetic_energy", &
    offset(c_loc(v_gg_stats%kinetic_energy), c_loc(v_gg_stats)))
  call expect("gg_stats.kinetic_energy_com", &
    offset(c_loc(v_gg_stats%kinetic_energy_com), c_loc(v_gg_stats)))
  call expect("gg_stats.energy_injected", &
    offset(c_loc(v_gg_stats%energy_injected), c_loc(v_gg_stats)))
  call expect("gg_stats.energy_dissipated", &
    offset(c_loc(v_gg_stats%energy_dissipated), c_loc(v_gg_stats)))
  call expect("gg_stats.initial_kinetic_energy", &
    offset(c_loc(v_gg_stats%initial_kinetic_energy), c_loc(v_gg_stats)))
  call expect("gg_stats.roundoff_contacts", &
    offset(c_loc(v_gg_stats%roundoff_contacts), c_loc(v_gg_stats)))
  call expect("gg_stats.repeat_collisions", &
    offset(c_loc(v_gg_stats%repeat_collisions), c_loc(v_gg_stats)))
  call expect("gg_stats.rotational_energy", &
    offset(c_loc(v_gg_stats%rotational_energy), c_loc(v_gg_stats)))
  call expect("gg_stats.wall_collisions", &
    offset(c_loc(v_gg_stats%wall_collisions), c_loc(v_gg_stats)))
  call expect("gg_stats.energy_dissipated_walls", &
    offset(c_loc(v_gg_stats%energy_dissipated_walls), c_loc(v_gg_stats)))
  call expect("gg_stats.potential_energy", &
    offset(c_loc(v_gg_stats%potential_energy), c_loc(v_gg_stats)))
  call expect("gg_stats.energy_injected_shear", &
    offset(c_loc(v_gg_stats%energy_injected_shear), c_loc(v_gg_stats)))
  call expect("gg_collision_model", int(c_sizeof(v_gg_collision_model), c_int64_t))
  call expect("gg_collision_model.struct_size", &
    offset(c_loc(v_gg_collision_model%struct_size), c_loc(v_gg_collision_model)))
  call expect("gg_collision_model.reserved0", &
    offset(c_loc(v_gg_collision_model%reserved0), c_loc(v_gg_collision_model)))
  call expect("gg_collision_model.restitution", &
    offset(c_loc(v_gg_collision_model%restitution), c_loc(v_gg_collision_model)))
  call expect("gg_collision_model.rotation_max", &
    offset(c_loc(v_gg_collision_model%rotation_max), c_loc(v_gg_collision_model)))
  call expect("gg_collision_model.rotation_policy", &
    offset(c_loc(v_gg_collision_model%rotation_policy), c_loc(v_gg_collision_model)))
  call expect("gg_collision_model.reserved1", &
    offset(c_loc(v_gg_collision_model%reserved1), c_loc(v_gg_collision_model)))
  call expect("gg_collision_model.tc_time", &
    offset(c_loc(v_gg_collision_model%tc_time), c_loc(v_gg_collision_model)))
  call expect("gg_collision_model.tangential_restitution", &
    offset(c_loc(v_gg_collision_model%tangential_restitution), c_loc(v_gg_collision_model)))
  call expect("gg_collision_model.restitution_law", &
    offset(c_loc(v_gg_collision_model%restitution_law), c_loc(v_gg_collision_model)))
  call expect("gg_collision_model.reserved2", &
    offset(c_loc(v_gg_collision_model%reserved2), c_loc(v_gg_collision_model)))
  call expect("gg_collision_model.viscoelastic_delta", &
    offset(c_loc(v_gg_collision_model%viscoelastic_delta), c_loc(v_gg_collision_model)))
  call expect("gg_collision_event", int(c_sizeof(v_gg_collision_event), c_int64_t))
  call expect("gg_collision_event.time", &
    offset(c_loc(v_gg_collision_event%time), c_loc(v_gg_collision_event)))
  call expect("gg_collision_event.i", &
    offset(c_loc(v_gg_collision_event%i), c_loc(v_gg_collision_event)))
  call expect("gg_collision_event.j", &
    offset(c_loc(v_gg_collision_event%j), c_loc(v_gg_collision_event)))
  call expect("gg_collision_event.x", &
    offset(c_loc(v_gg_collision_event%x), c_loc(v_gg_collision_event)))
  call expect("gg_collision_event.y", &
    offset(c_loc(v_gg_collision_event%y), c_loc(v_gg_collision_event)))
  call expect("gg_collision_event.normal_speed", &
    offset(c_loc(v_gg_collision_event%normal_speed), c_loc(v_gg_collision_event)))
  call expect("gg_collision_event.energy_dissipated", &
    offset(c_loc(v_gg_collision_event%energy_dissipated), c_loc(v_gg_collision_event)))
  call expect("gg_kick_event", int(c_sizeof(v_gg_kick_event), c_int64_t))
  call expect("gg_kick_event.time", &
    offset(c_loc(v_gg_kick_event%time), c_loc(v_gg_kick_event)))
  call expect("gg_kick_event.index", &
    offset(c_loc(v_gg_kick_event%index), c_loc(v_gg_kick_event)))
  call expect("gg_kick_event.energy_injected", &
    offset(c_loc(v_gg_kick_event%energy_injected), c_loc(v_gg_kick_event)))
  call expect("gg_sample_event", int(c_sizeof(v_gg_sample_event), c_int64_t))
  call expect("gg_sample_event.time", &
    offset(c_loc(v_gg_sample_event%time), c_loc(v_gg_sample_event)))
  call expect("gg_sample_event.index", &
    offset(c_loc(v_gg_sample_event%index), c_loc(v_gg_sample_event)))
  call expect("gg_collision_detail", int(c_sizeof(v_gg_collision_detail), c_int64_t))
  call expect("gg_collision_detail.event", &
    offset(c_loc(v_gg_collision_detail%event), c_loc(v_gg_collision_detail)))
  call expect("gg_collision_detail.vi_before", &
    offset(c_loc(v_gg_collision_detail%vi_before), c_loc(v_gg_collision_detail)))
  call expect("gg_collision_detail.vj_before", &
    offset(c_loc(v_gg_collision_detail%vj_before), c_loc(v_gg_collision_detail)))
  call expect("gg_collision_detail.vi_after", &
    offset(c_loc(v_gg_collision_detail%vi_after), c_loc(v_gg_collision_detail)))
  call expect("gg_collision_detail.vj_after", &
    offset(c_loc(v_gg_collision_detail%vj_after), c_loc(v_gg_collision_detail)))
  call expect("gg_collision_detail.normal", &
    offset(c_loc(v_gg_collision_detail%normal), c_loc(v_gg_collision_detail)))
  call expect("gg_collision_detail.tangential_speed", &
    offset(c_loc(v_gg_collision_detail%tangential_speed), c_loc(v_gg_collision_detail)))
  call expect("gg_collision_detail.rotation_angle", &
    offset(c_loc(v_gg_collision_detail%rotation_angle), c_loc(v_gg_collision_detail)))
  call expect("gg_collision_detail.restitution", &
    offset(c_loc(v_gg_collision_detail%restitution), c_loc(v_gg_collision_detail)))
  call expect("gg_collision_detail.flags", &
    offset(c_loc(v_gg_collision_detail%flags), c_loc(v_gg_collision_detail)))
  call expect("gg_collision_detail.reserved0", &
    offset(c_loc(v_gg_collision_detail%reserved0), c_loc(v_gg_collision_detail)))
  call expect("gg_observer_def", int(c_sizeof(v_gg_observer_def), c_int64_t))
  call expect("gg_observer_def.struct_size", &
    offset(c_loc(v_gg_observer_def%struct_size), c_loc(v_gg_observer_def)))
  call expect("gg_observer_def.reserved0", &
    offset(c_loc(v_gg_observer_def%reserved0), c_loc(v_gg_observer_def)))
  call expect("gg_observer_def.user_data", &
    offset(c_loc(v_gg_observer_def%user_data), c_loc(v_gg_observer_def)))
  call expect("gg_observer_def.batch_size", &
    offset(c_loc(v_gg_observer_def%batch_size), c_loc(v_gg_observer_def)))
  call expect("gg_observer_def.sample_interval", &
    offset(c_loc(v_gg_observer_def%sample_interval), c_loc(v_gg_observer_def)))
  call expect("gg_observer_def.sample_start", &
    offset(c_loc(v_gg_observer_def%sample_start), c_loc(v_gg_observer_def)))
  call expect("gg_measure_def", int(c_sizeof(v_gg_measure_def), c_int64_t))
  call expect("gg_measure_def.struct_size", &
    offset(c_loc(v_gg_measure_def%struct_size), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.kind", &
    offset(c_loc(v_gg_measure_def%kind), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.interval", &
    offset(c_loc(v_gg_measure_def%interval), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.start", &
    offset(c_loc(v_gg_measure_def%start), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.stop", &
    offset(c_loc(v_gg_measure_def%stop), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.frame", &
    offset(c_loc(v_gg_measure_def%frame), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.window", &
    offset(c_loc(v_gg_measure_def%window), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.bins", &
    offset(c_loc(v_gg_measure_def%bins), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.range_min", &
    offset(c_loc(v_gg_measure_def%range_min), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.range_max", &
    offset(c_loc(v_gg_measure_def%range_max), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.cell_size", &
    offset(c_loc(v_gg_measure_def%cell_size), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.segment_length", &
    offset(c_loc(v_gg_measure_def%segment_length), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.capacity", &
    offset(c_loc(v_gg_measure_def%capacity), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.blocks", &
    offset(c_loc(v_gg_measure_def%blocks), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.particles", &
    offset(c_loc(v_gg_measure_def%particles), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.particle_count", &
    offset(c_loc(v_gg_measure_def%particle_count), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.fit_min", &
    offset(c_loc(v_gg_measure_def%fit_min), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.fit_max", &
    offset(c_loc(v_gg_measure_def%fit_max), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.fit2_min", &
    offset(c_loc(v_gg_measure_def%fit2_min), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.fit2_max", &
    offset(c_loc(v_gg_measure_def%fit2_max), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.repeat_window", &
    offset(c_loc(v_gg_measure_def%repeat_window), c_loc(v_gg_measure_def)))
  call expect("gg_measure_def.axis", &
    offset(c_loc(v_gg_measure_def%axis), c_loc(v_gg_measure_def)))
  call expect("gg_fit", int(c_sizeof(v_gg_fit), c_int64_t))
  call expect("gg_fit.struct_size", &
    offset(c_loc(v_gg_fit%struct_size), c_loc(v_gg_fit)))
  call expect("gg_fit.n_params", &
    offset(c_loc(v_gg_fit%n_params), c_loc(v_gg_fit)))
  call expect("gg_fit.params", &
    offset(c_loc(v_gg_fit%params), c_loc(v_gg_fit)))
  call expect("gg_fit.errors", &
    offset(c_loc(v_gg_fit%errors), c_loc(v_gg_fit)))
  call expect("gg_fit.chi2_dof", &
    offset(c_loc(v_gg_fit%chi2_dof), c_loc(v_gg_fit)))
  call expect("gg_fit.dof", &
    offset(c_loc(v_gg_fit%dof), c_loc(v_gg_fit)))
  call expect("gg_mixture", int(c_sizeof(v_gg_mixture), c_int64_t))
  call expect("gg_mixture.struct_size", &
    offset(c_loc(v_gg_mixture%struct_size), c_loc(v_gg_mixture)))
  call expect("gg_mixture.species_count", &
    offset(c_loc(v_gg_mixture%species_count), c_loc(v_gg_mixture)))
  call expect("gg_mixture.counts", &
    offset(c_loc(v_gg_mixture%counts), c_loc(v_gg_mixture)))
  call expect("gg_mixture.diameters", &
    offset(c_loc(v_gg_mixture%diameters), c_loc(v_gg_mixture)))
  call expect("gg_mixture.masses", &
    offset(c_loc(v_gg_mixture%masses), c_loc(v_gg_mixture)))
  call expect("gg_mixture.inertia", &
    offset(c_loc(v_gg_mixture%inertia), c_loc(v_gg_mixture)))
  call expect("gg_mixture.kick_amplitudes", &
    offset(c_loc(v_gg_mixture%kick_amplitudes), c_loc(v_gg_mixture)))
  call expect("gg_mixture.restitution", &
    offset(c_loc(v_gg_mixture%restitution), c_loc(v_gg_mixture)))
  call expect("gg_mixture.species", &
    offset(c_loc(v_gg_mixture%species), c_loc(v_gg_mixture)))
  call expect("gg_species_info", int(c_sizeof(v_gg_species_info), c_int64_t))
  call expect("gg_species_info.struct_size", &
    offset(c_loc(v_gg_species_info%struct_size), c_loc(v_gg_species_info)))
  call expect("gg_species_info.reserved0", &
    offset(c_loc(v_gg_species_info%reserved0), c_loc(v_gg_species_info)))
  call expect("gg_species_info.count", &
    offset(c_loc(v_gg_species_info%count), c_loc(v_gg_species_info)))
  call expect("gg_species_info.diameter", &
    offset(c_loc(v_gg_species_info%diameter), c_loc(v_gg_species_info)))
  call expect("gg_species_info.mass", &
    offset(c_loc(v_gg_species_info%mass), c_loc(v_gg_species_info)))
  call expect("gg_species_info.inertia", &
    offset(c_loc(v_gg_species_info%inertia), c_loc(v_gg_species_info)))
  call expect("gg_species_info.kick_amplitude", &
    offset(c_loc(v_gg_species_info%kick_amplitude), c_loc(v_gg_species_info)))
  call expect("gg_impact", int(c_sizeof(v_gg_impact), c_int64_t))
  call expect("gg_impact.struct_size", &
    offset(c_loc(v_gg_impact%struct_size), c_loc(v_gg_impact)))
  call expect("gg_impact.reserved0", &
    offset(c_loc(v_gg_impact%reserved0), c_loc(v_gg_impact)))
  call expect("gg_impact.time", &
    offset(c_loc(v_gg_impact%time), c_loc(v_gg_impact)))
  call expect("gg_impact.i", &
    offset(c_loc(v_gg_impact%i), c_loc(v_gg_impact)))
  call expect("gg_impact.j", &
    offset(c_loc(v_gg_impact%j), c_loc(v_gg_impact)))
  call expect("gg_impact.species_i", &
    offset(c_loc(v_gg_impact%species_i), c_loc(v_gg_impact)))
  call expect("gg_impact.species_j", &
    offset(c_loc(v_gg_impact%species_j), c_loc(v_gg_impact)))
  call expect("gg_impact.normal_speed", &
    offset(c_loc(v_gg_impact%normal_speed), c_loc(v_gg_impact)))
  call expect("gg_impact.tangential_speed", &
    offset(c_loc(v_gg_impact%tangential_speed), c_loc(v_gg_impact)))
  call expect("gg_impact.normal", &
    offset(c_loc(v_gg_impact%normal), c_loc(v_gg_impact)))
  call expect("gg_impact.vi", &
    offset(c_loc(v_gg_impact%vi), c_loc(v_gg_impact)))
  call expect("gg_impact.vj", &
    offset(c_loc(v_gg_impact%vj), c_loc(v_gg_impact)))
  call expect("gg_impact.wi", &
    offset(c_loc(v_gg_impact%wi), c_loc(v_gg_impact)))
  call expect("gg_impact.wj", &
    offset(c_loc(v_gg_impact%wj), c_loc(v_gg_impact)))
  call expect("gg_collision_record", int(c_sizeof(v_gg_collision_record), c_int64_t))
  call expect("gg_collision_record.detail", &
    offset(c_loc(v_gg_collision_record%detail), c_loc(v_gg_collision_record)))
  call expect("gg_collision_record.species_i", &
    offset(c_loc(v_gg_collision_record%species_i), c_loc(v_gg_collision_record)))
  call expect("gg_collision_record.species_j", &
    offset(c_loc(v_gg_collision_record%species_j), c_loc(v_gg_collision_record)))
  call expect("gg_collision_record.wi_before", &
    offset(c_loc(v_gg_collision_record%wi_before), c_loc(v_gg_collision_record)))
  call expect("gg_collision_record.wj_before", &
    offset(c_loc(v_gg_collision_record%wj_before), c_loc(v_gg_collision_record)))
  call expect("gg_collision_record.wi_after", &
    offset(c_loc(v_gg_collision_record%wi_after), c_loc(v_gg_collision_record)))
  call expect("gg_collision_record.wj_after", &
    offset(c_loc(v_gg_collision_record%wj_after), c_loc(v_gg_collision_record)))
  call expect("gg_collision_record.tangential_restitution", &
    offset(c_loc(v_gg_collision_record%tangential_restitution), c_loc(v_gg_collision_record)))
  call expect("gg_collision_record.contact_tangential_speed", &
    offset(c_loc(v_gg_collision_record%contact_tangential_speed), c_loc(v_gg_collision_record)))
  call expect("gg_shear_stress", int(c_sizeof(v_gg_shear_stress), c_int64_t))
  call expect("gg_shear_stress.struct_size", &
    offset(c_loc(v_gg_shear_stress%struct_size), c_loc(v_gg_shear_stress)))
  call expect("gg_shear_stress.reserved0", &
    offset(c_loc(v_gg_shear_stress%reserved0), c_loc(v_gg_shear_stress)))
  call expect("gg_shear_stress.time", &
    offset(c_loc(v_gg_shear_stress%time), c_loc(v_gg_shear_stress)))
  call expect("gg_shear_stress.shear_rate", &
    offset(c_loc(v_gg_shear_stress%shear_rate), c_loc(v_gg_shear_stress)))
  call expect("gg_shear_stress.offset", &
    offset(c_loc(v_gg_shear_stress%offset), c_loc(v_gg_shear_stress)))
  call expect("gg_shear_stress.temperature", &
    offset(c_loc(v_gg_shear_stress%temperature), c_loc(v_gg_shear_stress)))
  call expect("gg_shear_stress.kinetic", &
    offset(c_loc(v_gg_shear_stress%kinetic), c_loc(v_gg_shear_stress)))
  call expect("gg_shear_stress.collisional", &
    offset(c_loc(v_gg_shear_stress%collisional), c_loc(v_gg_shear_stress)))
  call expect("gg_shear_stress.since", &
    offset(c_loc(v_gg_shear_stress%since), c_loc(v_gg_shear_stress)))
  call expect("gg_shear_stress.collisions", &
    offset(c_loc(v_gg_shear_stress%collisions), c_loc(v_gg_shear_stress)))
  call expect("gg_shear_stress.work", &
    offset(c_loc(v_gg_shear_stress%work), c_loc(v_gg_shear_stress)))
  call expect("gg_wall_event", int(c_sizeof(v_gg_wall_event), c_int64_t))
  call expect("gg_wall_event.time", &
    offset(c_loc(v_gg_wall_event%time), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.disk", &
    offset(c_loc(v_gg_wall_event%disk), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.wall", &
    offset(c_loc(v_gg_wall_event%wall), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.flags", &
    offset(c_loc(v_gg_wall_event%flags), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.x", &
    offset(c_loc(v_gg_wall_event%x), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.y", &
    offset(c_loc(v_gg_wall_event%y), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.wall_velocity", &
    offset(c_loc(v_gg_wall_event%wall_velocity), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.normal_velocity_before", &
    offset(c_loc(v_gg_wall_event%normal_velocity_before), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.normal_velocity_after", &
    offset(c_loc(v_gg_wall_event%normal_velocity_after), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.restitution", &
    offset(c_loc(v_gg_wall_event%restitution), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.energy_dissipated", &
    offset(c_loc(v_gg_wall_event%energy_dissipated), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.energy_injected", &
    offset(c_loc(v_gg_wall_event%energy_injected), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.tangential_velocity_before", &
    offset(c_loc(v_gg_wall_event%tangential_velocity_before), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.tangential_velocity_after", &
    offset(c_loc(v_gg_wall_event%tangential_velocity_after), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.spin_before", &
    offset(c_loc(v_gg_wall_event%spin_before), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.spin_after", &
    offset(c_loc(v_gg_wall_event%spin_after), c_loc(v_gg_wall_event)))
  call expect("gg_wall_event.tangential_restitution", &
    offset(c_loc(v_gg_wall_event%tangential_restitution), c_loc(v_gg_wall_event)))
  print '(i0,a,i0,a)', checked, ' sizes and offsets checked, ', failures, ' wrong'
  if (failures /= 0 .or. checked < 100) error stop 1
contains
  function offset(field, base) result(d)
    type(c_ptr), intent(in) :: field, base
    integer(c_int64_t) :: d
    d = int(transfer(field, 0_c_intptr_t) - transfer(base, 0_c_intptr_t), c_int64_t)
  end function
  subroutine expect(name, fortran)
    character(len=*), intent(in) :: name
    integer(c_int64_t), intent(in) :: fortran
    integer(c_int64_t) :: c
    c = gg_test_c_layout(name // c_null_char)
    checked = checked + 1
    if (c /= fortran) then
      print '(a,a,i0,a,i0)', name, ': C ', c, ', Fortran ', fortran
      failures = failures + 1
    end if
  end subroutine
end program
