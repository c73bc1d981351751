#!/usr/bin/env bash
# The main job on the embedded default, the maze environment: sets everything
# up, imports the plan, computes the reference route for the simulator's 90 deg
# camera, flies it in the simulator and reports what the flown path saw.
# Writes out/maze/{plan.json, plan.svg, summary.json, world.obj, route.json,
# route.tum, run/, coverage/}.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
fpx=build/bin/fpx
$fpx import assets/plans/maze.dxf -o out/maze --mesh out/maze/world.obj
$fpx info out/maze/plan.json
$fpx route maze --method visibility --fov 90 -o out/maze/route.json --tum out/maze/route.tum
$fpx simulate --env maze --trajectory out/maze/route.tum -o out/maze/run --progress
$fpx coverage maze --trajectory out/maze/run/gt.tum --range 5 --fov 90 -o out/maze/coverage --progress
echo "fpx: main job done; open out/maze/coverage/report.html"
