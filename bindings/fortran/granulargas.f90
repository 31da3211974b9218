! SPDX-License-Identifier: GPL-3.0-or-later
!> Fortran 2008 binding of the whole granulargas C interface
!> (include/granulargas/granulargas.h and measure.h), in two layers:
!>
!> * the C layer, module granulargas_c (granulargas_c.f90): every C function
!>   as a bind(c) interface under its C name, every C struct as a bind(c)
!>   derived type, every enum value as a named constant, the callback
!>   interfaces; this module makes all of it public again;
!> * the Fortran layer, here: gg_simulation and gg_measurement derived types
!>   with type-bound procedures and final procedures (the handle is
!>   destroyed when the owning variable goes out of scope; see the types for
!>   what assignment and views do), Fortran strings, allocatable arrays, and
!>   errors through optional `stat` and `errmsg` arguments: without `stat`,
!>   a failing call writes its message to error_unit and stops with ERROR
!>   STOP, as Fortran's intrinsic statements do.
! The Fortran layer's table of handles (handle_table.c), for module
! granulargas only (it makes these names private).
module granulargas_table
  use, intrinsic :: iso_c_binding
  implicit none
  interface
    function table_serial() bind(c, name="granulargas_fortran_serial") result(r)
      import :: c_int64_t
      integer(c_int64_t) :: r
    end function
    function table_add(handle, kind, owner) bind(c, name="granulargas_fortran_add") result(r)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: handle
      integer(c_int32_t), value :: kind
      integer(c_int64_t), value :: owner
      integer(c_int64_t) :: r
    end function
    ! Pure: they only read the table (under its lock), so that alive() and
    ! owns() are pure and may appear in any expression.
    pure function table_get(key, kind) bind(c, name="granulargas_fortran_get") result(r)
      import :: c_ptr, c_int32_t, c_int64_t
      integer(c_int64_t), value :: key
      integer(c_int32_t), value :: kind
      type(c_ptr) :: r
    end function
    pure function table_owns(key, kind, serial) bind(c, name="granulargas_fortran_owns") result(r)
      import :: c_int32_t, c_int64_t
      integer(c_int64_t), value :: key, serial
      integer(c_int32_t), value :: kind
      integer(c_int32_t) :: r
    end function
    subroutine table_give(key, kind, serial) bind(c, name="granulargas_fortran_give")
      import :: c_int32_t, c_int64_t
      integer(c_int64_t), value :: key, serial
      integer(c_int32_t), value :: kind
    end subroutine
    function table_destroy(key, kind) bind(c, name="granulargas_fortran_destroy") result(r)
      import :: c_int32_t, c_int64_t
      integer(c_int64_t), value :: key
      integer(c_int32_t), value :: kind
      integer(c_int32_t) :: r
    end function
  end interface
end module granulargas_table

