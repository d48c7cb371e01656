#!/usr/bin/env bash
# Install, build and run the test suite (ctest). --sanitize: the same under
# AddressSanitizer and UndefinedBehaviorSanitizer, in build-sanitize/.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$(./scripts/build.sh "${1:-}" | tail -n 1)
cd "$dir"
ctest --output-on-failure -j "$(nproc)"
