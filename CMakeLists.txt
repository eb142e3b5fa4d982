cmake_minimum_required(VERSION 3.25)
project(otgen VERSION 0.1.0 LANGUAGES CXX)

# Variables set here stay in otgen's directory scope: a parent project keeps its own.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# A default build type only for otgen's own build; an embedder's choice is theirs.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OTGEN_REGENERATE "Derive and generate the solvers at build time (needs GiNaC, CLN)"
       ${PROJECT_IS_TOP_LEVEL})
# What an embedder does not need is built only when otgen is the top-level project.
option(OTGEN_BUILD_CLI "Build the otgen command line tool (needs fmt)" ${PROJECT_IS_TOP_LEVEL})
option(OTGEN_BUILD_TESTS "Build the Google Test suite" ${PROJECT_IS_TOP_LEVEL})
option(OTGEN_BUILD_EXAMPLES "Build the example programs (examples/)" ${PROJECT_IS_TOP_LEVEL})
option(OTGEN_BUILD_PYTHON "Build the Python module (python/, needs pybind11)" OFF)
option(OTGEN_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(OTGEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OTGEN_WARNINGS_AS_ERRORS "-Werror on otgen's own targets" ${PROJECT_IS_TOP_LEVEL})
option(OTGEN_INSTALL "Install the runtime, its headers and the CMake package"
       ${PROJECT_IS_TOP_LEVEL})

# Where the runtime takes its solvers from: freshly generated into the build tree, or the
# checked-in generated/ alone (how an embedder builds otgen, without GiNaC).
if(OTGEN_REGENERATE)
  add_subdirectory(derive)
  add_subdirectory(generator)
  set(OTGEN_GENERATED_ROOT ${PROJECT_BINARY_DIR}/generated_root)
else()
  set(OTGEN_GENERATED_ROOT ${PROJECT_SOURCE_DIR})
endif()

add_subdirectory(runtime)
# The tests and the examples use the CLI's library (problem files, verification).
if(OTGEN_BUILD_CLI OR OTGEN_BUILD_TESTS OR OTGEN_BUILD_EXAMPLES)
  add_subdirectory(tools/cli)
endif()

if(OTGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OTGEN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(OTGEN_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
if(OTGEN_BUILD_PYTHON)
  enable_testing()  # its pytest suite
  add_subdirectory(python)
endif()

include(cmake/otgen_own_target_flags.cmake)
otgen_own_target_flags(${PROJECT_SOURCE_DIR})

if(OTGEN_INSTALL)
  include(cmake/otgen_install.cmake)
endif()
