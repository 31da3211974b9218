! SPDX-License-Identifier: GPL-3.0-or-later
!> The C layer of the Fortran binding (module granulargas_c): every C
!> function of include/granulargas/granulargas.h and measure.h as a bind(c)
!> interface under its C name, every C struct as a bind(c) derived type field
!> for field, every enum value as a named constant, and abstract interfaces
!> for the six callbacks (observers and the restitution law). Handles are type(c_ptr). Arguments C
!> allows to be NULL are type(c_ptr), value (pass c_null_ptr or c_loc(x)).
!> gg_sim_destroy and gg_measure_destroy reach the library through the
!> Fortran layer's table of handles (handle_table.c), which notes the
!> destruction so that a gg_simulation or gg_measurement holding that handle
!> knows it is gone.
!>
!> Module granulargas (granulargas.f90) uses this one and makes all of it
!> public: hosts `use granulargas` only. Layouts are checked against the C
!> compiler's sizeof/offsetof by bindings/fortran/tests/layout.f90. The
!> constants, structs and callbacks are here; the functions' interfaces in
!> the include files named at the end (library and simulation, mixtures,
!> measurements).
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
  integer(c_int32_t), parameter, public :: GG_ROTATION_DRAWS_STREAM = 0, GG_ROTATION_DRAWS_KEYED = 1
  integer(c_int32_t), parameter, public :: GG_DRIVE_NONE = 0, GG_DRIVE_PERIODIC = 1, &
    GG_DRIVE_POISSON = 2, GG_DRIVE_THERMOSTAT = 3
  integer(c_int32_t), parameter, public :: GG_KICK_UNIFORM = 0, GG_KICK_GAUSSIAN = 1
  integer(c_int32_t), parameter, public :: GG_COM_SUBTRACT = 0, GG_COM_FREE = 1
  integer(c_int32_t), parameter, public :: GG_INIT_RANDOM = 0, GG_INIT_SQUARE_LATTICE = 1, &
    GG_INIT_HEX_LATTICE = 2, GG_INIT_COMPRESSED = 3
  integer(c_int32_t), parameter, public :: GG_RESTITUTION_CONSTANT = 0, GG_RESTITUTION_VISCOELASTIC = 1, &
    GG_RESTITUTION_HOST = 2
  integer(c_int32_t), parameter, public :: GG_MAX_SPECIES = 64
  integer(c_int32_t), parameter, public :: GG_MAX_THREADS = 256
  integer(c_int32_t), parameter, public :: GG_BOUNDARY_PERIODIC = 0, GG_BOUNDARY_WALLS = 1
  integer(c_int32_t), parameter, public :: GG_WALL_NONE = 0, GG_WALL_X_LOW = 1, GG_WALL_X_HIGH = 2, &
    GG_WALL_Y_LOW = 3, GG_WALL_Y_HIGH = 4
  integer(c_int32_t), parameter, public :: GG_VIBRATION_SINE = 0, GG_VIBRATION_SAWTOOTH = 1
  integer(c_int32_t), parameter, public :: GG_WALL_EVENT_ELASTIC = 1, GG_WALL_EVENT_MOVING = 2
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
    GG_MEASURE_SPECIES = 12, GG_MEASURE_PROFILE = 13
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
    integer(c_int32_t) :: boundary_x = 0, boundary_y = 0
    real(c_double) :: wall_restitution = 0, wall_elastic_speed = 0, gravity_x = 0, gravity_y = 0
    integer(c_int32_t) :: vibrating_wall = 0, vibration_path = 0
    real(c_double) :: vibration_amplitude = 0, vibration_frequency = 0, vibration_phase = 0
    integer(c_int32_t) :: threads = 0, rotation_draws = 0
    real(c_double) :: shear_rate = 0
    real(c_double) :: wall_tangential_restitution = 0
  end type

  !> gg_stats (0.4 layout, 168 bytes): prepare with gg_stats_init().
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
    integer(c_int64_t) :: wall_collisions = 0
    real(c_double) :: energy_dissipated_walls = 0, energy_injected_walls = 0, potential_energy = 0
    real(c_double) :: energy_injected_shear = 0
  end type

  !> gg_shear_stress (0.4, 128 bytes): prepare with gg_shear_stress_init().
  !! Components xx, xy, yx, yy (x the flow, y the gradient), mass / time^2.
  type, bind(c), public :: gg_shear_stress
    integer(c_int32_t) :: struct_size = 0, reserved0 = 0
    real(c_double) :: time = 0, shear_rate = 0, offset = 0, temperature = 0
    real(c_double) :: kinetic(4) = 0, collisional(4) = 0
    real(c_double) :: since = 0
    integer(c_int64_t) :: collisions = 0
    real(c_double) :: work = 0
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

  !> gg_wall_event (frozen layout per size, delivered as arrays; 0.4): one
  !> collision of a disk with a wall. `flags` is uint32_t in C.
  type, bind(c), public :: gg_wall_event
    real(c_double) :: time = 0
    integer(c_int64_t) :: disk = 0
    integer(c_int32_t) :: wall = 0, flags = 0
    real(c_double) :: x = 0, y = 0, wall_velocity = 0
    real(c_double) :: normal_velocity_before = 0, normal_velocity_after = 0, restitution = 0
    real(c_double) :: energy_dissipated = 0, energy_injected = 0
    real(c_double) :: tangential_velocity_before = 0, tangential_velocity_after = 0
    real(c_double) :: spin_before = 0, spin_after = 0, tangential_restitution = 0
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
    integer(c_int32_t) :: axis = 0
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
    function gg_wall_callback(user_data, sim, events, count) bind(c) result(r)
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
  public :: gg_collision_record_callback, gg_restitution_callback, gg_wall_callback

  ! ---- the C functions, under their C names -----------------------------------
  public :: gg_status_string, gg_last_error, gg_last_error_field, gg_version, gg_version_string
  public :: gg_config_default
  public :: gg_sim_create, gg_sim_destroy, gg_sim_last_error, gg_sim_get_config
  public :: gg_sim_advance_until, gg_sim_advance_time, gg_sim_advance_collisions
  public :: gg_sim_advance_events, gg_sim_request_stop, gg_sim_withdraw_stop_request
  public :: gg_stats_init, gg_sim_get_stats, gg_sim_get_positions
  public :: gg_sim_get_velocities, gg_sim_get_disks, gg_sim_set_positions, gg_sim_set_velocities
  public :: gg_sim_validate, gg_collision_model_default, gg_sim_get_collision_model
  public :: gg_sim_set_collision_model, gg_sim_set_threads, gg_sim_checkpoint_size, gg_sim_save_buffer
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
  public :: gg_sim_observe_wall_collisions
  public :: gg_shear_stress_init, gg_sim_get_shear_stress, gg_sim_reset_shear_stress, gg_sim_get_velocity_profile

  include 'granulargas_c_sim.inc'
  include 'granulargas_c_mixture.inc'
  include 'granulargas_c_measure.inc'
end module granulargas_c
