#!/bin/sh
# Callgrind instructions per solve of a problem set, the file parsing excluded.
#
#   tools/callgrind_per_solve.sh SET|PROBLEMS.csv [--cold] [BUILD_DIR]
#
# SET is a name in tests/data (pos1_inside, pos3_time, ...) or a NAME.problems.csv path.
# Runs BUILD_DIR/tests/bench/otgen_callgrind_solve (default BUILD_DIR: build; configure with
# -DOTGEN_BUILD_BENCHMARKS=ON and build the target otgen_callgrind_solve) under callgrind with
# the instrumentation off until the program's CALLGRIND_START_INSTRUMENTATION: the problems
# are read and filtered uninstrumented, then every problem a cold solve solves is solved once
# as `otgen batch` times it (case orders carried from problem to problem; --cold: the cold
# order). Prints the instructions (Ir) of the solves, the solve count and their quotient.
set -eu
usage() {
  echo "usage: tools/callgrind_per_solve.sh SET|PROBLEMS.csv [--cold] [BUILD_DIR]" >&2
  exit 2
}
[ $# -ge 1 ] || usage
set_name=$1
shift
cold=
build=build
for arg in "$@"; do
  case $arg in
    --cold) cold=--cold ;;
    -*) usage ;;
    *) build=$arg ;;
  esac
done
exe=$build/tests/bench/otgen_callgrind_solve
if [ ! -x "$exe" ]; then
  echo "callgrind_per_solve.sh: no $exe (build the target otgen_callgrind_solve)" >&2
  exit 1
fi
command -v valgrind >/dev/null || { echo "callgrind_per_solve.sh: valgrind not found" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$tmp/out" \
  "$exe" "$set_name" $cold >"$tmp/stdout" 2>"$tmp/stderr" || {
  cat "$tmp/stderr" >&2
  exit 1
}
solves=$(sed -n 's/^solves //p' "$tmp/stdout")
# The totals line of the profile: the instructions of the instrumented part.
ir=$(sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$tmp/out")
[ -n "$ir" ] || ir=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$tmp/out")
if [ -z "$solves" ] || [ -z "$ir" ] || [ "$solves" -eq 0 ]; then
  echo "callgrind_per_solve.sh: could not read the solve count or the instruction total" >&2
  exit 1
fi
echo "set $set_name${cold:+ (cold order)}"
echo "solves $solves"
echo "instructions $ir"
awk -v ir="$ir" -v n="$solves" 'BEGIN { printf "instructions_per_solve %.0f\n", ir / n }'
