#!/usr/bin/env bash
# Two builds of lightpack timed in one run: `lightpack bench` of each, alternating, ROUNDS times,
# then each run's median frame time side by side and after/before (the mean over the rounds).
# Usage: bench/compare-builds.sh BEFORE_BINARY AFTER_BINARY [ROUNDS] [-- BENCH ARGUMENTS]
#   e.g. git worktree add /tmp/before REV && (cd /tmp/before && cmake --preset release &&
#        cmake --build --preset release --target lightpack)
#        bench/compare-builds.sh /tmp/before/build/release/apps/lightpack/lightpack \
#                                build/release/apps/lightpack/lightpack 2
# Run from the repository root (the bench finds nothing else on disk). Timing only: no test
# depends on it.
set -euo pipefail
before=$1 after=$2 rounds=${3:-2}
shift $(( $# < 3 ? $# : 3 ))
[ "${1:-}" = "--" ] && shift
args=("$@")
[ ${#args[@]} -eq 0 ] && args=(--renderers forward,clustered --lights 8,64,256 --shadows 0,4 --frames 10)
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for round in $(seq 1 "$rounds"); do
  for who in before after; do
    bin=$before; [ "$who" = after ] && bin=$after
    "$bin" bench "${args[@]}" --json | sed "s/^/$who $round /" >> "$out"
  done
done
python3 - "$out" "$rounds" <<'PY'
import collections, json, sys
runs = collections.defaultdict(dict)
for line in open(sys.argv[1]):
    who, rnd, text = line.split(" ", 2)
    d = json.loads(text)
    # The variant a line times (bench's alternating options; a field an older build does not print
    # takes the value it had then)
    defaults = {"loop": "", "texel_layout": "", "samples": 1, "environment": "none", "clearcoat": 0}
    variant = " ".join(str(d.get(k, default)) for k, default in defaults.items())
    runs[(d["renderer"], d["lights"], d["shadows"], variant)][(who, rnd)] = d["ms_median"]
rounds = [str(r) for r in range(1, int(sys.argv[2]) + 1)]
print("| renderer | lights | shadowed | loop, tables, samples, environment, clearcoat | " +
      " | ".join(f"before {r} | after {r}" for r in rounds) + " | after / before |")
print("|---|---|---|---|" + "---|---|" * len(rounds) + "---|")
for key in sorted(runs):
    r = runs[key]
    if any((who, n) not in r for who in ("before", "after") for n in rounds):
        continue  # a variant only one build has (an option the other lacks)
    cells = " | ".join(f"{r[('before', n)]:.1f} | {r[('after', n)]:.1f}" for n in rounds)
    ratio = sum(r[("after", n)] / r[("before", n)] for n in rounds) / len(rounds)
    print(f"| {key[0]} | {key[1]} | {key[2]} | {key[3]} | {cells} | {ratio:.3f} |")
PY
