#!/usr/bin/env bash
# Installs the Debian 12 packages Anticipate needs (only those missing), builds it,
# and puts `anticipate` on PATH, so that the README's commands run as written:
#   scripts/setup.sh [--sanitize] [--build-dir DIR] [--link-dir DIR | --no-link]
# As root (or with --link-dir) a symbolic link DIR/anticipate (default
# /usr/local/bin) to the built program; otherwise the PATH line to add is printed.
# The sanitizer build is never linked. Idempotent: a second run installs nothing,
# rebuilds incrementally and leaves the link as it is.
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=build
sanitize=OFF
link_dir=""
link=auto
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize) sanitize=ON; build_dir=build-asan ;;
    --build-dir) build_dir="$2"; shift ;;
    --link-dir) link_dir="$2"; link=yes; shift ;;
    --no-link) link=no ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done

packages=(build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libboost-program-options-dev
  libbullet-dev libosmesa6-dev libpng-dev coinor-libclp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ffmpeg gnuplot-nox
  pybind11-dev python3-dev python3-numpy python3-pytest python3-h5py
  clang libclang-rt-14-dev
  libopenmpi-dev openmpi-bin)

scripts/install_packages.sh setup "${packages[@]}"

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DANTICIPATE_SANITIZE="$sanitize" >/dev/null
cmake --build "$build_dir" -j2

# On PATH: `anticipate` as the README writes it.
[ "$sanitize" = OFF ] || exit 0
[ "$link" != no ] || exit 0
case "$build_dir" in
  /*) program="$build_dir/app/anticipate" ;;
  *) program="$(pwd)/$build_dir/app/anticipate" ;;
esac
if [ "$link" = auto ]; then
  if [ "$(id -u)" -eq 0 ]; then link_dir=/usr/local/bin; fi
fi
if [ -n "$link_dir" ]; then
  target="$link_dir/anticipate"
  if [ -e "$target" ] && [ ! -L "$target" ]; then
    # Not ours to replace (an installed copy): say so rather than overwrite it.
    echo "setup: $target exists and is not a link; not replacing it. Use: export PATH=\"$(dirname "$program"):\$PATH\"" >&2
  else
    mkdir -p "$link_dir"
    ln -sfn "$program" "$target"
    echo "setup: $target -> $program"
  fi
  case ":$PATH:" in
    *":$link_dir:"*) ;;
    *) echo "setup: $link_dir is not on PATH; add: export PATH=\"$link_dir:\$PATH\"" ;;
  esac
else
  case ":$PATH:" in
    *":$(dirname "$program"):"*) ;;
    *) echo "setup: to run anticipate by name, add to your shell (e.g. ~/.bashrc): export PATH=\"$(dirname "$program"):\$PATH\"" ;;
  esac
fi
