! SPDX-License-Identifier: GPL-3.0-or-later
! A Fortran host linking granulargas statically through pkg-config.
program consumer
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  type(gg_config), target :: cfg
  type(gg_stats), target :: st
  type(gg_measure_def) :: def
  type(gg_fit) :: fit
  type(c_ptr) :: sim, energy
  real(c_double) :: overlap, miss, tau
  real(c_double), allocatable :: series(:)
  real(c_double) :: x(3) = [1.0_c_double, 2.0_c_double, 4.0_c_double], y(3)
  if (gg_config_default(cfg, int(c_sizeof(cfg), c_int32_t)) /= GG_OK) stop 1
  cfg%n_particles = 256
  ! Started 50 times hotter than its steady state, so that the energy relaxes
  ! over the record and its fit describes it (from the default start the
  ! library reports no relaxation).
  cfg%init_kT = 0.05_c_double
  if (gg_sim_create(cfg, sim) /= GG_OK) then
    print *, gg_error_message()
    stop 1
  end if
  ! The derived types must match the C layouts (tests/test_api.c pins them).
  if (c_sizeof(def) /= 160 .or. c_sizeof(fit) /= 88) stop 1
  if (gg_measure_def_default(def, GG_MEASURE_ENERGY, int(c_sizeof(def), c_int32_t)) /= GG_OK) stop 1
  def%interval = 0.02_c_double
  if (gg_measure_create(sim, def, energy) /= GG_OK) stop 1
  if (gg_sim_advance_time(sim, 2.0_c_double) /= GG_OK) stop 1
  if (gg_measure_scalar(energy, "tau", tau) /= GG_OK .or. .not. tau > 0) stop 1
  if (gg_measure_array(energy, "energy", series) /= GG_OK .or. size(series) /= 101) stop 1
  if (gg_measure_scalar(energy, "no such result", tau) == GG_OK) stop 1
  if (gg_measure_destroy(energy) /= GG_OK) stop 1
  y = 3.0_c_double * x**0.5_c_double
  fit%struct_size = int(c_sizeof(fit), c_int32_t)
  if (gg_fit_power_law(x, y, c_null_ptr, 3_c_int64_t, fit) /= GG_OK) stop 1
  if (abs(fit%params(2) - 0.5_c_double) > 1e-12_c_double) stop 1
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
