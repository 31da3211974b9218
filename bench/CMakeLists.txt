add_executable(gg_bench bench_engine.c)
target_link_libraries(gg_bench PRIVATE granulargas m)
target_compile_options(gg_bench PRIVATE ${GG_WARNINGS})
add_custom_target(bench COMMAND gg_bench DEPENDS gg_bench USES_TERMINAL
                  COMMENT "Engine benchmark (Release build recommended)")

add_executable(gg_bench_observers bench_observers.c)
target_link_libraries(gg_bench_observers PRIVATE granulargas m)
target_compile_options(gg_bench_observers PRIVATE ${GG_WARNINGS})
add_custom_target(bench-observers COMMAND gg_bench_observers DEPENDS gg_bench_observers USES_TERMINAL
                  COMMENT "Cost of observers and measurements in the paper's regime")

add_executable(gg_bench_accuracy bench_accuracy.c)
target_link_libraries(gg_bench_accuracy PRIVATE granulargas m)
target_compile_options(gg_bench_accuracy PRIVATE ${GG_WARNINGS})
add_custom_target(bench-accuracy COMMAND gg_bench_accuracy DEPENDS gg_bench_accuracy USES_TERMINAL
                  COMMENT "Statistical error of the paper's headline numbers against wall time")

add_executable(gg_bench_naive naive_baseline.c)
target_link_libraries(gg_bench_naive PRIVATE granulargas m)
target_compile_options(gg_bench_naive PRIVATE ${GG_WARNINGS})

# Internal: reaches the engine behind the handle, so it links the static
# library and sees src/.
add_executable(gg_bench_scenes bench_scenes.cpp)
target_include_directories(gg_bench_scenes PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gg_bench_scenes PRIVATE granulargas_static PkgConfig::GSL PkgConfig::FFTW)
target_compile_options(gg_bench_scenes PRIVATE ${GG_WARNINGS})
add_custom_target(bench-scenes COMMAND gg_bench_scenes DEPENDS gg_bench_scenes USES_TERMINAL
                  COMMENT "Specialised event loops against the generic one, scene by scene")

add_executable(gg_bench_fixed bench_fixed_work.c)
target_link_libraries(gg_bench_fixed PRIVATE granulargas m)
target_compile_options(gg_bench_fixed PRIVATE ${GG_WARNINGS})
