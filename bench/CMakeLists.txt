add_executable(gg_bench bench_engine.c)
target_link_libraries(gg_bench PRIVATE granulargas m)
target_compile_options(gg_bench PRIVATE ${GG_WARNINGS})
add_custom_target(bench COMMAND gg_bench DEPENDS gg_bench USES_TERMINAL
                  COMMENT "Engine benchmark (Release build recommended)")
