#!/usr/bin/env bash
# Installs what brownout needs from Debian's packages (only what is missing)
# and builds it in build/. Idempotent: a second run installs nothing and
# rebuilds only what changed. Sourced by tools/demo.sh and tools/test.sh.
set -euo pipefail

BROWNOUT_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$BROWNOUT_ROOT"

# Compiler and build tools, the libraries the build finds with find_package
# and pkg-config, Mesa's software OpenGL for OSMesa and EGL, ffmpeg for video,
# clang's sanitizer and fuzzer runtimes, Open MPI for sweeps and renders
# over several processes (the build works without it).
BROWNOUT_PACKAGES=(
  g++ cmake ninja-build pkg-config
  libosmesa6-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libeigen3-dev libsleef-dev libstb-dev libspng-dev libassimp-dev libyaml-cpp-dev
  libgtest-dev libbenchmark-dev
  ffmpeg fonts-dejavu-core
  clang libclang-rt-14-dev
  libopenmpi-dev openmpi-bin
)

brownout_install_packages() {
  local missing=()
  for p in "${BROWNOUT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Configures once (CMakePresets.json: Release, Ninja, build/), then builds
# the targets named after the preset (all of them when none is named).
brownout_build() {
  local preset="${1:-default}" dir="build"
  [ "$preset" = default ] || dir="build-$preset"
  shift || true
  [ -f "$dir/build.ninja" ] || cmake --preset "$preset" >/dev/null
  local targets=()
  [ $# -eq 0 ] || targets=(--target "$@")
  cmake --build "$dir" --parallel "$(nproc)" "${targets[@]}"
}

brownout_install_packages
