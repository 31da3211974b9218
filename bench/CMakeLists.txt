# gg_add_bench(program source [TARGET name COMMENT text]): a benchmark
# program against the shared library, with an optional target that runs it.
function(gg_add_bench program source)
  cmake_parse_arguments(B "" "TARGET;COMMENT" "" ${ARGN})
  add_executable(${program} ${source})
  target_link_libraries(${program} PRIVATE granulargas m)
  target_compile_options(${program} PRIVATE ${GG_WARNINGS})
  if(B_TARGET)
    add_custom_target(${B_TARGET} COMMAND ${program} DEPENDS ${program} USES_TERMINAL
                      COMMENT "${B_COMMENT}")
  endif()
endfunction()

gg_add_bench(gg_bench bench_engine.c TARGET bench
             COMMENT "Engine benchmark (Release build recommended)")
gg_add_bench(gg_bench_observers bench_observers.c TARGET bench-observers
             COMMENT "Cost of observers and measurements in the paper's regime")
gg_add_bench(gg_bench_accuracy bench_accuracy.c TARGET bench-accuracy
             COMMENT "Statistical error of the paper's headline numbers against wall time")
gg_add_bench(gg_bench_details bench_details.c TARGET bench-details
             COMMENT "A custom measurement at collisions: detailed records against reading the state")
gg_add_bench(gg_bench_naive naive_baseline.c)
gg_add_bench(gg_bench_fixed bench_fixed_work.c)
gg_add_bench(gg_bench_memory_latency memory_latency.c)

# Counters and hashes of final states of a fixed set of scenes: two builds
# that print the same simulate the same trajectories (bench/compare.sh, which
# compiles checksum.c against each build's public interface alone). This
# build's also has --split (the engine's internals: the archive).
add_executable(gg_checksum checksum.c checksum_split.cpp)
target_link_libraries(gg_checksum PRIVATE granulargas_static)
target_include_directories(gg_checksum PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(gg_checksum PRIVATE GG_CHECKSUM_SPLIT=1)
target_compile_options(gg_checksum PRIVATE ${GG_WARNINGS})

# The C column of the bindings' cost per event (bench/bindings_cost.py).
gg_add_bench(gg_bench_binding_cost bench_binding_cost.c)

# The steady state over independent seeds, for comparing two builds
# statistically (bench/stats_check.sh).
gg_add_bench(gg_stats_check stats_check.c)

# One vibrated bed's temperature and centre of mass (bench/vibrated_bed.py and
# bench/vibrated_bed_breaks.py, docs/vibrated_bed.md).
gg_add_bench(gg_vibrated_bed vibrated_bed.c)

# The groups of a window (src/parallel; the shared library hides them, so
# they are compiled in) in the driven scenes: sizes, cost, the threaded
# engine's predicted speed-up.
gg_add_bench(gg_bench_groups bench_groups.cpp)
target_sources(gg_bench_groups PRIVATE ${PROJECT_SOURCE_DIR}/src/parallel/window_groups.cpp
               ${PROJECT_SOURCE_DIR}/src/parallel/pair_search.cpp ${PROJECT_SOURCE_DIR}/src/parallel/active_set.cpp
               ${PROJECT_SOURCE_DIR}/src/parallel/seeded_groups.cpp)
target_include_directories(gg_bench_groups PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests/support)

# One driven simulation on 1 and on T threads: wall and CPU time, the split
# kick's phases, Amdahl's prediction (the engine's internals: the archive).
add_executable(gg_bench_threads bench_threads.cpp)
target_link_libraries(gg_bench_threads PRIVATE granulargas_static)
target_include_directories(gg_bench_threads PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(gg_bench_threads PRIVATE ${GG_WARNINGS})

# The memory bandwidth on 1 and 2 tasks of the engine's pool: a STREAM-like
# triad and the mean pass's access to the disk records (docs/parallel_threaded.md).
add_executable(gg_bench_stream bench_stream.cpp)
target_link_libraries(gg_bench_stream PRIVATE granulargas_static)
target_include_directories(gg_bench_stream PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(gg_bench_stream PRIVATE ${GG_WARNINGS})

# The near list's build on one thread and split (the engine's internals: the
# archive), ms per build.
add_executable(gg_bench_near_list bench_near_list.cpp)
target_link_libraries(gg_bench_near_list PRIVATE granulargas_static)
target_include_directories(gg_bench_near_list PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(gg_bench_near_list PRIVATE ${GG_WARNINGS})
