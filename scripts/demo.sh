#!/usr/bin/env bash
# Install, build, and run the main job on the built-in default example.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh > /dev/null
./build/pillowref demo -o "${1:-pillowref-demo}"
./build/pillowref table
