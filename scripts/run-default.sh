#!/usr/bin/env bash
# The main job on the embedded default, the maze environment: sets everything
# up, imports the plan, computes the reference route for the simulator's 90 deg
# camera, and runs a short end-to-end experiment: a drift-aware planner (dap,
# an oracle) and a baseline (rcp) explore the maze for 5 simulated minutes,
# each run is evaluated (re-localization of 258 queries in its map, ATE,
# coverage over time) and reported as one HTML page.
# Writes out/maze/{plan.json, plan.svg, summary.json, world.obj, route.json,
# route.tum} and out/demo/{manifest.json, queries/, runs/, report/report.html}.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
fpx=build/bin/fpx
$fpx import assets/plans/maze.dxf -o out/maze --mesh out/maze/world.obj
$fpx info out/maze/plan.json
$fpx route maze --method visibility --fov 90 -o out/maze/route.json --tum out/maze/route.tum
# Resumable: run again, it only does what is missing (a finished demo is reused).
$fpx sweep --envs maze --planners dap,rcp --seeds 1 --duration 5m -j 2 -o out/demo
$fpx report out/demo -o out/demo/report/report.html --title "fpx demo: dap vs rcp, maze, 5 min"
echo "fpx: main job done; open out/demo/report/report.html"
