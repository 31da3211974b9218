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
!>
!> This file declares the module (its types and what is private); the
!> procedures are in the include files named at its end, one concept each.
!> The table of handles' module is granulargas_table.f90.
module granulargas
  use, intrinsic :: iso_c_binding
  use, intrinsic :: iso_fortran_env, only: error_unit, int8
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan
  use granulargas_c
  use granulargas_table
  implicit none
  ! Everything of granulargas_c is public here too; the procedures behind
  ! the type-bound ones, and the helpers, are not.
  private :: cstr, check_sim, check_thread, events_collision, events_detail, events_kick, events_sample
  private :: events_record, events_wall, ieee_value, ieee_quiet_nan
  private :: sim_view, sim_alive, sim_owns, sim_handle, sim_assign, sim_final, adopt, sim_create
  private :: table_take, handover
  private :: sim_destroy, sim_load_file, sim_load_buffer, sim_save_file, sim_save_buffer, sim_config
  private :: sim_stats, sim_last_error, sim_advance_until, sim_advance_time, sim_advance_collisions
  private :: sim_advance_events, sim_n_particles, sim_positions, sim_velocities, sim_disks
  private :: sim_set_positions, sim_set_velocities, sim_validate, sim_collision_model
  private :: sim_set_collision_model, observer_def, sim_observe_collisions, sim_observe_collision_details
  private :: sim_observe_kicks, sim_observe_samples, sim_remove_observer, sim_request_stop
  private :: sim_create_mixture, sim_species, sim_species_info, sim_angular_velocities
  private :: sim_set_angular_velocities, sim_species_count, sim_pair_restitution, sim_set_pair_restitution
  private :: sim_set_restitution_law, sim_remove_restitution_law, sim_observe_collision_records
  private :: sim_observe_wall_collisions, sim_shear_stress, sim_reset_shear_stress, sim_velocity_profile
  private :: sim_set_threads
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

  !> A host restitution law (sim%set_restitution_law): the C callback
  !> gg_restitution_callback with the impact as a type(gg_impact) argument.
  !> Set `normal` (and, for rough disks, `tangential`); return GG_CONTINUE.
  abstract interface
    function gg_restitution_law(user_data, impact, normal, tangential) bind(c) result(r)
      import :: c_ptr, c_double, c_int32_t, gg_impact
      type(c_ptr), value :: user_data
      type(gg_impact), intent(in) :: impact
      real(c_double), intent(inout) :: normal, tangential
      integer(c_int32_t) :: r
    end function
  end interface
  public :: gg_restitution_law

  !> Views of an event batch (a callback's `events`, `count`) as Fortran
  !> array pointers, valid only during the callback: copy what must outlive it.
  interface gg_events
    module procedure events_collision, events_detail, events_record, events_kick, events_sample, events_wall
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
    procedure :: observe_collision_records => sim_observe_collision_records
    procedure :: observe_wall_collisions => sim_observe_wall_collisions
    procedure :: observe_kicks => sim_observe_kicks
    procedure :: observe_samples => sim_observe_samples
    procedure :: remove_observer => sim_remove_observer
    procedure :: request_stop => sim_request_stop
    procedure :: withdraw_stop_request => sim_withdraw_stop_request
    procedure :: create_mixture => sim_create_mixture
    procedure :: species => sim_species
    procedure :: species_info => sim_species_info
    procedure :: angular_velocities => sim_angular_velocities
    procedure :: set_angular_velocities => sim_set_angular_velocities
    procedure :: species_count => sim_species_count
    procedure :: pair_restitution => sim_pair_restitution
    procedure :: set_pair_restitution => sim_set_pair_restitution
    procedure :: set_restitution_law => sim_set_restitution_law
    procedure :: remove_restitution_law => sim_remove_restitution_law
    procedure :: shear_stress => sim_shear_stress
    procedure :: reset_shear_stress => sim_reset_shear_stress
    procedure :: velocity_profile => sim_velocity_profile
    procedure :: set_threads => sim_set_threads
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

  include 'granulargas_errors.inc'
  include 'granulargas_handle.inc'
  include 'granulargas_state.inc'
  include 'granulargas_observers.inc'
  include 'granulargas_species.inc'
  include 'granulargas_restitution.inc'
  include 'granulargas_measurement.inc'
  include 'granulargas_shear.inc'

end module granulargas
