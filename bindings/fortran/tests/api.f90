! SPDX-License-Identifier: GPL-3.0-or-later
! The Fortran layer of the binding against the library: errors through
! stat/errmsg with the handle's message, observers of every kind with user
! data (batches, stop, failure, removal), state get/set, collision model,
! checkpoints (bitwise continuation), attached and detached measurements,
! fits. Every check that fails prints its line and the test stops non-zero.
module api_observers
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  type, bind(c) :: counts
    integer(c_int64_t) :: collisions = 0, details = 0, kicks = 0, samples = 0, calls = 0
    integer(c_int64_t) :: stop_after = -1, fail_after = -1
    real(c_double) :: last_time = -1, dissipated = 0
    integer(c_int64_t) :: bad = 0   ! records that break an invariant
  end type
contains
  function on_collisions(user, sim, events, count) bind(c) result(r)
    type(c_ptr), value :: user, sim, events
    integer(c_int64_t), value :: count
    integer(c_int32_t) :: r
    type(counts), pointer :: c
    type(gg_collision_event), pointer :: ev(:)
    integer(c_int64_t) :: k
    call c_f_pointer(user, c)
    call gg_events(events, count, ev)
    c%calls = c%calls + 1
    do k = 1, count
      if (ev(k)%time < c%last_time .or. .not. ev(k)%normal_speed > 0 .or. ev(k)%i == ev(k)%j) c%bad = c%bad + 1
      c%last_time = ev(k)%time
      c%dissipated = c%dissipated + ev(k)%energy_dissipated
    end do
    c%collisions = c%collisions + count
    r = GG_CONTINUE
    if (c%stop_after >= 0 .and. c%collisions >= c%stop_after) r = GG_STOP
    if (c%fail_after >= 0 .and. c%collisions >= c%fail_after) r = 7
  end function

  function on_details(user, sim, events, count) bind(c) result(r)
    type(c_ptr), value :: user, sim, events
    integer(c_int64_t), value :: count
    integer(c_int32_t) :: r
    type(counts), pointer :: c
    type(gg_collision_detail), pointer :: ev(:)
    integer(c_int64_t) :: k
    real(c_double) :: vn
    call c_f_pointer(user, c)
    call gg_events(events, count, ev)
    do k = 1, count
      ! The normal speed of the basic record is n . (v_i - v_j) before.
      vn = ev(k)%normal(1) * (ev(k)%vi_before(1) - ev(k)%vj_before(1)) + &
           ev(k)%normal(2) * (ev(k)%vi_before(2) - ev(k)%vj_before(2))
      if (abs(vn - ev(k)%event%normal_speed) > 1e-9_c_double * abs(vn)) c%bad = c%bad + 1
    end do
    c%details = c%details + count
    r = GG_CONTINUE
  end function

  function on_kicks(user, sim, events, count) bind(c) result(r)
    type(c_ptr), value :: user, sim, events
    integer(c_int64_t), value :: count
    integer(c_int32_t) :: r
    type(counts), pointer :: c
    type(gg_kick_event), pointer :: ev(:)
    call c_f_pointer(user, c)
    call gg_events(events, count, ev)
    if (ev(count)%index /= c%kicks + count) c%bad = c%bad + 1
    c%kicks = c%kicks + count
    r = GG_CONTINUE
  end function

  ! Reads the state through a view of the callback's handle.
  function on_samples(user, sim, sample) bind(c) result(r)
    type(c_ptr), value :: user, sim, sample
    integer(c_int32_t) :: r
    type(counts), pointer :: c
    type(gg_sample_event), pointer :: s
    type(gg_simulation) :: view
    type(gg_stats) :: st
    call c_f_pointer(user, c)
    call c_f_pointer(sample, s)
    view = gg_simulation_view(sim)
    st = view%stats()
    if (s%index /= c%samples .or. abs(st%time - s%time) > 1e-12_c_double) c%bad = c%bad + 1
    c%samples = c%samples + 1
    r = GG_CONTINUE
  end function
