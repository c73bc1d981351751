#!/usr/bin/env python3
"""How many seeds a planner comparison needs: the power of fpx report's ratio test.

usage: scripts/seed_power.py SWEEP_DIR --planner P [--baseline rcp] [--metric M]
                             [--ratio 1.5] [--seeds 20,40,80] [--env E ...]

SWEEP_DIR is an `fpx sweep -o` directory (runs/<env>/<planner>/seed-<N>/ with DONE).
For each environment it pairs the planner's complete runs with the baseline's by
seed and prints the observed ratio of means of the metric with its 95 % paired
percentile bootstrap interval (seeds resampled, 10,000 resamples, Python's random
seeded 1; fpx report computes the same interval with its own generator, so the
bounds may differ in the second decimal). Then the power: the planner's values are
scaled so that their ratio of means is --ratio (the effect assumed true, the spread
between seeds kept as observed), grids of n seeds are drawn from those pairs with
replacement (--trials of them), and each grid's interval (--inner resamples) is
tested as fpx report does; the cell is the share of grids whose interval lies above
1 (below 1 for a ratio under 1), i.e. that would call the assumed effect separable.

Metrics: queries_under_1m (reloc/reloc.json histogram bins ending at or below 1 m,
as fpx report), queries_localized (reloc.json), final_coverage (summary.json's
free_area_fraction).
"""
import argparse
import json
import os
import random
import sys

from time_to_coverage import bootstrap_interval


def metric_of(run_dir, metric):
    """The run's value of `metric`, None when the run lacks it."""
    if metric == "final_coverage":
        with open(os.path.join(run_dir, "summary.json")) as f:
            return json.load(f)["free_area_fraction"]
    path = os.path.join(run_dir, "reloc", "reloc.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        reloc = json.load(f)
    if metric == "queries_localized":
        return reloc["localized"]
    edges, counts = reloc["histogram"]["bin_edges_m"], reloc["histogram"]["counts"]
    under = 0
    for i in range(len(edges) - 1):
        if edges[i + 1] > 1.0 + 1e-9:
            return under if i > 0 and abs(edges[i] - 1.0) < 1e-9 else None
        under += counts[i]
    return None


def complete_runs(sweep, env, planner, metric):
    """seed -> the metric of every complete run (a DONE marker) of planner in env."""
    root = os.path.join(sweep, "runs", env, planner)
    out = {}
    if not os.path.isdir(root):
        return out
    for name in os.listdir(root):
        d = os.path.join(root, name)
        if not name.startswith("seed-") or not os.path.exists(os.path.join(d, "DONE")):
            continue
        value = metric_of(d, metric)
        if value is not None:
            out[int(name[len("seed-"):])] = value
    return out


def ratio_of_means(pairs):
    base = sum(b for _, b in pairs)
    return sum(a for a, _ in pairs) / base if base else float("inf")


def interval(pairs, seed, resamples):
    """95 % percentile interval of the ratio of means over seed resamples."""
    return bootstrap_interval(pairs, ratio_of_means, resamples, seed)


def separable(lo, hi, assumed):
    return lo > 1.0 if assumed > 1.0 else hi < 1.0


def power(pairs, assumed, n, trials, inner, rng):
    """Share of n-seed grids drawn from `pairs` scaled to `assumed` whose interval excludes 1."""
    observed = ratio_of_means(pairs)
    scaled = [(a * assumed / observed, b) for a, b in pairs]
    hits = 0
    for _ in range(trials):
        lo, hi = interval(rng.choices(scaled, k=n), rng.randrange(2**31), inner)
        hits += separable(lo, hi, assumed)
    return hits / trials


def environments(sweep):
    with open(os.path.join(sweep, "manifest.json")) as f:
        return json.load(f)["envs"]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("sweep", help="an fpx sweep -o directory")
    p.add_argument("--planner", required=True)
    p.add_argument("--baseline", default="rcp")
    p.add_argument("--metric", default="queries_under_1m",
                   choices=["queries_under_1m", "queries_localized", "final_coverage"])
    p.add_argument("--ratio", type=float, default=1.5,
                   help="the ratio of means assumed true (1.5)")
    p.add_argument("--seeds", default="20,40,80", help="grid sizes to test (20,40,80)")
    p.add_argument("--env", action="append", help="environments (default: the manifest's)")
    p.add_argument("--trials", type=int, default=2000,
                   help="simulated grids per size (2000: the share within about 1 point)")
    p.add_argument("--inner", type=int, default=1000,
                   help="bootstrap resamples per simulated grid (1000)")
    args = p.parse_args(argv)
    if args.ratio <= 0.0 or args.ratio == 1.0:
        p.error("--ratio must be > 0 and not 1 (no effect cannot be separable)")
    sizes = [int(s) for s in args.seeds.split(",")]
    if min(sizes) < 2 or args.trials < 1 or args.inner < 40:
        p.error("--seeds >= 2, --trials >= 1 and --inner >= 40")
    rng = random.Random(1)
    head = ["env", "seeds paired", "observed ratio, 95 % interval"]
    head += [f"n = {n}" for n in sizes]
    print(f"{args.planner} against {args.baseline}, {args.metric}: the share of n-seed grids "
          f"whose interval excludes 1 if the true ratio were {args.ratio}x")
    print("| " + " | ".join(head) + " |")
    print("|" + " --- |" * len(head))
    for env in args.env or environments(args.sweep):
        runs = complete_runs(args.sweep, env, args.planner, args.metric)
        base = complete_runs(args.sweep, env, args.baseline, args.metric)
        pairs = [(runs[s], base[s]) for s in sorted(runs) if s in base]
        if len(pairs) < 2 or ratio_of_means(pairs) in (0.0, float("inf")):
            print(f"| {env} | {len(pairs)} | too few pairs or a zero mean |" + " - |" * len(sizes))
            continue
        lo, hi = interval(pairs, 1, 10000)
        cells = [env, str(len(pairs)), f"{ratio_of_means(pairs):.2f}x ({lo:.2f} ... {hi:.2f})"]
        cells += [f"{power(pairs, args.ratio, n, args.trials, args.inner, rng):.0%}"
                  for n in sizes]
        print("| " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
