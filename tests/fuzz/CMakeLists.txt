# libFuzzer targets (configure with CC=clang CXX=clang++ -DGG_FUZZ=ON): the
# library's inputs (configurations, states, checkpoints, measurements,
# mixtures with host restitution laws) and
# the program's scene files.
# `fuzz-smoke` runs each for a bounded time on its committed corpus.
set(GG_FUZZ_SECONDS 45 CACHE STRING "Seconds per fuzz target in fuzz-smoke")
foreach(target config state checkpoint measure mixture)
  add_executable(fuzz_${target} fuzz_${target}.c)
  target_link_libraries(fuzz_${target} PRIVATE granulargas_static)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${GG_WARNINGS})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  list(APPEND GG_FUZZ_RUNS
       COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/new_${target}
       COMMAND fuzz_${target} -max_total_time=${GG_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
               -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/new_${target}
               ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
endforeach()
# The program's scene parser (programs/granulargas/lib/scene/ and the
# TOML reader in front of it), toml++ compiled in header-only so that the
# fuzzer's coverage reaches it too. Seeds: the example and test scenes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP_FUZZ REQUIRED tomlplusplus)
find_package(nlohmann_json 3.10 REQUIRED)
set(GG_PROGRAM_LIB ${PROJECT_SOURCE_DIR}/programs/granulargas/lib)
file(GLOB GG_PROGRAM_SCENE ${GG_PROGRAM_LIB}/scene/*.cpp)
add_executable(fuzz_scene fuzz_scene.cpp ${GG_PROGRAM_SCENE} ${GG_PROGRAM_LIB}/base/toml_input.cpp
               ${GG_PROGRAM_LIB}/base/output_folder.cpp ${GG_PROGRAM_LIB}/base/atomic_file.cpp)
target_include_directories(fuzz_scene PRIVATE ${GG_PROGRAM_LIB} ${PROJECT_SOURCE_DIR}/src
                           ${TOMLPP_FUZZ_INCLUDE_DIRS})
target_compile_definitions(fuzz_scene PRIVATE TOML_HEADER_ONLY=1)
target_link_libraries(fuzz_scene PRIVATE granulargas_static nlohmann_json::nlohmann_json)
target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer ${GG_WARNINGS})
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
list(APPEND GG_FUZZ_RUNS
     COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/new_scene
     COMMAND fuzz_scene -max_total_time=${GG_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=65536
             -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/new_scene ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scene)

add_executable(make_fuzz_seeds make_seeds.c)
target_link_libraries(make_fuzz_seeds PRIVATE granulargas_static)
add_custom_target(fuzz-smoke ${GG_FUZZ_RUNS} USES_TERMINAL
                  DEPENDS fuzz_config fuzz_state fuzz_checkpoint fuzz_measure fuzz_mixture fuzz_scene)
