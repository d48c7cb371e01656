#!/usr/bin/env bash
# Install, build and run the test suite (ctest: labels unit, cli, property,
# proof). --long: also the label proof-long (the whole 3x3x2 exhaustive
# grids, about 10 more minutes on 2 cores). --sanitize: under
# AddressSanitizer and UndefinedBehaviorSanitizer, in build-sanitize/, every
# label but the exhaustive grids (a slice of them runs as the unit test
# exhaustive.smoke), with fewer property cases and without the label
# sanitize-long (the seventeen slowest under the sanitizers, cli.table and
# cli.demo among them: tests/CMakeLists.txt); --sanitize --long runs them too.
# The label regions-long (issue 14's regions on the curvilinear grids) runs
# with --long only, in Release.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh --test
mode="${1:-}"
long="${2:-}"
dir=$(./scripts/build.sh "$([ "$mode" = "--sanitize" ] && echo --sanitize)" | tail -n 1)
cd "$dir"
case "$mode" in
  --sanitize)
    if [ "$long" = "--long" ]; then ctest --output-on-failure -j "$(nproc)" -LE 'proof|regions-long'
    else ctest --output-on-failure -j "$(nproc)" -LE 'proof|sanitize-long|regions-long'; fi ;;
  --long) ctest --output-on-failure -j "$(nproc)" ;;
  *) ctest --output-on-failure -j "$(nproc)" -LE 'proof-long|regions-long' ;;
esac
