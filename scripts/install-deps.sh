#!/usr/bin/env bash
# Install the Debian 12 packages pillowref builds with, when any is missing.
set -euo pipefail
packages=(build-essential cmake ninja-build libeigen3-dev doctest-dev librapidcheck-dev libcli11-dev nlohmann-json3-dev libbenchmark-dev)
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
