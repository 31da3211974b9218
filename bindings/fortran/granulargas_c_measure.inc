! SPDX-License-Identifier: GPL-3.0-or-later
! The C functions of measure.h: built-in measurements and fits.
! Included by granulargas_c.f90 in module granulargas_c.
  interface
    function gg_measure_def_default(def, kind, struct_size) bind(c, name="gg_measure_def_default") result(r)
      import :: gg_measure_def, c_int32_t
      type(gg_measure_def), intent(inout) :: def
      integer(c_int32_t), value :: kind, struct_size
      integer(c_int32_t) :: r
    end function
    function gg_measure_create(sim, def, measure) bind(c, name="gg_measure_create") result(r)
      import :: gg_measure_def, c_ptr, c_int32_t
      type(c_ptr), value :: sim
      type(gg_measure_def), intent(in) :: def
      type(c_ptr), intent(inout) :: measure
      integer(c_int32_t) :: r
    end function
    function gg_measure_destroy(measure) bind(c, name="granulargas_fortran_measure_destroy") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: measure
      integer(c_int32_t) :: r
    end function
    function gg_measure_detach(measure) bind(c, name="gg_measure_detach") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: measure
      integer(c_int32_t) :: r
    end function
    function gg_measure_reset(measure) bind(c, name="gg_measure_reset") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: measure
      integer(c_int32_t) :: r
    end function
    function gg_measure_result_count(measure, count) bind(c, name="gg_measure_result_count") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      integer(c_int64_t), intent(out) :: count
      integer(c_int32_t) :: r
    end function
    function gg_measure_result_name(measure, index) bind(c, name="gg_measure_result_name") result(r)
      import :: c_ptr, c_int64_t
      type(c_ptr), value :: measure
      integer(c_int64_t), value :: index
      type(c_ptr) :: r
    end function
    function gg_measure_get_result_name(measure, index, name) bind(c, name="gg_measure_get_result_name") result(r)
      import :: c_ptr, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      integer(c_int64_t), value :: index
      type(c_ptr), intent(out) :: name
      integer(c_int32_t) :: r
    end function
    !> values: c_loc of `capacity` doubles, or c_null_ptr to ask for the length.
    function gg_measure_get(measure, name, values, capacity, length) bind(c, name="gg_measure_get") result(r)
      import :: c_ptr, c_char, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      character(kind=c_char), intent(in) :: name(*)
      type(c_ptr), value :: values
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: length
      integer(c_int32_t) :: r
    end function
    function gg_measure_get_scalar(measure, name, value) bind(c, name="gg_measure_get_scalar") result(r)
      import :: c_ptr, c_char, c_double, c_int32_t
      type(c_ptr), value :: measure
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), intent(out) :: value
      integer(c_int32_t) :: r
    end function
    function gg_measure_create_detached(config, def, measure) &
        bind(c, name="gg_measure_create_detached") result(r)
      import :: gg_config, gg_measure_def, c_ptr, c_int32_t
      type(gg_config), intent(in) :: config
      type(gg_measure_def), intent(in) :: def
      type(c_ptr), intent(inout) :: measure
      integer(c_int32_t) :: r
    end function
    function gg_measure_feed_collisions(measure, events, count) &
        bind(c, name="gg_measure_feed_collisions") result(r)
      import :: c_ptr, gg_collision_event, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      type(gg_collision_event), intent(in) :: events(*)
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: r
    end function
    function gg_measure_feed_kicks(measure, events, count) bind(c, name="gg_measure_feed_kicks") result(r)
      import :: c_ptr, gg_kick_event, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      type(gg_kick_event), intent(in) :: events(*)
      integer(c_int64_t), value :: count
      integer(c_int32_t) :: r
    end function
    function gg_measure_feed_sample(measure, time, positions, velocities, length) &
        bind(c, name="gg_measure_feed_sample") result(r)
      import :: c_ptr, c_double, c_int64_t, c_int32_t
      type(c_ptr), value :: measure
      real(c_double), value :: time
      real(c_double), intent(in) :: positions(*), velocities(*)
      integer(c_int64_t), value :: length
      integer(c_int32_t) :: r
    end function
    !> baseline: a measure handle, or c_null_ptr to remove the subtraction.
    function gg_measure_set_baseline(measure, baseline) bind(c, name="gg_measure_set_baseline") result(r)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: measure, baseline
      integer(c_int32_t) :: r
    end function
    function gg_fit_init(fit, struct_size) bind(c, name="gg_fit_init") result(r)
      import :: gg_fit, c_int32_t
      type(gg_fit), intent(inout) :: fit
      integer(c_int32_t), value :: struct_size
      integer(c_int32_t) :: r
    end function
    !> gamma_err: c_loc of n doubles, or c_null_ptr for an unweighted fit.
    function gg_fit_collision_rate(eps, gamma, gamma_err, n, fit) bind(c, name="gg_fit_collision_rate") result(r)
      import :: c_double, c_ptr, c_int64_t, c_int32_t, gg_fit
      real(c_double), intent(in) :: eps(*), gamma(*)
      type(c_ptr), value :: gamma_err
      integer(c_int64_t), value :: n
      type(gg_fit), intent(inout) :: fit
      integer(c_int32_t) :: r
    end function
    !> y_err: c_loc of n doubles, or c_null_ptr for an unweighted fit.
    function gg_fit_power_law(x, y, y_err, n, fit) bind(c, name="gg_fit_power_law") result(r)
      import :: c_double, c_ptr, c_int64_t, c_int32_t, gg_fit
      real(c_double), intent(in) :: x(*), y(*)
      type(c_ptr), value :: y_err
      integer(c_int64_t), value :: n
      type(gg_fit), intent(inout) :: fit
      integer(c_int32_t) :: r
    end function
  end interface
