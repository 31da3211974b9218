! SPDX-License-Identifier: GPL-3.0-or-later
! The Fortran layer's table of handles (handle_table.c), for module
! granulargas only (it makes these names private).
module granulargas_table
  use, intrinsic :: iso_c_binding
  implicit none
  interface
    function table_serial() bind(c, name="granulargas_fortran_serial") result(r)
      import :: c_int64_t
      integer(c_int64_t) :: r
    end function
    function table_add(handle, kind, owner) bind(c, name="granulargas_fortran_add") result(r)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: handle
      integer(c_int32_t), value :: kind
      integer(c_int64_t), value :: owner
      integer(c_int64_t) :: r
    end function
    ! Pure: they only read the table (under its lock), so that alive() and
    ! owns() are pure and may appear in any expression.
    pure function table_get(key, kind) bind(c, name="granulargas_fortran_get") result(r)
      import :: c_ptr, c_int32_t, c_int64_t
      integer(c_int64_t), value :: key
      integer(c_int32_t), value :: kind
      type(c_ptr) :: r
    end function
    pure function table_owns(key, kind, serial) bind(c, name="granulargas_fortran_owns") result(r)
      import :: c_int32_t, c_int64_t
      integer(c_int64_t), value :: key, serial
      integer(c_int32_t), value :: kind
      integer(c_int32_t) :: r
    end function
    subroutine table_give(key, kind, serial) bind(c, name="granulargas_fortran_give")
      import :: c_int32_t, c_int64_t
      integer(c_int64_t), value :: key, serial
      integer(c_int32_t), value :: kind
    end subroutine
    function table_destroy(key, kind) bind(c, name="granulargas_fortran_destroy") result(r)
      import :: c_int32_t, c_int64_t
      integer(c_int64_t), value :: key
      integer(c_int32_t), value :: kind
      integer(c_int32_t) :: r
    end function
  end interface
end module granulargas_table
