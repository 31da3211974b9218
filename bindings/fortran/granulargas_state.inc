! SPDX-License-Identifier: GPL-3.0-or-later
! gg_simulation's state: configuration, counters, the advance calls, positions
! and velocities, validation, the collision model, stop requests.
! Included by granulargas.f90 in module granulargas (after its `contains`).

  !> The effective configuration.
  function sim_config(self, stat, errmsg) result(c)
    class(gg_simulation), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(gg_config) :: c
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_get_config", stat, errmsg)
    if (.not. c_associated(h)) return
    c%struct_size = int(c_sizeof(c), c_int32_t)
    call check_sim(h, gg_sim_get_config(h, c), "gg_sim_get_config", stat, errmsg)
  end function

  !> Counters and energies.
  function sim_stats(self, stat, errmsg) result(s)
    class(gg_simulation), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(gg_stats) :: s
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_get_stats", stat, errmsg)
    if (.not. c_associated(h)) return
    s%struct_size = int(c_sizeof(s), c_int32_t)
    call check_sim(h, gg_sim_get_stats(h, s), "gg_sim_get_stats", stat, errmsg)
  end function

  !> Message of the last failing call on this handle.
  function sim_last_error(self) result(msg)
    class(gg_simulation), intent(in) :: self
    character(len=:), allocatable :: msg
    type(c_ptr) :: h
    h = self%handle
    if (self%key /= 0) h = table_get(self%key, KIND_SIM)
    msg = "the simulation " // GONE
    if (c_associated(h)) msg = gg_string(gg_sim_last_error(h))
  end function

  !> The advance calls. GG_STOPPED (an observer asked to stop) is not an
  !> error: it comes back in `stat` when present and is silent otherwise.
  subroutine sim_advance_until(self, t_end, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    real(c_double), intent(in) :: t_end
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_advance_until", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_advance_until(h, t_end), "gg_sim_advance_until", stat, errmsg)
  end subroutine

  subroutine sim_advance_time(self, duration, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    real(c_double), intent(in) :: duration
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_advance_time", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_advance_time(h, duration), "gg_sim_advance_time", stat, errmsg)
  end subroutine

  subroutine sim_advance_collisions(self, count, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer(c_int64_t), intent(in) :: count
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_advance_collisions", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_advance_collisions(h, count), "gg_sim_advance_collisions", &
                   stat, errmsg)
  end subroutine

  subroutine sim_advance_events(self, count, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer(c_int64_t), intent(in) :: count
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_advance_events", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_advance_events(h, count), "gg_sim_advance_events", stat, errmsg)
  end subroutine

  function sim_n_particles(self) result(n)
    class(gg_simulation), intent(in) :: self
    integer(c_int64_t) :: n
    type(gg_stats) :: s
    s = sim_stats(self)
    n = s%n_particles
  end function

  !> Positions as a 2 x N array (x, y per disk), wrapped into [0, L).
  subroutine sim_positions(self, xy, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    real(c_double), allocatable, intent(out) :: xy(:, :)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int64_t) :: n
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_get_positions", stat, errmsg)
    if (.not. c_associated(h)) return
    n = sim_n_particles(self)
    allocate(xy(2, n))
    call check_sim(h, gg_sim_get_positions(h, xy, 2 * n), "gg_sim_get_positions", stat, errmsg)
  end subroutine

  !> Velocities as a 2 x N array; frame GG_FRAME_LAB (default) or GG_FRAME_COM.
  subroutine sim_velocities(self, v, frame, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    real(c_double), allocatable, intent(out) :: v(:, :)
    integer(c_int32_t), intent(in), optional :: frame
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int64_t) :: n
    integer(c_int32_t) :: f
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_get_velocities", stat, errmsg)
    if (.not. c_associated(h)) return
    f = GG_FRAME_LAB
    if (present(frame)) f = frame
    n = sim_n_particles(self)
    allocate(v(2, n))
    call check_sim(h, gg_sim_get_velocities(h, f, v, 2 * n), "gg_sim_get_velocities", &
                   stat, errmsg)
  end subroutine

  !> Positions and velocities of disks first .. first + count - 1 (0-based,
  !> as in C), each 2 x count; either may be left out.
  subroutine sim_disks(self, first, count, xy, v, frame, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    integer(c_int64_t), intent(in) :: first, count
    real(c_double), allocatable, target, intent(out), optional :: xy(:, :), v(:, :)
    integer(c_int32_t), intent(in), optional :: frame
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: pxy, pv
    integer(c_int32_t) :: f
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_get_disks", stat, errmsg)
    if (.not. c_associated(h)) return
    f = GG_FRAME_LAB
    if (present(frame)) f = frame
    pxy = c_null_ptr
    pv = c_null_ptr
    if (present(xy)) then
      allocate(xy(2, max(count, 0_c_int64_t)))
      if (count > 0) pxy = c_loc(xy)
    end if
    if (present(v)) then
      allocate(v(2, max(count, 0_c_int64_t)))
      if (count > 0) pv = c_loc(v)
    end if
    call check_sim(h, gg_sim_get_disks(h, first, count, f, pxy, pv, 2 * count), &
                   "gg_sim_get_disks", stat, errmsg)
  end subroutine

  !> Replace all positions (2 x N, each in [0, L)).
  subroutine sim_set_positions(self, xy, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    real(c_double), intent(in) :: xy(:, :)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_set_positions", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_set_positions(h, xy, int(size(xy), c_int64_t)), &
                   "gg_sim_set_positions", stat, errmsg)
  end subroutine

  !> Replace all velocities (2 x N).
  subroutine sim_set_velocities(self, v, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    real(c_double), intent(in) :: v(:, :)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_set_velocities", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_set_velocities(h, v, int(size(v), c_int64_t)), &
                   "gg_sim_set_velocities", stat, errmsg)
  end subroutine

  !> Check the state; worst_overlap receives the largest 1 - d / sigma.
  subroutine sim_validate(self, worst_overlap, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    real(c_double), intent(out), optional :: worst_overlap
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    real(c_double) :: w
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_validate", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_validate(h, w), "gg_sim_validate", stat, errmsg)
    if (present(worst_overlap)) worst_overlap = w
  end subroutine

  function sim_collision_model(self, stat, errmsg) result(m)
    class(gg_simulation), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(gg_collision_model) :: m
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_get_collision_model", stat, errmsg)
    if (.not. c_associated(h)) return
    m%struct_size = int(c_sizeof(m), c_int32_t)
    call check_sim(h, gg_sim_get_collision_model(h, m), "gg_sim_get_collision_model", &
                   stat, errmsg)
  end function

  subroutine sim_set_collision_model(self, model, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    type(gg_collision_model), intent(in) :: model
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_set_collision_model", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_set_collision_model(h, model), "gg_sim_set_collision_model", &
                   stat, errmsg)
  end subroutine


  !> Ask the advance running on this simulation (in another thread, or in
  !> a signal handler through the C layer's gg_sim_request_stop) to stop
  !> before its next event: it returns with stat = GG_STOPPED. Made while no
  !> advance runs, it stops the next one before its first event.
  subroutine sim_request_stop(self, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_request_stop", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_thread(gg_sim_request_stop(h), "gg_sim_request_stop", stat, errmsg)
  end subroutine

  !> Withdraw a stop request no advance has taken yet; pending tells
  !> whether there was one.
  subroutine sim_withdraw_stop_request(self, pending, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    logical, intent(out), optional :: pending
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    integer(c_int32_t), target :: p
    p = 0
    if (present(pending)) pending = .false.
    h = sim_handle(self, "gg_sim_withdraw_stop_request", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_thread(gg_sim_withdraw_stop_request(h, c_loc(p)), "gg_sim_withdraw_stop_request", stat, errmsg)
    if (present(pending)) pending = p /= 0
  end subroutine
