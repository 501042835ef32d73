#!/usr/bin/env bash
# Installs the Debian packages tradeoff needs (if missing) and builds it into build/.
# Usage: scripts/setup.sh [--no-build]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake ninja-build make pkg-config
  libeigen3-dev libboost-program-options-dev libyaml-cpp-dev nlohmann-json3-dev libfmt-dev
  libqhull-dev libglpk-dev librandom123-dev libsleef-dev libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null
fi

if [ "${1:-}" != "--no-build" ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTRADEOFF_WERROR=ON >/dev/null
  cmake --build build -j "$(nproc)"
fi
