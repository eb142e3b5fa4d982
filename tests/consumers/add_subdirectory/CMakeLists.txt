# A consumer that builds otgen as part of itself, from the checked-in generated/ solvers:
#   cmake -S . -B B [-DOTGEN_SOURCE=<otgen checkout>]
cmake_minimum_required(VERSION 3.25)
project(otgen_consumer_add_subdirectory LANGUAGES CXX)

set(OTGEN_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/../../.. CACHE PATH "otgen's source tree")
set(OTGEN_REGENERATE OFF CACHE BOOL "")
set(build_type_before "${CMAKE_BUILD_TYPE}")
add_subdirectory(${OTGEN_SOURCE} otgen)
add_executable(plan_move ${CMAKE_CURRENT_SOURCE_DIR}/../plan_move.cpp)
target_link_libraries(plan_move PRIVATE otgen::runtime)

# What embedding must not do: define otgen's programs (and so need fmt, GTest), hand its
# warning or optimization flags to its users, or choose the build type.
foreach(target otgen otgen_cli_lib otgen_tests otgen_kroeger)
  if(TARGET ${target})
    message(FATAL_ERROR "embedding otgen defined ${target}")
  endif()
endforeach()
if(DEFINED fmt_DIR OR DEFINED GTest_DIR)
  message(FATAL_ERROR "embedding otgen looked for fmt or GTest")
endif()
get_target_property(options otgen_runtime INTERFACE_COMPILE_OPTIONS)
if(options)
  message(FATAL_ERROR "otgen::runtime gives its users compile options: ${options}")
endif()
if(NOT "${CMAKE_BUILD_TYPE}" STREQUAL "${build_type_before}")
  message(FATAL_ERROR "otgen changed CMAKE_BUILD_TYPE to ${CMAKE_BUILD_TYPE}")
endif()
