cmake_minimum_required(VERSION 3.25)
project(otgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(OTGEN_REGENERATE "Derive and generate the solvers at build time (needs GiNaC, CLN)" ON)
option(OTGEN_BUILD_TESTS "Build the Google Test suite" ON)
option(OTGEN_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(OTGEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra -Werror)
if(OTGEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the runtime takes its solvers from: freshly generated into the build tree, or the
# checked-in generated/ alone (how an embedder builds otgen, without GiNaC).
if(OTGEN_REGENERATE)
  add_subdirectory(derive)
  add_subdirectory(generator)
  set(OTGEN_GENERATED_ROOT ${CMAKE_BINARY_DIR}/generated_root)
else()
  set(OTGEN_GENERATED_ROOT ${CMAKE_SOURCE_DIR})
endif()

add_subdirectory(runtime)
add_subdirectory(tools/cli)

if(OTGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OTGEN_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
