cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK config looks up MPI::MPI_C (see DESIGN.md).
project(inkrig VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(INKRIG_BUILD_TESTS "Build the test suite" ON)
option(INKRIG_BUILD_BENCHMARKS "Build the inkrig-bench benchmark target" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(InkrigDependencies)
include(InkrigHelpers)

set(INKRIG_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(INKRIG_RESOURCES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
# Real-world test data lives beside the checkout and is never shipped (DESIGN.md).
set(INKRIG_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Folder with the real BVH clips and silhouettes used by tests")

add_subdirectory(libs/base)
add_subdirectory(libs/geometry)
add_subdirectory(libs/io)
add_subdirectory(libs/document)
add_subdirectory(app)

if(INKRIG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(INKRIG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
