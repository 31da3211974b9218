! SPDX-License-Identifier: GPL-3.0-or-later
!> Fortran 2008 binding of the whole granulargas C interface
!> (include/granulargas/granulargas.h and measure.h), in two layers:
!>
!> * the C layer: every C function as a bind(c) interface under its C name,
!>   every C struct as a bind(c) derived type field for field, every enum
!>   value as a named constant, and abstract interfaces for the four
!>   observer callbacks (bind(c) procedures taking a type(c_ptr) user-data
!>   argument). Handles are type(c_ptr). Arguments C allows to be NULL are
!>   type(c_ptr), value (pass c_null_ptr or c_loc(x)).
!> * the Fortran layer: gg_simulation and gg_measurement derived types with
!>   type-bound procedures and final procedures (the handle is destroyed
!>   when the variable goes out of scope), Fortran strings, allocatable
!>   arrays, and errors through optional `stat` and `errmsg` arguments:
!>   without `stat`, a failing call writes its message to error_unit and
!>   stops with ERROR STOP, as Fortran's intrinsic statements do.
!>
!> Layouts are checked against the C compiler's sizeof/offsetof by
!> bindings/fortran/tests/layout.f90; keep the types in step with the headers.
module granulargas
  use, intrinsic :: iso_c_binding
  use, intrinsic :: iso_fortran_env, only: error_unit, int8
  implicit none
  private

  ! ---- status codes (enum gg_status_code) ---------------------------------
  integer(c_int32_t), parameter, public :: GG_OK = 0, GG_STOPPED = 1, GG_ERR_NULL_POINTER = 2, &
    GG_ERR_STRUCT_SIZE = 3, GG_ERR_NOT_FINITE = 4, GG_ERR_OUT_OF_RANGE = 5, &
    GG_ERR_INVALID_ARGUMENT = 6, GG_ERR_ARRAY_LENGTH = 7, GG_ERR_OVERLAP = 8, &
    GG_ERR_OUTSIDE_BOX = 9, GG_ERR_PLACEMENT_FAILED = 10, GG_ERR_OUT_OF_MEMORY = 11, &
    GG_ERR_IN_CALLBACK = 12, GG_ERR_NOT_FOUND = 13, GG_ERR_CALLBACK_FAILED = 14, &
    GG_ERR_INTERNAL = 15, GG_ERR_NO_EVENTS = 16, GG_ERR_COLLAPSE = 17, GG_ERR_CHECKPOINT = 18, &
    GG_ERR_IO = 19, GG_ERR_NOT_ENOUGH_DATA = 20, GG_ERR_FIT_FAILED = 21, GG_ERR_BUSY = 22
  ! ---- limits ---------------------------------------------------------------
  real(c_double), parameter, public :: GG_MAGNITUDE_LIMIT = 1e280_c_double
  real(c_double), parameter, public :: GG_MIN_SAMPLE_FRACTION = 1e-6_c_double
  real(c_double), parameter, public :: GG_MIN_KICK_PERIOD_FRACTION = 1e-7_c_double
  real(c_double), parameter, public :: GG_OVERLAP_TOLERANCE = 1e-9_c_double
  ! ---- configuration enums --------------------------------------------------
  integer(c_int32_t), parameter, public :: GG_ROTATION_ROTATE_ANYWAY = 0, GG_ROTATION_RESAMPLE = 1, &
    GG_ROTATION_SKIP = 2
  integer(c_int32_t), parameter, public :: GG_DRIVE_NONE = 0, GG_DRIVE_PERIODIC = 1, &
    GG_DRIVE_POISSON = 2
  integer(c_int32_t), parameter, public :: GG_KICK_UNIFORM = 0, GG_KICK_GAUSSIAN = 1
  integer(c_int32_t), parameter, public :: GG_COM_SUBTRACT = 0, GG_COM_FREE = 1
  integer(c_int32_t), parameter, public :: GG_INIT_RANDOM = 0, GG_INIT_SQUARE_LATTICE = 1, &
    GG_INIT_HEX_LATTICE = 2
  integer(c_int32_t), parameter, public :: GG_INIT_MAXWELL = 0, GG_INIT_AT_REST = 1
  integer(c_int32_t), parameter, public :: GG_FRAME_LAB = 0, GG_FRAME_COM = 1
  ! ---- observers --------------------------------------------------------------
  integer(c_int32_t), parameter, public :: GG_CONTINUE = 0, GG_STOP = 1
  integer(c_int32_t), parameter, public :: GG_COLLISION_REPEAT = 1, &
    GG_COLLISION_LEAVES_APPROACHING = 2, GG_COLLISION_TC_ELASTIC = 4, GG_COLLISION_ANGLE_REDRAWN = 8
  ! ---- measurements -----------------------------------------------------------
  integer(c_int32_t), parameter, public :: GG_MEASURE_ENERGY = 1, GG_MEASURE_COLLISION_RATE = 2, &
    GG_MEASURE_SNAPSHOTS = 3, GG_MEASURE_DISSIPATION_PLACES = 4, GG_MEASURE_VELOCITY = 5, &
    GG_MEASURE_CORRELATIONS = 6, GG_MEASURE_STRUCTURE = 7, GG_MEASURE_DISSIPATED_ENERGY = 8, &
    GG_MEASURE_TRACERS = 9, GG_MEASURE_REPEATS = 10, GG_MEASURE_PLACE_WINDOWS = 11
  integer(c_int32_t), parameter, public :: GG_WINDOW_HANN = 0, GG_WINDOW_RECTANGULAR = 1

  ! ---- the C structs ----------------------------------------------------------
  !> gg_config: fill with gg_config_default().
  type, bind(c), public :: gg_config
    integer(c_int32_t) :: struct_size = 0, reserved0 = 0
    integer(c_int64_t) :: n_particles = 0
    real(c_double) :: box_length = 0, diameter = 0, area_fraction = 0, mass = 0
    real(c_double) :: restitution = 0, rotation_max = 0
    integer(c_int32_t) :: rotation_policy = 0, drive = 0
    real(c_double) :: kick_period = 0, kick_amplitude = 0
    integer(c_int32_t) :: kick_distribution = 0, com_policy = 0
    integer(c_int32_t) :: init_positions = 0, init_velocities = 0
    real(c_double) :: init_kT = 0
    integer(c_int64_t) :: seed = 0  ! uint64_t in C: seeds above huge(0_c_int64_t) are negative here
    real(c_double) :: tc_time = 0
  end type

  !> gg_stats (0.2 layout, 120 bytes): prepare with gg_stats_init().
  type, bind(c), public :: gg_stats
    integer(c_int32_t) :: struct_size = 0, reserved0 = 0
    real(c_double) :: time = 0
    integer(c_int64_t) :: n_particles = 0, collisions = 0, kicks = 0, events = 0
    integer(c_int64_t) :: cell_crossings = 0, stale_events = 0
    real(c_double) :: kinetic_energy = 0, kinetic_energy_com = 0
    real(c_double) :: energy_injected = 0, energy_dissipated = 0
    real(c_double) :: initial_kinetic_energy = 0
    integer(c_int64_t) :: roundoff_contacts = 0
    integer(c_int64_t) :: repeat_collisions = 0
  end type

  !> gg_collision_model: fill with gg_collision_model_default().
  type, bind(c), public :: gg_collision_model
    integer(c_int32_t) :: struct_size = 0, reserved0 = 0
    real(c_double) :: restitution = 0, rotation_max = 0
    integer(c_int32_t) :: rotation_policy = 0, reserved1 = 0
    real(c_double) :: tc_time = 0
  end type

  !> gg_collision_event (frozen layout, delivered as arrays).
  type, bind(c), public :: gg_collision_event
    real(c_double) :: time = 0
    integer(c_int64_t) :: i = 0, j = 0
    real(c_double) :: x = 0, y = 0, normal_speed = 0, energy_dissipated = 0
  end type

  !> gg_kick_event.
  type, bind(c), public :: gg_kick_event
    real(c_double) :: time = 0
    integer(c_int64_t) :: index = 0
    real(c_double) :: energy_injected = 0
  end type

  !> gg_sample_event.
  type, bind(c), public :: gg_sample_event
    real(c_double) :: time = 0
    integer(c_int64_t) :: index = 0
  end type

  !> gg_collision_detail (frozen layout). `flags` is uint32_t in C.
  type, bind(c), public :: gg_collision_detail
    type(gg_collision_event) :: event
    real(c_double) :: vi_before(2) = 0, vj_before(2) = 0, vi_after(2) = 0, vj_after(2) = 0
    real(c_double) :: normal(2) = 0
    real(c_double) :: tangential_speed = 0, rotation_angle = 0, restitution = 0
    integer(c_int32_t) :: flags = 0, reserved0 = 0
  end type

  !> gg_observer_def: fill with gg_observer_def_default().
  type, bind(c), public :: gg_observer_def
    integer(c_int32_t) :: struct_size = 0, reserved0 = 0
    type(c_ptr) :: user_data = c_null_ptr
    integer(c_int64_t) :: batch_size = 0
    real(c_double) :: sample_interval = 0, sample_start = 0
  end type

  !> gg_measure_def: fill with gg_measure_def_default(). `particles` is
  !> c_loc of an int64 array (copied at creation) or c_null_ptr.
  type, bind(c), public :: gg_measure_def
    integer(c_int32_t) :: struct_size = 0, kind = 0
    real(c_double) :: interval = 0, start = 0, stop = 0
    integer(c_int32_t) :: frame = 0, window = 0
    integer(c_int64_t) :: bins = 0
    real(c_double) :: range_min = 0, range_max = 0, cell_size = 0
    integer(c_int64_t) :: segment_length = 0, capacity = 0, blocks = 0
    type(c_ptr) :: particles = c_null_ptr
    integer(c_int64_t) :: particle_count = 0
    real(c_double) :: fit_min = 0, fit_max = 0, fit2_min = 0, fit2_max = 0
    real(c_double) :: repeat_window = 0
  end type

  !> gg_fit: prepare with gg_fit_init().
  type, bind(c), public :: gg_fit
    integer(c_int32_t) :: struct_size = 0, n_params = 0
    real(c_double) :: params(4) = 0, errors(4) = 0
    real(c_double) :: chi2_dof = 0
    integer(c_int64_t) :: dof = 0
  end type

  ! ---- observer callbacks ---------------------------------------------------------
  !> Write observers as bind(c) functions with these interfaces and register
  !> them with c_funloc(f). `events` points at `count` records valid during
  !> the call only: view them with gg_events(events, count, array).
  !> Return GG_CONTINUE, GG_STOP, or any other value to fail the run.
  abstract interface
    function gg_collision_callback(user_data, sim, events, count) bind(c) result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: user_data, sim, events
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: r
    end function
    function gg_collision_detail_callback(user_data, sim, events, count) bind(c) result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: user_data, sim, events
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: r
    end function
    function gg_kick_callback(user_data, sim, events, count) bind(c) result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: user_data, sim, events
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: r
    end function
    !> `sample` points at one gg_sample_event; `sim` may be read with the
    !> gg_sim_get_* functions (or gg_simulation_view(sim)).
    function gg_sample_callback(user_data, sim, sample) bind(c) result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: user_data, sim, sample
      integer(c_int32_t) :: r
    end function
  end interface
  public :: gg_collision_callback, gg_collision_detail_callback, gg_kick_callback, gg_sample_callback

  ! ---- the C functions, under their C names -----------------------------------
  public :: gg_status_string, gg_last_error, gg_last_error_field, gg_version, gg_version_string
  public :: gg_config_default
  public :: gg_sim_create, gg_sim_destroy, gg_sim_last_error, gg_sim_get_config
  public :: gg_sim_advance_until, gg_sim_advance_time, gg_sim_advance_collisions
  public :: gg_sim_advance_events, gg_sim_request_stop, gg_stats_init, gg_sim_get_stats, gg_sim_get_positions
  public :: gg_sim_get_velocities, gg_sim_get_disks, gg_sim_set_positions, gg_sim_set_velocities
  public :: gg_sim_validate, gg_collision_model_default, gg_sim_get_collision_model
  public :: gg_sim_set_collision_model, gg_sim_checkpoint_size, gg_sim_save_buffer
  public :: gg_sim_create_from_buffer, gg_sim_create_from_file, gg_sim_load_buffer
  public :: gg_sim_save_file, gg_sim_load_file, gg_observer_def_default
  public :: gg_sim_observe_collisions, gg_sim_observe_collision_details, gg_sim_observe_kicks
  public :: gg_sim_observe_samples, gg_sim_remove_observer
  public :: gg_measure_def_default, gg_measure_create, gg_measure_destroy, gg_measure_detach
  public :: gg_measure_reset, gg_measure_result_count, gg_measure_result_name
  public :: gg_measure_get_result_name, gg_measure_get, gg_measure_get_scalar
  public :: gg_measure_create_detached, gg_measure_feed_collisions, gg_measure_feed_kicks
  public :: gg_measure_feed_sample, gg_measure_set_baseline, gg_fit_init
  public :: gg_fit_collision_rate, gg_fit_power_law

  interface
    function gg_status_string(status) bind(c, name="gg_status_string") result(r)
      import :: c_int32_t, c_ptr
      integer(c_int32_t), value :: status
      type(c_ptr) :: r
    end function
    function gg_last_error() bind(c, name="gg_last_error") result(r)
      import :: c_ptr
      type(c_ptr) :: r
    end function
    function gg_last_error_field() bind(c, name="gg_last_error_field") result(r)
      import :: c_ptr
      type(c_ptr) :: r
    end function
    !> uint32_t in C (the value fits an int32).
    function gg_version() bind(c, name="gg_version") result(r)
      import :: c_int32_t
      integer(c_int32_t) :: r
    end function
    function gg_version_string() bind(c, name="gg_version_string") result(r)
      import :: c_ptr
      type(c_ptr) :: r
    end function
    function gg_config_default(config, struct_size) bind(c, name="gg_config_default") result(r)
      import :: gg_config, c_int32_t
      type(gg_config), intent(inout) :: config
      integer(c_int32_t), value :: struct_size
      integer(c_int32_t) :: r
    end function
    function gg_sim_create(config, sim) bind(c, name="gg_sim_create") result(r)
      import :: gg_config, c_ptr, c_int32_t
      type(gg_config), intent(in) :: config
      type(c_ptr), intent(out) :: sim
      integer(c_int32_t) :: r
    end function
    function gg_sim_destroy(sim) bind(c, name="gg_sim_destroy") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t) :: r
    end function
    function gg_sim_last_error(sim) bind(c, name="gg_sim_last_error") result(r)
      import :: c_ptr
      type(c_ptr), value :: sim
      type(c_ptr) :: r
    end function
    function gg_sim_get_config(sim, config) bind(c, name="gg_sim_get_config") result(r)
      import :: gg_config, c_ptr, c_int32_t
      type(c_ptr), value :: sim
      type(gg_config), intent(inout) :: config
      integer(c_int32_t) :: r
    end function
    function gg_sim_advance_until(sim, t_end) bind(c, name="gg_sim_advance_until") result(r)
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), value :: t_end
      integer(c_int32_t) :: r
    end function
    function gg_sim_advance_time(sim, duration) bind(c, name="gg_sim_advance_time") result(r)
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), value :: duration
      integer(c_int32_t) :: r
    end function
    function gg_sim_advance_collisions(sim, count) bind(c, name="gg_sim_advance_collisions") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: r
    end function
    function gg_sim_advance_events(sim, count) bind(c, name="gg_sim_advance_events") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: r
    end function
    function gg_sim_request_stop(sim) bind(c, name="gg_sim_request_stop") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t) :: r
    end function
    function gg_stats_init(stats, struct_size) bind(c, name="gg_stats_init") result(r)
      import :: gg_stats, c_int32_t
      type(gg_stats), intent(inout) :: stats
      integer(c_int32_t), value :: struct_size
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_stats(sim, stats) bind(c, name="gg_sim_get_stats") result(r)
      import :: c_ptr, gg_stats, c_int32_t
      type(c_ptr), value :: sim
      type(gg_stats), intent(inout) :: stats
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_positions(sim, xy, length) bind(c, name="gg_sim_get_positions") result(r)
      import :: c_ptr, c_double, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), intent(inout) :: xy(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_velocities(sim, frame, v, length) bind(c, name="gg_sim_get_velocities") result(r)
      import :: c_ptr, c_double, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: frame
      real(c_double), intent(inout) :: v(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    !> xy and v: c_loc of 2*count doubles, or c_null_ptr to skip one.
    function gg_sim_get_disks(sim, first, count, frame, xy, v, length) &
        bind(c, name="gg_sim_get_disks") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: first, count
      integer(c_int32_t), value :: frame
      type(c_ptr), value :: xy, v
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    function gg_sim_set_positions(sim, xy, length) bind(c, name="gg_sim_set_positions") result(r)
      import :: c_ptr, c_double, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), intent(in) :: xy(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    function gg_sim_set_velocities(sim, v, length) bind(c, name="gg_sim_set_velocities") result(r)
      import :: c_ptr, c_double, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), intent(in) :: v(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    !> worst_overlap may be NULL in C; here it is always a variable (the
    !> 0.1 binding's signature, kept).
    function gg_sim_validate(sim, worst_overlap) bind(c, name="gg_sim_validate") result(r)
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: worst_overlap
      integer(c_int32_t) :: r
    end function
    function gg_collision_model_default(model, struct_size) &
        bind(c, name="gg_collision_model_default") result(r)
      import :: gg_collision_model, c_int32_t
      type(gg_collision_model), intent(inout) :: model
      integer(c_int32_t), value :: struct_size
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_collision_model(sim, model) bind(c, name="gg_sim_get_collision_model") result(r)
      import :: c_ptr, gg_collision_model, c_int32_t
      type(c_ptr), value :: sim
      type(gg_collision_model), intent(inout) :: model
      integer(c_int32_t) :: r
    end function
    function gg_sim_set_collision_model(sim, model) bind(c, name="gg_sim_set_collision_model") result(r)
      import :: c_ptr, gg_collision_model, c_int32_t
      type(c_ptr), value :: sim
      type(gg_collision_model), intent(in) :: model
      integer(c_int32_t) :: r
    end function
    function gg_sim_checkpoint_size(sim, size) bind(c, name="gg_sim_checkpoint_size") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int64_t), intent(out) :: size
      integer(c_int32_t) :: r
    end function
    !> buffer: c_loc of `capacity` bytes; written: c_loc of an int64 or c_null_ptr.
    function gg_sim_save_buffer(sim, buffer, capacity, written) bind(c, name="gg_sim_save_buffer") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim, buffer
      integer(c_int64_t), value :: capacity
      type(c_ptr), value :: written
      integer(c_int32_t) :: r
    end function
    function gg_sim_create_from_buffer(buffer, size, sim) bind(c, name="gg_sim_create_from_buffer") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: buffer
      integer(c_int64_t), value :: size
      type(c_ptr), intent(out) :: sim
      integer(c_int32_t) :: r
    end function
    function gg_sim_create_from_file(path, sim) bind(c, name="gg_sim_create_from_file") result(r)
      import :: c_ptr, c_char, c_int32_t
      character(kind=c_char), intent(in) :: path(*)
      type(c_ptr), intent(out) :: sim
      integer(c_int32_t) :: r
    end function
    function gg_sim_load_buffer(buffer, size, sim) bind(c, name="gg_sim_load_buffer") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: buffer
      integer(c_int64_t), value :: size
      type(c_ptr), intent(out) :: sim
      integer(c_int32_t) :: r
    end function
    function gg_sim_save_file(sim, path) bind(c, name="gg_sim_save_file") result(r)
      import :: c_ptr, c_char, c_int32_t
      type(c_ptr), value :: sim
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int32_t) :: r
    end function
    function gg_sim_load_file(path, sim) bind(c, name="gg_sim_load_file") result(r)
      import :: c_ptr, c_char, c_int32_t
      character(kind=c_char), intent(in) :: path(*)
      type(c_ptr), intent(out) :: sim
      integer(c_int32_t) :: r
    end function
    function gg_observer_def_default(def, struct_size) bind(c, name="gg_observer_def_default") result(r)
      import :: gg_observer_def, c_int32_t
      type(gg_observer_def), intent(inout) :: def
      integer(c_int32_t), value :: struct_size
      integer(c_int32_t) :: r
    end function
    !> callback: c_funloc of a procedure(gg_collision_callback).
    function gg_sim_observe_collisions(sim, def, callback, id) bind(c, name="gg_sim_observe_collisions") result(r)
      import :: c_ptr, gg_observer_def, c_funptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      type(gg_observer_def), intent(in) :: def
      type(c_funptr), value :: callback
      integer(c_int64_t), intent(out) :: id
      integer(c_int32_t) :: r
    end function
    !> callback: c_funloc of a procedure(gg_collision_detail_callback).
    function gg_sim_observe_collision_details(sim, def, callback, id) &
        bind(c, name="gg_sim_observe_collision_details") result(r)
      import :: c_ptr, gg_observer_def, c_funptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      type(gg_observer_def), intent(in) :: def
      type(c_funptr), value :: callback
      integer(c_int64_t), intent(out) :: id
      integer(c_int32_t) :: r
    end function
    !> callback: c_funloc of a procedure(gg_kick_callback).
    function gg_sim_observe_kicks(sim, def, callback, id) bind(c, name="gg_sim_observe_kicks") result(r)
      import :: c_ptr, gg_observer_def, c_funptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      type(gg_observer_def), intent(in) :: def
      type(c_funptr), value :: callback
      integer(c_int64_t), intent(out) :: id
      integer(c_int32_t) :: r
    end function
    !> callback: c_funloc of a procedure(gg_sample_callback).
    function gg_sim_observe_samples(sim, def, callback, id) bind(c, name="gg_sim_observe_samples") result(r)
      import :: c_ptr, gg_observer_def, c_funptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      type(gg_observer_def), intent(in) :: def
      type(c_funptr), value :: callback
      integer(c_int64_t), intent(out) :: id
      integer(c_int32_t) :: r
    end function
    function gg_sim_remove_observer(sim, id) bind(c, name="gg_sim_remove_observer") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: id
      integer(c_int32_t) :: r
    end function
    function gg_measure_def_default(def, kind, struct_size) bind(c, name="gg_measure_def_default") result(r)
      import :: gg_measure_def, c_int32_t
      type(gg_measure_def), intent(inout) :: def
      integer(c_int32_t), value :: kind, struct_size
      integer(c_int32_t) :: r
    end function
    function gg_measure_create(sim, def, measure) bind(c, name="gg_measure_create") result(r)
      import :: gg_measure_def, c_ptr, c_int32_t
      type(c_ptr), value :: sim
      type(gg_measure_def), intent(in) :: def
      type(c_ptr), intent(inout) :: measure
      integer(c_int32_t) :: r
    end function
    function gg_measure_destroy(measure) bind(c, name="gg_measure_destroy") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: measure
      integer(c_int32_t) :: r
    end function
    function gg_measure_detach(measure) bind(c, name="gg_measure_detach") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: measure
      integer(c_int32_t) :: r
    end function
    function gg_measure_reset(measure) bind(c, name="gg_measure_reset") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: measure
      integer(c_int32_t) :: r
    end function
    function gg_measure_result_count(measure, count) bind(c, name="gg_measure_result_count") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      integer(c_int64_t), intent(out) :: count
      integer(c_int32_t) :: r
    end function
    function gg_measure_result_name(measure, index) bind(c, name="gg_measure_result_name") result(r)
      import :: c_ptr, c_int64_t
      type(c_ptr), value :: measure
      integer(c_int64_t), value :: index
      type(c_ptr) :: r
    end function
    function gg_measure_get_result_name(measure, index, name) bind(c, name="gg_measure_get_result_name") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      integer(c_int64_t), value :: index
      type(c_ptr), intent(out) :: name
      integer(c_int32_t) :: r
    end function
    !> values: c_loc of `capacity` doubles, or c_null_ptr to ask for the length.
    function gg_measure_get(measure, name, values, capacity, length) bind(c, name="gg_measure_get") result(r)
      import :: c_ptr, c_char, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      character(kind=c_char), intent(in) :: name(*)
      type(c_ptr), value :: values
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: length
      integer(c_int32_t) :: r
    end function
    function gg_measure_get_scalar(measure, name, value) bind(c, name="gg_measure_get_scalar") result(r)
      import :: c_ptr, c_char, c_double, c_int32_t
      type(c_ptr), value :: measure
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), intent(out) :: value
      integer(c_int32_t) :: r
    end function
    function gg_measure_create_detached(config, def, measure) &
        bind(c, name="gg_measure_create_detached") result(r)
      import :: gg_config, gg_measure_def, c_ptr, c_int32_t
      type(gg_config), intent(in) :: config
      type(gg_measure_def), intent(in) :: def
      type(c_ptr), intent(inout) :: measure
      integer(c_int32_t) :: r
    end function
    function gg_measure_feed_collisions(measure, events, count) &
        bind(c, name="gg_measure_feed_collisions") result(r)
      import :: c_ptr, gg_collision_event, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      type(gg_collision_event), intent(in) :: events(*)
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: r
    end function
    function gg_measure_feed_kicks(measure, events, count) bind(c, name="gg_measure_feed_kicks") result(r)
      import :: c_ptr, gg_kick_event, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      type(gg_kick_event), intent(in) :: events(*)
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: r
    end function
    function gg_measure_feed_sample(measure, time, positions, velocities, length) &
        bind(c, name="gg_measure_feed_sample") result(r)
      import :: c_ptr, c_double, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      real(c_double), value :: time
      real(c_double), intent(in) :: positions(*), velocities(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    !> baseline: a measure handle, or c_null_ptr to remove the subtraction.
    function gg_measure_set_baseline(measure, baseline) bind(c, name="gg_measure_set_baseline") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: measure, baseline
      integer(c_int32_t) :: r
    end function
    function gg_fit_init(fit, struct_size) bind(c, name="gg_fit_init") result(r)
      import :: gg_fit, c_int32_t
      type(gg_fit), intent(inout) :: fit
      integer(c_int32_t), value :: struct_size
      integer(c_int32_t) :: r
    end function
    !> gamma_err: c_loc of n doubles, or c_null_ptr for an unweighted fit.
    function gg_fit_collision_rate(eps, gamma, gamma_err, n, fit) bind(c, name="gg_fit_collision_rate") result(r)
      import :: c_double, c_ptr, c_int64_t, c_int32_t, gg_fit
      real(c_double), intent(in) :: eps(*), gamma(*)
      type(c_ptr), value :: gamma_err
      integer(c_int64_t), value :: n
      type(gg_fit), intent(inout) :: fit
      integer(c_int32_t) :: r
    end function
    !> y_err: c_loc of n doubles, or c_null_ptr for an unweighted fit.
    function gg_fit_power_law(x, y, y_err, n, fit) bind(c, name="gg_fit_power_law") result(r)
      import :: c_double, c_ptr, c_int64_t, c_int32_t, gg_fit
      real(c_double), intent(in) :: x(*), y(*)
      type(c_ptr), value :: y_err
      integer(c_int64_t), value :: n
      type(gg_fit), intent(inout) :: fit
      integer(c_int32_t) :: r
    end function
    function c_strlen(s) bind(c, name="strlen") result(r)
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: r
    end function
  end interface

  ! ---- the Fortran layer ------------------------------------------------------------
  public :: gg_string, gg_error_message, gg_status_message, gg_version_text, gg_events
  public :: gg_measure_scalar, gg_measure_array, gg_simulation_view, gg_check

  !> Views of an event batch (a callback's `events`, `count`) as Fortran
  !> array pointers, valid only during the callback: copy what must outlive it.
  interface gg_events
    module procedure events_collision, events_detail, events_kick, events_sample
  end interface

  !> One simulation. Created with sim%create(config) or sim%load_file(path);
  !> destroyed by sim%destroy() or when the variable goes out of scope.
  !> Assigning one gg_simulation to another gives a view that does not own
  !> the handle (one owner, so one destroy).
  type, public :: gg_simulation
    type(c_ptr) :: handle = c_null_ptr
    logical :: owner = .false.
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
    procedure, private :: sim_assign
    generic :: assignment(=) => sim_assign
    final :: sim_final
  end type

  !> One built-in measurement, attached (create) or fed by hand
  !> (create_detached); destroyed by m%destroy() or out of scope. Assignment
  !> gives a non-owning view, as for gg_simulation.
  type, public :: gg_measurement
    type(c_ptr) :: handle = c_null_ptr
    logical :: owner = .false.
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

  !> A view of a handle that does not own it: for the `sim` argument of a
  !> callback, to read the state with the type-bound procedures.
  function gg_simulation_view(handle) result(sim)
    type(c_ptr), intent(in) :: handle
    type(gg_simulation) :: sim
    sim%handle = handle
    sim%owner = .false.
  end function

  subroutine sim_assign(self, other)
    class(gg_simulation), intent(inout) :: self
    class(gg_simulation), intent(in) :: other
    call sim_destroy(self)
    self%handle = other%handle
    self%owner = .false.
  end subroutine

  subroutine sim_final(self)
    type(gg_simulation), intent(inout) :: self
    integer :: st
    call sim_destroy(self, stat=st)
  end subroutine

  subroutine adopt(self, handle, status, what, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    type(c_ptr), intent(in) :: handle
    integer(c_int32_t), intent(in) :: status
    character(len=*), intent(in) :: what
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_thread(status, what, stat, errmsg)
    if (status /= GG_OK) return
    call sim_destroy(self)
    self%handle = handle
    self%owner = .true.
  end subroutine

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

  !> Destroy the handle (if this variable owns it); a view just forgets it.
  subroutine sim_destroy(self, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int32_t) :: status
    status = GG_OK
    if (self%owner .and. c_associated(self%handle)) status = gg_sim_destroy(self%handle)
    call check_sim(self%handle, status, "gg_sim_destroy", stat, errmsg)
    if (status /= GG_OK) return
    self%handle = c_null_ptr
    self%owner = .false.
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
    call check_sim(self%handle, gg_sim_save_file(self%handle, cstr(path)), "gg_sim_save_file", stat, errmsg)
  end subroutine

  !> The checkpoint as bytes (allocated to its size).
  subroutine sim_save_buffer(self, bytes, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    integer(int8), allocatable, target, intent(out) :: bytes(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int64_t), target :: n, written
    integer(c_int32_t) :: status
    n = 0
    status = gg_sim_checkpoint_size(self%handle, n)
    if (status == GG_OK) then
      allocate(bytes(n))
      status = gg_sim_save_buffer(self%handle, c_loc(bytes), n, c_loc(written))
    end if
    call check_sim(self%handle, status, "gg_sim_save_buffer", stat, errmsg)
  end subroutine

  !> The effective configuration.
  function sim_config(self, stat, errmsg) result(c)
    class(gg_simulation), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(gg_config) :: c
    c%struct_size = int(c_sizeof(c), c_int32_t)
    call check_sim(self%handle, gg_sim_get_config(self%handle, c), "gg_sim_get_config", stat, errmsg)
  end function

  !> Counters and energies.
  function sim_stats(self, stat, errmsg) result(s)
    class(gg_simulation), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(gg_stats) :: s
    s%struct_size = int(c_sizeof(s), c_int32_t)
    call check_sim(self%handle, gg_sim_get_stats(self%handle, s), "gg_sim_get_stats", stat, errmsg)
  end function

  !> Message of the last failing call on this handle.
  function sim_last_error(self) result(msg)
    class(gg_simulation), intent(in) :: self
    character(len=:), allocatable :: msg
    msg = gg_string(gg_sim_last_error(self%handle))
  end function

  !> The advance calls. GG_STOPPED (an observer asked to stop) is not an
  !> error: it comes back in `stat` when present and is silent otherwise.
  subroutine sim_advance_until(self, t_end, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    real(c_double), intent(in) :: t_end
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_sim(self%handle, gg_sim_advance_until(self%handle, t_end), "gg_sim_advance_until", stat, errmsg)
  end subroutine

  subroutine sim_advance_time(self, duration, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    real(c_double), intent(in) :: duration
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_sim(self%handle, gg_sim_advance_time(self%handle, duration), "gg_sim_advance_time", stat, errmsg)
  end subroutine

  subroutine sim_advance_collisions(self, count, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer(c_int64_t), intent(in) :: count
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_sim(self%handle, gg_sim_advance_collisions(self%handle, count), "gg_sim_advance_collisions", &
                   stat, errmsg)
  end subroutine

  subroutine sim_advance_events(self, count, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer(c_int64_t), intent(in) :: count
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_sim(self%handle, gg_sim_advance_events(self%handle, count), "gg_sim_advance_events", stat, errmsg)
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
    n = sim_n_particles(self)
    allocate(xy(2, n))
    call check_sim(self%handle, gg_sim_get_positions(self%handle, xy, 2 * n), "gg_sim_get_positions", stat, errmsg)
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
    f = GG_FRAME_LAB
    if (present(frame)) f = frame
    n = sim_n_particles(self)
    allocate(v(2, n))
    call check_sim(self%handle, gg_sim_get_velocities(self%handle, f, v, 2 * n), "gg_sim_get_velocities", &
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
    call check_sim(self%handle, gg_sim_get_disks(self%handle, first, count, f, pxy, pv, 2 * count), &
                   "gg_sim_get_disks", stat, errmsg)
  end subroutine

  !> Replace all positions (2 x N, each in [0, L)).
  subroutine sim_set_positions(self, xy, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    real(c_double), intent(in) :: xy(:, :)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_sim(self%handle, gg_sim_set_positions(self%handle, xy, int(size(xy), c_int64_t)), &
                   "gg_sim_set_positions", stat, errmsg)
  end subroutine

  !> Replace all velocities (2 x N).
  subroutine sim_set_velocities(self, v, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    real(c_double), intent(in) :: v(:, :)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_sim(self%handle, gg_sim_set_velocities(self%handle, v, int(size(v), c_int64_t)), &
                   "gg_sim_set_velocities", stat, errmsg)
  end subroutine

  !> Check the state; worst_overlap receives the largest 1 - d / sigma.
  subroutine sim_validate(self, worst_overlap, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    real(c_double), intent(out), optional :: worst_overlap
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    real(c_double) :: w
    call check_sim(self%handle, gg_sim_validate(self%handle, w), "gg_sim_validate", stat, errmsg)
    if (present(worst_overlap)) worst_overlap = w
  end subroutine

  function sim_collision_model(self, stat, errmsg) result(m)
    class(gg_simulation), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(gg_collision_model) :: m
    m%struct_size = int(c_sizeof(m), c_int32_t)
    call check_sim(self%handle, gg_sim_get_collision_model(self%handle, m), "gg_sim_get_collision_model", &
                   stat, errmsg)
  end function

  subroutine sim_set_collision_model(self, model, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    type(gg_collision_model), intent(in) :: model
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_sim(self%handle, gg_sim_set_collision_model(self%handle, model), "gg_sim_set_collision_model", &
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
    call check_sim(self%handle, gg_sim_observe_collisions(self%handle, &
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
    call check_sim(self%handle, gg_sim_observe_collision_details(self%handle, &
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
    call check_sim(self%handle, gg_sim_observe_kicks(self%handle, &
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
    call check_sim(self%handle, gg_sim_observe_samples(self%handle, &
                   observer_def(user_data, sample_interval=interval, sample_start=start), &
                   c_funloc(callback), id), "gg_sim_observe_samples", stat, errmsg)
  end subroutine

  subroutine sim_remove_observer(self, id, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer(c_int64_t), intent(in) :: id
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_sim(self%handle, gg_sim_remove_observer(self%handle, id), "gg_sim_remove_observer", stat, errmsg)
  end subroutine

  ! ---- gg_measurement ------------------------------------------------------------------

  subroutine meas_assign(self, other)
    class(gg_measurement), intent(inout) :: self
    class(gg_measurement), intent(in) :: other
    call meas_destroy(self)
    self%handle = other%handle
    self%owner = .false.
  end subroutine

  subroutine meas_final(self)
    type(gg_measurement), intent(inout) :: self
    integer :: st
    call meas_destroy(self, stat=st)
  end subroutine

  !> Attach a measurement to a simulation: def (from
  !> gg_default_measure_def(kind), fields changed as wanted).
  subroutine meas_create(self, sim, def, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    class(gg_simulation), intent(inout) :: sim
    type(gg_measure_def), intent(in) :: def
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    integer(c_int32_t) :: status
    h = c_null_ptr
    status = gg_measure_create(sim%handle, def, h)
    call check_thread(status, "gg_measure_create", stat, errmsg)
    if (status /= GG_OK) return
    call meas_destroy(self)
    self%handle = h
    self%owner = .true.
  end subroutine

  !> A measurement fed by hand (feed_collisions, feed_kicks, feed_sample).
  subroutine meas_create_detached(self, config, def, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    type(gg_config), intent(in) :: config
    type(gg_measure_def), intent(in) :: def
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    integer(c_int32_t) :: status
    h = c_null_ptr
    status = gg_measure_create_detached(config, def, h)
    call check_thread(status, "gg_measure_create_detached", stat, errmsg)
    if (status /= GG_OK) return
    call meas_destroy(self)
    self%handle = h
    self%owner = .true.
  end subroutine

  subroutine meas_destroy(self, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int32_t) :: status
    status = GG_OK
    if (self%owner .and. c_associated(self%handle)) status = gg_measure_destroy(self%handle)
    call check_thread(status, "gg_measure_destroy", stat, errmsg)
    if (status /= GG_OK) return
    self%handle = c_null_ptr
    self%owner = .false.
  end subroutine

  subroutine meas_detach(self, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_thread(gg_measure_detach(self%handle), "gg_measure_detach", stat, errmsg)
  end subroutine

  subroutine meas_reset(self, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_thread(gg_measure_reset(self%handle), "gg_measure_reset", stat, errmsg)
  end subroutine

  function meas_result_count(self, stat, errmsg) result(n)
    class(gg_measurement), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int64_t) :: n
    n = 0
    call check_thread(gg_measure_result_count(self%handle, n), "gg_measure_result_count", stat, errmsg)
  end function

  !> Name of result `index` (0-based, as in C).
  function meas_result_name(self, index, stat, errmsg) result(name)
    class(gg_measurement), intent(in) :: self
    integer(c_int64_t), intent(in) :: index
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    character(len=:), allocatable :: name
    type(c_ptr) :: p
    p = c_null_ptr
    call check_thread(gg_measure_get_result_name(self%handle, index, p), "gg_measure_get_result_name", &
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
    call check_thread(gg_measure_array(self%handle, name, values), "gg_measure_get(" // trim(name) // ")", &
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
    value = 0
    call check_thread(gg_measure_get_scalar(self%handle, cstr(name), value), &
                      "gg_measure_get_scalar(" // trim(name) // ")", stat, errmsg)
  end function

  subroutine meas_feed_collisions(self, events, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    type(gg_collision_event), intent(in) :: events(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_thread(gg_measure_feed_collisions(self%handle, events, int(size(events), c_int64_t)), &
                      "gg_measure_feed_collisions", stat, errmsg)
  end subroutine

  subroutine meas_feed_kicks(self, events, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    type(gg_kick_event), intent(in) :: events(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_thread(gg_measure_feed_kicks(self%handle, events, int(size(events), c_int64_t)), &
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
    if (size(positions) /= size(velocities)) then
      status = GG_ERR_ARRAY_LENGTH
      call gg_check(status, "gg_measure_feed_sample", "positions and velocities differ in size", stat, errmsg)
      return
    end if
    call check_thread(gg_measure_feed_sample(self%handle, time, positions, velocities, &
                      int(size(positions), c_int64_t)), "gg_measure_feed_sample", stat, errmsg)
  end subroutine

  subroutine meas_set_baseline(self, baseline, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    class(gg_measurement), intent(in) :: baseline
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_thread(gg_measure_set_baseline(self%handle, baseline%handle), "gg_measure_set_baseline", &
                      stat, errmsg)
  end subroutine

  subroutine meas_remove_baseline(self, stat, errmsg)
    class(gg_measurement), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    call check_thread(gg_measure_set_baseline(self%handle, c_null_ptr), "gg_measure_set_baseline", stat, errmsg)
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
