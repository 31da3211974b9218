cmake_minimum_required(VERSION 3.20)
project(granulargas VERSION 0.1.0 DESCRIPTION "Driven granular gas of inelastic hard disks, event-driven"
        LANGUAGES C CXX)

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

if(GG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are errors on our own code only.
set(GG_WARNINGS -Wall -Wextra -Werror)

configure_file(include/granulargas/version.h.in
               ${PROJECT_BINARY_DIR}/include/granulargas/version.h @ONLY)

set(GG_SOURCES
  src/calendar/event_calendar.cpp
  src/capi/sim.cpp
  src/capi/status.cpp
  src/collision/collision_rule.cpp
  src/config/config.cpp
  src/engine/engine.cpp
  src/geometry/cell_grid.cpp
  src/init/initial_state.cpp
  src/observers/observer_registry.cpp
)

# One set of objects (position independent) for both libraries.
add_library(granulargas_objects OBJECT ${GG_SOURCES})
target_include_directories(granulargas_objects
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(granulargas_objects PRIVATE GG_BUILDING_LIBRARY)
target_compile_options(granulargas_objects PRIVATE ${GG_WARNINGS})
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
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/src/granulargas.map
  -Wl,--no-undefined)
target_link_libraries(granulargas PRIVATE m)

add_library(granulargas_static STATIC $<TARGET_OBJECTS:granulargas_objects>)
target_include_directories(granulargas_static PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
set_target_properties(granulargas_static PROPERTIES OUTPUT_NAME granulargas)
target_link_libraries(granulargas_static INTERFACE stdc++ m)

add_library(granulargas::granulargas ALIAS granulargas)
add_library(granulargas::granulargas_static ALIAS granulargas_static)

if(GG_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(GG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
