#!/usr/bin/env bash
# Regenerate the README's pictures in docs/pictures/: the 2D example's steps
# (pillowref demo2d) and a 3D cut-away of the stair step (pillowref render).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh > /dev/null
out=docs/pictures
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
./build/pillowref demo2d --shape example-2d -o "$tmp/demo2d" > /dev/null
# The grid, pass X1's first shrink set and its pillow, and the final mesh.
cp "$tmp/demo2d/step-001.svg" "$out/demo2d-grid.svg"
cp "$tmp/demo2d/step-002.svg" "$out/demo2d-x1-shrink-set.svg"
cp "$tmp/demo2d/step-003.svg" "$out/demo2d-x1-pillow.svg"
last=$(ls "$tmp/demo2d"/step-*.svg | tail -n 1)
cp "$last" "$out/demo2d-final.svg"
./build/pillowref refine --shape stair --smooth none -q -o "$tmp/stair.vtu"
./build/pillowref render "$tmp/stair.vtu" -o "$out/stair-cutaway-zone.svg" --cut "y<7" --color zone > /dev/null
./build/pillowref refine --shape stair -q -o "$tmp/stair-smoothed.vtu"
./build/pillowref render "$tmp/stair-smoothed.vtu" -o "$out/stair-cutaway-quality.svg" --cut "y<7" --color quality > /dev/null
ls "$out"
