! SPDX-License-Identifier: GPL-3.0-or-later
! A sheared gas through the Fortran layer (gg_config%shear_rate,
! sim%shear_stress, sim%reset_shear_stress, sim%velocity_profile,
! sim%set_threads): an elastic gas started in the imposed flow gains
! exactly the boundary's work, its stress is symmetric with P_yx < 0, and
! its velocity profile, averaged over 40 readings, has the slope gamma_dot
! to 15 % (measured within 3 %); every field equals what a twin made and
! run through the C layer alone reports; set_threads keeps the trajectory
! (two threads against one, bit for bit); an unsheared gas has no shear
! stress; a sheared gas with walls is refused by name.
program shear
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  integer, parameter :: BINS = 8, READINGS = 40
  real(c_double), parameter :: GAMMA = 1
  type(gg_simulation) :: sim, other
  type(gg_config) :: c
  type(gg_stats) :: st
  type(gg_shear_stress) :: p, raw
  type(c_ptr) :: twin
  real(c_double), allocatable :: xy(:, :), v(:, :), u(:, :), v1(:, :), v2(:, :)
  integer(c_int64_t), allocatable :: counts(:)
  real(c_double) :: e0, slope, y(BINS), kinetic_yx
  character(len=512) :: msg
  integer :: k, b, s

  c = gg_default_config()
  c%n_particles = 400
  c%area_fraction = 0.2_c_double
  c%restitution = 1
  c%rotation_max = 0
  c%drive = GG_DRIVE_NONE
  c%shear_rate = GAMMA
  c%init_kT = 0.01_c_double
  c%seed = 31
  call sim%create(c)
  call check(gg_sim_create(c, twin) == GG_OK, "the C layer's twin")
  ! The imposed flow gamma_dot (y - L/2) in the unit box, in both.
  call sim%positions(xy)
  call sim%velocities(v)
  v(1, :) = v(1, :) + GAMMA * (xy(2, :) - 0.5_c_double)
  call sim%set_velocities(v)
  call check(gg_sim_set_velocities(twin, v, int(size(v), c_int64_t)) == GG_OK, "the twin's flow")
  st = sim%stats()
  e0 = st%kinetic_energy
  call sim%reset_shear_stress()
  call check(gg_sim_reset_shear_stress(twin) == GG_OK, "the twin's reset")
  y = [((b - 0.5_c_double) / BINS - 0.5_c_double, b = 1, BINS)]
  slope = 0
  kinetic_yx = 0
  do k = 1, READINGS
    call sim%advance_time(0.05_c_double)
    call check(gg_sim_advance_time(twin, 0.05_c_double) == GG_OK, "the twin's advance")
    call sim%velocity_profile(BINS, u, counts)
    call check(size(u, 2) == BINS .and. sum(counts) == 400, "the profile's slabs")
    slope = slope + sum(y * u(1, :)) / sum(y * y) / READINGS
    p = sim%shear_stress()
    kinetic_yx = kinetic_yx + p%kinetic(3) / READINGS
  end do
  p = sim%shear_stress()
  st = sim%stats()
  print '(a,f8.4,a,es11.4,a,es11.4,a,es11.4)', "fortran_shear: slope ", slope, ", P_yx ", &
        kinetic_yx + p%collisional(3), ", work ", p%work, ", T ", p%temperature
  call check(same(p%shear_rate, GAMMA) .and. same(p%work, st%energy_injected_shear) .and. p%work > 0, "rate and work")
  call check(abs(st%kinetic_energy - e0 - p%work) < 1e-9_c_double * st%kinetic_energy, "the elastic gas gains the work")
  call check(p%temperature > 0 .and. p%collisions > 0 .and. same(p%since, 0.0_c_double) .and. p%time > 1.99_c_double, "the average")
  call check(same(p%kinetic(2), p%kinetic(3)), "a symmetric kinetic stress")
  call check(abs(p%collisional(2) - p%collisional(3)) <= 1e-12_c_double * abs(p%collisional(2)), &
             "a symmetric collisional stress")
  call check(p%kinetic(3) + p%collisional(3) < 0 .and. kinetic_yx + p%collisional(3) < 0, "P_yx < 0")
  call check(abs(slope / GAMMA - 1) < 0.15_c_double, "the profile's slope is gamma_dot")
  raw%struct_size = int(c_sizeof(raw), c_int32_t)
  call check(gg_sim_get_shear_stress(twin, raw) == GG_OK, "the twin's stress")
  call check(same(raw%time, p%time) .and. same(raw%offset, p%offset) .and. same(raw%temperature, p%temperature) &
             .and. all(same(raw%kinetic, p%kinetic)) .and. all(same(raw%collisional, p%collisional)) .and. &
             raw%collisions == p%collisions .and. same(raw%work, p%work), "the C layer's stress, bit for bit")
  call check(gg_sim_destroy(twin) == GG_OK, "the twin destroyed")
  call sim%reset_shear_stress()
  p = sim%shear_stress()
  call check(same(p%since, p%time) .and. p%collisions == 0 .and. all(same(p%collisional, 0.0_c_double)), "a new average")

  ! set_threads: the same course on two threads as on one.
  call sim%save_file("shear.ggck")
  call other%load_file("shear.ggck")
  call other%set_threads(2)
  call sim%advance_time(0.5_c_double)
  call other%advance_time(0.5_c_double)
  call sim%velocities(v1)
  call other%velocities(v2)
  call check(all(same(v1, v2)), "two threads run the one thread's course")
  msg = ""
  call other%set_threads(0, stat=s, errmsg=msg)
  call check(s == GG_ERR_OUT_OF_RANGE .and. index(msg, "threads") > 0, "0 threads refused by name")
  call other%destroy()

  ! No shear: no shear stress; walls with shear: refused by name.
  c%shear_rate = 0
  call other%create(c)
  p = other%shear_stress(stat=s)
  call check(s == GG_ERR_INVALID_ARGUMENT, "an unsheared gas has no shear stress")
  call other%velocity_profile(0, u, stat=s)
  call check(s == GG_ERR_OUT_OF_RANGE, "0 slabs refused")
  call other%destroy()
  c%shear_rate = GAMMA
  c%boundary_y = GG_BOUNDARY_WALLS
  msg = ""
  call other%create(c, stat=s, errmsg=msg)
  call check(s == GG_ERR_INVALID_ARGUMENT .and. index(msg, "shear_rate") > 0, "shear with walls refused by name")
  ! The main program's variables are never finalized, nor its arrays freed
  ! (LeakSanitizer counts them).
  call sim%destroy()
  if (allocated(xy)) deallocate(xy)
  if (allocated(v)) deallocate(v)
  if (allocated(u)) deallocate(u)
  if (allocated(v1)) deallocate(v1)
  if (allocated(v2)) deallocate(v2)
  if (allocated(counts)) deallocate(counts)
  print '(a)', "fortran_shear: all checks passed"
contains
  !> Equal bit for bit.
  elemental logical function same(a, b)
    real(c_double), intent(in) :: a, b
    same = transfer(a, 0_c_int64_t) == transfer(b, 0_c_int64_t)
  end function

  include 'check_or_stop.inc'
end program
