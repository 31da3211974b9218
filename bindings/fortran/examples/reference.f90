! SPDX-License-Identifier: GPL-3.0-or-later
! The reference scenario (bindings/reference/reference_scenario.c) in
! Fortran: the paper's Fig. 1 system with m = 2, seed 20261215, 20000
! collisions; a collision observer in batches of 64 summing the energy
! dissipated and histogramming the normal speed (40 bins of 0.005, plus
! overflow), and the built-in velocity measurement sampled every 0.05.
! Prints the same "name value" lines as the C program.
module reference_tally
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  integer, parameter :: bins = 40
  real(c_double), parameter :: bin_width = 0.005_c_double
  type, bind(c) :: tally
    integer(c_int64_t) :: collisions = 0
    real(c_double) :: dissipated = 0
    integer(c_int64_t) :: histogram(0:bins) = 0  ! the last bin: normal_speed >= bins * bin_width
  end type
contains
  function on_collisions(user, sim, events, count) bind(c) result(r)
    type(c_ptr), value :: user, sim, events
    integer(c_int64_t), value :: count
    integer(c_int32_t) :: r
    type(tally), pointer :: t
    type(gg_collision_event), pointer :: ev(:)
    integer(c_int64_t) :: k, bin
    call c_f_pointer(user, t)
    call gg_events(events, count, ev)
    do k = 1, count
      t%collisions = t%collisions + 1
      t%dissipated = t%dissipated + ev(k)%energy_dissipated
      bin = min(int(ev(k)%normal_speed / bin_width, c_int64_t), int(bins, c_int64_t))
      t%histogram(bin) = t%histogram(bin) + 1
    end do
    r = GG_CONTINUE
  end function
end module

program reference
  use, intrinsic :: iso_c_binding
  use granulargas
  use reference_tally
  implicit none
  type(gg_config) :: cfg
  type(gg_simulation) :: sim
  type(gg_measurement) :: velocity
  type(gg_measure_def) :: md
  type(gg_stats) :: s
  type(tally), target :: t
  integer(c_int64_t) :: id
  integer :: b, k
  character(len=*), parameter :: names(6) = [character(len=14) :: "T_g", "T_g_error", "a2", "a2_error", &
                                             "kurtosis", "kurtosis_error"]

  cfg = gg_default_config()
  cfg%mass = 2
  cfg%seed = 20261215
  call sim%create(cfg)
  call sim%observe_collisions(on_collisions, id, user_data=c_loc(t), batch_size=64_c_int64_t)
  md = gg_default_measure_def(GG_MEASURE_VELOCITY)
  md%interval = 0.05_c_double
  call velocity%create(sim, md)
  call sim%advance_collisions(20000_c_int64_t)

  s = sim%stats()
  call line("time", s%time)
  call iline("collisions", s%collisions)
  call iline("kicks", s%kicks)
  call line("kinetic_energy_com", s%kinetic_energy_com)
  call line("energy_injected", s%energy_injected)
  call line("energy_dissipated", s%energy_dissipated)
  call iline("observed_collisions", t%collisions)
  call line("mean_dissipated_per_collision", t%dissipated / real(t%collisions, c_double))
  do b = 0, bins
    call iline("normal_speed_hist_" // itoa(b), t%histogram(b))
  end do
  do k = 1, size(names)
    call line(trim(names(k)), velocity%scalar(names(k)))
  end do
contains
  include 'reference_lines.inc'
end program
