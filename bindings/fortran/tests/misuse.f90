! SPDX-License-Identifier: GPL-3.0-or-later
! What a careless Fortran host does to its handles (issue 25, item 5), and
! what it gets: `a = a`, a raw gg_sim_destroy followed by the finalizer, a
! view used after its owner destroyed the simulation, `sim = make()` from a
! function, assignment moving ownership, the same for measurements, and a
! stop request from a raw observer. Each case runs in its own procedure, so
! that the finalizers run at its end (the main program's variables are not
! finalized); run it under valgrind or ASan to see that nothing is freed
! twice, read after it is freed, or leaked.
module misuse_cases
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  integer :: failures = 0
contains
  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      print '(2a)', 'FAILED: ', what
      failures = failures + 1
    end if
  end subroutine

  function small() result(c)
    type(gg_config) :: c
    c = gg_default_config()
    c%n_particles = 64
  end function

  function make() result(s)
    type(gg_simulation) :: s
    call s%create(small())
  end function

  subroutine self_assignment()
    type(gg_simulation) :: a
    integer :: stat
    call a%create(small())
    a = a
    call check(a%owns() .and. a%alive(), "a = a keeps a's simulation and its ownership")
    call a%advance_time(0.01_c_double, stat=stat)
    call check(stat == GG_OK, "a = a: the simulation still runs")
  end subroutine

  subroutine raw_destroy_then_finalizer()
    type(gg_simulation) :: s
    type(gg_stats) :: st
    integer :: stat
    character(len=200) :: msg
    call s%create(small())
    call check(gg_sim_destroy(s%handle) == GG_OK, "raw destroy")
    call check(.not. s%alive(), "the variable knows its handle was destroyed through the C layer")
    msg = ""
    st = s%stats(stat=stat, errmsg=msg)
    call check(stat == GG_ERR_NULL_POINTER .and. index(msg, "destroyed") > 0, &
               "a call after the raw destroy is refused: " // trim(msg))
    ! The finalizer at the end of this procedure must not destroy it again.
  end subroutine

  subroutine view_after_owner_destroyed()
    type(gg_simulation) :: owner, v, w
    type(gg_stats) :: st
    integer :: stat
    call owner%create(small())
    v = owner%view()
    call check(owner%owns() .and. .not. v%owns() .and. v%alive(), "a view does not own")
    st = v%stats(stat=stat)
    call check(stat == GG_OK .and. st%n_particles == 64, "a view reads the live simulation")
    w = owner            ! a move: w owns now, owner is a view
    call check(w%owns() .and. .not. owner%owns(), "assignment moves the ownership")
    call w%destroy()
    call check(.not. v%alive() .and. .not. owner%alive(), "every view knows the simulation is gone")
    st = v%stats(stat=stat)
    call check(stat == GG_ERR_NULL_POINTER, "a view of a destroyed simulation reports it")
    call v%advance_time(0.1_c_double, stat=stat)
    call check(stat == GG_ERR_NULL_POINTER, "and does not advance it")
    call owner%destroy(stat=stat)
    call check(stat == GG_OK, "destroying a view of a destroyed simulation is a no-op")
  end subroutine

  subroutine from_a_function()
    type(gg_simulation) :: s
    integer :: stat
    s = make()
    call check(s%owns(), "sim = make(): the variable owns what make() created")
    call s%advance_time(0.01_c_double, stat=stat)
    call check(stat == GG_OK, "sim = make(): it runs")
    s = make()           ! the first one is destroyed, the second owned
    call check(s%owns(), "a second sim = make()")
  end subroutine

  subroutine measurements_likewise()
    type(gg_simulation) :: s
    type(gg_measurement) :: m, v, moved
    real(c_double) :: x
    integer :: stat
    call s%create(small())
    call m%create(s, gg_default_measure_def(GG_MEASURE_ENERGY))
    m = m
    v = m%view()
    call s%advance_time(0.2_c_double)
    x = v%scalar("mean", stat=stat)
    call check(stat == GG_OK .and. m%owns(), "a measurement view reads, m = m keeps it")
    moved = m
    call check(moved%owns() .and. .not. m%owns(), "assignment moves a measurement's ownership")
    call check(gg_measure_destroy(moved%handle) == GG_OK, "raw measurement destroy")
    x = m%scalar("mean", stat=stat)
    call check(stat == GG_ERR_NULL_POINTER .and. .not. v%alive(), "views of it know")
  end subroutine

  function stop_at_first_kick(user, sim, events, count) bind(c) result(r)
    type(c_ptr), value :: user, sim, events
    integer(c_int64_t), value :: count
    integer(c_int32_t) :: r
    type(gg_simulation) :: view
    view = gg_simulation_view(sim)
    call view%request_stop()
    r = GG_CONTINUE
  end function

  subroutine stop_requests()
    type(gg_simulation) :: s
    type(gg_stats) :: st
    integer(c_int64_t) :: id
    integer :: stat
    logical :: pending
    call s%create(small())
    call s%observe_kicks(stop_at_first_kick, id)
    call s%advance_time(1.0_c_double, stat=stat)
    st = s%stats()
    call check(stat == GG_STOPPED .and. st%kicks == 1, "a stop request from an observer")
    call s%remove_observer(id)
    call s%request_stop()
    call s%withdraw_stop_request(pending)
    call check(pending, "a pending request is withdrawn")
    call s%advance_time(0.1_c_double, stat=stat)
    call check(stat == GG_OK, "and does not stop the next advance")
  end subroutine
end module

program misuse
  use misuse_cases
  implicit none
  call self_assignment()
  call raw_destroy_then_finalizer()
  call view_after_owner_destroyed()
  call from_a_function()
  call measurements_likewise()
  call stop_requests()
  print '(a,i0)', 'fortran misuse test: failures ', failures
  if (failures /= 0) error stop 1
end program
