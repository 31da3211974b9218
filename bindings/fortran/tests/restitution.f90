! SPDX-License-Identifier: GPL-3.0-or-later
! Collision records, pair restitutions and the host's restitution law
! through the Fortran layer, on a binary mixture of rough disks: every
! record names the species of its disks, applies the pair's restitution (or
! the law's answer) and beta, and its contact speed is t . g + r_i w_i + r_j w_j;
! a law that answers NaN, a value out of range or a failing status fails the
! advance with the collision not made, and a run whose law was mended ends
! bitwise where a twin that never failed does.
module restitution_fixture
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  ! What the law answers: mode 0 (e, beta), 1 NaN, 2 e = 1.5, 3 beta = 2, 4 a failing status.
  type, bind(c) :: law_data
    real(c_double) :: e = 0, beta = 0
    integer(c_int32_t) :: mode = 0, reserved = 0
    integer(c_int64_t) :: calls = 0, bad = 0
  end type
  ! What the records should show: e per pair of species, beta, the radii.
  type, bind(c) :: record_data
    real(c_double) :: e(2, 2) = 0, beta = 0, radius(2) = 0
    integer(c_int64_t) :: records = 0, cross = 0, spun = 0, bad = 0
  end type
  integer(c_int32_t), allocatable :: species_of(:)
contains
  function law(user, impact, normal, tangential) bind(c) result(r)
    type(c_ptr), value :: user
    type(gg_impact), intent(in) :: impact
    real(c_double), intent(inout) :: normal, tangential
    integer(c_int32_t) :: r
    type(law_data), pointer :: d
    real(c_double) :: zero
    call c_f_pointer(user, d)
    d%calls = d%calls + 1
    if (.not. impact%normal_speed > 0 .or. impact%species_i /= species_of(impact%i + 1) .or. &
        impact%species_j /= species_of(impact%j + 1)) d%bad = d%bad + 1
    zero = 0
    r = GG_CONTINUE
    normal = d%e
    tangential = d%beta
    select case (d%mode)
    case (1)
      normal = zero / zero
    case (2)
      normal = 1.5_c_double
    case (3)
      tangential = 2
    case (4)
      r = 3
    end select
  end function

  function on_records(user, sim, events, count) bind(c) result(r)
    type(c_ptr), value :: user, sim, events
    integer(c_int64_t), value :: count
    integer(c_int32_t) :: r
    type(record_data), pointer :: d
    type(gg_collision_record), pointer :: ev(:)
    integer(c_int64_t) :: k
    integer :: a, b
    real(c_double) :: gt, e
    call c_f_pointer(user, d)
    call gg_events(events, count, ev)
    do k = 1, count
      associate (x => ev(k), det => ev(k)%detail)
        a = x%species_i + 1
        b = x%species_j + 1
        if (x%species_i /= species_of(det%event%i + 1) .or. x%species_j /= species_of(det%event%j + 1)) then
          d%bad = d%bad + 1
          cycle
        end if
        if (a /= b) d%cross = d%cross + 1
        e = d%e(a, b)
        if (iand(det%flags, GG_COLLISION_TC_ELASTIC) /= 0) e = 1
        if (.not. same(det%restitution, e) .or. .not. same(x%tangential_restitution, d%beta)) d%bad = d%bad + 1
        gt = -det%normal(2) * (det%vi_before(1) - det%vj_before(1)) + &
             det%normal(1) * (det%vi_before(2) - det%vj_before(2)) + &
             d%radius(a) * x%wi_before + d%radius(b) * x%wj_before
        if (abs(gt - x%contact_tangential_speed) > 1e-9_c_double * (abs(gt) + 1e-300_c_double)) d%bad = d%bad + 1
        if (.not. same(x%wi_after, x%wi_before) .and. .not. same(x%wj_after, x%wj_before)) d%spun = d%spun + 1
      end associate
    end do
    d%records = d%records + count
    r = GG_CONTINUE
  end function

  ! Bitwise equality (reals compared exactly, on purpose).
  elemental logical function same(a, b)
    real(c_double), intent(in) :: a, b
    same = transfer(a, 0_c_int64_t) == transfer(b, 0_c_int64_t)
  end function
end module

