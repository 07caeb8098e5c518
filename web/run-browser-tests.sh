#!/usr/bin/env bash
# Browser tests of `clipflip serve`: builds the binary (debug), then runs the Playwright
# tests under test/browser/ with Debian's Chromium (never a downloaded browser). Each test
# file starts its own server on a free port against a temporary project folder.
#
#   bash web/run-browser-tests.sh            # from anywhere
#   CHROMIUM=/path/to/chromium bash web/run-browser-tests.sh
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(dirname "$here")
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$root/target}
export CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$CHROMIUM" ]; then
  echo "run-browser-tests: no Chromium at $CHROMIUM (install it with: apt-get install -y chromium)" >&2
  exit 2
fi
(cd "$root" && cargo build -p clipflip --quiet)
export CLIPFLIP_BIN="$CARGO_TARGET_DIR/debug/clipflip"
cd "$here"
if [ ! -f node_modules/playwright-core/package.json ]; then
  PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --silent
fi
exec node --test --test-concurrency=1 test/browser/
