! SPDX-License-Identifier: GPL-3.0-or-later
! The second reference scenario (bindings/reference/reference_mixture.c) in
! Fortran: a driven binary mixture of 256 + 256 rough disks (diameters
! 1 : 1.4, masses 1 : 2, inertia 0.4 and 0.5, kick amplitudes 0.001 and
! 0.0008, pair restitutions 0.9, 0.8, 0.7, beta = 0.5, no Deltour-Barrat
! rotation, seed 20261224), 10000 collisions; a collision-record observer
! in batches of 64 that, per pair of species, counts the collisions, sums
! the energy dissipated and the change of spin, and the built-in species
! measurement sampled every 0.05. Prints the same "name value" lines as the
! C program, summed in the same order (so equal bit for bit).
module reference_mixture_tally
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  ! Indices are species 0 and 1, as in C; (a, b) with a <= b for pairs.
  type, bind(c) :: tally
    integer(c_int64_t) :: collisions(0:1, 0:1) = 0
    real(c_double) :: dissipated(0:1, 0:1) = 0
    real(c_double) :: spin_change(0:1, 0:1) = 0  ! of the species-a disk in collisions with species b
  end type
contains
  function on_records(user, sim, events, count) bind(c) result(r)
    type(c_ptr), value :: user, sim, events
    integer(c_int64_t), value :: count
    integer(c_int32_t) :: r
    type(tally), pointer :: t
    type(gg_collision_record), pointer :: rec(:)
    integer(c_int64_t) :: k
    integer :: a, b, lo, hi
    call c_f_pointer(user, t)
    call gg_events(events, count, rec)
    do k = 1, count
      a = rec(k)%species_i
      b = rec(k)%species_j
      lo = min(a, b)
      hi = max(a, b)
      t%collisions(lo, hi) = t%collisions(lo, hi) + 1
      t%dissipated(lo, hi) = t%dissipated(lo, hi) + rec(k)%detail%event%energy_dissipated
      t%spin_change(a, b) = t%spin_change(a, b) + (rec(k)%wi_after - rec(k)%wi_before)
      t%spin_change(b, a) = t%spin_change(b, a) + (rec(k)%wj_after - rec(k)%wj_before)
    end do
    r = GG_CONTINUE
  end function
end module

program reference_mixture
  use, intrinsic :: iso_c_binding
  use granulargas
  use reference_mixture_tally
  implicit none
  type(gg_config) :: cfg
  type(gg_simulation) :: sim
  type(gg_measurement) :: species
  type(gg_measure_def) :: md
  type(gg_stats) :: s
  type(tally), target :: t
  real(c_double), allocatable :: values(:)
  integer(c_int64_t) :: id
  integer :: a, b, k, v
  character(len=*), parameter :: names(7) = [character(len=16) :: "T_mean", "T_mean_error", "T_rot_mean", &
                                             "T_rot_mean_error", "T_ratio", "a2", "collision_rate"]

  cfg = gg_default_config()
  cfg%n_particles = 512
  cfg%rotation_max = 0
  cfg%tangential_restitution = 0.5_c_double
  cfg%seed = 20261224
  call sim%create_mixture([256_c_int64_t, 256_c_int64_t], cfg, diameters=[1.0_c_double, 1.4_c_double], &
                          masses=[1.0_c_double, 2.0_c_double], inertia=[0.4_c_double, 0.5_c_double], &
                          kick_amplitudes=[0.001_c_double, 0.0008_c_double], &
                          restitution=reshape([0.9_c_double, 0.8_c_double, 0.8_c_double, 0.7_c_double], [2, 2]))
  call sim%observe_collision_records(on_records, id, user_data=c_loc(t), batch_size=64_c_int64_t)
  md = gg_default_measure_def(GG_MEASURE_SPECIES)
  md%interval = 0.05_c_double
  call species%create(sim, md)
  call sim%advance_collisions(10000_c_int64_t)

  s = sim%stats()
  call line("time", s%time)
  call iline("collisions", s%collisions)
  call iline("kicks", s%kicks)
  call line("kinetic_energy", s%kinetic_energy)
  call line("rotational_energy", s%rotational_energy)
  call line("energy_injected", s%energy_injected)
  call line("energy_dissipated", s%energy_dissipated)
  do a = 0, 1
    do b = a, 1
      call iline("collisions_" // itoa(a) // itoa(b), t%collisions(a, b))
      call line("dissipated_" // itoa(a) // itoa(b), t%dissipated(a, b))
    end do
  end do
  do a = 0, 1
    do b = 0, 1
      call line("spin_change_" // itoa(a) // itoa(b), t%spin_change(a, b))
    end do
  end do
  do k = 1, size(names)
    call species%get(trim(names(k)), values)
    do v = 1, size(values)
      call line(trim(names(k)) // "_" // itoa(v - 1), values(v))
    end do
  end do
  ! The main program's variables live to its end, which frees nothing.
  deallocate(values)
  call species%destroy()
  call sim%destroy()
contains
  include 'reference_lines.inc'
end program
