#!/bin/sh
# The kernel's unit tests once under AddressSanitizer + UBSan (clang): builds BUILD (default
# build-asan, shared with kernel/fuzz/run.sh: -DSHEARCELL_FUZZ=ON, which implies the sanitizers)
# and runs ctest there. Any report fails the test that
# caused it (-fno-sanitize-recover=all; leaks are reported at exit).
#   kernel/sanitize.sh [BUILD] [ctest args...]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/${1:-build-asan}
[ $# -gt 0 ] && shift
jobs=${JOBS:-2}
launcher=$(command -v ccache >/dev/null 2>&1 && echo "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache" || true)
cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
  -DSHEARCELL_FUZZ=ON $launcher > "$build.cmake.log" 2>&1 || { cat "$build.cmake.log"; exit 2; }
cmake --build "$build" -j"$jobs" > "$build.build.log" 2>&1 || { tail -40 "$build.build.log"; exit 2; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" -j"$jobs" --output-on-failure "$@"
