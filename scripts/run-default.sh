#!/usr/bin/env bash
# The main job on the embedded default: sets everything up, then imports the
# maze asset and writes out/maze/{plan.json, plan.svg, summary.json, world.obj}.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
build/bin/fpx import assets/plans/maze.dxf -o out/maze --mesh out/maze/world.obj
build/bin/fpx info out/maze/plan.json
