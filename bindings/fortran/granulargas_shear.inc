! SPDX-License-Identifier: GPL-3.0-or-later
! (included by granulargas.f90) A sheared gas (gg_config%shear_rate > 0,
! Lees-Edwards boundaries; docs/shear.md): its stress and velocity profile;
! and the thread count of the kicks.

  !> The stress, temperature and boundary work now (gg_sim_get_shear_stress,
  !> O(N)): components xx, xy, yx, yy; the pressure tensor is kinetic +
  !> collisional (its yx component < 0 under shear). stat =
  !> GG_ERR_INVALID_ARGUMENT for a scene without shear.
  function sim_shear_stress(self, stat, errmsg) result(s)
    class(gg_simulation), intent(in) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(gg_shear_stress) :: s
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_get_shear_stress", stat, errmsg)
    if (.not. c_associated(h)) return
    s%struct_size = int(c_sizeof(s), c_int32_t)
    call check_sim(h, gg_sim_get_shear_stress(h, s), "gg_sim_get_shear_stress", stat, errmsg)
  end function

  !> Start a new collisional average now (gg_shear_stress%since).
  subroutine sim_reset_shear_stress(self, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_reset_shear_stress", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_reset_shear_stress(h), "gg_sim_reset_shear_stress", stat, errmsg)
  end subroutine

  !> The mean lab-frame velocity of the disks in each of `bins` equal slabs
  !> of y, from y = 0 up (gg_sim_get_velocity_profile): u(1:2, b) = (u_x,
  !> u_y) of slab b (NaN when empty), counts(b) its disks. With shear, u_x
  !> is about shear_rate (y - L/2). stat = GG_ERR_OUT_OF_RANGE for bins
  !> outside [1, N].
  subroutine sim_velocity_profile(self, bins, u, counts, stat, errmsg)
    class(gg_simulation), intent(in) :: self
    integer, intent(in) :: bins
    real(c_double), allocatable, intent(out) :: u(:, :)
    integer(c_int64_t), allocatable, intent(out), optional :: counts(:)
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    integer(c_int64_t), allocatable :: c(:)
    type(c_ptr) :: h
    allocate(u(2, max(bins, 0)), c(max(bins, 0)))
    h = sim_handle(self, "gg_sim_get_velocity_profile", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_get_velocity_profile(h, int(bins, c_int32_t), u, c, int(size(u), c_int64_t)), &
                   "gg_sim_get_velocity_profile", stat, errmsg)
    if (present(counts)) call move_alloc(c, counts)
  end subroutine

  !> Run this simulation's kicks on `threads` threads from now on (1 to
  !> GG_MAX_THREADS, gg_sim_set_threads): the trajectory is the one
  !> thread's bit for bit, only the speed changes. A simulation loaded from
  !> a checkpoint runs on 1 until this is called. Not during an advance.
  subroutine sim_set_threads(self, threads, stat, errmsg)
    class(gg_simulation), intent(inout) :: self
    integer, intent(in) :: threads
    integer, intent(out), optional :: stat
    character(len=*), intent(inout), optional :: errmsg
    type(c_ptr) :: h
    h = sim_handle(self, "gg_sim_set_threads", stat, errmsg)
    if (.not. c_associated(h)) return
    call check_sim(h, gg_sim_set_threads(h, int(threads, c_int32_t)), "gg_sim_set_threads", stat, errmsg)
  end subroutine
