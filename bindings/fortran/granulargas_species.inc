! SPDX-License-Identifier: GPL-3.0-or-later
! The gg_simulation procedures of mixtures and rough disks, included by
! granulargas.f90 in module granulargas (after its `contains`).

  !> Create a mixture (gg_sim_create_mixture): counts(s) disks of species
  !> s - 1 (disk ids in order of species); the per-species arrays, each of
  !> size(counts) values, and the S x S symmetric `restitution` table (NaN:
  !> the pair follows config%restitution) are optional (the library's
  !> defaults). A handle the variable held before is destroyed once the new
  !> one exists. Lengths are checked here (GG_ERR_ARRAY_LENGTH).
  subroutine sim_create_mixture(self, counts, config, diameters, masses, inertia, kick_amplitudes, &
                                restitution, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer(c_int64_t), intent(in) :: counts(:)
    type(gg_config), intent(in), optional :: config
    real(c_double), intent(in), optional :: diameters(:), masses(:), inertia(:), kick_amplitudes(:)
    real(c_double), intent(in), optional :: restitution(:, :)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int64_t), allocatable, target :: n(:)
    real(c_double), allocatable, target :: d(:), m(:), q(:), a(:), r(:)
    type(gg_config) :: c
    type(gg_mixture) :: mix
    type(c_ptr) :: h
    integer(c_int32_t) :: status
    character(len=*), parameter :: what = "gg_sim_create_mixture"
    integer :: s
    s = size(counts)
    if (.not. fits(diameters, "diameters")) return
    if (.not. fits(masses, "masses")) return
    if (.not. fits(inertia, "inertia")) return
    if (.not. fits(kick_amplitudes, "kick_amplitudes")) return
    if (present(restitution)) then
      if (size(restitution, 1) /= s .or. size(restitution, 2) /= s) then
        call gg_check(GG_ERR_ARRAY_LENGTH, what, "restitution must be size(counts) x size(counts)", stat, errmsg)
        return
      end if
    end if
    c = gg_default_config()
    if (present(config)) c = config
    call gg_check(gg_mixture_default(mix, int(c_sizeof(mix), c_int32_t)), "gg_mixture_default", &
                  gg_error_message(), stat, errmsg)
    mix%species_count = int(s, c_int32_t)
    n = counts
    mix%counts = c_loc(n)
    if (present(diameters)) then
      d = diameters
      mix%diameters = c_loc(d)
    end if
    if (present(masses)) then
      m = masses
      mix%masses = c_loc(m)
    end if
    if (present(inertia)) then
      q = inertia
      mix%inertia = c_loc(q)
    end if
    if (present(kick_amplitudes)) then
      a = kick_amplitudes
      mix%kick_amplitudes = c_loc(a)
    end if
    if (present(restitution)) then
      r = reshape(restitution, [s * s])  ! symmetric: row- and column-major agree
      mix%restitution = c_loc(r)
    end if
    status = gg_sim_create_mixture(c, mix, h)
    call adopt(self, h, status, what, stat, errmsg)
  contains
    logical function fits(x, name)
      real(c_double), intent(in), optional :: x(:)
      character(len=*), intent(in) :: name
      fits = .true.
      if (.not. present(x)) return
      fits = size(x) == s
      if (.not. fits) call gg_check(GG_ERR_ARRAY_LENGTH, what, name // " must have size(counts) values", &
                                    stat, errmsg)
    end function
  end subroutine

  !> The species of every disk (0-based, as in C), N values.
  subroutine sim_species(self, species, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    integer(c_int32_t), allocatable, intent(out) :: species(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    integer(c_int64_t) :: n
    h = sim_handle(self, "gg_sim_get_species", stat, errmsg)
    if (.not. c_associated(h)) return
    n = sim_n_particles(self)
    allocate(species(n))
    call check_sim(h, gg_sim_get_species(h, species, n), "gg_sim_get_species", stat, errmsg)
  end subroutine

  !> Species s's (0-based) count, diameter, mass, inertia, kick amplitude.
  function sim_species_info(self, s, stat, errmsg) result(info)
    class(gg_simulation), intent(in) :: self
    integer, intent(in) :: s
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(gg_species_info) :: info
    type(c_ptr) :: h
    call gg_check(gg_species_info_init(info, int(c_sizeof(info), c_int32_t)), "gg_species_info_init", &
                  gg_error_message(), stat, errmsg)
    h = sim_handle(self, "gg_sim_get_species_info", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_get_species_info(h, int(s, c_int32_t), info), "gg_sim_get_species_info", &
                   stat, errmsg)
  end function

  !> Every disk's spin w (radians per time unit), N values; 0 for smooth disks.
  subroutine sim_angular_velocities(self, w, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    real(c_double), allocatable, intent(out) :: w(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    integer(c_int64_t) :: n
    h = sim_handle(self, "gg_sim_get_angular_velocities", stat, errmsg)
    if (.not. c_associated(h)) return
    n = sim_n_particles(self)
    allocate(w(n))
    call check_sim(h, gg_sim_get_angular_velocities(h, w, n), "gg_sim_get_angular_velocities", stat, errmsg)
  end subroutine

  !> Replace every disk's spin (N values); on an error nothing changes.
  subroutine sim_set_angular_velocities(self, w, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    real(c_double), intent(in) :: w(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_set_angular_velocities", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_set_angular_velocities(h, w, int(size(w), c_int64_t)), &
                   "gg_sim_set_angular_velocities", stat, errmsg)
  end subroutine
