# Google Benchmark programs for the runtime solver (built with -DOTGEN_BUILD_BENCHMARKS=ON).
find_package(benchmark REQUIRED)

# The reference sets and a solver that solves them as `otgen batch` does (bench_sets.hpp).
add_library(otgen_bench_sets STATIC bench_sets.cpp)
target_link_libraries(otgen_bench_sets PUBLIC otgen_runtime)
target_compile_options(otgen_bench_sets PRIVATE -O3)
target_compile_definitions(otgen_bench_sets PRIVATE
  OTGEN_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(otgen_bench bench_solve.cpp)
target_link_libraries(otgen_bench PRIVATE otgen_bench_sets benchmark::benchmark)
target_compile_options(otgen_bench PRIVATE -O3)

# Instructions per solve under callgrind (tools/callgrind_per_solve.sh); needs valgrind's
# client-request header (Debian: valgrind).
include(CheckIncludeFileCXX)
check_include_file_cxx(valgrind/callgrind.h OTGEN_HAVE_CALLGRIND_H)
if(OTGEN_HAVE_CALLGRIND_H)
  add_executable(otgen_callgrind_solve callgrind_solve.cpp)
  target_link_libraries(otgen_callgrind_solve PRIVATE otgen_bench_sets)
  target_compile_options(otgen_callgrind_solve PRIVATE -O3)
endif()

# Interception against a fixed target of the same family (bench_intercept.cpp).
add_executable(otgen_bench_intercept bench_intercept.cpp)
target_link_libraries(otgen_bench_intercept PRIVATE otgen_bench_sets benchmark::benchmark)
target_compile_options(otgen_bench_intercept PRIVATE -O3)
