#!/usr/bin/env python3
"""Markdown table of a sweep report's baseline comparison (fpx report
--baseline, its summary.json), for docs/results.md.

usage: scripts/baseline_md.py REPORT_DIR/summary.json [REPORT_DIR/summary.json ...]
Per environment and planner: the seeds both ran (n), each metric's mean ± std
over those runs for the planner, the ratio of means to the baseline with its
paired bootstrap interval, and the verdict (a ratio whose interval contains 1
is "not separable"). Several reports (e.g. a grid run in two parts with the
same baseline) are listed one after the other."""
import json
import sys

from results_md import get

METRICS = [("queries_under_1m", "queries < 1 m"), ("queries_localized", "queries localized"),
           ("final_free_area", "final coverage [%]")]


def planner_mean(p, metric):
    if metric == "queries_under_1m":
        bins = get(p, "reloc", "histogram", "bins") or []
        if not bins:
            return None
        return bins[0]["mean"], bins[0].get("std")
    if metric == "queries_localized":
        loc = get(p, "reloc", "localized") or {}
        return loc.get("mean"), loc.get("std")
    cov = get(p, "coverage", "final_free_area_fraction") or {}
    if cov.get("mean") is None:
        return None
    return 100 * cov["mean"], 100 * (cov.get("std") or 0)


def cell(mean_std, digits=1):
    if not mean_std or mean_std[0] is None:
        return "-"
    mean, std = mean_std
    return f"{mean:.{digits}f}" + ("" if std is None else f" ± {std:.{digits}f}")


def main(paths):
    for path in paths:
        with open(path) as f:
            report = json.load(f)
        for env in report["environments"]:
            base = env.get("baseline")
            if not base:
                continue
            planners = {p["planner"]: p for p in env["planners"]}
            print(f"### {env['env']}: against {base['planner']}\n")
            print("| planner | metric | n | planner mean ± std | baseline mean ± std | "
                  "ratio of means | 95 % interval | verdict |")
            print("| --- | --- | ---: | ---: | ---: | ---: | --- | --- |")
            for metric, label in METRICS:
                for r in base["ratios"]:
                    if r["metric"] != metric:
                        continue
                    p = planners.get(r["planner"], {})
                    b = planners.get(base["planner"], {})
                    ratio = f"{r['ratio']:.2f}x" if "ratio" in r else "-"
                    ci = f"[{r['low']:.2f}, {r['high']:.2f}]" if "low" in r else "-"
                    print(f"| {r['planner']} | {label} | {r['pairs']} | "
                          f"{cell(planner_mean(p, metric))} | {cell(planner_mean(b, metric))} | "
                          f"{ratio} | {ci} | {r['verdict']} |")
            print()


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
