# The exact reference: the derive library's case equations evaluated on a problem's exact
# rational inputs at 60 digits (GiNaC/CLN), every valid profile and the true minimum
# duration. Built only with OTGEN_REGENERATE (it needs GiNaC); the otgen CLI only reads the
# files it writes (tests/data/exact/).
add_library(otgen_exact_reference STATIC compiled_expression.cpp real_roots.cpp exact_profile.cpp
                                         exact_solver.cpp exact_csv.cpp)
target_include_directories(otgen_exact_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(otgen_exact_reference PUBLIC otgen_derive otgen_cli_lib)

# otgen_exact PROBLEMS.csv -o OUT.csv: writes an exact reference file.
add_executable(otgen_exact otgen_exact.cpp)
target_link_libraries(otgen_exact PRIVATE otgen_exact_reference)

# otgen against the exact reference on random problems and the checked-in files.
find_package(GTest REQUIRED)
add_executable(otgen_exact_tests test_exact_reference.cpp random_axis_problems.cpp runtime_profile_check.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/../support/sync_property.cpp)
target_include_directories(otgen_exact_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(otgen_exact_tests PRIVATE otgen_exact_reference otgen_runtime otgen_verifier GTest::gtest
                                                GTest::gtest_main)
target_compile_definitions(otgen_exact_tests PRIVATE
  OTGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
  OTGEN_EXACT_PATH="$<TARGET_FILE:otgen_exact>")
add_dependencies(otgen_exact_tests otgen_exact)
include(GoogleTest)
gtest_discover_tests(otgen_exact_tests DISCOVERY_TIMEOUT 60)
