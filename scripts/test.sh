#!/usr/bin/env bash
# Sets everything up, builds, and runs every test suite. Tests that need the
# shared real data read it from FPX_DATA_DIR (default: ../shared/data) and
# skip visibly when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
export FPX_DATA_DIR=${FPX_DATA_DIR:-$(cd .. && pwd)/shared/data}
ctest --test-dir "${FPX_BUILD_DIR:-build}" --output-on-failure -j "${FPX_JOBS:-$(nproc)}"
