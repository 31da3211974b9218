! SPDX-License-Identifier: GPL-3.0-or-later
! gg_measurement (attached and detached built-in measurements) and the
! helpers on raw measure handles.
! Included by granulargas.f90 in module granulargas (after its `contains`).

  ! ---- gg_measurement ------------------------------------------------------------------

  !> A view of this variable's measurement (as gg_simulation's view()).
  function meas_view(self) result(v)
    class(gg_measurement), intent(in) :: self
    type(gg_measurement) :: v
    v%handle = self%handle
    v%key = self%key
  end function

  !> Whether the measurement exists (created and not destroyed).
  pure logical function meas_alive(self)
    class(gg_measurement), intent(in) :: self
    meas_alive = .false.
    if (self%key /= 0) meas_alive = c_associated(table_get(self%key, KIND_MEASURE))
  end function

  !> Whether this variable owns the measurement.
  pure logical function meas_owns(self)
    class(gg_measurement), intent(in) :: self
    meas_owns = .false.
    if (self%key /= 0) meas_owns = table_owns(self%key, KIND_MEASURE, self%serial) /= 0
  end function

  ! The live handle, or c_null_ptr after reporting GG_ERR_NULL_POINTER.
  function meas_handle(self, what, stat, errmsg) result(h)
    class(gg_measurement), intent(in) :: self
    character(len=*), intent(in) :: what
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = c_null_ptr
    if (self%key /= 0) h = table_get(self%key, KIND_MEASURE)
    if (.not. c_associated(h)) call gg_check(GG_ERR_NULL_POINTER, what, "the measurement " // GONE, stat, errmsg)
  end function

  subroutine meas_assign(self, other)
    class(gg_measurement), intent(inout) :: self
    class(gg_measurement), intent(in) :: other
    logical :: take
    if (self%key == other%key .and. self%serial == other%serial) return
    take = meas_owns(other)
    if (self%key /= other%key .or. self%key == 0) then
      call meas_destroy(self)
    else
      if (meas_owns(self)) take = .true.
    end if
    self%handle = other%handle
    self%key = other%key
    self%serial = handover(self%key, KIND_MEASURE, take)
  end subroutine

  subroutine meas_final(self)
    type(gg_measurement), intent(inout) :: self
    integer :: st
    call meas_destroy(self, stat=st)
  end subroutine

  ! Makes this variable the owner of a new measurement handle.
  subroutine meas_adopt(self, h, status, what, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    type(c_ptr), intent(in) :: h
    integer(c_int32_t), intent(in) :: status
    character(len=*), intent(in) :: what
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int64_t) :: key, serial
    call check_thread(status, what, stat, errmsg)
    if (status /= GG_OK) return
    call meas_destroy(self)
    call table_take(h, KIND_MEASURE, what, key, serial, stat, errmsg)
    if (key == 0) return
    self%handle = h
    self%key = key
    self%serial = serial
  end subroutine

  !> Attach a measurement to a simulation: def (from
  !> gg_default_measure_def(kind), fields changed as wanted).
  subroutine meas_create(self, sim, def, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    class(gg_simulation), intent(inout) :: sim
    type(gg_measure_def), intent(in) :: def
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h, s
    s = sim_handle(sim, "gg_measure_create", stat, errmsg)
    if (.not. c_associated(s)) return
    h = c_null_ptr
    call meas_adopt(self, h, gg_measure_create(s, def, h), "gg_measure_create", stat, errmsg)
  end subroutine

  !> A measurement fed by hand (feed_collisions, feed_kicks, feed_sample).
  subroutine meas_create_detached(self, config, def, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    type(gg_config), intent(in) :: config
    type(gg_measure_def), intent(in) :: def
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = c_null_ptr
    call meas_adopt(self, h, gg_measure_create_detached(config, def, h), "gg_measure_create_detached", &
                    stat, errmsg)
  end subroutine

  !> Destroy the measurement if this variable owns it; a view forgets it.
  subroutine meas_destroy(self, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int32_t) :: status
    status = GG_OK
    if (meas_owns(self)) status = table_destroy(self%key, KIND_MEASURE)
    call check_thread(status, "gg_measure_destroy", stat, errmsg)
    if (status /= GG_OK) return
    self%handle = c_null_ptr
    self%key = 0
    self%serial = 0
  end subroutine

  subroutine meas_detach(self, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = meas_handle(self, "gg_measure_detach", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_thread(gg_measure_detach(h), "gg_measure_detach", stat, errmsg)
  end subroutine

  subroutine meas_reset(self, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = meas_handle(self, "gg_measure_reset", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_thread(gg_measure_reset(h), "gg_measure_reset", stat, errmsg)
  end subroutine

  function meas_result_count(self, stat, errmsg) result(n)
    class(gg_measurement), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int64_t) :: n
    type(c_ptr) :: h
    h = meas_handle(self, "gg_measure_result_count", stat, errmsg)
    if (.not. c_associated(h)) return
    n = 0
    call check_thread(gg_measure_result_count(h, n), "gg_measure_result_count", stat, errmsg)
  end function

  !> Name of result `index` (0-based, as in C).
  function meas_result_name(self, index, stat, errmsg) result(name)
    class(gg_measurement), intent(in) :: self
    integer(c_int64_t), intent(in) :: index
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    character(len=:), allocatable :: name
    type(c_ptr) :: p
    type(c_ptr) :: h
    h = meas_handle(self, "gg_measure_get_result_name", stat, errmsg)
    if (.not. c_associated(h)) return
    p = c_null_ptr
    call check_thread(gg_measure_get_result_name(h, index, p), "gg_measure_get_result_name", &
                      stat, errmsg)
    name = gg_string(p)
  end function

  !> A result array by name, allocated to its length.
  subroutine meas_get(self, name, values, stat, errmsg)
    class(gg_measurement), intent(in) :: self
    character(len=*), intent(in) :: name
    real(c_double), allocatable, intent(out) :: values(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = meas_handle(self, "gg_measure_get", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_thread(gg_measure_array(h, name, values), "gg_measure_get(" // trim(name) // ")", &
                      stat, errmsg)
    if (.not. allocated(values)) allocate(values(0))
  end subroutine

  !> A scalar result by name.
  function meas_scalar(self, name, stat, errmsg) result(value)
    class(gg_measurement), intent(in) :: self
    character(len=*), intent(in) :: name
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    real(c_double) :: value
    type(c_ptr) :: h
    h = meas_handle(self, "gg_measure_get_scalar", stat, errmsg)
    if (.not. c_associated(h)) return
    value = 0
    call check_thread(gg_measure_get_scalar(h, cstr(name), value), &
                      "gg_measure_get_scalar(" // trim(name) // ")", stat, errmsg)
  end function

  subroutine meas_feed_collisions(self, events, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    type(gg_collision_event), intent(in) :: events(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = meas_handle(self, "gg_measure_feed_collisions", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_thread(gg_measure_feed_collisions(h, events, int(size(events), c_int64_t)), &
                      "gg_measure_feed_collisions", stat, errmsg)
  end subroutine

  subroutine meas_feed_kicks(self, events, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    type(gg_kick_event), intent(in) :: events(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = meas_handle(self, "gg_measure_feed_kicks", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_thread(gg_measure_feed_kicks(h, events, int(size(events), c_int64_t)), &
                      "gg_measure_feed_kicks", stat, errmsg)
  end subroutine

  !> One sample: positions and velocities 2 x N (same shape).
  subroutine meas_feed_sample(self, time, positions, velocities, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    real(c_double), intent(in) :: time
    real(c_double), intent(in) :: positions(:, :), velocities(:, :)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int32_t) :: status
    type(c_ptr) :: h
    h = meas_handle(self, "gg_measure_feed_sample", stat, errmsg)
    if (.not. c_associated(h)) return
    if (size(positions) /= size(velocities)) then
      status = GG_ERR_ARRAY_LENGTH
      call gg_check(status, "gg_measure_feed_sample", "positions and velocities differ in size", stat, errmsg)
      return
    end if
    call check_thread(gg_measure_feed_sample(h, time, positions, velocities, &
                      int(size(positions), c_int64_t)), "gg_measure_feed_sample", stat, errmsg)
  end subroutine

  subroutine meas_set_baseline(self, baseline, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    class(gg_measurement), intent(in) :: baseline
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h, b
    h = meas_handle(self, "gg_measure_set_baseline", stat, errmsg)
    if (.not. c_associated(h)) return
    b = meas_handle(baseline, "gg_measure_set_baseline", stat, errmsg)
    if (.not. c_associated(b)) return
    call check_thread(gg_measure_set_baseline(h, b), "gg_measure_set_baseline", &
                      stat, errmsg)
  end subroutine

  subroutine meas_remove_baseline(self, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = meas_handle(self, "gg_measure_set_baseline", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_thread(gg_measure_set_baseline(h, c_null_ptr), "gg_measure_set_baseline", stat, errmsg)
  end subroutine

  ! ---- helpers on raw handles (kept from the first version of this module) -----------------

  !> A scalar result by name on a raw handle; returns the status.
  function gg_measure_scalar(measure, name, value) result(status)
    type(c_ptr), intent(in) :: measure
    character(len=*), intent(in) :: name
    real(c_double), intent(out) :: value
    integer(c_int32_t) :: status
    status = gg_measure_get_scalar(measure, cstr(name), value)
  end function

  !> A result array by name on a raw handle, allocated to its length;
  !> returns the status.
  function gg_measure_array(measure, name, values) result(status)
    type(c_ptr), intent(in) :: measure
    character(len=*), intent(in) :: name
    real(c_double), allocatable, target, intent(out) :: values(:)
    integer(c_int32_t) :: status
    integer(c_int64_t) :: n, capacity
    n = 0
    status = gg_measure_get(measure, cstr(name), c_null_ptr, 0_c_int64_t, n)
    if (status /= GG_OK) return
    capacity = n
    allocate(values(max(capacity, 1_c_int64_t)))
    status = gg_measure_get(measure, cstr(name), c_loc(values), capacity, n)
    if (status /= GG_OK .or. n == 0) then
      deallocate(values)
      allocate(values(0))
    end if
  end function
