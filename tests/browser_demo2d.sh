#!/usr/bin/env bash
# The demo2d page in headless Chromium: index.html?selftest clicks Next
# through every step, waits for each picture, clicks Previous once, and
# writes the outcome into the page, which --dump-dom prints; then a
# screenshot. Exit 77 (ctest: skipped) only when Chromium is not installed.
#   browser_demo2d.sh DIR STEPS
set -euo pipefail
dir=$(cd "$1" && pwd)
steps=$2
if ! command -v chromium > /dev/null; then
  echo "SKIP: chromium is not installed (Debian: apt-get install chromium; scripts/install-deps.sh --test does it)"
  exit 77
fi
flags=(--headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking)
dom=$(timeout 120 chromium "${flags[@]}" --virtual-time-budget=20000 --dump-dom "file://$dir/index.html?selftest" 2> /dev/null)
result=$(grep -o '<p id="selftest">[^<]*</p>' <<< "$dom" || true)
echo "page says: $result"
grep -q "selftest passed: $steps steps" <<< "$result"
rm -f "$dir/screenshot.png"
timeout 120 chromium "${flags[@]}" --window-size=1100,950 --screenshot="$dir/screenshot.png" "file://$dir/index.html" 2> /dev/null
test -s "$dir/screenshot.png"
echo "screenshot: $dir/screenshot.png ($(stat -c %s "$dir/screenshot.png") bytes)"
