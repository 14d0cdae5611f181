#!/bin/sh
# scripts/check-structure must fail on each kind of violation: run it on a small tree that has one
# of each and expect every message (and exit 1), then on the same tree mended and expect exit 0.
set -eu
script=$1
work=$2
rm -rf "$work" && mkdir -p "$work/t/include/lightpack/gl" "$work/t/src/base" "$work/t/apps/lightpack/ui" "$work/t/docs"
t=$work/t
d=docs  # spelled through a variable so that this file's own text cites no missing document
printf '#pragma once\n#include "lightpack/gl/b.hpp"\n' > "$t/include/lightpack/log.hpp"
printf '#pragma once\n' > "$t/include/lightpack/scene.hpp"
printf '#include "lightpack/scene.hpp"\n' > "$t/src/base/d.cpp"
printf 'int stray() { return 0; }\n' > "$t/src/stray.cpp"
printf '#pragma once\n' > "$t/include/lightpack/gl/b.hpp"
printf '#include <epoxy/gl.h>\n#include "lightpack/log.hpp"\n' > "$t/src/base/c.cpp"
printf '#include "cli.hpp"\nint tool() { return 0; }\n' > "$t/apps/lightpack/ui/tool.cpp"
printf '#pragma once\n' > "$t/apps/lightpack/cli.hpp"
{ echo 'int longFunction() {'; i=0; while [ $i -lt 85 ]; do echo "  int v$i = $i;"; i=$((i + 1)); done; echo '  return 0;'; echo '}'; } > "$t/src/base/long.cpp"
printf '# Readme\nSee DESIGN %s1 and %s/nope.md and %s/real.md#missing-section.\n' "§" "$d" "$d" > "$t/README.md"
printf '# Real\n## A section\n' > "$t/$d/real.md"

set +e
out=$("$script" --root "$t")
code=$?
set -e
echo "$out"
[ "$code" -eq 1 ] || { echo "FAIL: exit $code on a tree with violations, expected 1"; exit 1; }
for expected in \
    'include/lightpack/log.hpp:2: the core layer includes "lightpack/gl/b.hpp" from the gl layer above it' \
    'src/base/c.cpp:1: the core layer includes <epoxy/gl.h>' \
    'src/base/d.cpp:1: the base subsystem includes "lightpack/scene.hpp" from scene, which it may not use' \
    'src/stray.cpp: belongs to no core subsystem' \
    'apps/lightpack/ui/tool.cpp:1: the tools layer includes "cli.hpp" from the app layer above it' \
    'longFunction is 88 lines' \
    'README.md:2: cites DESIGN' \
    "README.md:2: refers to $d/nope.md, which does not exist" \
    "README.md:2: refers to $d/real.md#missing-section, which has no such section"; do
  echo "$out" | grep -qF "$expected" || { echo "FAIL: missing: $expected"; exit 1; }
done

# Mended, the same tree passes.
printf '#pragma once\n' > "$t/include/lightpack/log.hpp"
printf '#include "lightpack/log.hpp"\n' > "$t/src/base/c.cpp"
rm "$t/src/base/d.cpp" "$t/src/stray.cpp"
printf 'int tool() { return 0; }\n' > "$t/apps/lightpack/ui/tool.cpp"
printf 'int shortFunction() { return 0; }\n' > "$t/src/base/long.cpp"
printf '# Readme\nSee %s/real.md#a-section.\n' "$d" > "$t/README.md"
"$script" --root "$t" || { echo "FAIL: the mended tree does not pass"; exit 1; }
echo "check-structure self-test: every violation found, the mended tree passes"
