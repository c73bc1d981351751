#!/usr/bin/env bash
# Sets everything up, builds, and runs every test suite. Tests that need the
# shared real data read it from FPX_DATA_DIR (default: ../shared/data) and
# skip visibly when it is absent. --sanitize does the same under ASan + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
  cat <<'USAGE'
Usage: scripts/test.sh [--sanitize] [--modules LIST]

Without options: installs what is missing, builds build/ (Release) and runs
every ctest suite.

--sanitize      builds build-sanitize/ instead, every fpx target compiled by
                clang-14 with -fsanitize=address,undefined
                -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g1
                (the Debian libraries stay uninstrumented; the same tree holds
                the libFuzzer harnesses of scripts/fuzz.sh), and runs the suites
                under AddressSanitizer, LeakSanitizer and
                UndefinedBehaviorSanitizer: any report fails its test.
                scripts/lsan.supp and scripts/ubsan.supp list the
                suppressions (third-party code only).
--modules LIST  builds and runs only the module suites named (comma-separated:
                geometry, floorplan, coverage, render, explorer, evaluation,
                cli, fuzz), e.g. --modules geometry,floorplan.

Environment: FPX_DATA_DIR (shared data), FPX_JOBS (build and test jobs),
FPX_BUILD_DIR (build directory), FPX_CMAKE_ARGS (extra CMake options).
USAGE
}

sanitize=0
modules=""
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage; exit 0 ;;
    --sanitize) sanitize=1 ;;
    --modules)
      [ $# -ge 2 ] || { echo "fpx test: --modules needs a list (see --help)" >&2; exit 2; }
      modules=$2
      shift ;;
    *) echo "fpx test: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

ctest_args=()
if [ -n "$modules" ]; then
  targets=""
  for m in ${modules//,/ }; do
    case "$m" in
      geometry | floorplan | coverage | render | explorer | evaluation | cli | fuzz) ;;
      *) echo "fpx test: unknown module '$m' (see --help)" >&2; exit 2 ;;
    esac
    targets+="${m}_test "
  done
  [ -n "$targets" ] || { echo "fpx test: --modules needs a list (see --help)" >&2; exit 2; }
  # cli tests run the fpx binary.
  [[ " $targets " == *" cli_test "* ]] && targets+="fpx "
  export FPX_BUILD_TARGETS=$targets
  ctest_args+=(-L "^(${modules//,/|})\$")
fi
if [ $sanitize -eq 1 ]; then
  source scripts/sanitize-env.sh
  ./scripts/setup.sh --packages-only "${FPX_SANITIZE_PACKAGES[@]}"
  export FPX_BUILD_DIR=${FPX_BUILD_DIR:-$FPX_SANITIZE_BUILD_DIR}
  export FPX_CMAKE_ARGS="$FPX_SANITIZE_CMAKE_ARGS ${FPX_CMAKE_ARGS:-}"
  # In effect already while the build lists the tests (gtest_discover_tests runs them).
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:check_initialization_order=1:strict_init_order=1}
  export LSAN_OPTIONS=${LSAN_OPTIONS:-$FPX_LSAN_OPTIONS}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-$FPX_UBSAN_OPTIONS}
fi
# Before the build: the tests take the data directory from the CMake cache.
export FPX_DATA_DIR=${FPX_DATA_DIR:-$(cd .. && pwd)/shared/data}
./scripts/setup.sh
ctest --test-dir "${FPX_BUILD_DIR:-build}" --output-on-failure -j "${FPX_JOBS:-$(nproc)}" \
  ${ctest_args[@]+"${ctest_args[@]}"}
