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
gg_add_test(test_collision_rule "physics")
gg_add_test(test_elastic "physics")
gg_add_test(test_driven "physics")
gg_add_test(test_reproducibility "api;physics")
gg_add_test(test_observers "api")
