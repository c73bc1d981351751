#!/usr/bin/env python3
"""Regenerates the route table of docs/routes.md.

For each map and method: `fpx route` (visibility and seed) with a TUM output,
then `fpx coverage` on that TUM file with the same sensor (range 5 m, 360 deg),
and one markdown row from route.json and report.json.

    scripts/route_table.py [--fpx build/bin/fpx] [--data ../shared/data] [--out /tmp/route_table]
"""

import argparse
import json
import subprocess
import time
from pathlib import Path

# (map, import options, route-only options)
CLEAN = ["--min-passage-width", "0.4"]
MAPS = [
    ("turtlebot3_world/map.yaml", [], []),
    ("aws_small_house/map.yaml", [], []),
    ("aws_small_house/map.yaml", CLEAN, ["--robot-radius", "0.2"]),
    ("nav2_bringup/depot.yaml", [], []),
    ("nav2_bringup/depot.yaml", CLEAN, ["--robot-radius", "0.2"]),
    ("explore_bench/blueprints/loop.yaml", [], []),
    ("explore_bench/blueprints/room.yaml", [], []),
    ("ipa/office_a.png", ["--resolution", "0.05"], []),
]
SENSOR = ["--sensor-range", "5", "--fov", "360"]
COVERAGE_SENSOR = ["--range", "5", "--fov", "360"]


def run(cmd):
    t0 = time.time()
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)}\n{done.stderr}")
    return time.time() - t0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fpx", default="build/bin/fpx")
    parser.add_argument("--data", default="../shared/data")
    parser.add_argument("--out", default="/tmp/route_table")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print("| map | import | method | route length m | viewpoints | wall coverage | area coverage "
          "| coverable walls | route s | coverage s |")
    print("| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for index, (name, options, route_options) in enumerate(MAPS):
        plan = str(Path(args.data) / "maps" / name)
        for method in ("seed", "visibility"):
            stem = out / f"{index}_{method}"
            route_s = run([args.fpx, "route", plan, *options, *route_options, "--method", method, *SENSOR,
                           "-o", f"{stem}.json", "--tum", f"{stem}.tum"])
            coverage_s = run([args.fpx, "coverage", plan, *options, "--trajectory", f"{stem}.tum",
                              *COVERAGE_SENSOR, "-o", f"{stem}_coverage"])
            route = json.loads(Path(f"{stem}.json").read_text())
            report = json.loads(Path(f"{stem}_coverage/report.json").read_text())
            stats = route["stats"]
            viewpoints = str(len(route["viewpoints"]))
            if stats.get("dropped_unreachable"):
                viewpoints += f" ({stats['dropped_unreachable']} dropped)"
            coverable = route.get("coverable_wall_fraction")
            print(f"| {name} | {' '.join(options + route_options) or 'default'} | {method} "
                  f"| {route['length_m']:.1f} | {viewpoints} "
                  f"| {100 * report['wall_fraction']:.2f} % | {100 * report['area_fraction']:.2f} % "
                  f"| {'-' if coverable is None else f'{100 * coverable:.2f} %'} "
                  f"| {route_s:.1f} | {coverage_s:.1f} |", flush=True)


if __name__ == "__main__":
    main()
