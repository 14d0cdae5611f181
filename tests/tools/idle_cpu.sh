#!/usr/bin/env bash
# idle_cpu.sh LIGHTPACK XVFB SOURCE_DIR: each windowed tool, left alone (no --frames), uses
# under 5 % of a core: it sleeps in glfwWaitEvents instead of redrawing. CPU time is read from
# /proc/PID/stat (utime + stime) over 4 s after a 2 s start; before the fix an idle explorer
# used 99 %.
set -euo pipefail
exe=$1 xvfb=$2 source_dir=$3
limit_percent=5
ticks=$(getconf CLK_TCK)

cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }

measure() {  # measure NAME ARGS...: prints the tool's idle CPU share, fails above the limit
  local name=$1; shift
  "$(dirname "$0")/with_xvfb.sh" "$xvfb" "$exe" "$@" > /dev/null 2>&1 &
  local runner=$! pid=""
  for _ in $(seq 100); do
    pid=$(pgrep -f -n "^$exe $1" || true)
    [ -n "$pid" ] && break
    sleep 0.1
  done
  [ -n "$pid" ] || { echo "$name did not start" >&2; kill "$runner" 2>/dev/null; return 1; }
  # Start-up and the first frames (three after any input): wait until a second passes with the
  # tool under the limit (at most 30 s; a tool that never settles is then measured busy). A fixed
  # 2 s was too short for the viewer's first multisampled frames under ASan.
  local settled=0 mark
  for _ in $(seq 30); do
    mark=$(cpu_ticks "$pid")
    sleep 1
    if awk -v d=$(($(cpu_ticks "$pid") - mark)) -v t="$ticks" -v l="$limit_percent" 'BEGIN { exit !(d * 100 / t < l) }'; then
      settled=1
      break
    fi
  done
  [ "$settled" = 1 ] || echo "$name: still busy after 30 s" >&2
  local before after
  before=$(cpu_ticks "$pid")
  sleep 4
  after=$(cpu_ticks "$pid")
  kill "$pid" 2>/dev/null || true
  wait "$runner" 2>/dev/null || true
  local percent
  percent=$(awk -v d=$((after - before)) -v t="$ticks" 'BEGIN { printf "%.1f", d * 100 / (t * 4) }')
  echo "$name: $percent % of a core while idle (limit $limit_percent %)"
  awk -v p="$percent" -v l="$limit_percent" 'BEGIN { exit !(p < l) }'
}

cd "$source_dir"
measure "explore attenuation" explore attenuation
measure "explore spotlight" explore spotlight
measure "view examples/stage.json" view examples/stage.json