end module

program api
  use, intrinsic :: iso_c_binding
  use, intrinsic :: iso_fortran_env, only: int8
  use granulargas
  use api_observers
  implicit none
  type(gg_config) :: cfg
  type(gg_simulation) :: sim, copy, loaded
  type(gg_measurement) :: energy, detached
  type(gg_stats) :: st, st2
  type(gg_collision_model) :: model
  type(counts), target :: cnt, cnt2
  type(gg_collision_event) :: fed(3)
  type(gg_fit) :: fit
  integer(c_int64_t) :: idc, idd, idk, ids, id2
  integer(int8), allocatable :: bytes(:)
  real(c_double), allocatable :: xy(:, :), v(:, :), sub_xy(:, :), series(:)
  real(c_double) :: worst, eps(5), gamma(5)
  character(len=200) :: msg
  integer :: stat, failures = 0, k

  ! -- errors: stat and errmsg, the handle's and the thread's messages
  ! (Impure functions one per check: the compiler may skip the second operand of .and.)
  call check(gg_status_message(GG_ERR_OVERLAP) /= "", "status string")
  call check(gg_status_message(12345) == "unknown status", "unknown status string")
  call check(gg_version_text() /= "", "version string")
  call check(gg_version() >= 200, "version number")
  cfg = gg_default_config()
  cfg%restitution = 1.5_c_double
  msg = ""
  call sim%create(cfg, stat=stat, errmsg=msg)
  call check(stat == GG_ERR_OUT_OF_RANGE .and. index(msg, "restitution") > 0, "bad config refused: " // trim(msg))
  call check(.not. c_associated(sim%handle), "no handle after a failed create")
  cfg = gg_default_config()
  call check(cfg%rotation_draws == GG_ROTATION_DRAWS_STREAM, "the stream's rotation draws by default")
  cfg%rotation_draws = 2
  call sim%create(cfg, stat=stat, errmsg=msg)
  call check(stat == GG_ERR_OUT_OF_RANGE .and. index(msg, "rotation_draws") > 0, "bad draws refused: " // trim(msg))
  cfg%rotation_draws = GG_ROTATION_DRAWS_KEYED
  call sim%create(cfg)
  cfg = sim%config()
  call check(cfg%rotation_draws == GG_ROTATION_DRAWS_KEYED, "keyed rotation draws read back")
  call sim%destroy()

  cfg = gg_default_config()
  cfg%n_particles = 256
  cfg%mass = 2
  call sim%create(cfg)
  call sim%advance_until(-1.0_c_double, stat=stat, errmsg=msg)
  call check(stat /= GG_OK .and. len_trim(msg) > 0, "advance_until into the past refused")
  call check(sim%last_error() == trim(msg), "errmsg is the handle's message")

  ! -- observers of every kind, batched
  call sim%observe_collisions(on_collisions, idc, user_data=c_loc(cnt), batch_size=16_c_int64_t)
  call sim%observe_collision_details(on_details, idd, user_data=c_loc(cnt), batch_size=5_c_int64_t)
  call sim%observe_kicks(on_kicks, idk, user_data=c_loc(cnt), batch_size=3_c_int64_t)
  call sim%observe_samples(on_samples, 0.01_c_double, ids, user_data=c_loc(cnt))
  call sim%advance_until(0.5_c_double)
  st = sim%stats()
  call check(cnt%collisions == st%collisions .and. cnt%details == st%collisions .and. st%collisions > 0, &
             "every collision delivered to both collision observers")
  call check(cnt%kicks == st%kicks .and. st%kicks == 250, "every kick delivered")
  call check(cnt%samples == 51, "samples at 0, 0.01, ..., 0.5")
  call check(cnt%bad == 0, "records consistent")
  call check(abs(cnt%dissipated - st%energy_dissipated) <= 1e-12_c_double * st%energy_dissipated, &
             "dissipated energy summed from the records")
  call check(cnt%calls < cnt%collisions, "batches of 16 take fewer calls than collisions")
  call sim%remove_observer(idd)
  call sim%remove_observer(idk)
  call sim%remove_observer(ids)
  call sim%remove_observer(ids, stat=stat)
  call check(stat == GG_ERR_NOT_FOUND, "removing twice is GG_ERR_NOT_FOUND")

  ! -- stop and failure from a callback
  cnt%stop_after = cnt%collisions + 10
  call sim%advance_time(1.0_c_double, stat=stat)
  call check(stat == GG_STOPPED, "an observer's GG_STOP gives GG_STOPPED")
  call sim%advance_time(0.0_c_double)   ! without stat, GG_STOPPED is not an error
  cnt%stop_after = -1
  cnt%fail_after = cnt%collisions + 1
  call sim%advance_collisions(100_c_int64_t, stat=stat, errmsg=msg)
  call check(stat == GG_ERR_CALLBACK_FAILED .and. len_trim(msg) > 0, "a callback's error value fails the run")
  cnt%fail_after = -1
  call sim%remove_observer(idc)

  ! -- state: get, set, subsets, validate, collision model
  call sim%positions(xy)
  call sim%velocities(v, GG_FRAME_COM)
  call check(size(xy, 2) == 256 .and. size(v, 1) == 2, "state arrays 2 x N")
  call sim%disks(10_c_int64_t, 3_c_int64_t, xy=sub_xy)
  call check(all(same(sub_xy, xy(:, 11:13))), "disks 10..12 (0-based) are columns 11..13")
  v = 2 * v
  call sim%set_velocities(v)
  st = sim%stats()
  call check(abs(st%kinetic_energy - 0.5_c_double * 2 * sum(v**2)) <= 1e-12_c_double * st%kinetic_energy, &
             "set_velocities: E = (1/2) m sum v^2 with m = 2")
  xy(:, 2) = xy(:, 1)
  call sim%set_positions(xy, stat=stat, errmsg=msg)
  call check(stat == GG_ERR_OVERLAP .and. len_trim(msg) > 0, "overlapping positions refused")
  call sim%set_positions(xy(:, 1:10), stat=stat)
  call check(stat == GG_ERR_ARRAY_LENGTH, "a short array refused")
  call sim%validate(worst)
  call check(worst < GG_OVERLAP_TOLERANCE, "valid state")
  model = sim%collision_model()
  call check(abs(model%restitution - 0.8_c_double) < 1e-15_c_double, "collision model read")
  model%restitution = 0.9_c_double
  call sim%set_collision_model(model)
  cfg = sim%config()
  call check(abs(cfg%restitution - 0.9_c_double) < 1e-15_c_double .and. cfg%diameter > 0, "config reflects the model")

  ! -- checkpoints: a loaded copy continues bitwise identically
  call sim%save_buffer(bytes)
  call copy%load_buffer(bytes)
  call sim%save_file("fortran_api_test.ggcp")
  call loaded%load_file("fortran_api_test.ggcp")
  call sim%advance_collisions(2000_c_int64_t)
  call copy%advance_collisions(2000_c_int64_t)
  call loaded%advance_collisions(2000_c_int64_t)
  st = sim%stats()
  st2 = copy%stats()
  call check(same(st%time, st2%time) .and. same(st%kinetic_energy, st2%kinetic_energy), "buffer checkpoint bitwise")
  st2 = loaded%stats()
  call check(same(st%time, st2%time) .and. same(st%energy_dissipated, st2%energy_dissipated), "file checkpoint bitwise")
  bytes(40) = not(bytes(40))
  call copy%load_buffer(bytes, stat=stat, errmsg=msg)
  call check(stat == GG_ERR_CHECKPOINT .and. c_associated(copy%handle), "damaged checkpoint refused, copy kept")
  call loaded%load_file("/nonexistent/dir/x", stat=stat)
  call check(stat == GG_ERR_IO, "missing file is GG_ERR_IO")
  call loaded%destroy()
  call check(.not. c_associated(loaded%handle), "destroyed")

  ! -- measurements: attached, results by name, errors
  call energy%create(sim, gg_default_measure_def(GG_MEASURE_ENERGY))
  call sim%advance_time(1.0_c_double)
  call energy%get("energy", series)
  call check(size(series) == 11, "energy sampled 11 times in 1.0 at interval 0.1")
  call check(energy%scalar("mean") > 0, "mean energy")
  call check(energy%result_count() > 5, "result count")
  call check(energy%result_name(0_c_int64_t) /= "", "result names")
  worst = energy%scalar("no such result", stat=stat, errmsg=msg)
  call check(stat == GG_ERR_NOT_FOUND .and. len_trim(msg) > 0, "unknown result name")
  call energy%reset()
  call energy%detach()

  ! -- a detached measurement fed by hand
  call detached%create_detached(sim%config(), gg_default_measure_def(GG_MEASURE_COLLISION_RATE))
  do k = 1, 3
    fed(k) = gg_collision_event(time=0.1_c_double * k, i=0, j=1, x=0.5_c_double, y=0.5_c_double, &
                                normal_speed=0.01_c_double, energy_dissipated=1e-5_c_double)
  end do
  call detached%feed_collisions(fed)
  call detached%feed_kicks([gg_kick_event(time=0.2_c_double, index=1, energy_injected=1e-4_c_double)])
  call sim%positions(xy)
  call sim%velocities(v)
  call detached%feed_sample(0.3_c_double, xy, v)
  call detached%feed_sample(0.4_c_double, xy, v(:, 1:3), stat=stat)
  call check(stat == GG_ERR_ARRAY_LENGTH, "mismatched sample arrays refused")
  call detached%get("count", series)
  call check(size(series) >= 1, "detached measurement has results")
  call detached%remove_baseline(stat=stat)
  call check(stat == GG_ERR_INVALID_ARGUMENT, "baseline only for structure measurements")

  ! -- fits (raw C layer)
  eps = [0.1_c_double, 0.3_c_double, 0.5_c_double, 0.7_c_double, 0.9_c_double]
  gamma = 2 + 3 / (1 - eps)**0.5_c_double
  fit = gg_new_fit()
  call check(gg_fit_collision_rate(eps, gamma, c_null_ptr, 5_c_int64_t, fit) == GG_OK, "collision-rate fit")
  call check(abs(fit%params(3) - 0.5_c_double) < 1e-6_c_double, "fit recovers c = 0.5")

  ! -- a second simulation and views: assignment never double-frees
  cfg = gg_default_config()
  cfg%n_particles = 64
  call copy%create(cfg)
  call copy%observe_collisions(on_collisions, id2, user_data=c_loc(cnt2))
  call copy%advance_events(100_c_int64_t)
  st = copy%stats()
  call check(st%events == 100 .and. cnt2%collisions == st%collisions, "advance_events")
  call check(gg_sim_destroy(c_null_ptr) == GG_OK, "destroying NULL is a no-op")

  ! Variables of a main program are not finalized at END PROGRAM (the
  ! standard's rule), nor are its allocatables freed: do it here, so that
  ! LeakSanitizer checks the binding and not that rule.
  call energy%destroy()
  call detached%destroy()
  call copy%destroy()
  call sim%destroy()
  call check(.not. c_associated(sim%handle), "sim destroyed")
  deallocate(bytes, xy, v, sub_xy, series)

  print '(a,i0)', 'fortran api test: failures ', failures
  if (failures /= 0) error stop 1
contains
  ! Bitwise equality (what checkpoints and copies promise), not ==.
  elemental logical function same(a, b)
    real(c_double), intent(in) :: a, b
    same = transfer(a, 0_c_int64_t) == transfer(b, 0_c_int64_t)
  end function
  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      print '(2a)', 'FAILED: ', what
      failures = failures + 1
    end if
  end subroutine
end program
