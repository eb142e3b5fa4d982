find_package(GTest REQUIRED)
file(GLOB OTGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(otgen_tests ${OTGEN_TEST_SOURCES})
target_include_directories(otgen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(otgen_tests PRIVATE otgen_cli_lib otgen_runtime GTest::gtest GTest::gtest_main)
target_compile_definitions(otgen_tests PRIVATE
  OTGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  OTGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OTGEN_BINARY_DIR="${PROJECT_BINARY_DIR}"
  OTGEN_CLI_PATH="$<TARGET_FILE:otgen>")
add_dependencies(otgen_tests otgen)
# The sanitizer build runs the long random property tests with fewer problems.
if(OTGEN_SANITIZE)
  target_compile_definitions(otgen_tests PRIVATE OTGEN_SANITIZED_BUILD=1)
endif()

# Diagnostic program, not a test: census of the time-synchronization failures over random
# problems (tools/sync_failure_census.cpp).
add_executable(otgen_sync_census tools/sync_failure_census.cpp support/sync_property.cpp)
target_include_directories(otgen_sync_census PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(otgen_sync_census PRIVATE otgen_runtime otgen_verifier)
if(OTGEN_REGENERATE)
  target_compile_definitions(otgen_tests PRIVATE
    OTGEN_FRESH_GENERATED_DIR="${PROJECT_BINARY_DIR}/generated_root/generated")
  add_subdirectory(derive)
  add_subdirectory(exact)
endif()
include(GoogleTest)
gtest_discover_tests(otgen_tests DISCOVERY_TIMEOUT 60)

# Diagnostic program, not a test: census of the closed-loop failures (tools/closed_loop_census.cpp).
add_executable(otgen_closed_loop_census tools/closed_loop_census.cpp support/closed_loop.cpp
               support/sync_property.cpp)
target_include_directories(otgen_closed_loop_census PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(otgen_closed_loop_census PRIVATE otgen_runtime otgen_verifier)

# Diagnostic program, not a test: census of the one-axis Bellman failures (tools/bellman_census.cpp).
add_executable(otgen_bellman_census tools/bellman_census.cpp support/bellman.cpp
               support/sync_property.cpp)
target_include_directories(otgen_bellman_census PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(otgen_bellman_census PRIVATE otgen_runtime otgen_verifier)

# Diagnostic program, not a test: census of the Step-2 shapes that give time synchronization's
# profiles, for the order of runtime/src/step2_order.hpp (tools/step2_shape_census.cpp).
add_executable(otgen_step2_census tools/step2_shape_census.cpp support/sync_property.cpp)
target_include_directories(otgen_step2_census PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${OTGEN_GENERATED_ROOT})
target_link_libraries(otgen_step2_census PRIVATE otgen_runtime otgen_verifier)

# libFuzzer target of the problem-file path (clang only; see tests/fuzz/CMakeLists.txt).
option(OTGEN_BUILD_FUZZ "Build the libFuzzer target in tests/fuzz (needs clang)" OFF)
if(OTGEN_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
