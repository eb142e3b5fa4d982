# Example programs, built on the runtime alone (like an embedder would use otgen).
add_subdirectory(support)
add_subdirectory(kroeger)
add_subdirectory(beul_behnke)

# Numbered examples of the C++ API: each checks its own result and exits non-zero when it is
# wrong, so ctest runs them as tests.
foreach(example 01_position_move 02_velocity_interface 03_phase_synchronization 04_online_loop)
  add_executable(otgen_example_${example} ${example}.cpp)
  target_link_libraries(otgen_example_${example} PRIVATE otgen_runtime)
  if(OTGEN_BUILD_TESTS)
    add_test(NAME example.${example} COMMAND otgen_example_${example})
  endif()
endforeach()
