# SPDX-License-Identifier: GPL-3.0-or-later
# The Fortran 2008 binding: built, installed and tested when a Fortran
# compiler exists (gfortran on Debian). Installs
#   lib/libgranulargas_fortran.a                (the modules' code and the table of handles)
#   include/granulargas/fortran/granulargas.mod, granulargas_c.mod (compiler-specific, gfortran's)
#   include/granulargas/fortran/granulargas_c.f90, granulargas_table.f90, granulargas.f90, their
#                                               *.inc files and handle_table.c (to rebuild it with
#                                               another compiler)
#   lib/pkgconfig/granulargas-fortran.pc, and granulargas::fortran for find_package.
include(CheckLanguage)
check_language(Fortran)
if(NOT CMAKE_Fortran_COMPILER OR GG_FUZZ)
  message(STATUS "No Fortran compiler (or a fuzz build): the Fortran binding is not built")
  return()
endif()
enable_language(Fortran)

set(GG_FORTRAN_FLAGS -std=f2008 -Wall -Wextra -Werror
    # Observer callbacks have a fixed interface and rarely use every argument.
    -Wno-unused-dummy-argument)
set(GG_FORTRAN_MODDIR ${CMAKE_INSTALL_INCLUDEDIR}/granulargas/fortran)

# The two modules' sources, split by concept into include files (one
# module each, so that hosts' code `use granulargas` as before).
set(GG_FORTRAN_C_INCLUDES granulargas_c_sim.inc granulargas_c_mixture.inc granulargas_c_measure.inc)
set(GG_FORTRAN_INCLUDES granulargas_errors.inc granulargas_handle.inc granulargas_state.inc
    granulargas_observers.inc granulargas_species.inc granulargas_restitution.inc granulargas_measurement.inc
    granulargas_shear.inc)
add_library(granulargas_fortran STATIC granulargas_c.f90 granulargas_table.f90 granulargas.f90 handle_table.c)
set_target_properties(granulargas_fortran PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME fortran
  Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modules)
target_compile_options(granulargas_fortran PRIVATE
  $<$<COMPILE_LANGUAGE:Fortran>:${GG_FORTRAN_FLAGS}> $<$<COMPILE_LANGUAGE:C>:${GG_WARNINGS}>)
find_package(Threads REQUIRED)
target_include_directories(granulargas_fortran PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/modules>
  $<INSTALL_INTERFACE:${GG_FORTRAN_MODDIR}>)
# The table of handles takes a pthread mutex: the thread flag as a plain
# flag (empty with glibc >= 2.34), not the Threads::Threads target, which a
# Fortran-only consumer's find_package could not provide.
target_link_libraries(granulargas_fortran PUBLIC granulargas ${CMAKE_THREAD_LIBS_INIT})
add_library(granulargas::fortran ALIAS granulargas_fortran)

install(TARGETS granulargas_fortran EXPORT granulargasFortranTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/modules/granulargas.mod ${CMAKE_CURRENT_BINARY_DIR}/modules/granulargas_c.mod
              ${CMAKE_CURRENT_BINARY_DIR}/modules/granulargas_table.mod
              granulargas_c.f90 ${GG_FORTRAN_C_INCLUDES} granulargas_table.f90 granulargas.f90
              ${GG_FORTRAN_INCLUDES} handle_table.c
        DESTINATION ${GG_FORTRAN_MODDIR})
install(EXPORT granulargasFortranTargets NAMESPACE granulargas:: DESTINATION ${GG_CMAKE_DIR})
configure_file(granulargas-fortran.pc.in ${PROJECT_BINARY_DIR}/granulargas-fortran.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/granulargas-fortran.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

function(gg_fortran_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE granulargas_fortran)
  target_compile_options(${name} PRIVATE
    $<$<COMPILE_LANGUAGE:Fortran>:${GG_FORTRAN_FLAGS}> $<$<COMPILE_LANGUAGE:C>:${GG_WARNINGS}>)
  set_target_properties(${name} PROPERTIES Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modules_${name})
endfunction()

if(GG_BUILD_EXAMPLES)
  gg_fortran_program(gg_fortran_reference examples/reference.f90)
  gg_fortran_program(gg_fortran_reference_mixture examples/reference_mixture.f90)
  # Cost per collision event of per-event and batched callbacks (not a test).
  gg_fortran_program(gg_fortran_bench_observer bench/cost_per_event.f90)
  add_executable(gg_c_bench_observer bench/cost_per_event.c)
  target_link_libraries(gg_c_bench_observer PRIVATE granulargas)
  target_compile_options(gg_c_bench_observer PRIVATE ${GG_WARNINGS})
endif()

if(GG_BUILD_TESTS)
  gg_fortran_program(fortran_layout tests/layout.f90 tests/layout_c.c)
  add_test(NAME fortran_layout COMMAND fortran_layout)
  gg_fortran_program(fortran_api tests/api.f90)
  add_test(NAME fortran_api COMMAND fortran_api WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # Misuse of handle variables (a = a, raw destroy, views, sim = make()).
  gg_fortran_program(fortran_misuse tests/misuse.f90)
  add_test(NAME fortran_misuse COMMAND fortran_misuse)
  gg_fortran_program(fortran_mixture tests/mixture.f90)
  add_test(NAME fortran_mixture COMMAND fortran_mixture)
  # Collision records, pair restitutions and the host's restitution law.
  gg_fortran_program(fortran_restitution tests/restitution.f90)
  add_test(NAME fortran_restitution COMMAND fortran_restitution)
  # Walls, gravity, the vibrating wall and the wall observer.
  gg_fortran_program(fortran_walls tests/walls.f90)
  add_test(NAME fortran_walls COMMAND fortran_walls)
  gg_fortran_program(fortran_shear tests/shear.f90)
  add_test(NAME fortran_shear COMMAND fortran_shear WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  gg_fortran_program(fortran_error_stop tests/error_stop.f90)
  # ERROR STOP exits non-zero (WILL_FAIL) after printing the message (checked by a
  # second test on the output, as CTest cannot require both of one run).
  add_test(NAME fortran_error_stop COMMAND fortran_error_stop)
  add_test(NAME fortran_error_stop_message COMMAND fortran_error_stop)
  set_tests_properties(fortran_error_stop PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(fortran_error_stop_message PROPERTIES
    PASS_REGULAR_EXPRESSION "granulargas: gg_sim_create: [^\n]*: [^\n]*restitution"
    FAIL_REGULAR_EXPRESSION "not reached")
  set_tests_properties(fortran_layout fortran_api fortran_misuse fortran_mixture fortran_restitution
                       fortran_walls fortran_shear fortran_error_stop fortran_error_stop_message
                       PROPERTIES LABELS "api;fortran" TIMEOUT 120)
  if(GG_BUILD_EXAMPLES)
    add_test(NAME fortran_reference
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/compare_reference.py
                     $<TARGET_FILE:gg_reference_scenario> $<TARGET_FILE:gg_fortran_reference>)
    set_tests_properties(fortran_reference PROPERTIES LABELS "api;fortran" TIMEOUT 300)
    # The mixture of rough disks with collision records: bit for bit (rtol 0).
    add_test(NAME fortran_reference_mixture
             COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bindings/reference/compare.py --rtol 0
                     -- $<TARGET_FILE:gg_reference_mixture> -- $<TARGET_FILE:gg_fortran_reference_mixture>)
    set_tests_properties(fortran_reference_mixture PROPERTIES LABELS "api;fortran" TIMEOUT 300)
  endif()
endif()
