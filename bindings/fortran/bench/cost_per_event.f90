! SPDX-License-Identifier: GPL-3.0-or-later
! Cost per collision event of a Fortran observer (not a test): the paper's
! Fig. 1 regime (N = 1024, m = 2), after a transient of 2 time units, run
! for a fixed number of collisions bare and with an observer that sums
! energy_dissipated, delivered per event (batch 1) and in batches of 64 and
! 1024. Process CPU time (cpu_time), cases interleaved in each repeat, same
! seed, so every case sees the same events. cost_per_event.c is the same
! program in C. Prints, per case, the median and the minimum ns per
! collision and the median extra over the bare run.
! With BATCH, only that case (0 = bare) is run, REPEATS times: for
! valgrind --tool=callgrind, whose instruction counts are steadier than
! time on a shared machine.
! Usage: gg_fortran_bench_observer [COLLISIONS [REPEATS [BATCH]]]   (50000 5)
module bench_observer
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
contains
  function summing(user, sim, events, count) bind(c) result(r)
    type(c_ptr), value :: user, sim, events
    integer(c_int64_t), value :: count
    integer(c_int32_t) :: r
    real(c_double), pointer :: total
    type(gg_collision_event), pointer :: ev(:)
    integer(c_int64_t) :: k
    call c_f_pointer(user, total)
    call gg_events(events, count, ev)
    do k = 1, count
      total = total + ev(k)%energy_dissipated
    end do
    r = GG_CONTINUE
  end function
end module

program cost_per_event
  use, intrinsic :: iso_c_binding
  use granulargas
  use bench_observer
  implicit none
  integer, parameter :: ncases = 4
  integer(c_int64_t), parameter :: batch(ncases) = [0_c_int64_t, 1_c_int64_t, 64_c_int64_t, 1024_c_int64_t]
  integer(c_int64_t) :: collisions = 50000, only = -1
  integer :: repeats = 5, r, k
  real(c_double), allocatable :: ns(:, :)
  real(c_double) :: base
  character(len=32) :: arg
  if (command_argument_count() >= 1) then
    call get_command_argument(1, arg)
    read(arg, *) collisions
  end if
  if (command_argument_count() >= 2) then
    call get_command_argument(2, arg)
    read(arg, *) repeats
  end if
  if (command_argument_count() >= 3) then
    call get_command_argument(3, arg)
    read(arg, *) only
    do r = 1, repeats
      print '(a,i0,a,f12.2)', 'fortran batch ', only, ' ns/collision ', run(only)
    end do
    stop
  end if
  allocate(ns(repeats, ncases))
  do r = 1, repeats
    do k = 1, ncases
      ns(r, k) = run(batch(k))
    end do
  end do
  base = median(ns(:, 1))
  print '(a)', 'language'//achar(9)//'batch'//achar(9)//'ns_per_collision_median'//achar(9)//'min' &
        //achar(9)//'extra_over_bare_ns'
  do k = 1, ncases
    print '(a,a,i0,3(a,f9.2))', 'fortran', achar(9), batch(k), achar(9), median(ns(:, k)), achar(9), &
          minval(ns(:, k)), achar(9), median(ns(:, k)) - base
  end do
contains
  function run(b) result(nsper)
    integer(c_int64_t), intent(in) :: b
    real(c_double) :: nsper
    type(gg_simulation) :: sim
    type(gg_config) :: cfg
    real(c_double), target :: total
    integer(c_int64_t) :: id
    real(c_double) :: t0, t1
    cfg = gg_default_config()
    cfg%mass = 2
    call sim%create(cfg)
    call sim%advance_time(2.0_c_double)
    total = 0
    if (b > 0) call sim%observe_collisions(summing, id, user_data=c_loc(total), batch_size=b)
    call cpu_time(t0)
    call sim%advance_collisions(collisions)
    call cpu_time(t1)
    nsper = 1e9_c_double * (t1 - t0) / real(collisions, c_double)
    if (b > 0 .and. .not. total > 0) error stop 'nothing observed'
  end function
  function median(x) result(m)
    real(c_double), intent(in) :: x(:)
    real(c_double) :: m, y(size(x)), t
    integer :: i, j
    y = x
    do i = 2, size(y)
      t = y(i)
      j = i - 1
      do while (j >= 1)
        if (y(j) <= t) exit
        y(j + 1) = y(j)
        j = j - 1
      end do
      y(j + 1) = t
    end do
    m = 0.5_c_double * (y((size(y) + 1) / 2) + y(size(y) / 2 + 1))
  end function
end program
