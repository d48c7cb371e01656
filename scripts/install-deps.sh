#!/usr/bin/env bash
# Install the Debian 12 packages pillowref builds with, when any is missing.
# --test: also what the tests use (Debian's Python for the picture checks,
# Chromium for the demo2d page, rsvg-convert for PNG output, and the
# independent readers of our mesh files: VTK 9, Gmsh and meshio for Debian's
# Python, with netCDF4 so that meshio reads Exodus II). --fuzz: clang with
# libFuzzer and its sanitizer runtimes (scripts/fuzz.sh).
set -euo pipefail
packages=(build-essential cmake ninja-build libeigen3-dev doctest-dev librapidcheck-dev libcli11-dev nlohmann-json3-dev libbenchmark-dev zlib1g-dev libexodusii-dev pybind11-dev python3-dev python3-numpy)
if [ "${1:-}" = "--test" ]; then
  packages+=(python3 chromium librsvg2-bin python3-vtk9 python3-gmsh gmsh python3-meshio python3-netcdf4 python3-numpy)
fi
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang libclang-rt-dev)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
