! Fortran 2008 interface to the granulargas C API (iso_c_binding).
! Covers configuration, creation, advancing, statistics, state arrays and
! validation; observers (C function pointers) are not bound yet.
! The derived types mirror the C structs field for field: keep them in step
! with include/granulargas/granulargas.h (the install test checks sizes).
module granulargas
  use, intrinsic :: iso_c_binding
  implicit none
  private

  integer(c_int32_t), parameter, public :: GG_OK = 0, GG_STOPPED = 1
  integer(c_int32_t), parameter, public :: GG_DRIVE_NONE = 0, GG_DRIVE_PERIODIC = 1, &
                                           GG_DRIVE_POISSON = 2
  integer(c_int32_t), parameter, public :: GG_FRAME_LAB = 0, GG_FRAME_COM = 1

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
    integer(c_int64_t) :: seed = 0
    real(c_double) :: tc_time = 0
  end type

  type, bind(c), public :: gg_stats
    integer(c_int32_t) :: struct_size = 0, reserved0 = 0
    real(c_double) :: time = 0
    integer(c_int64_t) :: n_particles = 0, collisions = 0, kicks = 0, events = 0
    integer(c_int64_t) :: cell_crossings = 0, stale_events = 0
    real(c_double) :: kinetic_energy = 0, kinetic_energy_com = 0
    real(c_double) :: energy_injected = 0, energy_dissipated = 0
    real(c_double) :: initial_kinetic_energy = 0
    integer(c_int64_t) :: roundoff_contacts = 0
  end type

  public :: gg_version, gg_config_default, gg_sim_create, gg_sim_destroy
  public :: gg_sim_advance_time, gg_sim_advance_collisions, gg_sim_get_stats
  public :: gg_sim_get_positions, gg_sim_get_velocities, gg_sim_validate
  public :: gg_error_message

  interface
    function gg_version() bind(c, name="gg_version")
      import :: c_int32_t
      integer(c_int32_t) :: gg_version
    end function
    function gg_config_default(config, struct_size) bind(c, name="gg_config_default")
      import :: gg_config, c_int32_t
      type(gg_config), intent(inout) :: config
      integer(c_int32_t), value :: struct_size
      integer(c_int32_t) :: gg_config_default
    end function
    function gg_sim_create(config, sim) bind(c, name="gg_sim_create")
      import :: gg_config, c_ptr, c_int32_t
      type(gg_config), intent(in) :: config
      type(c_ptr), intent(out) :: sim
      integer(c_int32_t) :: gg_sim_create
    end function
    function gg_sim_destroy(sim) bind(c, name="gg_sim_destroy")
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t) :: gg_sim_destroy
    end function
    function gg_sim_advance_time(sim, duration) bind(c, name="gg_sim_advance_time")
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), value :: duration
      integer(c_int32_t) :: gg_sim_advance_time
    end function
    function gg_sim_advance_collisions(sim, count) bind(c, name="gg_sim_advance_collisions")
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: gg_sim_advance_collisions
    end function
    function gg_sim_get_stats(sim, stats) bind(c, name="gg_sim_get_stats")
      import :: c_ptr, gg_stats, c_int32_t
      type(c_ptr), value :: sim
      type(gg_stats), intent(inout) :: stats
      integer(c_int32_t) :: gg_sim_get_stats
    end function
    function gg_sim_get_positions(sim, xy, length) bind(c, name="gg_sim_get_positions")
      import :: c_ptr, c_double, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: xy(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: gg_sim_get_positions
    end function
    function gg_sim_get_velocities(sim, frame, v, length) bind(c, name="gg_sim_get_velocities")
      import :: c_ptr, c_double, c_int64_t, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: frame
      real(c_double), intent(out) :: v(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: gg_sim_get_velocities
    end function
    function gg_sim_validate(sim, worst_overlap) bind(c, name="gg_sim_validate")
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: sim
      real(c_double), intent(out) :: worst_overlap
      integer(c_int32_t) :: gg_sim_validate
    end function
    function c_gg_last_error() bind(c, name="gg_last_error")
      import :: c_ptr
      type(c_ptr) :: c_gg_last_error
    end function
    function c_strlen(s) bind(c, name="strlen")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: c_strlen
    end function
  end interface

contains

  !> This thread's last error message as a Fortran string.
  function gg_error_message() result(msg)
    character(len=:), allocatable :: msg
    type(c_ptr) :: p
    character(kind=c_char), pointer :: chars(:)
    integer :: n, k
    p = c_gg_last_error()
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: msg)
    do k = 1, n
      msg(k:k) = chars(k)
    end do
  end function

end module granulargas
