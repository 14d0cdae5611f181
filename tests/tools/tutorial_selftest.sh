#!/bin/sh
# scripts/tutorial check must fail on each thing it guards: run it on a copy of the tree (the
# tutorial, what it quotes and links) with one of each broken, and expect every message (and exit
# 1); the unbroken copy must pass.
# Usage: tutorial_selftest.sh SOURCE WORK LIGHTPACK WITH_XVFB XVFB
set -eu
source=$1 work=$2 lightpack=$3 with_xvfb=$4 xvfb=$5
rm -rf "$work" && mkdir -p "$work"
t=$work/t
mkdir -p "$t"
for part in scripts/tutorial docs examples src include shaders apps; do
  mkdir -p "$t/$(dirname "$part")" && cp -r "$source/$part" "$t/$part"
done
"$t/scripts/tutorial" check "$lightpack" --xvfb "$with_xvfb" "$xvfb" || { echo "FAIL: the unbroken copy does not pass"; exit 1; }

chapter=$t/docs/tutorial/02-attenuation.md
sed -i 's|Horner.s rule$|Horner rule|' "$t/src/lights/light.cpp"            # a quoted line changes
rm "$t/docs/tutorial/images/04-range.png"                                   # a picture goes
sed -i 's|(../lighting-model.md#design-by-distance)|(../lighting-model.md#no-such-heading)|' "$chapter"
sed -i 's|attenuation.html?A0=1&A1=0.35&A2=0.44&maxDistance=13)|attenuation.html?A0=1\&A1=0.35\&A3=0.44\&maxDistance=13)|' "$chapter"
sed -i 's|^Next: \[The clamp: attenuation is at most 1\](03-the-clamp.md)|Next: [Ranges](04-ranges.md)|' "$chapter"

set +e
out=$("$t/scripts/tutorial" check "$lightpack" --xvfb "$with_xvfb" "$xvfb" 2>&1)
code=$?
set -e
echo "$out"
[ "$code" -eq 1 ] || { echo "FAIL: exit $code on a broken tutorial, expected 1"; exit 1; }
for expected in \
    'docs/tutorial/02-attenuation.md: the quote of src/lights/light.cpp from "float attenuationAt(" is stale' \
    'examples/tutorial/04-range.json has no picture docs/tutorial/images/04-range.png' \
    'a chapter shows images/04-range.png, which does not exist' \
    'lighting-model.md has no heading #no-such-heading' \
    'the explorer refuses these settings: lightpack explore: --set A3: unknown control' \
    'docs/tutorial/02-attenuation.md: ends with Next:'; do
  case "$out" in
    *"$expected"*) ;;
    *) echo "FAIL: no message containing: $expected"; exit 1 ;;
  esac
done
echo "tutorial self-test: every kind of problem found"
