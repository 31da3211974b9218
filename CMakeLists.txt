cmake_minimum_required(VERSION 3.20)
project(granulargas VERSION 0.3.0
        DESCRIPTION "Driven granular gas of inelastic hard disks, exact event-driven dynamics"
        LANGUAGES C CXX)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GG_BUILD_TESTS "Build the cmocka test suite" ON)
option(GG_BUILD_EXAMPLES "Build the example programs" ON)
option(GG_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GG_FUZZ "Build the libFuzzer targets (needs clang; implies ASan and UBSan)" OFF)
option(GG_BUILD_PROGRAM "Build the granulargas program (needs toml++, nlohmann-json, HDF5)" ON)
set(GG_WITH_MPI AUTO CACHE STRING "granulargas sweep across MPI ranks: ON, OFF or AUTO (on when MPI is found)")
set_property(CACHE GG_WITH_MPI PROPERTY STRINGS AUTO ON OFF)

if(GG_SANITIZE OR GG_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GG_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings are errors on our own code only.
set(GG_WARNINGS -Wall -Wextra -Werror)

configure_file(include/granulargas/version.h.in
               ${PROJECT_BINARY_DIR}/include/granulargas/version.h @ONLY)

set(GG_SOURCES
  src/analysis/block_accumulator.cpp
  src/analysis/fit.cpp
  src/analysis/msd.cpp
  src/analysis/spectrum.cpp
  src/analysis/statistics.cpp
  src/calendar/calendar_queue.cpp
  src/calendar/indexed_heap.cpp
  src/checkpoint/checkpoint_format.cpp
  src/checkpoint/legacy_formats.cpp
  src/capi/checkpoint_api.cpp
  src/capi/fit_api.cpp
  src/capi/measure_api.cpp
  src/capi/measure_observers.cpp
  src/capi/observer_api.cpp
  src/capi/sim.cpp
  src/capi/sim_state.cpp
  src/capi/shear_api.cpp
  src/capi/sim_create.cpp
  src/capi/mixture_api.cpp
  src/capi/status.cpp
  src/collision/collision_rule.cpp
  src/collision/general_rule.cpp
  src/common/regular_file.cpp
  src/config/config.cpp
  src/config/boundary_checks.cpp
  src/config/mixture.cpp
  src/engine/engine.cpp
  src/engine/disk_kinds.cpp
  src/engine/engine_general.cpp
  src/engine/engine_kick.cpp
  src/engine/engine_thermostat.cpp
  src/engine/speed_guard.cpp
  src/engine/engine_predict.cpp
  src/engine/engine_state.cpp
  src/engine/engine_threads.cpp
  src/engine/engine_groups.cpp
  src/engine/engine_walls.cpp
  src/engine/engine_shear.cpp
  src/engine/engine_shear_listed.cpp
  src/engine/near_list.cpp
  src/engine/near_list_split.cpp
  src/engine/saved_state.cpp
  src/engine/kick_pass.cpp
  src/engine/renumber.cpp
  src/engine/renumber_split.cpp
  src/geometry/cell_grid.cpp
  src/init/compress.cpp
  src/init/initial_state.cpp
  src/measure/collision_rate.cpp
  src/measure/correlations.cpp
  src/measure/dissipated_energy.cpp
  src/measure/dissipation_places.cpp
  src/measure/energy.cpp
  src/measure/kinds.cpp
  src/measure/place_spectrum.cpp
  src/measure/place_windows.cpp
  src/measure/profile.cpp
  src/measure/repeat_filter.cpp
  src/measure/repeats.cpp
  src/measure/snapshots.cpp
  src/measure/species.cpp
  src/measure/structure.cpp
  src/measure/tracers.cpp
  src/measure/velocity.cpp
  src/observers/observer_registry.cpp
  src/parallel/active_set.cpp
  src/parallel/pair_search.cpp
  src/parallel/seeded_groups.cpp
  src/parallel/split_sort.cpp
  src/parallel/thread_pool.cpp
  src/parallel/window_groups.cpp
  src/rng/xoshiro_jump.cpp
)

# Measurements fit with GSL and transform with FFTW (Debian: libgsl-dev,
# libfftw3-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
# The engine's thread pool (src/parallel/thread_pool.cpp).
find_package(Threads REQUIRED)

# One set of objects (position independent) for both libraries.
add_library(granulargas_objects OBJECT ${GG_SOURCES})
target_link_libraries(granulargas_objects PRIVATE PkgConfig::GSL PkgConfig::FFTW)
target_include_directories(granulargas_objects
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(granulargas_objects PRIVATE GG_BUILDING_LIBRARY)
target_compile_options(granulargas_objects PRIVATE ${GG_WARNINGS})
# The kick pass has a version per instruction set (engine/kick_pass.hpp):
# no operation may be fused in any of them, so that all give the same bits.
set_source_files_properties(src/engine/kick_pass.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_target_properties(granulargas_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

add_library(granulargas SHARED $<TARGET_OBJECTS:granulargas_objects>)
target_include_directories(granulargas PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
set_target_properties(granulargas PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS ${PROJECT_SOURCE_DIR}/src/granulargas.map)
target_link_options(granulargas PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/src/granulargas.map)
if(NOT GG_FUZZ)  # clang leaves the sanitizer runtime out of shared libraries
  target_link_options(granulargas PRIVATE -Wl,--no-undefined)
endif()
target_link_libraries(granulargas PRIVATE PkgConfig::GSL PkgConfig::FFTW Threads::Threads m)

add_library(granulargas_static STATIC $<TARGET_OBJECTS:granulargas_objects>)
target_include_directories(granulargas_static PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
set_target_properties(granulargas_static PROPERTIES OUTPUT_NAME granulargas)
# A host linking the archive needs GSL (GSL::gsl brings GSL::gslcblas) and
# FFTW by imported targets, so that they are found wherever they live; the
# installed granulargasConfig.cmake finds the same two (FindGSL; FFTW has no
# CMake package on Debian, so pkg-config's fftw3.pc). The C++ runtime and
# libm come by name: a C or Fortran host's linker does not add them. The
# engine's threads need no library of their own on glibc 2.34 and later
# (Debian 12): pthread_create is in libc.
find_package(GSL REQUIRED)
target_link_libraries(granulargas_static INTERFACE GSL::gsl PkgConfig::FFTW stdc++ m)

add_library(granulargas::granulargas ALIAS granulargas)
add_library(granulargas::granulargas_static ALIAS granulargas_static)

# ---- install: libraries, headers, pkg-config, CMake package, docs --------
install(TARGETS granulargas granulargas_static EXPORT granulargasTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/granulargas/granulargas.h include/granulargas/measure.h
              include/granulargas/export.h
              ${PROJECT_BINARY_DIR}/include/granulargas/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/granulargas)
# The .pc file finds its prefix from its own location, so an installed tree
# can be moved (cmake --install --prefix DIR works whatever was configured).
file(RELATIVE_PATH GG_PC_PREFIX_FROM_PCDIR
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" GG_PC_PREFIX_FROM_PCDIR "${GG_PC_PREFIX_FROM_PCDIR}")
configure_file(pkgconfig/granulargas.pc.in ${PROJECT_BINARY_DIR}/granulargas.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/granulargas.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
set(GG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/granulargas)
install(EXPORT granulargasTargets NAMESPACE granulargas:: DESTINATION ${GG_CMAKE_DIR})
configure_package_config_file(cmake/granulargasConfig.cmake.in
  ${PROJECT_BINARY_DIR}/granulargasConfig.cmake INSTALL_DESTINATION ${GG_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/granulargasConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/granulargasConfig.cmake
              ${PROJECT_BINARY_DIR}/granulargasConfigVersion.cmake
        DESTINATION ${GG_CMAKE_DIR})
install(FILES README.md docs/model.md docs/model_limits.md docs/model_algorithm.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(GG_BUILD_EXAMPLES)
  add_subdirectory(examples)
  add_subdirectory(bench)
endif()

if(GG_BUILD_PROGRAM AND NOT GG_FUZZ)
  add_subdirectory(programs/granulargas)
endif()

if(GG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bindings/rust)
  add_subdirectory(bindings/python)
endif()
add_subdirectory(bindings/fortran)
add_subdirectory(bindings/julia)

if(GG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---- documentation: Doxygen on the public headers, warnings as errors ----
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(docs/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/Doxyfile
    # The pages link figures/...; Doxygen copies only images named bare.
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/docs/figures
            ${PROJECT_BINARY_DIR}/docs/html/figures
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    COMMENT "Doxygen: public headers and docs/*.md -> ${PROJECT_BINARY_DIR}/docs/html"
    VERBATIM)
  install(DIRECTORY ${PROJECT_BINARY_DIR}/docs/html DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL)
endif()
