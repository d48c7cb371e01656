#!/usr/bin/env bash
# Install, build and run the test suite (ctest: labels unit, cli, property,
# proof). --sanitize: under AddressSanitizer and UndefinedBehaviorSanitizer,
# in build-sanitize/, every label but the exhaustive `proof` grids (a slice of
# them runs as the unit test exhaustive.smoke), with fewer property cases.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh --test
dir=$(./scripts/build.sh "${1:-}" | tail -n 1)
cd "$dir"
if [ "${1:-}" = "--sanitize" ]; then
  ctest --output-on-failure -j "$(nproc)" -LE proof
else
  ctest --output-on-failure -j "$(nproc)"
fi
