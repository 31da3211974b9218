# SPDX-License-Identifier: GPL-3.0-or-later
# A Fortran consumer project: find_package(granulargas COMPONENTS fortran)
# and the imported target granulargas::fortran (module and library).
cmake_minimum_required(VERSION 3.20)
project(granulargas_fortran_consumer LANGUAGES Fortran)
find_package(granulargas 0.2 REQUIRED COMPONENTS fortran)
add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../consumer.f90)
target_link_libraries(consumer PRIVATE granulargas::fortran)
