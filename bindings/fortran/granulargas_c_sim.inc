! SPDX-License-Identifier: GPL-3.0-or-later
! The C functions of the library, the configuration and the simulation:
! lifecycle, advance, state, collision model, checkpoints, observers.
! Included by granulargas_c.f90 in module granulargas_c.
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
    function gg_shear_stress_init(stress, struct_size) bind(c, name="gg_shear_stress_init") result(r)
      import :: gg_shear_stress, c_int32_t
      type(gg_shear_stress), intent(inout) :: stress
      integer(c_int32_t), value :: struct_size
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_shear_stress(sim, out) bind(c, name="gg_sim_get_shear_stress") result(r)
      import :: c_ptr, gg_shear_stress, c_int32_t
      type(c_ptr), value :: sim
      type(gg_shear_stress), intent(inout) :: out
      integer(c_int32_t) :: r
    end function
    function gg_sim_reset_shear_stress(sim) bind(c, name="gg_sim_reset_shear_stress") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t) :: r
    end function
    function gg_sim_get_velocity_profile(sim, bins, u, counts, length) &
        bind(c, name="gg_sim_get_velocity_profile") result(r)
      import :: c_ptr, c_int32_t, c_int64_t, c_double
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: bins
      real(c_double), intent(out) :: u(*)
      integer(c_int64_t), intent(out) :: counts(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    function gg_sim_set_threads(sim, threads) bind(c, name="gg_sim_set_threads") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: sim
      integer(c_int32_t), value :: threads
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
  end interface
