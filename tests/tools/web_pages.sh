#!/usr/bin/env bash
# web_pages.sh LIGHTPACK SOURCE_DIR WORK XVFB CHROMIUM [SCREENSHOT_DIR]: builds the web pages (scripts/build-web, into
# SOURCE_DIR/build/web) and checks them in headless chromium (tests/web/pages.test.mjs, with
# playwright-core from the npm registry, pinned by tests/web's lock file).
set -euo pipefail
lightpack=$1 source=$2 work=$3 xvfb=$4 chromium=$5 screenshots=${6:-}
mkdir -p "$work"
"$source/scripts/build-web"
cp "$source/tests/web/package.json" "$source/tests/web/package-lock.json" "$source/tests/web/pages.test.mjs" "$work/"
(cd "$work" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
node "$work/pages.test.mjs" "$source/build/web" "$lightpack" "$work" "$source/tests/tools/with_xvfb.sh" "$xvfb" "$chromium" ${screenshots:+"$(cd "$screenshots" && pwd)"}
