find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)

# Each test is one C program against the shared library's public interface.
# Labels: "api" (contract), "physics" (asserts physical laws), "slow" (over
# about ten seconds in a Release build).
function(gg_add_test name labels)
  add_executable(${name} ${name}.c)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE granulargas PkgConfig::CMOCKA PkgConfig::GSL m)
  target_compile_options(${name} PRIVATE ${GG_WARNINGS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT 600)
endfunction()

gg_add_test(test_api "api")
# Hostile and careless use of the 0.1.0 interface, one concept a program
# (tests/support/hostile.h).
find_package(Threads REQUIRED)
gg_add_test(test_hostile "api")
gg_add_test(test_hostile_values "api")
gg_add_test(test_hostile_files "api")
gg_add_test(test_hostile_measure "api")
gg_add_test(test_hostile_threads "api")
# test_threads lowers the split threshold (tests/support/split_threshold.cpp):
# linked to the static library alone, whose internals that reaches.
add_executable(test_threads test_threads.c support/split_threshold.cpp)
target_include_directories(test_threads PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(test_threads PRIVATE granulargas_static PkgConfig::CMOCKA PkgConfig::GSL m)
target_compile_options(test_threads PRIVATE ${GG_WARNINGS})
add_test(NAME test_threads COMMAND test_threads)
set_tests_properties(test_threads PROPERTIES LABELS "api;physics" TIMEOUT 600)
target_link_libraries(test_hostile_threads PRIVATE Threads::Threads)
gg_add_test(test_collision_rule "physics")
gg_add_test(test_elastic "physics")
gg_add_test(test_driven "physics")
gg_add_test(test_reproducibility "api;physics")
gg_add_test(test_observers "api")
gg_add_test(test_stop_request "api")
target_link_libraries(test_stop_request PRIVATE Threads::Threads)
gg_add_test(test_details "api;physics")
gg_add_test(test_contract "api")
gg_add_test(test_measure_core "api;physics")
gg_add_test(test_checkpoint "api;physics")
gg_add_test(test_checkpoint_formats "api;physics")
target_compile_definitions(test_checkpoint_formats PRIVATE GG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gg_add_test(test_stress "stress")
gg_add_test(test_measure_tracers "physics")
gg_add_test(test_measure_dissipation "physics")
gg_add_test(test_measure_dissipation_places "physics")
gg_add_test(test_measure_velocity "physics")
gg_add_test(test_measure_fit "api;physics")
gg_add_test(test_measure_correlations "physics")
gg_add_test(test_measure_structure "physics")
gg_add_test(test_measure_repeats "api;physics")
gg_add_test(test_storage_order "api;physics")
gg_add_test(test_mixture "api;physics")
gg_add_test(test_mixture_limits "api")
gg_add_test(test_rough "api;physics")
gg_add_test(test_restitution_law "api;physics")
gg_add_test(test_kinetic_theory "physics")
gg_add_test(test_walls "api;physics")
gg_add_test(test_gravity "api;physics")
gg_add_test(test_profile_axis "api;physics")
gg_add_test(test_vibrating_wall "api;physics;stress")
gg_add_test(test_sawtooth_wall "api;physics")
gg_add_test(test_keyed_rotation "api;physics")
target_compile_definitions(test_keyed_rotation PRIVATE GG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gg_add_test(test_shear "api;physics")
gg_add_test(test_shear_driven "api;physics")
gg_add_test(test_vibrated_bed "physics")
gg_add_test(test_wall_events "api;physics")
gg_add_test(test_rough_walls "api;physics")
target_compile_definitions(test_rough_walls PRIVATE GG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gg_add_test(test_usf_theory "physics")
gg_add_test(test_enskog_viscosity "physics")
# Internal units, compiled from their sources (not part of the C API): data
# structures whose correctness the physics tests can only see indirectly.
function(gg_add_unit_test name)
  add_executable(${name} internal/${name}.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE PkgConfig::CMOCKA)
  target_compile_options(${name} PRIVATE ${GG_WARNINGS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "unit" TIMEOUT 600)
endfunction()
gg_add_unit_test(test_indexed_heap ${PROJECT_SOURCE_DIR}/src/calendar/indexed_heap.cpp)
gg_add_unit_test(test_calendar_queue ${PROJECT_SOURCE_DIR}/src/calendar/calendar_queue.cpp
                 ${PROJECT_SOURCE_DIR}/src/calendar/indexed_heap.cpp)
gg_add_unit_test(test_cell_grid ${PROJECT_SOURCE_DIR}/src/geometry/cell_grid.cpp)
gg_add_unit_test(test_wall_contact)  # collision/wall_contact.hpp: header only
set(GG_PARALLEL_SOURCES ${PROJECT_SOURCE_DIR}/src/parallel/window_groups.cpp
    ${PROJECT_SOURCE_DIR}/src/parallel/pair_search.cpp ${PROJECT_SOURCE_DIR}/src/parallel/active_set.cpp
    ${PROJECT_SOURCE_DIR}/src/parallel/seeded_groups.cpp)
gg_add_unit_test(test_window_groups ${GG_PARALLEL_SOURCES})
# The engine with the whole library's objects (static): its guards, and its
# near list against the grid.
function(gg_add_engine_test name labels timeout)
  add_executable(${name} internal/${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include
                             ${PROJECT_BINARY_DIR}/include ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE granulargas_static PkgConfig::CMOCKA)
  target_compile_options(${name} PRIVATE ${GG_WARNINGS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
endfunction()
gg_add_engine_test(test_engine_guards "unit" 60)
gg_add_engine_test(test_near_list "unit;physics" 120)
gg_add_engine_test(test_near_list_walls "unit;physics" 120)
gg_add_engine_test(test_near_list_shear "unit;physics" 120)
# The groups of a window (src/parallel) against the engine's collisions,
# through the C API.
gg_add_engine_test(test_window_groups_engine "unit;physics" 120)
target_include_directories(test_window_groups_engine PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
gg_add_engine_test(test_kick_pass "unit" 60)
gg_add_engine_test(test_threads_engine "unit" 120)
gg_add_engine_test(test_group_windows "unit" 120)
target_include_directories(test_threads_engine PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gg_add_engine_test(test_saved_state "unit;api" 120)
gg_add_engine_test(test_keyed_draws "unit;physics" 120)

# gg_checksum's scenes with the kick's split passes forced, on 1, 2 and 4
# threads: the serial run's bits (bench/checksum_split.cpp). --quick (a
# tenth of the events, a few seconds) in the suite, which also runs under
# the sanitizers and at -O0; the full length is
# `tests/threads/check_checksum_split.sh build/bench/gg_checksum`.
if(TARGET gg_checksum)
  add_test(NAME checksum_split
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/threads/check_checksum_split.sh $<TARGET_FILE:gg_checksum> --quick)
  set_tests_properties(checksum_split PROPERTIES LABELS "api;physics" TIMEOUT 600)
endif()

add_custom_target(stress-long COMMAND test_stress --long DEPENDS test_stress USES_TERMINAL
                  COMMENT "Long stress runs: N = 10^6 and 10^9 collisions (about an hour)")

# Packaging: install into a temporary prefix and link hosts against it.
# The Fortran host needs gfortran (installed by the README's first command).
# Not in sanitizer builds: uninstrumented hosts cannot load an ASan library.
if(NOT GG_SANITIZE)
  find_program(GG_GFORTRAN gfortran REQUIRED)
  add_test(NAME install_and_link
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.sh
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
  set_tests_properties(install_and_link PROPERTIES LABELS "packaging" TIMEOUT 300)
endif()

# The ABI promise: a host compiled against the 0.1.0 headers alone (linked by
# file, so that no newer header is on its include path), run against this
# library.
add_executable(test_abi_host_0_1_0 abi/host_0_1_0.c)
target_include_directories(test_abi_host_0_1_0 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi/v0_1_0)
target_link_libraries(test_abi_host_0_1_0 PRIVATE $<TARGET_FILE:granulargas> PkgConfig::CMOCKA m)
add_dependencies(test_abi_host_0_1_0 granulargas)
target_compile_options(test_abi_host_0_1_0 PRIVATE ${GG_WARNINGS})
set_target_properties(test_abi_host_0_1_0 PROPERTIES BUILD_RPATH $<TARGET_FILE_DIR:granulargas>)
add_test(NAME test_abi_host_0_1_0 COMMAND test_abi_host_0_1_0)
set_tests_properties(test_abi_host_0_1_0 PROPERTIES LABELS "api;packaging")

# ABI hygiene: only gg_* is exported, at version node GRANULARGAS_<major>.
add_test(NAME exported_symbols
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_exports.sh
                 $<TARGET_FILE:granulargas> ${PROJECT_VERSION_MAJOR})
set_tests_properties(exported_symbols PROPERTIES LABELS "packaging")
# The release's numbers agree: CHANGELOG.md's top entry, the version, the
# functions added beyond the 0.1.0 baseline, struct sizes, checkpoint formats.
add_test(NAME release_consistency
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/abi/check_release.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE_DIR:granulargas>)
set_tests_properties(release_consistency PROPERTIES LABELS "packaging")

# Every public header compiles on its own as C99 and as C++17, pedantic: a
# translation unit that includes only that header (plus one declaration,
# since ISO C forbids an empty translation unit).
file(GLOB GG_PUBLIC_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/granulargas/*.h)
list(APPEND GG_PUBLIC_HEADERS granulargas/version.h)
foreach(header ${GG_PUBLIC_HEADERS})
  get_filename_component(stem ${header} NAME_WE)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/header_${stem}.c)
  file(WRITE ${tu} "#include \"${header}\"\ntypedef int gg_header_${stem}_is_self_contained;\n")
  set(flags -Wall -Wextra -pedantic -Werror -fsyntax-only
      -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include)
  add_test(NAME header_c99_${stem} COMMAND ${CMAKE_C_COMPILER} -std=c99 ${flags} -x c ${tu})
  add_test(NAME header_cxx17_${stem} COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 ${flags} -x c++ ${tu})
  set_tests_properties(header_c99_${stem} header_cxx17_${stem} PROPERTIES LABELS "packaging")
endforeach()

# Include arrows between the folders of src/ point down the layers only.
add_test(NAME include_layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/structure/include_layers.sh
                                     ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(include_layers PROPERTIES LABELS "packaging")
# The same for the program's library: base, scene, replica, run, sweep, paper.
add_test(NAME program_include_layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/structure/include_layers.sh
                                             ${PROJECT_SOURCE_DIR}/programs/granulargas/lib
                                             "common=0 base=0 scene=1 replica=2 run=3 sweep=4 paper=5")
set_tests_properties(program_include_layers PROPERTIES LABELS "packaging")

# The README's first program is examples/first.c, verbatim.
add_test(NAME readme_first_program
         COMMAND ${PROJECT_SOURCE_DIR}/examples/first_program.sh --check)
set_tests_properties(readme_first_program PROPERTIES LABELS "packaging")

# The granulargas program.
if(TARGET granulargas_program)
  add_subdirectory(program)
endif()

# Kinetic theory: the formulas' limits and short physics checks (test), and
# the generator of docs/kinetic_theory.md (gg_kinetic_theory; its quick mode
# as a test that it runs).
add_executable(gg_kinetic_theory theory/kinetic_theory.c theory/report.c theory/runs.c
               theory/experiments_mixture.c theory/experiments_cooling.c theory/experiments_rough.c)
target_link_libraries(gg_kinetic_theory PRIVATE granulargas m)
target_compile_options(gg_kinetic_theory PRIVATE ${GG_WARNINGS})
add_test(NAME kinetic_theory_quick
         COMMAND gg_kinetic_theory --quick ${CMAKE_CURRENT_BINARY_DIR}/kinetic_theory_quick.md)
set_tests_properties(kinetic_theory_quick PROPERTIES LABELS "physics" TIMEOUT 300)
# The probes behind docs/mixtures.md's readings of the disagreements (a tool, not a test).
add_executable(gg_theory_probes theory/probes.c theory/runs.c)
target_link_libraries(gg_theory_probes PRIVATE granulargas m)
target_compile_options(gg_theory_probes PRIVATE ${GG_WARNINGS})

# The first-Sonine cooling state of 2D disks derived exactly (sympy) against
# kinetic_theory.h's a2 and Sonine factors.
add_test(NAME sonine_2d COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/theory/sonine_2d.py)
set_tests_properties(sonine_2d PROPERTIES LABELS "physics" TIMEOUT 300)

# The constants of docs/shear.md's Enskog viscosity of disks and Grad's
# closure for sheared disks, by Monte Carlo quadrature (numpy).
add_test(NAME theory_quadrature
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/theory/theory_quadrature.py --samples 2000000)
set_tests_properties(theory_quadrature PROPERTIES LABELS "physics" TIMEOUT 300)
