# libFuzzer target for the problem-file path of `otgen batch` (issue 8). Clang only:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DOTGEN_BUILD_FUZZ=ON
#   cmake --build build-fuzz --target otgen_fuzz_problem_file
#   build-fuzz/tests/fuzz/otgen_fuzz_problem_file -max_total_time=60 \
#       -dict=tests/fuzz/problem_file.dict NEW_DIR tests/fuzz/corpus
# (NEW_DIR, first, receives the inputs found.) corpus/ is the seed: the first lines of
# several tests/data/*.problems.csv (two of them with sync changed to none and
# straight_line) and two hand-made files (Beul & Behnke's Fig. 2 with a braking start,
# velocity-interface phase synchronization).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "OTGEN_BUILD_FUZZ needs clang (libFuzzer): the fuzz target is not built")
  return()
endif()

# The code under test is instrumented too: libFuzzer's coverage feedback and the sanitizers
# must see inside the reader and the runtime, not only the entry point. Set on the runtime's
# interface, so that everything linking it (the CLI library, otgen, the tests) agrees.
set(OTGEN_FUZZ_SANITIZERS -fsanitize=fuzzer-no-link,address,undefined)
target_compile_options(otgen_runtime PUBLIC ${OTGEN_FUZZ_SANITIZERS} -fno-omit-frame-pointer
                       -fno-sanitize-recover=undefined)
target_link_options(otgen_runtime PUBLIC ${OTGEN_FUZZ_SANITIZERS})

add_executable(otgen_fuzz_problem_file fuzz_problem_file.cpp)
target_link_libraries(otgen_fuzz_problem_file PRIVATE otgen_cli_lib)
target_link_options(otgen_fuzz_problem_file PRIVATE -fsanitize=fuzzer)
