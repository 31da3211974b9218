! SPDX-License-Identifier: GPL-3.0-or-later
! Mixtures and rough disks through the Fortran layer: a binary mixture has
! its species and their properties, bad lengths are refused by name before
! the C call and bad values by the library, spins carry (1/2) q m r^2 w^2,
! and elastic perfectly rough disks conserve translational + rotational
! energy to round-off while the spins take part.
program mixture
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  type(gg_simulation) :: sim
  type(gg_config) :: c
  type(gg_stats) :: st
  type(gg_species_info) :: small, large
  integer(c_int32_t), allocatable :: sp(:)
  real(c_double), allocatable :: w(:)
  real(c_double) :: spin_energy, total, inertia
  character(len=512) :: msg
  integer :: s

  c = gg_default_config()
  c%n_particles = 400
  c%area_fraction = 0.1_c_double
  c%mass = 2
  call sim%create_mixture([300_c_int64_t, 100_c_int64_t], c, diameters=[1.0_c_double, 2.0_c_double], &
                          masses=[1.0_c_double, 4.0_c_double])
  call sim%species(sp)
  call check(size(sp) == 400 .and. all(sp(1:300) == 0) .and. all(sp(301:) == 1), "species by counts")
  small = sim%species_info(0)
  large = sim%species_info(1)
  call check(small%count == 300 .and. large%count == 100, "species counts")
  call check(abs(small%mass - 2) < 1e-15_c_double .and. abs(large%mass - 8) < 1e-14_c_double, "species masses")
  call check(abs(large%diameter - 2 * small%diameter) < 1e-15_c_double * large%diameter, "diameters")
  large = sim%species_info(2, stat=s)
  call check(s == GG_ERR_OUT_OF_RANGE, "a species that does not exist")

  msg = ""
  call sim%create_mixture([300_c_int64_t, 100_c_int64_t], c, masses=[1.0_c_double], stat=s, errmsg=msg)
  call check(s == GG_ERR_ARRAY_LENGTH .and. index(msg, "masses") > 0, "masses of the wrong length")
  call check(sim%alive(), "a refused create keeps the simulation")
  call sim%create_mixture([300_c_int64_t, 99_c_int64_t], c, stat=s, errmsg=msg)
  call check(s /= GG_OK .and. index(msg, "counts") > 0, "counts that miss N")
  call sim%create_mixture([300_c_int64_t, 100_c_int64_t], c, &
                          restitution=reshape([0.9_c_double, 0.5_c_double, 0.4_c_double, 0.9_c_double], [2, 2]), &
                          stat=s, errmsg=msg)
  call check(s /= GG_OK .and. index(msg, "restitution") > 0, "an asymmetric restitution table")

  c = gg_default_config()
  c%n_particles = 256
  c%restitution = 1
  c%tangential_restitution = 1
  c%rotation_max = 0
  c%drive = GG_DRIVE_NONE
  c%seed = 5
  call sim%create(c)
  c = sim%config()
  call sim%angular_velocities(w)
  inertia = c%inertia * c%mass * (c%diameter / 2)**2
  spin_energy = sum(0.5_c_double * inertia * w**2)
  st = sim%stats()
  call check(spin_energy > 0 .and. abs(st%rotational_energy - spin_energy) < 1e-12_c_double * spin_energy, &
             "the spins' energy")
  total = st%kinetic_energy + st%rotational_energy
  call sim%advance_collisions(5000_c_int64_t)
  st = sim%stats()
  call check(abs(st%kinetic_energy + st%rotational_energy - total) < 1e-12_c_double * total, &
             "elastic perfectly rough disks conserve energy")
  call check(abs(st%rotational_energy - spin_energy) > 1e-6_c_double * spin_energy, "the spins took part")
  w = 0
  call sim%set_angular_velocities(w)
  st = sim%stats()
  call check(.not. st%rotational_energy > 0, "spins set to 0")
  call sim%set_angular_velocities(w(1:255), stat=s)
  call check(s == GG_ERR_ARRAY_LENGTH, "spins of the wrong length")
  ! The main program's variables are never finalized or deallocated.
  call sim%destroy()
  deallocate(sp, w)
  print '(a)', "fortran_mixture: all checks passed"
contains
  include 'check_or_stop.inc'
end program
