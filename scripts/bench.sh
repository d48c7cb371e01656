#!/usr/bin/env bash
# Build (Release) and print issue 15's benchmark table: whole-process CPU
# seconds, elements per CPU-second and peak bytes per element of `pillowref
# refine` on the ball series, a fixed box in growing grids and 2D balls; the
# default smoothing against the refinement; `pillowref check`; the phase
# shares, the writers and the property throughput from bench/.
#   scripts/bench.sh [--quick | --full]   (--full: also 128^3 and 256^3, minutes and GB)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$(./scripts/build.sh | tail -n 1)
echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
/usr/bin/python3 scripts/bench_table.py "$dir" "$@"
