#!/usr/bin/env python3
"""Time to a coverage fraction over fpx explore runs, and a paired comparison.

usage: scripts/time_to_coverage.py [--fraction 0.9] RUN_DIR... [--against RUN_DIR...]

Each RUN_DIR is one `fpx explore -o` output (coverage.csv, summary.json). Prints a
markdown table row per group: runs that reach the fraction, the mean and sd of the
time to it (first second of coverage.csv with free_area_fraction >= F; runs that
never reach it are left out of the mean and counted), the runs with a collision,
and the stall time before it. A stall second lies in a stretch of --stall-window
seconds (120) over which coverage rises by less than --stall-rise (0.005), once
coverage is above 0.3. With --against: the paired difference of the times (this
group minus the other, matched by summary.json's seed, both reaching the fraction)
with a 95 % percentile bootstrap interval of its mean (10,000 resamples,
Python's random seeded 1; the cell says how many seeds it left out because a run
never reached the fraction), and the ratio of the mean times over the seeds both ran
with its paired bootstrap interval (seeds resampled, the same generator); there a
run that never reaches the fraction counts at the end of its run, and the cell says
how many did (the ratio is then a bound, not an estimate). The fuel tables of
bench/results/explore.md come from it.
"""
import argparse
import csv
import json
import os
import random
import statistics
import sys


def coverage_rows(run_dir):
    """(t_s, free_area_fraction) of coverage.csv, once per simulated second."""
    with open(os.path.join(run_dir, "coverage.csv"), newline="") as f:
        return [(float(r["t_s"]), float(r["free_area_fraction"])) for r in csv.DictReader(f)]


def time_to(rows, fraction):
    """The first time the coverage reaches `fraction`, None when it never does."""
    return next((t for t, c in rows if c >= fraction), None)


def stall_seconds(rows, end_s, window_s=120, rise=0.005, min_coverage=0.3):
    """Seconds before end_s inside a window over which coverage rose by less than `rise`."""
    at = {int(t): c for t, c in rows}
    stalled = set()
    for t in range(0, int(end_s) - window_s):
        start = at.get(t, 0.0)
        if start > min_coverage and at.get(t + window_s, 1.0) - start < rise:
            stalled.update(range(t, t + window_s))
    return sum(1 for s in stalled if s < end_s)


def run_figures(run_dir, args):
    rows = coverage_rows(run_dir)
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    t = time_to(rows, args.fraction)
    end = t if t is not None else rows[-1][0]
    return {
        "seed": summary["seed"],
        "time": t,
        "end": end,
        "collided": summary["collisions"] > 0,
        "stall": stall_seconds(rows, end, args.stall_window, args.stall_rise),
    }


def bootstrap_interval(values, statistic=statistics.mean, resamples=10000, seed=1):
    """95 % percentile interval of `statistic` over resamples of `values` with replacement."""
    rng = random.Random(seed)
    stats = sorted(statistic(rng.choices(values, k=len(values))) for _ in range(resamples))
    return stats[int(0.025 * resamples)], stats[int(0.975 * resamples)]


def ratio_of_sums(pairs):
    return sum(a for a, _ in pairs) / sum(b for _, b in pairs)


def matched_by_seed(runs, base):
    """(run, base run) for every seed both groups ran."""
    by_seed = {r["seed"]: r for r in base}
    return [(r, by_seed[r["seed"]]) for r in runs if r["seed"] in by_seed]


def paired(runs, base):
    """Mean paired difference over the seeds where both runs reach the fraction; the
    cell names the seeds left out because one of the two never does (the ratio counts
    them), since leaving a run that never gets there out favours it."""
    pairs = matched_by_seed(runs, base)
    diffs = [a["time"] - b["time"] for a, b in pairs
             if a["time"] is not None and b["time"] is not None]
    left_out = len(pairs) - len(diffs)
    if len(diffs) < 2:
        return "n < 2"
    lo, hi = bootstrap_interval(diffs)
    cell = f"{statistics.mean(diffs):+.0f} s ({lo:.0f} ... {hi:.0f} s), n = {len(diffs)}"
    return cell + (f", {left_out} left out (a run short of the fraction)" if left_out else "")


def ratio(runs, base):
    """mean(this group's times) / mean(base's), paired by seed, with a bootstrap interval."""
    pairs = matched_by_seed(runs, base)
    if len(pairs) < 2:
        return "n < 2"
    times = [(a["time"] if a["time"] is not None else a["end"],
              b["time"] if b["time"] is not None else b["end"]) for a, b in pairs]
    censored = sum((a["time"] is None) + (b["time"] is None) for a, b in pairs)
    lo, hi = bootstrap_interval(times, ratio_of_sums)
    cell = f"{ratio_of_sums(times):.3f}x ({lo:.3f} ... {hi:.3f}), n = {len(times)}"
    return cell + (f", {censored} counted at their end" if censored else "")


def row(label, runs, paired_cell=None):
    times = [r["time"] for r in runs if r["time"] is not None]
    mean = f"{statistics.mean(times):.0f} s" if times else "-"
    sd = f"{statistics.stdev(times):.0f} s" if len(times) > 1 else "-"
    cells = [label, f"{len(times)} / {len(runs)}", f"{mean} ({sd})",
             f"{statistics.mean(r['stall'] for r in runs):.0f} s",
             str(sum(r["collided"] for r in runs))]
    if paired_cell is not None:
        cells.extend(paired_cell)
    return "| " + " | ".join(cells) + " |"


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("runs", nargs="+", help="fpx explore output directories")
    p.add_argument("--against", nargs="+", help="the runs to compare with, paired by seed")
    p.add_argument("--fraction", type=float, default=0.9, help="coverage fraction (0.9)")
    p.add_argument("--stall-window", type=int, default=120, help="stall window [s] (120)")
    p.add_argument("--stall-rise", type=float, default=0.005, help="stall rise [-] (0.005)")
    args = p.parse_args(argv)
    try:
        runs = [run_figures(d, args) for d in args.runs]
        base = [run_figures(d, args) for d in args.against] if args.against else None
    except (OSError, KeyError, ValueError) as e:
        print(f"time_to_coverage.py: error: {e}", file=sys.stderr)
        return 2
    pct = f"{100 * args.fraction:g} %"
    header = ["runs", f"reach {pct}", f"time to {pct}: mean (sd)", "stall before it",
              "runs with a collision"]
    if base is not None:
        header += ["paired against --against, 95 % interval",
                   "ratio of means to --against, 95 % interval"]
    print("| " + " | ".join(header) + " |")
    print("|" + " --- |" * len(header))
    compared = [paired(runs, base), ratio(runs, base)] if base is not None else None
    print(row(f"{len(runs)} runs", runs, compared))
    if base is not None:
        print(row(f"--against: {len(base)} runs", base, ["-", "-"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
