# SPDX-License-Identifier: GPL-3.0-or-later
# The Julia binding cannot be run here (no Julia); it is checked mechanically:
#   julia_binding_check  every C function, struct, enum value, callback type and
#                        observer registration of the headers (read by clang)
#                        against the Julia source (src/GranularGas.jl and the
#                        files it includes, parsed by tree-sitter-julia);
#   julia_binding_mutations  the checker itself, on mutated copies of the source
#                        that must fail (and two that must pass);
#   julia_parse          tree-sitter-julia parses every Julia file without an
#                        error node. Its npm modules are installed into the build
#                        tree when CMake configures (npm registry needed once):
#                          npm install --ignore-scripts --prefix BUILD/bindings/julia/node \
#                              tree-sitter@0.21.1 tree-sitter-julia@0.23.1
#                        Without them the test reports itself skipped.
if(NOT GG_BUILD_TESTS)
  return()
endif()
# The module is src/GranularGas.jl and the files it includes (src/*.jl).
file(GLOB GG_JULIA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.jl)
file(GLOB GG_JULIA_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.jl)
set(GG_JULIA_FILES ${GG_JULIA_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test/runtests.jl ${GG_JULIA_EXAMPLES})

option(GG_JULIA_NPM "Install tree-sitter-julia from npm into the build tree for the Julia parse check" ON)
find_program(GG_NODE node)
find_program(GG_NPM npm)
set(GG_NODE_DIR ${CMAKE_CURRENT_BINARY_DIR}/node)
if(GG_NODE)
  if(GG_JULIA_NPM AND GG_NPM AND NOT EXISTS ${GG_NODE_DIR}/node_modules/tree-sitter-julia/package.json)
    message(STATUS "Installing tree-sitter and tree-sitter-julia from npm into ${GG_NODE_DIR}")
    file(COPY ${CMAKE_CURRENT_SOURCE_DIR}/tools/package.json DESTINATION ${GG_NODE_DIR})
    execute_process(COMMAND ${GG_NPM} install --ignore-scripts --no-audit --no-fund --loglevel=error
                    WORKING_DIRECTORY ${GG_NODE_DIR} RESULT_VARIABLE gg_npm_result
                    OUTPUT_QUIET TIMEOUT 300)
    if(NOT gg_npm_result EQUAL 0)
      message(STATUS "npm install failed (${gg_npm_result}): julia_parse will report itself skipped")
    endif()
  endif()
  add_test(NAME julia_parse
           COMMAND ${GG_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/parse_check.js ${GG_NODE_DIR}/node_modules
                   ${GG_JULIA_FILES})
  set_tests_properties(julia_parse PROPERTIES LABELS "julia" TIMEOUT 120 SKIP_RETURN_CODE 77)
  find_program(GG_CLANG NAMES clang clang-14)
  if(GG_CLANG)
    set(GG_JULIA_CHECK_ARGS ${GG_CLANG} ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include
        ${CMAKE_CURRENT_SOURCE_DIR}/src/GranularGas.jl ${GG_NODE} ${GG_NODE_DIR}/node_modules)
    add_test(NAME julia_binding_check
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_binding.py ${GG_JULIA_CHECK_ARGS})
    add_test(NAME julia_binding_mutations
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_check_binding.py ${GG_JULIA_CHECK_ARGS})
    set_tests_properties(julia_binding_check julia_binding_mutations PROPERTIES
                         LABELS "api;julia" TIMEOUT 300 SKIP_RETURN_CODE 77)
  else()
    message(STATUS "clang not found: the Julia binding is not checked against the headers")
  endif()
else()
  message(STATUS "node not found: the Julia sources are neither parsed nor checked against the headers")
endif()
