# Kröger's experiment (docs/method.md section 8): a 6-axis move with two sensor-triggered target
# switches, run in a 1 kHz loop with time and with phase synchronization.
find_package(fmt REQUIRED)
add_executable(otgen_kroeger main.cpp experiment.cpp checks.cpp output.cpp)
target_link_libraries(otgen_kroeger PRIVATE otgen_runtime otgen_example_plots fmt::fmt)
target_compile_definitions(otgen_kroeger PRIVATE
  OTGEN_KROEGER_DEFAULT_OUT="${CMAKE_CURRENT_BINARY_DIR}")

if(OTGEN_BUILD_TESTS)
  # The experiment and its checks (exit status), with the plots.
  add_test(NAME example.kroeger COMMAND otgen_kroeger ${CMAKE_CURRENT_BINARY_DIR})
  # Without gnuplot the run must fail clearly and leave no output behind.
  add_test(NAME example.kroeger_without_gnuplot
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:otgen_kroeger>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/without_gnuplot
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/without_gnuplot.cmake)
endif()
