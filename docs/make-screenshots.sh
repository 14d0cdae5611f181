#!/usr/bin/env bash
# Makes the README's screenshots of the windowed tools, under Xvfb, with their scripting options.
set -euo pipefail
cd "$(dirname "$0")/.."
lightpack=${1:-build/release/apps/lightpack/lightpack}
run() { tests/tools/with_xvfb.sh Xvfb "$lightpack" "$@"; }
run explore attenuation --frames 3 --set design=1,3,50 --set height=0.6 --set maxDistance=60 \
    --screenshot docs/images/attenuation-explorer.png
run explore spotlight --frames 3 --set design=25,30 --screenshot docs/images/spotlight-explorer.png
run view examples/stage.json --frames 3 --select 1 --screenshot docs/images/viewer.png
"$lightpack" render examples/stage.json -o docs/images/stage-light-count.png --size 640x360 --renderer clustered \
    --debug light-count --legend
# The web pages (scripts/build-web), as the browser tests leave them, in headless chromium.
tests/tools/web_pages.sh "$(realpath "$lightpack")" "$PWD" build/web-screenshots "$(command -v Xvfb)" \
    "$(command -v chromium)" docs/images