program restitution
  use, intrinsic :: iso_c_binding
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan, ieee_is_nan
  use granulargas
  use restitution_fixture
  implicit none
  type(gg_simulation) :: sim, twin, view
  type(gg_config) :: c
  type(gg_stats) :: before, after
  type(gg_species_info) :: info
  type(law_data), target :: answer, twin_answer
  type(record_data), target :: expect
  real(c_double), allocatable :: xy(:, :), xy2(:, :), v(:, :), v2(:, :), w(:), w2(:)
  character(len=*), parameter :: words(4) = [character(len=16) :: "nan", "not in [0, 1]", "[-1, 1]", "returned 3"]
  real(c_double) :: e, e2
  character(len=512) :: msg
  integer(c_int64_t) :: id
  integer :: s, mode

  c = gg_default_config()
  c%n_particles = 200
  c%area_fraction = 0.15_c_double
  c%restitution = 0.9_c_double
  c%tangential_restitution = 0.5_c_double
  c%seed = 11
  call mixture(sim, c)
  call check(sim%species_count() == 2, "two species")
  call sim%species(species_of)

  ! ---- pair restitutions -------------------------------------------------------------
  call check(same(sim%pair_restitution(0, 1), 0.9_c_double), "a pair follows the configuration's restitution")
  call sim%set_pair_restitution(1, 0, 0.6_c_double)
  e = sim%pair_restitution(0, 1)
  e2 = sim%pair_restitution(1, 0)
  call check(same(e, 0.6_c_double) .and. same(e2, 0.6_c_double), "a pair's restitution, both orders")
  e = sim%pair_restitution(0, 0)
  e2 = sim%pair_restitution(1, 1)
  call check(same(e, 0.9_c_double) .and. same(e2, 0.9_c_double), "the other pairs unchanged")
  msg = ""
  call sim%set_pair_restitution(0, 1, 1.5_c_double, stat=s, errmsg=msg)
  call check(s == GG_ERR_OUT_OF_RANGE .and. index(msg, "restitution") > 0, "a restitution above 1 is refused")
  call check(same(sim%pair_restitution(0, 1), 0.6_c_double), "a refused restitution changes nothing")
  call sim%set_pair_restitution(0, 2, 0.5_c_double, stat=s)
  call check(s == GG_ERR_OUT_OF_RANGE, "a species that does not exist (set)")
  e = sim%pair_restitution(-1, 0, stat=s)
  call check(s == GG_ERR_OUT_OF_RANGE .and. ieee_is_nan(e), "a species that does not exist (get)")
  call sim%set_pair_restitution(0, 0, ieee_value(e, ieee_quiet_nan))
  call check(same(sim%pair_restitution(0, 0), 0.9_c_double), "NaN: the pair follows the model again")

  ! ---- collision records ----------------------------------------------------------------
  expect%e = reshape([0.9_c_double, 0.6_c_double, 0.6_c_double, 0.9_c_double], [2, 2])
  expect%beta = 0.5_c_double
  info = sim%species_info(0)
  expect%radius(1) = info%diameter / 2
  info = sim%species_info(1)
  expect%radius(2) = info%diameter / 2
  call sim%observe_collision_records(on_records, id, user_data=c_loc(expect), batch_size=16_c_int64_t)
  call sim%advance_collisions(3000_c_int64_t)
  call check(expect%records == 3000, "every collision recorded")
  call check(expect%bad == 0, "records: species, restitutions, contact speed")
  call check(expect%cross > 100 .and. expect%spun > 1000, "records of both pairs, spins that changed")
  call sim%remove_observer(id)

  ! ---- the host's law --------------------------------------------------------------------
  c%restitution_law = GG_RESTITUTION_HOST
  call mixture(sim, c)
  call sim%advance_collisions(10_c_int64_t, stat=s, errmsg=msg)
  call check(s == GG_ERR_INVALID_ARGUMENT .and. index(msg, "no restitution callback") > 0, &
             "the host law without a function")
  answer = law_data(e=0.7_c_double, beta=0.2_c_double)
  call sim%set_restitution_law(law, user_data=c_loc(answer))
  expect = record_data(e=0.7_c_double, beta=0.2_c_double, radius=expect%radius)
  call sim%observe_collision_records(on_records, id, user_data=c_loc(expect))
  call sim%advance_collisions(2000_c_int64_t)
  call check(answer%calls == 2000 .and. answer%bad == 0, "the law asked once per collision, told the species")
  call check(expect%records == 2000 .and. expect%bad == 0, "records apply the law's e and beta")
  do mode = 1, 4
    answer%mode = mode
    before = sim%stats()
    call sim%velocities(v)
    call sim%angular_velocities(w)
    msg = ""
    call sim%advance_collisions(100_c_int64_t, stat=s, errmsg=msg)
    after = sim%stats()
    call sim%velocities(v2)
    call sim%angular_velocities(w2)
    call check(s == GG_ERR_CALLBACK_FAILED .and. index(msg, trim(words(mode))) > 0, &
               "a bad answer fails the advance, named: " // trim(words(mode)))
    ! Kicks change velocities only; a refused collision changes neither.
    call check(after%collisions == before%collisions .and. all(same(w, w2)) .and. &
               (after%kicks /= before%kicks .or. all(same(v, v2))), &
               "the collision a bad answer refused has not happened")
  end do
  answer%mode = 0
  call sim%advance_collisions(1000_c_int64_t)

  ! The twin never failed: 3000 collisions under the same law.
  call mixture(twin, c)
  twin_answer = law_data(e=0.7_c_double, beta=0.2_c_double)
  call twin%set_restitution_law(law, user_data=c_loc(twin_answer))
  call twin%advance_collisions(3000_c_int64_t)
  call sim%positions(xy)
  call twin%positions(xy2)
  call sim%velocities(v)
  call twin%velocities(v2)
  call check(all(same(xy, xy2)) .and. all(same(v, v2)), "a mended law continues bitwise as one that never failed")

  call sim%remove_restitution_law()
  call sim%advance_collisions(10_c_int64_t, stat=s)
  call check(s == GG_ERR_INVALID_ARGUMENT, "a removed law")
  view = sim%view()
  call sim%destroy()
  call view%set_restitution_law(law, stat=s)
  call check(s == GG_ERR_NULL_POINTER, "a law on a destroyed simulation")
  call view%set_pair_restitution(0, 1, 0.5_c_double, stat=s)
  call check(s == GG_ERR_NULL_POINTER, "a pair restitution on a destroyed simulation")
  ! The main program's variables are never finalized or deallocated.
  call twin%destroy()
  deallocate(species_of, xy, xy2, v, v2, w, w2)
  print '(a)', "fortran_restitution: all checks passed"
contains
  subroutine mixture(s, c)
    type(gg_simulation), intent(inout) :: s
    type(gg_config), intent(in) :: c
    call s%create_mixture([150_c_int64_t, 50_c_int64_t], c, diameters=[1.0_c_double, 1.5_c_double], &
                          masses=[1.0_c_double, 3.0_c_double])
  end subroutine
  include 'check_or_stop.inc'
end program
