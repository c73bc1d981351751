#!/usr/bin/env python3
"""Tables of an exploration grid: an fpx sweep directory, or one folder per
run named ENV-PLANNER-SEED holding fpx explore's summary.json (and
coverage.csv).

usage: scripts/explore_table.py GRID_DIR
Prints markdown: per environment and planner the coverage, collisions,
divergences and distance over the seeds; then the floor-plan localization
figures of the runs that have them (dafp, dafp-tsp); then the revisiting
figures: new free area per minute and the true position error at the loop
closures (tracking.csv at each loop_closure event of events.jsonl); then per
planner the runs diverged and with a collision, the median ATE (ate.json of an
fpx sweep run, diverged runs left out) and the median wall time and real-time
factor (docs/results.md)."""
import json
import os
import re
import statistics
import subprocess
import sys

FPX = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "bin", "fpx")


def free_area_m2(env, summary):
    """The plan's free area: summary.json's free_area_m2, else `fpx info ENV`."""
    if "free_area_m2" in summary:
        return summary["free_area_m2"]
    out = subprocess.run([FPX, "info", env], capture_output=True, text=True, check=True).stdout
    return float(re.search(r"free area\s+([0-9.]+)", out).group(1))


def run_folders(grid):
    """(env, planner, seed, folder) of every finished run: an fpx sweep
    directory (runs/ENV/PLANNER/seed-N with DONE) or a flat folder of
    ENV-PLANNER-SEED runs."""
    found = []
    runs = os.path.join(grid, "runs")
    if os.path.isdir(runs):
        for env in sorted(os.listdir(runs)):
            for planner in sorted(os.listdir(os.path.join(runs, env))):
                base = os.path.join(runs, env, planner)
                for name in sorted(os.listdir(base)):
                    m = re.fullmatch(r"seed-(\d+)", name)
                    if m and os.path.isfile(os.path.join(base, name, "DONE")):
                        found.append((env, planner, int(m.group(1)), os.path.join(base, name)))
        return found
    for name in sorted(os.listdir(grid)):
        if not os.path.isfile(os.path.join(grid, name, "summary.json")):
            continue
        env, rest = name.split("-", 1)
        planner, seed = rest.rsplit("-", 1)
        found.append((env, planner, int(seed), os.path.join(grid, name)))
    return found


def main(grid):
    runs, folders = {}, {}
    for env, planner, seed, run_dir in run_folders(grid):
        with open(os.path.join(run_dir, "summary.json")) as f:
            runs.setdefault((env, planner), []).append((seed, json.load(f)))
        folders[(env, planner, seed)] = run_dir
    order = ["rcp", "aep", "rh-nbvp", "frontier", "fuel", "dap", "dap-tsp", "dafp", "dafp-tsp",
             "uap", "uap-tsp"]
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

    print()
    print("| env | planner | new free area [m^2/min] | position error at loop closures: mean / median [m] | loop closures (mean) | online ATE RMSE (mean) [m] |")
    print("| --- | --- | ---: | --- | ---: | ---: |")
    for env in ("maze", "warehouse"):
        for planner in order:
            rs = runs.get((env, planner), [])
            if not rs:
                continue
            rate, errors, closures, ate = [], [], [], []
            for seed, r in rs:
                folder = folders[(env, planner, seed)]
                minutes = r["simulated_s"] / 60.0
                rate.append(r["free_area_fraction"] * free_area_m2(env, r) / minutes)
                error_at = {}
                with open(os.path.join(folder, "tracking.csv")) as f:
                    next(f)
                    for line in f:
                        t, _, e = line.strip().split(",")
                        error_at[round(float(t), 1)] = float(e)
                n = 0
                with open(os.path.join(folder, "events.jsonl")) as f:
                    for line in f:
                        ev = json.loads(line)
                        if ev["kind"] != "loop_closure":
                            continue
                        n += 1
                        t = round(round(ev["time"] * 10.0) / 10.0, 1)
                        if t in error_at:
                            errors.append(error_at[t])
                closures.append(n)
                ate.append(r["ate_online"]["rmse_m"])
            err = f"{statistics.mean(errors):.2f} / {statistics.median(errors):.2f}" if errors else "-"
            print(f"| {env} | {planner} | {statistics.mean(rate):.1f} | {err} | {statistics.mean(closures):.0f} | {statistics.mean(ate):.2f} |")

    print()
    health_table(runs, folders, order)


def health_table(runs, folders, order):
    """Runs diverged and with a collision, median ATE and run time per planner."""
    for env in ("maze", "warehouse"):
        print(f"{env}:")
        print()
        print("| planner | runs diverged | runs with a collision | median ATE [m] | wall s per run, median | real-time factor, median |")
        print("| --- | ---: | ---: | ---: | ---: | ---: |")
        for planner in order:
            rs = runs.get((env, planner), [])
            if not rs:
                continue
            ate = []
            for seed, r in rs:
                path = os.path.join(folders[(env, planner, seed)], "ate.json")
                if not r["diverged"] and os.path.isfile(path):
                    with open(path) as f:
                        ate.append(json.load(f)["translation"]["rmse"])
            median_ate = f"{statistics.median(ate):.2f}" if ate else "-"
            wall = statistics.median(r["wall_time_s"] for _, r in rs)
            factor = statistics.median(r["real_time_factor"] for _, r in rs)
            print(f"| {planner} | {sum(1 for _, r in rs if r['diverged'])} | "
                  f"{sum(1 for _, r in rs if r['collisions'] > 0)} | {median_ate} | {wall:.1f} | {factor:.0f}x |")
        print()


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
