#!/usr/bin/env bash
# Configure and build into build/ (or build-sanitize/ with --sanitize).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
dir=build
args=(-DCMAKE_BUILD_TYPE=Release)
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-sanitize
  # Fewer property cases under the sanitizers (about 10x slower).
  # The benchmarks are left out: their figures mean nothing under the sanitizers, and the Release build runs them.
  args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DPILLOW_SANITIZE=ON -DPILLOW_BENCHMARKS=OFF "-DPILLOW_RC_PARAMS=seed=20261214 max_success=25")
fi
cmake -S . -B "$dir" -G Ninja "${args[@]}" >&2
cmake --build "$dir" -j "$(nproc)" >&2
echo "$dir"
