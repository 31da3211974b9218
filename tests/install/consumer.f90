! A Fortran host linking granulargas statically through pkg-config.
program consumer
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  type(gg_config), target :: cfg
  type(gg_stats), target :: st
  type(c_ptr) :: sim
  real(c_double) :: overlap, miss
  if (gg_config_default(cfg, int(c_sizeof(cfg), c_int32_t)) /= GG_OK) stop 1
  cfg%n_particles = 256
  if (gg_sim_create(cfg, sim) /= GG_OK) then
    print *, gg_error_message()
    stop 1
  end if
  if (gg_sim_advance_time(sim, 2.0_c_double) /= GG_OK) stop 1
  st%struct_size = int(c_sizeof(st), c_int32_t)
  if (gg_sim_get_stats(sim, st) /= GG_OK) stop 1
  if (gg_sim_validate(sim, overlap) /= GG_OK) stop 1
  miss = st%initial_kinetic_energy + st%energy_injected - st%energy_dissipated - st%kinetic_energy
  print '(a,i0,a,i0,a,es9.2)', 'fortran: ', st%collisions, ' collisions, ', st%kicks, &
        ' kicks, balance ', miss
  if (st%collisions <= 0 .or. st%kicks /= 1000 .or. abs(miss) > 1e-12_c_double) stop 1
  if (gg_sim_destroy(sim) /= GG_OK) stop 1
  ! A wrong struct_size must be refused with a message.
  if (gg_config_default(cfg, 3_c_int32_t) == GG_OK) stop 1
  if (len(gg_error_message()) == 0) stop 1
end program consumer
