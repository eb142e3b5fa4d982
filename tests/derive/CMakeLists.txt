# Tests of derive/ and generator/ (need GiNaC): self-checks, and the generated C++ against the
# derived expressions evaluated by GiNaC.
add_executable(otgen_derive_tests test_self_check.cpp test_generated_matches_derivation.cpp)
target_link_libraries(otgen_derive_tests PRIVATE otgen_generator GTest::gtest GTest::gtest_main)
target_include_directories(otgen_derive_tests PRIVATE ${PROJECT_BINARY_DIR}/generated_root)
add_dependencies(otgen_derive_tests otgen_generated)
gtest_discover_tests(otgen_derive_tests DISCOVERY_TIMEOUT 60)
add_test(NAME derive_self_checks COMMAND otgen-derive)
