! SPDX-License-Identifier: GPL-3.0-or-later
! gg_simulation as a handle: views, ownership through the table of handles,
! assignment (a move), finalization, creation, destruction and checkpoints.
! Included by granulargas.f90 in module granulargas (after its `contains`).

  ! ---- gg_simulation ----------------------------------------------------------------------

  !> A view of a raw handle that does not own it: for the `sim` argument of
  !> a callback, to read the state with the type-bound procedures. It is as
  !> safe as the raw handle (the table does not know it).
  function gg_simulation_view(handle) result(sim)
    type(c_ptr), intent(in) :: handle
    type(gg_simulation) :: sim
    sim%handle = handle
  end function

  !> A view of this variable's simulation: it works while the simulation
  !> lives and reports GG_ERR_NULL_POINTER after; it never destroys it.
  function sim_view(self) result(v)
    class(gg_simulation), intent(in) :: self
    type(gg_simulation) :: v
    v%handle = self%handle
    v%key = self%key
  end function

  !> Whether the simulation exists (created and not destroyed).
  pure logical function sim_alive(self)
    class(gg_simulation), intent(in) :: self
    if (self%key == 0) then
      sim_alive = c_associated(self%handle)
    else
      sim_alive = c_associated(table_get(self%key, KIND_SIM))
    end if
  end function

  !> Whether this variable owns the simulation (destroys it at its end).
  pure logical function sim_owns(self)
    class(gg_simulation), intent(in) :: self
    sim_owns = .false.
    if (self%key /= 0) sim_owns = table_owns(self%key, KIND_SIM, self%serial) /= 0
  end function

  ! The live handle, or c_null_ptr after reporting GG_ERR_NULL_POINTER.
  function sim_handle(self, what, stat, errmsg) result(h)
    class(gg_simulation), intent(in) :: self
    character(len=*), intent(in) :: what
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = self%handle
    if (self%key /= 0) h = table_get(self%key, KIND_SIM)
    if (.not. c_associated(h)) call gg_check(GG_ERR_NULL_POINTER, what, "the simulation " // GONE, stat, errmsg)
  end function

  ! b = a: see the type's comment.
  subroutine sim_assign(self, other)
    class(gg_simulation), intent(inout) :: self
    class(gg_simulation), intent(in) :: other
    logical :: take
    if (self%key == other%key .and. self%serial == other%serial .and. &
        (c_associated(self%handle, other%handle) .or. .not. c_associated(other%handle))) return
    take = sim_owns(other)
    if (self%key /= other%key .or. self%key == 0) then
      call sim_destroy(self)
    else
      if (sim_owns(self)) take = .true.
    end if
    self%handle = other%handle
    self%key = other%key
    self%serial = handover(self%key, KIND_SIM, take)
  end subroutine

  subroutine sim_final(self)
    type(gg_simulation), intent(inout) :: self
    integer :: st
    call sim_destroy(self, stat=st)
  end subroutine

  ! Makes this variable the owner of a new handle (after a successful call).
  subroutine adopt(self, handle, status, what, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    type(c_ptr), intent(in) :: handle
    integer(c_int32_t), intent(in) :: status
    character(len=*), intent(in) :: what
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int64_t) :: key, serial
    call check_thread(status, what, stat, errmsg)
    if (status /= GG_OK) return
    call sim_destroy(self)
    call table_take(handle, KIND_SIM, what, key, serial, stat, errmsg)
    if (key == 0) return
    self%handle = handle
    self%key = key
    self%serial = serial
  end subroutine

  ! Enters a new handle in the table for a variable that will own it: its
  ! key and serial; or key 0, the handle destroyed, GG_ERR_OUT_OF_MEMORY
  ! reported, when the table cannot grow.
  subroutine table_take(h, kind, what, key, serial, stat, errmsg)
    type(c_ptr), intent(in) :: h
    integer(c_int32_t), intent(in) :: kind
    character(len=*), intent(in) :: what
    integer(c_int64_t), intent(out) :: key, serial
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int32_t) :: st
    serial = table_serial()
    key = table_add(h, kind, serial)
    if (key /= 0) return
    if (kind == KIND_SIM) then
      st = gg_sim_destroy(h)
    else
      st = gg_measure_destroy(h)
    end if
    call gg_check(GG_ERR_OUT_OF_MEMORY, what, "no memory for the table of handles", stat, errmsg)
  end subroutine

  ! The serial of a variable that now refers to the handle of `key`: a new
  ! one that owns it if `take`, else 0 (a view).
  function handover(key, kind, take) result(serial)
    integer(c_int64_t), intent(in) :: key
    integer(c_int32_t), intent(in) :: kind
    logical, intent(in) :: take
    integer(c_int64_t) :: serial
    serial = 0
    if (.not. take) return
    serial = table_serial()
    call table_give(key, kind, serial)
  end function

  !> Create from a configuration (default: gg_default_config()). A handle
  !> the variable held before is destroyed once the new one exists.
  subroutine sim_create(self, config, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    type(gg_config), intent(in), optional :: config
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(gg_config) :: c
    type(c_ptr) :: h
    integer(c_int32_t) :: status
    if (present(config)) then
      c = config
    else
      c = gg_default_config()
    end if
    status = gg_sim_create(c, h)
    call adopt(self, h, status, "gg_sim_create", stat, errmsg)
  end subroutine

  !> Destroy the simulation if this variable owns it; a view just forgets it.
  subroutine sim_destroy(self, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int32_t) :: status
    type(c_ptr) :: h
    status = GG_OK
    h = c_null_ptr
    if (sim_owns(self)) then
      h = table_get(self%key, KIND_SIM)
      status = table_destroy(self%key, KIND_SIM)
    end if
    call check_sim(h, status, "gg_sim_destroy", stat, errmsg)
    if (status /= GG_OK) return
    self%handle = c_null_ptr
    self%key = 0
    self%serial = 0
  end subroutine

  !> Replace this variable's simulation by one loaded from a checkpoint file.
  subroutine sim_load_file(self, path, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    character(len=*), intent(in) :: path
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    integer(c_int32_t) :: status
    status = gg_sim_create_from_file(cstr(path), h)
    call adopt(self, h, status, "gg_sim_create_from_file", stat, errmsg)
  end subroutine

  !> Replace this variable's simulation by one loaded from checkpoint bytes.
  subroutine sim_load_buffer(self, bytes, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer(int8), intent(in), target :: bytes(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    integer(c_int32_t) :: status
    integer(int8), target :: none(1)
    if (size(bytes) > 0) then
      status = gg_sim_create_from_buffer(c_loc(bytes), int(size(bytes), c_int64_t), h)
    else
      status = gg_sim_create_from_buffer(c_loc(none), 0_c_int64_t, h)
    end if
    call adopt(self, h, status, "gg_sim_create_from_buffer", stat, errmsg)
  end subroutine

  subroutine sim_save_file(self, path, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    character(len=*), intent(in) :: path
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_save_file", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_save_file(h, cstr(path)), "gg_sim_save_file", stat, errmsg)
  end subroutine

  !> The checkpoint as bytes (allocated to its size).
  subroutine sim_save_buffer(self, bytes, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    integer(int8), allocatable, target, intent(out) :: bytes(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int64_t), target :: n, written
    integer(c_int32_t) :: status
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_save_buffer", stat, errmsg)
    if (.not. c_associated(h)) return
    n = 0
    status = gg_sim_checkpoint_size(h, n)
    if (status == GG_OK) then
      allocate(bytes(n))
      status = gg_sim_save_buffer(h, c_loc(bytes), n, c_loc(written))
    end if
    call check_sim(h, status, "gg_sim_save_buffer", stat, errmsg)
  end subroutine
