#!/usr/bin/env bash
# Install the build tree into a fresh prefix, then configure, build and run
# a separate project against it with find_package(pillowref CONFIG REQUIRED).
#   install_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
# A failing step shows its log (the steps' output goes to files).
trap 'status=$?; [ $status -eq 0 ] || { echo "FAIL: step failed (exit $status)"; tail -n 30 "$work"/*.log 2> /dev/null; }' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
[ -f "$work/prefix/lib/cmake/pillowref/pillowrefConfig.cmake" ] || { echo "FAIL: no pillowrefConfig.cmake"; exit 1; }
[ -f "$work/prefix/include/pillowref/kernel/two_refinement.hpp" ] || { echo "FAIL: no headers"; exit 1; }
cmake -S "$here/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
"$work/consumer/refine_a_box"
echo "PASS: a separate project built against the installed package and refined a box"
