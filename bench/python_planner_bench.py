"""The cost of a planner written in Python, per decision, against its C++ twin.

The example planner (examples/python/frontier_planner.py) and fpx.FrontierCellPlanner
make the same decisions from the same view; each run is flown once with each, and the
two runs must be identical (same estimated trajectory, same number of decisions), so
the wall time per decision compares like with like: the Python one pays for the
callback, the view object and numpy around the same C++ queries.

    PYTHONPATH=build/python python3 bench/python_planner_bench.py [--seeds 5] [--duration 600]

Prints a Markdown table (bench/results/python_planner.md holds the committed one).
"""

import argparse
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

import fpx

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "examples" / "python"))
from frontier_planner import FrontierPlanner  # noqa: E402

import numpy as np  # noqa: E402


def machine():
    model = "unknown CPU"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            model = line.split(":", 1)[1].strip()
            break
    return f"`{model}`, {os.cpu_count()} cores, Python {platform.python_version()}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--env", default="maze")
    ap.add_argument("--seeds", type=int, default=5, help="runs 1..N")
    ap.add_argument("--duration", type=float, default=600.0, help="simulated seconds per run")
    args = ap.parse_args()

    rows = []
    for seed in range(1, args.seeds + 1):
        t0 = time.perf_counter()
        cpp = fpx.explore(args.env, planner=fpx.FrontierCellPlanner(), duration_s=args.duration,
                          seed=seed)
        t1 = time.perf_counter()
        py = fpx.explore(args.env, planner=FrontierPlanner(), duration_s=args.duration, seed=seed)
        t2 = time.perf_counter()
        same = (np.array_equal(cpp["estimate"]["position"], py["estimate"]["position"])
                and cpp["timing"]["decisions"] == py["timing"]["decisions"])
        n = cpp["timing"]["decisions"]
        c_ms = 1e3 * cpp["timing"]["next_wall_s"] / n
        p_ms = 1e3 * py["timing"]["next_wall_s"] / py["timing"]["decisions"]
        rows.append((seed, n, same, c_ms, p_ms, p_ms / c_ms, t1 - t0, t2 - t1,
                     py["summary"]["free_area_fraction"]))
        print(f"seed {seed}: {n} decisions, same run {same}, C++ {c_ms:.3f} ms, "
              f"Python {p_ms:.3f} ms per decision ({p_ms / c_ms:.2f}x)", file=sys.stderr)

    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True, cwd=Path(__file__).parent).stdout.strip()
    print(f"Machine: {machine()}. Commit `{commit}`, {time.strftime('%Y-%m-%d')}.")
    print(f"Environment {args.env}, {args.duration:.0f} s simulated per run, fidelity realistic.")
    print()
    print("| seed | decisions | same run | C++ ms/decision | Python ms/decision | ratio "
          "| C++ run [s] | Python run [s] | coverage |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r[0]} | {r[1]} | {'yes' if r[2] else 'NO'} | {r[3]:.3f} | {r[4]:.3f} "
              f"| **{r[5]:.2f}x** | {r[6]:.1f} | {r[7]:.1f} | {100 * r[8]:.1f} % |")
    ratios = [r[5] for r in rows]
    print()
    print(f"Ratio over {len(rows)} runs: median {statistics.median(ratios):.2f}x, "
          f"max {max(ratios):.2f}x.")
    return 0 if all(r[2] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
