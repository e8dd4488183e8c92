cmake_minimum_required(VERSION 3.25)
project(strider VERSION 0.1.0 LANGUAGES C CXX)

# ---- build settings ---------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(STRIDER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STRIDER_BUILD_TESTS "Build the test suite" ON)
option(STRIDER_BUILD_BENCH "Build the benchmarks" ON)

# Warnings as errors for project code only (an INTERFACE target every project
# target links PRIVATE; third-party headers come in as SYSTEM includes).
add_library(strider_warnings INTERFACE)
target_compile_options(strider_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Werror -Wno-error=deprecated-declarations)

if(STRIDER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies (Debian packages, see scripts/install-deps) ----------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Project-wide include root: headers are included as "control/model/x.h".
set(STRIDER_INCLUDE_ROOT ${PROJECT_SOURCE_DIR})
set(STRIDER_CONFIG_DIR ${PROJECT_SOURCE_DIR}/config)

# ---- layers (dependency direction: control <- drivers <- daemon) --------------
add_subdirectory(control)
add_subdirectory(drivers)
add_subdirectory(sim_plant)
add_subdirectory(daemon)
add_subdirectory(tools)

# Install layout, systemd units and the Debian package (docs/deployment.md).
include(${PROJECT_SOURCE_DIR}/cmake/StriderInstall.cmake)

if(STRIDER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(${PROJECT_SOURCE_DIR}/cmake/StriderTesting.cmake)
  add_subdirectory(tests)
endif()
if(STRIDER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
