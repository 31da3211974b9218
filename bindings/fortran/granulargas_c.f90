! SPDX-License-Identifier: GPL-3.0-or-later
!> The C layer of the Fortran binding (module granulargas_c): every C
!> function of include/granulargas/granulargas.h and measure.h as a bind(c)
!> interface under its C name, every C struct as a bind(c) derived type field
!> for field, every enum value as a named constant, and abstract interfaces
!> for the four observer callbacks. Handles are type(c_ptr). Arguments C
!> allows to be NULL are type(c_ptr), value (pass c_null_ptr or c_loc(x)).
!> gg_sim_destroy and gg_measure_destroy reach the library through the
!> Fortran layer's table of handles (handle_table.c), which notes the
!> destruction so that a gg_simulation or gg_measurement holding that handle
!> knows it is gone.
!>
!> Module granulargas (granulargas.f90) uses this one and makes all of it
!> public: hosts `use granulargas` only. Layouts are checked against the C
!> compiler's sizeof/offsetof by bindings/fortran/tests/layout.f90.
module granulargas_c
  use, intrinsic :: iso_c_binding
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
    GG_INIT_HEX_LATTICE = 2, GG_INIT_COMPRESSED = 3
  integer(c_int32_t), parameter, public :: GG_RESTITUTION_CONSTANT = 0, GG_RESTITUTION_VISCOELASTIC = 1, &
    GG_RESTITUTION_HOST = 2
  integer(c_int32_t), parameter, public :: GG_MAX_SPECIES = 64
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
    GG_MEASURE_TRACERS = 9, GG_MEASURE_REPEATS = 10, GG_MEASURE_PLACE_WINDOWS = 11, &
    GG_MEASURE_SPECIES = 12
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
    real(c_double) :: tangential_restitution = 0
    integer(c_int32_t) :: restitution_law = 0, reserved1 = 0
    real(c_double) :: viscoelastic_delta = 0, inertia = 0
  end type

  !> gg_stats (0.3 layout, 128 bytes): prepare with gg_stats_init().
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
    real(c_double) :: rotational_energy = 0
  end type

  !> gg_collision_model: fill with gg_collision_model_default().
  type, bind(c), public :: gg_collision_model
    integer(c_int32_t) :: struct_size = 0, reserved0 = 0
    real(c_double) :: restitution = 0, rotation_max = 0
    integer(c_int32_t) :: rotation_policy = 0, reserved1 = 0
    real(c_double) :: tc_time = 0
    real(c_double) :: tangential_restitution = 0
    integer(c_int32_t) :: restitution_law = 0, reserved2 = 0
    real(c_double) :: viscoelastic_delta = 0
  end type

  !> gg_mixture: fill with gg_mixture_default(); the arrays are c_loc of
  !> the caller's (or c_null_ptr), read at creation.
  type, bind(c), public :: gg_mixture
    integer(c_int32_t) :: struct_size = 0, species_count = 0
    type(c_ptr) :: counts = c_null_ptr, diameters = c_null_ptr, masses = c_null_ptr
    type(c_ptr) :: inertia = c_null_ptr, kick_amplitudes = c_null_ptr, restitution = c_null_ptr
    type(c_ptr) :: species = c_null_ptr
  end type

  !> gg_species_info: prepare with gg_species_info_init().
  type, bind(c), public :: gg_species_info
    integer(c_int32_t) :: struct_size = 0, reserved0 = 0
    integer(c_int64_t) :: count = 0
    real(c_double) :: diameter = 0, mass = 0, inertia = 0, kick_amplitude = 0
  end type

  !> gg_impact: what a restitution callback is told of one impact.
  type, bind(c), public :: gg_impact
    integer(c_int32_t) :: struct_size = 0, reserved0 = 0
    real(c_double) :: time = 0
    integer(c_int64_t) :: i = 0, j = 0
    integer(c_int32_t) :: species_i = 0, species_j = 0
    real(c_double) :: normal_speed = 0, tangential_speed = 0
    real(c_double) :: normal(2) = 0, vi(2) = 0, vj(2) = 0
    real(c_double) :: wi = 0, wj = 0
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

  !> gg_collision_record (frozen layout per size, delivered as arrays).
  type, bind(c), public :: gg_collision_record
    type(gg_collision_detail) :: detail
    integer(c_int32_t) :: species_i = 0, species_j = 0
    real(c_double) :: wi_before = 0, wj_before = 0, wi_after = 0, wj_after = 0
    real(c_double) :: tangential_restitution = 0, contact_tangential_speed = 0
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
    function gg_collision_record_callback(user_data, sim, events, count) bind(c) result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: user_data, sim, events
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: r
    end function
    !> `impact` points at one gg_impact; set normal (and, rough disks, tangential).
    function gg_restitution_callback(user_data, impact, normal, tangential) bind(c) result(r)
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: user_data, impact
      real(c_double), intent(inout) :: normal, tangential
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
  public :: gg_collision_record_callback, gg_restitution_callback

  ! ---- the C functions, under their C names -----------------------------------
  public :: gg_status_string, gg_last_error, gg_last_error_field, gg_version, gg_version_string
  public :: gg_config_default
  public :: gg_sim_create, gg_sim_destroy, gg_sim_last_error, gg_sim_get_config
  public :: gg_sim_advance_until, gg_sim_advance_time, gg_sim_advance_collisions
  public :: gg_sim_advance_events, gg_sim_request_stop, gg_sim_withdraw_stop_request
  public :: gg_stats_init, gg_sim_get_stats, gg_sim_get_positions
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
  public :: gg_mixture_default, gg_sim_create_mixture, gg_sim_get_species_count, gg_sim_get_species
  public :: gg_species_info_init, gg_sim_get_species_info, gg_sim_get_pair_restitution
  public :: gg_sim_set_pair_restitution, gg_sim_get_angular_velocities, gg_sim_set_angular_velocities
  public :: gg_sim_set_restitution_callback, gg_viscoelastic_restitution, gg_sim_observe_collision_records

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
    function gg_sim_destroy(sim) bind(c, name="granulargas_fortran_sim_destroy") result(r)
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
    !> pending: c_null_ptr, or c_loc of an integer(c_int32_t).
    function gg_sim_withdraw_stop_request(sim, pending) bind(c, name="gg_sim_withdraw_stop_request") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: sim, pending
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
    function gg_mixture_default(mixture, struct_size) bind(c, name="gg_mixture_default") result(r)
      import :: gg_mixture, c_int32_t
      type(gg_mixture), intent(inout) :: mixture
      integer(c_int32_t), value :: struct_size
      integer(c_int32_t) :: r
    end function
    function gg_sim_create_mixture(config, mixture, sim) bind(c, name="gg_sim_create_mixture") result(r)
      import :: c_ptr, gg_config, gg_mixture, c_int32_t
      type(gg_config), intent(in) :: config
      type(gg_mixture), intent(in) :: mixture
      type(c_ptr), intent(out) :: sim
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_species_count(sim, count) bind(c, name="gg_sim_get_species_count") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), intent(out) :: count
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_species(sim, species, length) bind(c, name="gg_sim_get_species") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), intent(out) :: species(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    function gg_species_info_init(info, struct_size) bind(c, name="gg_species_info_init") result(r)
      import :: gg_species_info, c_int32_t
      type(gg_species_info), intent(inout) :: info
      integer(c_int32_t), value :: struct_size
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_species_info(sim, s, info) bind(c, name="gg_sim_get_species_info") result(r)
      import :: c_ptr, gg_species_info, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: s
      type(gg_species_info), intent(inout) :: info
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_pair_restitution(sim, a, b, restitution) &
        bind(c, name="gg_sim_get_pair_restitution") result(r)
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: a, b
      real(c_double), intent(out) :: restitution
      integer(c_int32_t) :: r
    end function
    function gg_sim_set_pair_restitution(sim, a, b, restitution) &
        bind(c, name="gg_sim_set_pair_restitution") result(r)
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: a, b
      real(c_double), value :: restitution
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_angular_velocities(sim, w, length) bind(c, name="gg_sim_get_angular_velocities") result(r)
      import :: c_ptr, c_double, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: w(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    function gg_sim_set_angular_velocities(sim, w, length) bind(c, name="gg_sim_set_angular_velocities") result(r)
      import :: c_ptr, c_double, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), intent(in) :: w(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    !> callback: c_funloc of a procedure(gg_restitution_callback), or c_null_funptr.
    function gg_sim_set_restitution_callback(sim, callback, user_data) &
        bind(c, name="gg_sim_set_restitution_callback") result(r)
      import :: c_ptr, c_funptr, c_int32_t
      type(c_ptr), value :: sim
      type(c_funptr), value :: callback
      type(c_ptr), value :: user_data
      integer(c_int32_t) :: r
    end function
    function gg_viscoelastic_restitution(normal_speed, delta) bind(c, name="gg_viscoelastic_restitution") result(r)
      import :: c_double
      real(c_double), value :: normal_speed, delta
      real(c_double) :: r
    end function
    !> callback: c_funloc of a procedure(gg_collision_record_callback);
    !> record_size: c_sizeof of a type(gg_collision_record).
    function gg_sim_observe_collision_records(sim, def, record_size, callback, id) &
        bind(c, name="gg_sim_observe_collision_records") result(r)
      import :: c_ptr, gg_observer_def, c_funptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      type(gg_observer_def), intent(in) :: def
      integer(c_int32_t), value :: record_size
      type(c_funptr), value :: callback
      integer(c_int64_t), intent(out) :: id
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
    function gg_measure_destroy(measure) bind(c, name="granulargas_fortran_measure_destroy") result(r)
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
  end interface
end module granulargas_c
