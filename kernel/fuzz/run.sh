#!/bin/sh
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS on its corpus
# (kept in BUILD/corpus-<target>, so longer runs by hand build on shorter ones). A crash, a leak,
# a sanitizer report or a hang is copied to kernel/tests/fuzz_regressions/<target>/ (where the
# unit tests replay it until it is fixed) and the script exits 1.
#   kernel/fuzz/run.sh [SECONDS] [BUILD]      defaults: 20 seconds per target, build-asan (shared
#   with kernel/sanitize.sh: one instrumented build of the kernel serves both)
set -eu
secs=${1:-20}
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/${2:-build-asan}
jobs=${JOBS:-2}
launcher=$(command -v ccache >/dev/null 2>&1 && echo "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache" || true)
cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
  -DSHEARCELL_FUZZ=ON $launcher > "$build.cmake.log" 2>&1 || { cat "$build.cmake.log"; exit 2; }
cmake --build "$build" -j"$jobs" --target fuzz_config fuzz_checkpoint > "$build.build.log" 2>&1 || { tail -40 "$build.build.log"; exit 2; }

found=0
for t in config checkpoint; do
  corpus=$build/corpus-$t
  crashes=$build/crashes-$t
  mkdir -p "$corpus" "$crashes"
  regress=$root/kernel/tests/fuzz_regressions/$t
  for f in "$regress"/*; do [ -f "$f" ] && [ "${f##*/}" != README.md ] && cp "$f" "$corpus/"; done
  extra=""
  if [ "$t" = config ]; then
    for f in "$root"/examples/*.json; do cp "$f" "$corpus/"; done
    extra="-dict=$root/kernel/fuzz/config.dict"
  else
    SHEARCELL_FUZZ_WRITE_SEED=$corpus/seed "$build/bin/fuzz_checkpoint"
  fi
  echo "fuzz_$t: $secs s"
  # -max_len: configs are small; checkpoints of the fuzz cell are about 40 kB.
  maxlen=$([ "$t" = config ] && echo 4096 || echo 65536)
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
      "$build/bin/fuzz_$t" -max_total_time="$secs" -timeout=20 -rss_limit_mb=2048 -max_len="$maxlen" \
      -print_final_stats=1 -artifact_prefix="$crashes/" $extra "$corpus" > "$build/fuzz_$t.log" 2>&1; then
    found=1
    tail -60 "$build/fuzz_$t.log"
    for c in "$crashes"/*; do
      [ -f "$c" ] || continue
      cp "$c" "$regress/$t-${c##*/}"
      echo "fuzz_$t: kept $regress/$t-${c##*/}"
    done
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added|^#[0-9]+.*DONE" "$build/fuzz_$t.log" | sed "s/^/fuzz_$t: /" || true
done
exit $found
