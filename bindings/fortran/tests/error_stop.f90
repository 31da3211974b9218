! SPDX-License-Identifier: GPL-3.0-or-later
! Without `stat`, a failing call stops the program with the library's
! message, as a Fortran intrinsic statement does (CTest matches the message
! and requires the non-zero exit of ERROR STOP).
program error_stop
  use, intrinsic :: iso_c_binding
  use granulargas
  implicit none
  type(gg_config) :: cfg
  type(gg_simulation) :: sim
  cfg = gg_default_config()
  cfg%restitution = 1.5_c_double
  call sim%create(cfg)
  print '(a)', 'not reached: the bad configuration was accepted'
end program
