! SPDX-License-Identifier: GPL-3.0-or-later
! The "name value" lines of the reference scenarios' Fortran programs, as
! the C programs print them; included after their `contains`.
  subroutine line(name, value)  ! 17 significant digits, as C's %.17g
    character(len=*), intent(in) :: name
    real(c_double), intent(in) :: value
    character(len=40) :: buf
    write(buf, '(es24.16e3)') value
    print '(a,1x,a)', name, trim(adjustl(buf))
  end subroutine
  subroutine iline(name, value)
    character(len=*), intent(in) :: name
    integer(c_int64_t), intent(in) :: value
    print '(a,1x,i0)', name, value
  end subroutine
  function itoa(i) result(s)
    integer, intent(in) :: i
    character(len=:), allocatable :: s
    character(len=12) :: buf
    write(buf, '(i0)') i
    s = trim(buf)
  end function
