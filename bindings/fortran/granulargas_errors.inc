! SPDX-License-Identifier: GPL-3.0-or-later
! Strings, statuses and errors (gg_check: stat/errmsg or ERROR STOP), and
! the defaults as Fortran functions.
! Included by granulargas.f90 in module granulargas (after its `contains`).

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
