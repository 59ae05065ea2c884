#!/usr/bin/env bash
# Installs the Debian 12 packages Anticipate needs (only those missing) and builds it.
#   scripts/setup.sh [--sanitize] [--build-dir DIR]
# Idempotent: a second run installs nothing and rebuilds incrementally.
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=build
sanitize=OFF
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize) sanitize=ON; build_dir=build-asan ;;
    --build-dir) build_dir="$2"; shift ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done

packages=(build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libboost-program-options-dev
  libbullet-dev libosmesa6-dev libpng-dev coinor-libclp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ffmpeg gnuplot-nox
  pybind11-dev python3-dev python3-numpy python3-pytest
  clang libclang-rt-14-dev
  libopenmpi-dev openmpi-bin)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DANTICIPATE_SANITIZE="$sanitize" >/dev/null
cmake --build "$build_dir" -j2
