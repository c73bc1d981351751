#!/usr/bin/env bash
# Sets up fpx on Debian 12: installs the Debian packages it needs (only the
# missing ones; apt-get as root, or through sudo), configures and builds into
# build/. Safe to run again: it does only what is left to do.
#   scripts/setup.sh --packages-only [PACKAGE...]   installs the packages (and
#   the extra ones named, e.g. clang-14 for scripts/fuzz.sh) without building.
set -euo pipefail
cd "$(dirname "$0")/.."

packages_only=0
extra=()
if [ "${1:-}" = "--packages-only" ]; then
  packages_only=1
  shift
  extra=("$@")
fi

PACKAGES=(
  cmake ninja-build g++ pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libpolyclipping-dev
  libeigen3-dev libopencv-dev libembree-dev liboctomap-dev libpcl-dev libceres-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libbenchmark-dev
  pybind11-dev python3-pybind11 python3-dev python3-numpy  # the Python module
  slurm-wlm munge
  chromium  # the fpx report test opens report.html in headless Chromium
  ${extra[@]+"${extra[@]}"}
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fpx setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
[ $packages_only -eq 1 ] && exit 0

BUILD_DIR=${FPX_BUILD_DIR:-build}
JOBS=${FPX_JOBS:-$(nproc)}
# FPX_DATA_DIR (the shared real data) reaches the tests through the CMake cache.
data_arg=()
[ -n "${FPX_DATA_DIR:-}" ] && data_arg=("-DFPX_DATA_DIR=$FPX_DATA_DIR")
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release ${data_arg[@]+"${data_arg[@]}"} \
  ${FPX_CMAKE_ARGS:-} > "$BUILD_DIR.configure.log" 2>&1 \
  || { cat "$BUILD_DIR.configure.log"; exit 1; }
rm -f "$BUILD_DIR.configure.log"
# FPX_BUILD_TARGETS: only these targets (scripts/test.sh --modules).
cmake --build "$BUILD_DIR" -j "$JOBS" ${FPX_BUILD_TARGETS:+--target $FPX_BUILD_TARGETS}
