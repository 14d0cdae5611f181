#!/usr/bin/env bash
# Times `lightpack render` on every example: the whole command (load, GL context, render,
# readback, PNG encode), median of RUNS runs, as the README's table reports it.
set -euo pipefail
cd "$(dirname "$0")/.."
lightpack=${LIGHTPACK:-build/release/apps/lightpack/lightpack}
runs=${RUNS:-5}
size=${SIZE:-1280x720}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '| scene | lights | objects | size | median wall time (ms) |\n|---|---|---|---|---|\n'
for scene in four-lights sun spotlights stage; do
  times=()
  for ((i = 0; i < runs; i++)); do
    start=$(date +%s%N)
    line=$("$lightpack" render "examples/$scene.json" -o "$out/$scene.png" --size "$size")
    times+=($(( ($(date +%s%N) - start) / 1000000 )))
  done
  median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (runs + 1) / 2 ))p")
  lights=$(sed -E 's/.*, ([0-9]+) lights.*/\1/' <<<"$line")
  objects=$(sed -E 's/.*, ([0-9]+) objects.*/\1/' <<<"$line")
  printf '| %s | %s | %s | %s | %s |\n' "$scene" "$lights" "$objects" "$size" "$median"
done
