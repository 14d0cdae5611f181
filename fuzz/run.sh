#!/usr/bin/env bash
# Builds the libFuzzer targets (cmake --preset fuzz: clang, ASan + UBSan) and runs each for
# SECONDS (default 60), with a 1 s limit per input. Seeds come from fuzz/corpus/TARGET; the
# growing corpus stays in the build folder. A crash, hang, leak or sanitizer report stops the run
# with a non-zero exit and leaves the input as build/fuzz/artifacts/TARGET/crash-*: fix the bug
# and copy the input to fuzz/regressions/TARGET/ (the unit suite replays it).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
printf '| target | seconds | executions | corpus files | result |\n|---|---|---|---|---|\n' > build/fuzz/summary.md
status=0
for target in scene_json obj gltf texture lights panorama; do
  work=build/fuzz/corpus/$target artifacts=build/fuzz/artifacts/$target
  mkdir -p "$work" "$artifacts"
  log=build/fuzz/$target.log
  # A fixed seed makes a run repeatable (the same mutations in the same order).
  if build/fuzz/fuzz/fuzz_$target -seed="${LIGHTPACK_FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$artifacts/" "$work" "fuzz/corpus/$target" > "$log" 2>&1; then
    result=clean
  else
    result="FAILED: $(ls "$artifacts" | head -1)"
    status=1
    tail -40 "$log"
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  files=$(ls "$work" | wc -l)
  printf '| %s | %s | %s | %s | %s |\n' "$target" "$seconds" "$runs" "$files" "$result" | tee -a build/fuzz/summary.md
done
exit $status