module granulargas
  use, intrinsic :: iso_c_binding
  use, intrinsic :: iso_fortran_env, only: error_unit, int8
  use granulargas_c
  use granulargas_table
  implicit none
  ! Everything of granulargas_c is public here too; the procedures behind
  ! the type-bound ones, and the helpers, are not.
  private :: cstr, check_sim, check_thread, events_collision, events_detail, events_kick, events_sample
  private :: sim_view, sim_alive, sim_owns, sim_handle, sim_assign, sim_final, adopt, sim_create
  private :: table_take, handover
  private :: sim_destroy, sim_load_file, sim_load_buffer, sim_save_file, sim_save_buffer, sim_config
  private :: sim_stats, sim_last_error, sim_advance_until, sim_advance_time, sim_advance_collisions
  private :: sim_advance_events, sim_n_particles, sim_positions, sim_velocities, sim_disks
  private :: sim_set_positions, sim_set_velocities, sim_validate, sim_collision_model
  private :: sim_set_collision_model, observer_def, sim_observe_collisions, sim_observe_collision_details
  private :: sim_observe_kicks, sim_observe_samples, sim_remove_observer, sim_request_stop
  private :: sim_withdraw_stop_request, meas_view, meas_alive, meas_owns, meas_handle, meas_assign
  private :: meas_final, meas_adopt, meas_create, meas_create_detached, meas_destroy, meas_detach
  private :: meas_reset, meas_result_count, meas_result_name, meas_get, meas_scalar, meas_feed_collisions
  private :: meas_feed_kicks, meas_feed_sample, meas_set_baseline, meas_remove_baseline
  private :: KIND_SIM, KIND_MEASURE, GONE
  private :: c_strlen, table_serial, table_add, table_get, table_owns, table_give, table_destroy

  interface
    function c_strlen(s) bind(c, name="strlen") result(r)
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: r
    end function
  end interface
  integer(c_int32_t), parameter :: KIND_SIM = 1, KIND_MEASURE = 2
  character(len=*), parameter :: GONE = "does not exist: never created, destroyed, or this variable " // &
                                        "is a view of one that was destroyed"

  ! ---- the Fortran layer ------------------------------------------------------------
  public :: gg_string, gg_error_message, gg_status_message, gg_version_text, gg_events
  public :: gg_measure_scalar, gg_measure_array, gg_simulation_view, gg_check

  !> Views of an event batch (a callback's `events`, `count`) as Fortran
  !> array pointers, valid only during the callback: copy what must outlive it.
  interface gg_events
    module procedure events_collision, events_detail, events_kick, events_sample
  end interface

  !> One simulation. Created with sim%create(config) or sim%load_file(path);
  !> destroyed by sim%destroy() or when the owning variable goes out of
  !> scope. One variable owns the handle; the others that refer to it are
  !> views, which work while it lives and report GG_ERR_NULL_POINTER after
  !> (never touching freed memory):
  !>   a = a          nothing happens;
  !>   b = a          b takes a's simulation and its ownership (a move): a
  !>                  stays a view of it; b's own simulation, if any, is
  !>                  destroyed first (sim = make() from a function works so);
  !>   v = a%view()   v is a view, a still owns;
  !>   a raw gg_sim_destroy(a%handle): a and its views know it (the C
  !>                  layer's destroy goes through the table of handles),
  !>                  the finalizer does nothing more.
  !> A compiler's bitwise copy (intrinsic assignment of arrays, temporaries)
  !> is harmless too: the handle is destroyed once at most. `handle` is the
  !> raw handle for the C layer (valid while alive() is true).
  type, public :: gg_simulation
    type(c_ptr) :: handle = c_null_ptr
    integer(c_int64_t), private :: key = 0     ! entry in the table of handles (handle_table.c)
    integer(c_int64_t), private :: serial = 0  ! this variable, as owner
  contains
    procedure :: create => sim_create
    procedure :: destroy => sim_destroy
    procedure :: load_file => sim_load_file
    procedure :: load_buffer => sim_load_buffer
    procedure :: save_file => sim_save_file
    procedure :: save_buffer => sim_save_buffer
    procedure :: config => sim_config
    procedure :: stats => sim_stats
    procedure :: last_error => sim_last_error
    procedure :: advance_until => sim_advance_until
    procedure :: advance_time => sim_advance_time
    procedure :: advance_collisions => sim_advance_collisions
    procedure :: advance_events => sim_advance_events
    procedure :: n_particles => sim_n_particles
    procedure :: positions => sim_positions
    procedure :: velocities => sim_velocities
    procedure :: disks => sim_disks
    procedure :: set_positions => sim_set_positions
    procedure :: set_velocities => sim_set_velocities
    procedure :: validate => sim_validate
    procedure :: collision_model => sim_collision_model
    procedure :: set_collision_model => sim_set_collision_model
    procedure :: observe_collisions => sim_observe_collisions
    procedure :: observe_collision_details => sim_observe_collision_details
    procedure :: observe_kicks => sim_observe_kicks
    procedure :: observe_samples => sim_observe_samples
    procedure :: remove_observer => sim_remove_observer
    procedure :: request_stop => sim_request_stop
    procedure :: withdraw_stop_request => sim_withdraw_stop_request
    procedure :: view => sim_view
    procedure :: alive => sim_alive
    procedure :: owns => sim_owns
    procedure, private :: sim_assign
    generic :: assignment(=) => sim_assign
    final :: sim_final
  end type

  !> One built-in measurement, attached (create) or fed by hand
  !> (create_detached); destroyed by m%destroy() or when the owning variable
  !> goes out of scope. Assignment, views and a raw gg_measure_destroy as
  !> for gg_simulation.
  type, public :: gg_measurement
    type(c_ptr) :: handle = c_null_ptr
    integer(c_int64_t), private :: key = 0, serial = 0
  contains
    procedure :: create => meas_create
    procedure :: create_detached => meas_create_detached
    procedure :: destroy => meas_destroy
    procedure :: detach => meas_detach
    procedure :: reset => meas_reset
    procedure :: result_count => meas_result_count
    procedure :: result_name => meas_result_name
    procedure :: get => meas_get
    procedure :: scalar => meas_scalar
    procedure :: feed_collisions => meas_feed_collisions
    procedure :: feed_kicks => meas_feed_kicks
    procedure :: feed_sample => meas_feed_sample
    procedure :: set_baseline => meas_set_baseline
    procedure :: remove_baseline => meas_remove_baseline
    procedure :: view => meas_view
    procedure :: alive => meas_alive
    procedure :: owns => meas_owns
    procedure, private :: meas_assign
    generic :: assignment(=) => meas_assign
    final :: meas_final
  end type

  !> Defaults as Fortran functions (the C *_default() calls cannot fail for
  !> the sizes of this module's types).
  public :: gg_default_config, gg_default_observer_def, gg_default_measure_def
  public :: gg_default_collision_model, gg_new_stats, gg_new_fit

contains

  ! ---- strings and statuses ---------------------------------------------------------

  !> A NUL-terminated C string as a Fortran string ("" for a null pointer).
  function gg_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer :: n, k
    if (.not. c_associated(p)) then
      s = ""
      return
    end if
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: s)
    do k = 1, n
      s(k:k) = chars(k)
    end do
  end function

  !> This thread's last error message (gg_last_error()).
  function gg_error_message() result(msg)
    character(len=:), allocatable :: msg
    msg = gg_string(gg_last_error())
  end function

  !> The short description of a status code (gg_status_string()).
  function gg_status_message(status) result(msg)
    integer(c_int32_t), intent(in) :: status
    character(len=:), allocatable :: msg
    msg = gg_string(gg_status_string(status))
  end function

  !> The loaded library's "MAJOR.MINOR.PATCH".
  function gg_version_text() result(v)
    character(len=:), allocatable :: v
    v = gg_string(gg_version_string())
  end function

  function cstr(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char, len=:), allocatable :: c
    c = trim(s) // c_null_char
  end function

  !> Report a status the Fortran way: into `stat` and `errmsg` when present;
  !> otherwise a failure (anything but GG_OK and GG_STOPPED) writes
  !> "granulargas: <what>: <status string>: <message>" to error_unit and
  !> stops with ERROR STOP. `msg` is the message of the failing call.
  subroutine gg_check(status, what, msg, stat, errmsg)
    integer(c_int32_t), intent(in) :: status
    character(len=*), intent(in) :: what, msg
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    if (present(stat)) stat = int(status)
    if (status == GG_OK .or. status == GG_STOPPED) return
    if (present(errmsg)) errmsg = msg
    if (present(stat)) return
    write(error_unit, '(5a)') 'granulargas: ', what, ': ', gg_status_message(status) // ': ', msg
    error stop 1
  end subroutine

  ! Statuses of calls on a simulation carry its own message; of the others,
  ! the thread's.
  subroutine check_sim(sim, status, what, stat, errmsg)
    type(c_ptr), intent(in) :: sim
    integer(c_int32_t), intent(in) :: status
    character(len=*), intent(in) :: what
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    if (status == GG_OK .or. status == GG_STOPPED) then
      call gg_check(status, what, "", stat, errmsg)
    else if (c_associated(sim)) then
      call gg_check(status, what, gg_string(gg_sim_last_error(sim)), stat, errmsg)
    else
      call gg_check(status, what, gg_error_message(), stat, errmsg)
    end if
  end subroutine

  subroutine check_thread(status, what, stat, errmsg)
    integer(c_int32_t), intent(in) :: status
    character(len=*), intent(in) :: what
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    if (status == GG_OK .or. status == GG_STOPPED) then
      call gg_check(status, what, "", stat, errmsg)
    else
      call gg_check(status, what, gg_error_message(), stat, errmsg)
    end if
  end subroutine

  ! ---- defaults -------------------------------------------------------------------------

  !> gg_config_default(): the paper's Fig. 1 system with m = 1.
  function gg_default_config() result(c)
    type(gg_config) :: c
    call gg_check(gg_config_default(c, int(c_sizeof(c), c_int32_t)), "gg_config_default", gg_error_message())
  end function

  function gg_default_observer_def() result(d)
    type(gg_observer_def) :: d
    call gg_check(gg_observer_def_default(d, int(c_sizeof(d), c_int32_t)), "gg_observer_def_default", &
                  gg_error_message())
  end function

  !> The defaults of one kind; stat and errmsg report an unknown kind.
  function gg_default_measure_def(kind, stat, errmsg) result(d)
    integer(c_int32_t), intent(in) :: kind
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(gg_measure_def) :: d
    call check_thread(gg_measure_def_default(d, kind, int(c_sizeof(d), c_int32_t)), &
                      "gg_measure_def_default", stat, errmsg)
  end function

  function gg_default_collision_model() result(m)
    type(gg_collision_model) :: m
    call gg_check(gg_collision_model_default(m, int(c_sizeof(m), c_int32_t)), "gg_collision_model_default", &
                  gg_error_message())
  end function

  !> A gg_stats with struct_size set (gg_stats_init()).
  function gg_new_stats() result(s)
    type(gg_stats) :: s
    call gg_check(gg_stats_init(s, int(c_sizeof(s), c_int32_t)), "gg_stats_init", gg_error_message())
  end function

  !> A gg_fit with struct_size set (gg_fit_init()).
  function gg_new_fit() result(f)
    type(gg_fit) :: f
    call gg_check(gg_fit_init(f, int(c_sizeof(f), c_int32_t)), "gg_fit_init", gg_error_message())
  end function

  ! ---- event views ------------------------------------------------------------------------

  subroutine events_collision(events, count, array)
    type(c_ptr), intent(in) :: events
    integer(c_int64_t), intent(in) :: count
    type(gg_collision_event), pointer, intent(out) :: array(:)
    call c_f_pointer(events, array, [count])
  end subroutine

  subroutine events_detail(events, count, array)
    type(c_ptr), intent(in) :: events
    integer(c_int64_t), intent(in) :: count
    type(gg_collision_detail), pointer, intent(out) :: array(:)
    call c_f_pointer(events, array, [count])
  end subroutine

  subroutine events_kick(events, count, array)
    type(c_ptr), intent(in) :: events
    integer(c_int64_t), intent(in) :: count
    type(gg_kick_event), pointer, intent(out) :: array(:)
    call c_f_pointer(events, array, [count])
  end subroutine

  subroutine events_sample(events, count, array)
    type(c_ptr), intent(in) :: events
    integer(c_int64_t), intent(in) :: count
    type(gg_sample_event), pointer, intent(out) :: array(:)
    call c_f_pointer(events, array, [count])
  end subroutine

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

  function observer_def(user_data, batch_size, sample_interval, sample_start) result(d)
    type(c_ptr), intent(in), optional :: user_data
    integer(c_int64_t), intent(in), optional :: batch_size
    real(c_double), intent(in), optional :: sample_interval, sample_start
    type(gg_observer_def) :: d
    d = gg_default_observer_def()
    if (present(user_data)) d%user_data = user_data
    if (present(batch_size)) d%batch_size = batch_size
    if (present(sample_interval)) d%sample_interval = sample_interval
    if (present(sample_start)) d%sample_start = sample_start
  end function

  !> Register a collision observer: callback is a bind(c) function with the
  !> interface gg_collision_callback; user_data (default c_null_ptr) is
  !> passed back to it; batch_size events per call (default 1).
  subroutine sim_observe_collisions(self, callback, id, user_data, batch_size, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    procedure(gg_collision_callback) :: callback
    integer(c_int64_t), intent(out) :: id
    type(c_ptr), intent(in), optional :: user_data
    integer(c_int64_t), intent(in), optional :: batch_size
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_observe_collisions", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_observe_collisions(h, &
                   observer_def(user_data, batch_size), c_funloc(callback), id), &
                   "gg_sim_observe_collisions", stat, errmsg)
  end subroutine

  !> As observe_collisions, with gg_collision_detail records.
  subroutine sim_observe_collision_details(self, callback, id, user_data, batch_size, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    procedure(gg_collision_detail_callback) :: callback
    integer(c_int64_t), intent(out) :: id
    type(c_ptr), intent(in), optional :: user_data
    integer(c_int64_t), intent(in), optional :: batch_size
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_observe_collision_details", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_observe_collision_details(h, &
                   observer_def(user_data, batch_size), c_funloc(callback), id), &
                   "gg_sim_observe_collision_details", stat, errmsg)
  end subroutine

  subroutine sim_observe_kicks(self, callback, id, user_data, batch_size, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    procedure(gg_kick_callback) :: callback
    integer(c_int64_t), intent(out) :: id
    type(c_ptr), intent(in), optional :: user_data
    integer(c_int64_t), intent(in), optional :: batch_size
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_observe_kicks", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_observe_kicks(h, &
                   observer_def(user_data, batch_size), c_funloc(callback), id), &
                   "gg_sim_observe_kicks", stat, errmsg)
  end subroutine

  !> Samples every `interval` from `start` (default: now).
  subroutine sim_observe_samples(self, callback, interval, id, user_data, start, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    procedure(gg_sample_callback) :: callback
    real(c_double), intent(in) :: interval
    integer(c_int64_t), intent(out) :: id
    type(c_ptr), intent(in), optional :: user_data
    real(c_double), intent(in), optional :: start
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_observe_samples", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_observe_samples(h, &
                   observer_def(user_data, sample_interval=interval, sample_start=start), &
                   c_funloc(callback), id), "gg_sim_observe_samples", stat, errmsg)
  end subroutine

  subroutine sim_remove_observer(self, id, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer(c_int64_t), intent(in) :: id
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_remove_observer", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_remove_observer(h, id), "gg_sim_remove_observer", stat, errmsg)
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

end module granulargas
