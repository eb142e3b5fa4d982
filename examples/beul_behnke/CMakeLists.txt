# Beul & Behnke 2017 (issue 11): moving targets (Figs. 3, 4), the aerobatic flight through
# moving waypoints (Fig. 7) and replanning under a gust and noise (Figs. 5, 6).
find_package(fmt REQUIRED)
add_executable(otgen_beul_behnke main.cpp common.cpp moving_target.cpp waypoints.cpp
                                 disturbance.cpp)
target_link_libraries(otgen_beul_behnke PRIVATE otgen_runtime otgen_example_plots fmt::fmt)
target_compile_definitions(otgen_beul_behnke PRIVATE
  OTGEN_BEUL_BEHNKE_DEFAULT_OUT="${CMAKE_CURRENT_BINARY_DIR}")

if(OTGEN_BUILD_TESTS)
  foreach(example moving_target waypoints disturbance)
    # The example and its checks (exit status), with the plots.
    add_test(NAME example.beul_behnke_${example}
             COMMAND otgen_beul_behnke ${example} ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
  # Without gnuplot in PATH the run must fail clearly and leave no output behind.
  add_test(NAME example.beul_behnke_without_gnuplot
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:otgen_beul_behnke>
                   -DEXAMPLE=waypoints -DOUT=${CMAKE_CURRENT_BINARY_DIR}/without_gnuplot
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/without_gnuplot.cmake)
endif()
