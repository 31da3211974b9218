! SPDX-License-Identifier: GPL-3.0-or-later
! The gg_simulation procedures of restitutions: a pair of species' own
! normal restitution, and the host's restitution law (GG_RESTITUTION_HOST).
! Included by granulargas.f90 in module granulargas (after its `contains`).

  !> The number of species S (1 for a simulation made by create).
  function sim_species_count(self, stat, errmsg) result(n)
    class(gg_simulation), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer :: n
    integer(c_int32_t) :: count
    type(c_ptr) :: h
    n = 0
    h = sim_handle(self, "gg_sim_get_species_count", stat, errmsg)
    if (.not. c_associated(h)) return
    count = 0
    call check_sim(h, gg_sim_get_species_count(h, count), "gg_sim_get_species_count", stat, errmsg)
    n = int(count)
  end function

  !> The normal restitution of collisions between species a and b (0-based,
  !> as in C) under GG_RESTITUTION_CONSTANT: the pair's own, or the
  !> collision model's. A bad species is GG_ERR_OUT_OF_RANGE.
  function sim_pair_restitution(self, a, b, stat, errmsg) result(e)
    class(gg_simulation), intent(in) :: self
    integer, intent(in) :: a, b
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    real(c_double) :: e
    type(c_ptr) :: h
    e = ieee_value(e, ieee_quiet_nan)
    h = sim_handle(self, "gg_sim_get_pair_restitution", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_get_pair_restitution(h, int(a, c_int32_t), int(b, c_int32_t), e), &
                   "gg_sim_get_pair_restitution", stat, errmsg)
  end function

  !> Give the pair of species (a, b) (both orders) its own normal
  !> restitution e in [0, 1] for the rest of the run, or NaN to let it follow
  !> the collision model's again. On an error nothing changes.
  subroutine sim_set_pair_restitution(self, a, b, e, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer, intent(in) :: a, b
    real(c_double), intent(in) :: e
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_set_pair_restitution", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_set_pair_restitution(h, int(a, c_int32_t), int(b, c_int32_t), e), &
                   "gg_sim_set_pair_restitution", stat, errmsg)
  end subroutine

  !> Set the host's restitution law, used while the configuration's (or the
  !> collision model's) restitution_law is GG_RESTITUTION_HOST: `law` is a
  !> bind(c) function with the interface gg_restitution_law, called once per
  !> collision before it happens, with user_data (default c_null_ptr) passed
  !> back. It sets `normal` (in [0, 1]; it holds config%restitution on entry)
  !> and, for rough disks, may change `tangential` (in [-1, 1]; it holds the
  !> model's on entry), and returns GG_CONTINUE. Any other return, NaN, or a
  !> value out of its range fails the advance with stat =
  !> GG_ERR_CALLBACK_FAILED and a message naming the value and the
  !> collision; that collision has not happened, and the next advance asks
  !> again. Whatever user_data points at must live while the law is set.
  !> Checkpoints keep the law's kind, not the function.
  subroutine sim_set_restitution_law(self, law, user_data, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    procedure(gg_restitution_law) :: law
    type(c_ptr), intent(in), optional :: user_data
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h, user
    h = sim_handle(self, "gg_sim_set_restitution_callback", stat, errmsg)
    if (.not. c_associated(h)) return
    user = c_null_ptr
    if (present(user_data)) user = user_data
    call check_sim(h, gg_sim_set_restitution_callback(h, c_funloc(law), user), &
                   "gg_sim_set_restitution_callback", stat, errmsg)
  end subroutine

  !> Remove the host's law: an advance under GG_RESTITUTION_HOST then fails
  !> with GG_ERR_INVALID_ARGUMENT naming restitution_law.
  subroutine sim_remove_restitution_law(self, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_set_restitution_callback", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_set_restitution_callback(h, c_null_funptr, c_null_ptr), &
                   "gg_sim_set_restitution_callback", stat, errmsg)
  end subroutine
