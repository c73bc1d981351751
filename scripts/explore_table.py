#!/usr/bin/env python3
"""Tables of an exploration grid: one folder per run named ENV-PLANNER-SEED
holding fpx explore's summary.json (and coverage.csv).

usage: scripts/explore_table.py GRID_DIR
Prints markdown: per environment and planner the coverage, collisions,
divergences and distance over the seeds; then the floor-plan localization
figures of the runs that have them (dafp, dafp-tsp)."""
import json
import os
import statistics
import sys


def main(grid):
    runs = {}
    for name in sorted(os.listdir(grid)):
        path = os.path.join(grid, name, "summary.json")
        if not os.path.isfile(path):
            continue
        env, rest = name.split("-", 1)
        planner, seed = rest.rsplit("-", 1)
        with open(path) as f:
            runs.setdefault((env, planner), []).append((int(seed), json.load(f)))
    order = ["rcp", "aep", "rh-nbvp", "frontier", "dap", "dap-tsp", "dafp", "dafp-tsp"]
    print("| env | planner | seeds | free area observed (mean, min-max) | collisions (per seed) | diverged | metres flown (mean) |")
    print("| --- | --- | ---: | --- | --- | ---: | ---: |")
    for env in ("maze", "warehouse"):
        for planner in order:
            rs = sorted(runs.get((env, planner), []), key=lambda r: r[0])
            if not rs:
                continue
            cov = [100.0 * r["free_area_fraction"] for _, r in rs]
            col = [str(r["collisions"]) for _, r in rs]
            div = sum(1 for _, r in rs if r["diverged"])
            dist = statistics.mean(r["distance_m"] for _, r in rs)
            print(f"| {env} | {planner} | {','.join(str(s) for s, _ in rs)} | "
                  f"{statistics.mean(cov):.1f} % ({min(cov):.1f}-{max(cov):.1f}) | "
                  f"{' / '.join(col)} | {div} | {dist:.0f} |")
    print()
    print("| env | planner | seed | floor-plan median / RMSE / max [m] | odometry median / RMSE / max [m] | updates accepted | diverged |")
    print("| --- | --- | ---: | --- | --- | --- | ---: |")
    for env in ("maze", "warehouse"):
        for planner in ("dafp", "dafp-tsp"):
            for seed, r in sorted(runs.get((env, planner), []), key=lambda r: r[0]):
                loc = r.get("localization")
                if not loc:
                    continue
                fp, od = loc["floorplan"]["translation"], loc["odometry"]["translation"]
                up = loc["updates"]
                print(f"| {env} | {planner} | {seed} | {fp['median_m']:.3f} / {fp['rmse_m']:.3f} / {fp['max_m']:.2f} | "
                      f"{od['median_m']:.3f} / {od['rmse_m']:.3f} / {od['max_m']:.2f} | "
                      f"{up['accepted']} of {up['attempts']} | {'yes' if r['diverged'] else 'no'} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
