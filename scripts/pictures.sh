#!/usr/bin/env bash
# Regenerate the README's pictures in docs/pictures/: the 2D example's steps
# (pillowref demo2d), 3D cut-aways of the stair step, and of the Ch. 4 test
# models A and B after two- and after three-refinement, smoothed (thesis
# Figs. 4-3 to 4-6; pillowref render).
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
for t in test-a test-b; do
  for r in 2 3; do
    ./build/pillowref refine --shape "$t" --refinement "$r" -q -o "$tmp/$t-$r.vtu"
    ./build/pillowref render "$tmp/$t-$r.vtu" -o "$out/$t-${r}ref-cutaway.svg" --cut "y<8" --color zone > /dev/null
  done
done
# The adapted overlay grids (adapt): pillowref demo draws them.
./build/pillowref demo -o "$tmp/demo" > /dev/null
cp "$tmp/demo/adapted-circle.svg" "$tmp/demo/adapted-sphere.svg" "$out/"
ls "$out"
