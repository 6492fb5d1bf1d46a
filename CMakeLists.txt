cmake_minimum_required(VERSION 3.25)
project(hyposcope VERSION 0.1.0 DESCRIPTION "Multi-hypothesis kinodynamic lattice planner and its debugger" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HYPOSCOPE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HYPOSCOPE_BUILD_BENCH "Build the benchmarks under bench/" ON)
# libFuzzer targets under fuzz/ (make fuzz, docs/fuzzing.md): clang only; everything is built
# with coverage instrumentation, AddressSanitizer and UndefinedBehaviorSanitizer.
option(HYPOSCOPE_BUILD_FUZZ "Build the libFuzzer targets under fuzz/ (clang only)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)

# Sanitizer builds (make test-sanitize, make test-tsan): "address,undefined" or "thread".
set(HYPOSCOPE_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined | thread | empty")
if(HYPOSCOPE_SANITIZE)
  add_compile_options(-fsanitize=${HYPOSCOPE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HYPOSCOPE_SANITIZE})
endif()
if(HYPOSCOPE_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HYPOSCOPE_BUILD_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14 CC=clang-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Eigen: the viewer's camera, world/screen mapping and picking geometry (viewer/logic). Core keeps
# its frame arithmetic scalar: the generator's bytes and the planner's outputs depend on its exact
# rounding order, which Eigen's expression evaluation would change (docs/datasets.md, "Reproducibility").
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(Threads REQUIRED)

# The git revision and build type are recorded in benchmark and trace outputs. The revision is
# read at every build (core/CMakeLists.txt, cmake/GitRevision.cmake), not once at configure time:
# a build after a new commit must not report the old one.

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(server)
add_subdirectory(viewer)

if(HYPOSCOPE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(HYPOSCOPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HYPOSCOPE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
