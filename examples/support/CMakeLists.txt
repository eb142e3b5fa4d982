# The staged output directory and gnuplot runner of the plotting examples.
find_package(fmt REQUIRED)
add_library(otgen_example_plots STATIC staged_plots.cpp)
target_include_directories(otgen_example_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(otgen_example_plots PUBLIC otgen_cli_lib fmt::fmt)
