# The granulargas program: a host of the public C API like any other (it
# links libgranulargas and sees only include/granulargas/*.h), which also
# compiles the library's reader of regular files (src/common/regular_file.cpp)
# for every file it reads. Debian:
# libtomlplusplus-dev, nlohmann-json3-dev, libhdf5-dev; MPI optional
# (libopenmpi-dev, openmpi-bin).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

string(TOUPPER "${GG_WITH_MPI}" GG_WITH_MPI_UPPER)
set(GG_PROGRAM_MPI OFF)
if(GG_WITH_MPI_UPPER STREQUAL "ON" OR GG_WITH_MPI_UPPER STREQUAL "AUTO")
  if(GG_WITH_MPI_UPPER STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
  if(MPI_CXX_FOUND)
    set(GG_PROGRAM_MPI ON)
  endif()
endif()
set(GG_PROGRAM_MPI ${GG_PROGRAM_MPI} PARENT_SCOPE)
message(STATUS "granulargas program: MPI sweeps ${GG_PROGRAM_MPI} (GG_WITH_MPI=${GG_WITH_MPI})")

# The reusable part (scene -> run -> record; sweeps, thread pool, MPI):
# a static library that later commands link as well.
add_library(granulargas_program_lib STATIC
  lib/base/atomic_file.cpp
  lib/base/cli.cpp
  lib/base/distribute.cpp
  lib/base/interrupt.cpp
  lib/base/output_folder.cpp
  lib/base/pool.cpp
  lib/base/state_file.cpp
  lib/base/toml_input.cpp
  lib/base/trajectory.cpp
  lib/base/trajectory_h5md.cpp
  lib/base/trajectory_xyz.cpp
  lib/scene/measure_keys.cpp
  lib/scene/scene_check.cpp
  lib/scene/scene_keys.cpp
  lib/scene/scene_parse.cpp
  lib/scene/scene_text.cpp
  lib/scene/species.cpp
  lib/scene/values.cpp
  lib/replica/measure_set.cpp
  lib/replica/position.cpp
  lib/replica/records.cpp
  lib/replica/replica.cpp
  lib/replica/results.cpp
  lib/replica/shear_record.cpp
  lib/replica/sim_io.cpp
  lib/replica/tables.cpp
  lib/replica/trajectory_recorder.cpp
  lib/base/python.cpp
  lib/run/describe.cpp
  lib/run/figures.cpp
  lib/run/run_command.cpp
  lib/run/run_folder.cpp
  lib/run/summary.cpp
  lib/sweep/sweep_command.cpp
  lib/sweep/sweep_file.cpp
  lib/sweep/sweep_fits.cpp
  lib/sweep/sweep_outputs.cpp
  lib/sweep/sweep_runs.cpp
  lib/paper/paper_command.cpp
  lib/paper/plan.cpp
  ${PROJECT_SOURCE_DIR}/src/common/regular_file.cpp)
target_include_directories(granulargas_program_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib)
# That one header of the library's inside, alone on an include path.
configure_file(${PROJECT_SOURCE_DIR}/src/common/regular_file.hpp
               ${CMAKE_CURRENT_BINARY_DIR}/library_inside/common/regular_file.hpp COPYONLY)
target_include_directories(granulargas_program_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/library_inside)
target_link_libraries(granulargas_program_lib PUBLIC granulargas PkgConfig::TOMLPP PkgConfig::HDF5
                      nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(granulargas_program_lib PRIVATE ${GG_WARNINGS})
target_link_libraries(granulargas_program_lib PRIVATE ${CMAKE_DL_LIBS})

# The program's share folder (its Python package with the granulargas
# binding it takes the library's fits from, the paper's plan, the
# examples), laid out in the build tree as it is installed: share/granulargas
# beside the executable there, BIN/../share/granulargas once installed
# (lib/base/python.cpp finds either; never the source tree).
set(GG_SHARE ${CMAKE_CURRENT_BINARY_DIR}/share/granulargas)
add_custom_target(granulargas_share ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/python ${GG_SHARE}/python
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/bindings/python/granulargas
          ${GG_SHARE}/python/granulargas
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/paper ${GG_SHARE}/paper
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/docs/reproduction/bands.json
          ${GG_SHARE}/paper/bands.json
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/examples ${GG_SHARE}/examples
  COMMENT "granulargas: the share folder in the build tree")

if(GG_PROGRAM_MPI)
  target_link_libraries(granulargas_program_lib PUBLIC MPI::MPI_CXX)
  target_compile_definitions(granulargas_program_lib PRIVATE GG_WITH_MPI)
endif()

add_executable(granulargas_program main.cpp)
set_target_properties(granulargas_program PROPERTIES OUTPUT_NAME granulargas
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(granulargas_program PRIVATE granulargas_program_lib)
add_dependencies(granulargas_program granulargas_share)
target_compile_options(granulargas_program PRIVATE ${GG_WARNINGS})

install(TARGETS granulargas_program RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY paper/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granulargas/paper)
# The --quick bands, derived by the last full run (docs/reproduction.md) from its own runs.
install(FILES ${PROJECT_SOURCE_DIR}/docs/reproduction/bands.json DESTINATION ${CMAKE_INSTALL_DATADIR}/granulargas/paper)
install(DIRECTORY python/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granulargas/python PATTERN __pycache__ EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/bindings/python/granulargas DESTINATION ${CMAKE_INSTALL_DATADIR}/granulargas/python
        PATTERN __pycache__ EXCLUDE)
install(FILES examples/fig1.toml examples/fig6_sweep.toml examples/fig2_sweep.toml examples/all_measurements.toml
        examples/binary_mixture.toml examples/rough_cooling.toml examples/cooling_clusters.toml
        examples/vibrated_bed.toml examples/sheared_gas.toml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/granulargas/examples)
install(FILES ${PROJECT_SOURCE_DIR}/docs/granulargas.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_SOURCE_DIR}/docs/program.md ${PROJECT_SOURCE_DIR}/docs/program_outputs.md
              ${PROJECT_SOURCE_DIR}/docs/program_sweeps.md ${PROJECT_SOURCE_DIR}/docs/program_paper.md
              ${PROJECT_SOURCE_DIR}/docs/program_guarantees.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
