# Google Benchmark programs for the runtime solver (built with -DOTGEN_BUILD_BENCHMARKS=ON).
find_package(benchmark REQUIRED)

add_executable(otgen_bench bench_solve.cpp)
target_link_libraries(otgen_bench PRIVATE otgen_runtime benchmark::benchmark)
target_compile_options(otgen_bench PRIVATE -O3)
target_compile_definitions(otgen_bench PRIVATE
  OTGEN_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
