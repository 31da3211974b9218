! SPDX-License-Identifier: GPL-3.0-or-later
! A failed check of a test program: its name printed, the program stopped
! non-zero (ERROR STOP). Included after the program's `contains`.
  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (ok) return
    print '(2a)', "FAILED: ", what
    error stop 1
  end subroutine
