cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK config looks up MPI::MPI_C (see DESIGN.md).
project(inkrig VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries are linked into MODULE plugins (plugins/), which need -fPIC.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(INKRIG_BUILD_TESTS "Build the test suite" ON)
option(INKRIG_BUILD_BENCHMARKS "Build the inkrig-bench benchmark target" ON)
# OFF leaves out what needs VTK or a display: libs/viewport, the studio and their tests
# (the sanitizer tree, scripts/sanitize, builds without them).
option(INKRIG_BUILD_STUDIO "Build the studio, its VTK viewport and their tests" ON)
# OFF leaves out the tests that open our exports in Blender (label interop).
option(INKRIG_BUILD_INTEROP_TESTS "Build the Blender interoperability tests" ON)
# libFuzzer targets in fuzz/ (clang only; scripts/fuzz builds and runs them).
option(INKRIG_BUILD_FUZZERS "Build the libFuzzer targets" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(InkrigDependencies)
include(InkrigHelpers)

set(INKRIG_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(INKRIG_RESOURCES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
# Real-world test data lives beside the checkout (../shared/data) and is never shipped
# (DESIGN.md). A clone elsewhere finds the workplace copy, or is told with -D or $INKRIG_SHARED_DATA.
set(_inkrig_shared_candidates "$ENV{INKRIG_SHARED_DATA}" "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" "/work/shared/data")
foreach(_candidate IN LISTS _inkrig_shared_candidates)
  if(_candidate AND EXISTS "${_candidate}/shapes" AND NOT INKRIG_SHARED_DATA_DIR)
    get_filename_component(_candidate "${_candidate}" ABSOLUTE)
    set(INKRIG_SHARED_DATA_DIR "${_candidate}" CACHE PATH "Folder with the real BVH clips and silhouettes used by tests")
  endif()
endforeach()
if(NOT INKRIG_SHARED_DATA_DIR)
  message(WARNING "No shared test data found (../shared/data): the corpus tests will fail. Set INKRIG_SHARED_DATA_DIR.")
  set(INKRIG_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")
endif()

add_subdirectory(libs/base)
add_subdirectory(libs/geometry)
add_subdirectory(libs/rig)
add_subdirectory(libs/anim)
add_subdirectory(libs/io)
add_subdirectory(libs/document)
# geometry, rig and anim are the core: they link no Qt, so that they serve any front end.
inkrig_check_links_no_qt(inkrig_geometry inkrig_rig inkrig_anim)
add_subdirectory(plugins)
add_subdirectory(tools/make-motions)
if(INKRIG_BUILD_STUDIO)
  add_subdirectory(libs/viewport)
endif()
add_subdirectory(app)
# What is installed and packaged is the studio and the tool together (cmake/InkrigInstall.cmake).
if(INKRIG_BUILD_STUDIO)
  add_subdirectory(tools/render-icon)
  include(InkrigInstall)
endif()

if(INKRIG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(INKRIG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(INKRIG_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
