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

option(STRIDER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize: the unit suite)" OFF)
option(STRIDER_TSAN "Build with ThreadSanitizer (scripts/sanitize: the end-to-end HIL test)" OFF)
option(STRIDER_BUILD_TESTS "Build the test suite" ON)
option(STRIDER_BUILD_BENCH "Build the benchmarks" ON)
option(STRIDER_FUZZ "Build the libFuzzer targets of tests/fuzz with clang, ASan and UBSan (scripts/fuzz)" OFF)

# Warnings as errors for project code only (an INTERFACE target every project
# target links PRIVATE; third-party headers come in as SYSTEM includes).
add_library(strider_warnings INTERFACE)
target_compile_options(strider_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Werror -Wno-error=deprecated-declarations)

if(STRIDER_SANITIZE AND STRIDER_TSAN)
  message(FATAL_ERROR "STRIDER_SANITIZE (ASan + UBSan) and STRIDER_TSAN cannot be combined: use two build directories")
endif()
if(STRIDER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(STRIDER_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# GCC's -Wmaybe-uninitialized gives false positives under sanitizer instrumentation at -O1
# (seen in Eigen's check_for_aliasing on a constructed transpose); the uninstrumented Release
# build keeps it as an error.
if(STRIDER_SANITIZE OR STRIDER_TSAN)
  target_compile_options(strider_warnings INTERFACE -Wno-maybe-uninitialized)
endif()
# Sanitizer builds skip mlockall (daemon/rt/thread_scheduling.cc, strider-plant).
if(STRIDER_SANITIZE OR STRIDER_TSAN OR STRIDER_FUZZ)
  add_compile_definitions(STRIDER_SANITIZED=1)
endif()

if(STRIDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STRIDER_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++ (scripts/fuzz does)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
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
if(STRIDER_FUZZ AND NOT STRIDER_BUILD_TESTS)
  add_subdirectory(tests/fuzz)  # the test build adds it with the other test directories
endif()
if(STRIDER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
