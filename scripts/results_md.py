#!/usr/bin/env python3
"""Markdown tables of a sweep report (fpx report's summary.json) next to the
seed thesis' chapter 6 figures, for docs/results.md.

usage: scripts/results_md.py REPORT_DIR/summary.json
Prints, per environment: queries localized (mean +- std over seeds) and runs
diverged beside the seed's Tables 6.1 / 6.2; the re-localization error
histogram (mean queries per 1 m bin); ATE RMSE medians; coverage at 5 minutes
and at the end; and the floor-plan localization medians of the dafp runs."""
import json
import sys

# The seed's Table 6.1 (maze) and Table 6.2 (warehouse): queries localized
# (mean, std over 5 runs) and runs diverged; planner names as in fpx.
SEED = {
    "maze": {"rh-nbvp": (104.75, 20.42, None), "aep": (160.0, 9.03, None),
             "rcp": (174.0, 5.61, None), "dap": (166.0, 8.49, None),
             "dap-tsp": (164.4, 11.28, None), "dafp": (170.6, 6.78, None),
             "dafp-tsp": (163.6, 14.06, None)},
    "warehouse": {"rh-nbvp": (20.5, 5.0, 0), "aep": (26.4, 13.58, 2), "rcp": (31.5, 7.94, 2),
                  "dap": (24.8, 4.66, 2), "dap-tsp": (26.5, 9.95, 3), "dafp": (26.75, 2.36, 1),
                  "dafp-tsp": (27.6, 13.58, 1)},
}
ORDER = ["rcp", "aep", "rh-nbvp", "frontier", "dap", "dap-tsp", "dafp", "dafp-tsp"]


def get(d, *keys):
    for k in keys:
        if d is None or k not in d:
            return None
        d = d[k]
    return d


def fmt(x, digits=1):
    return "-" if x is None else f"{x:.{digits}f}"


def coverage_at(p, t_s):
    curve = get(p, "coverage", "curve")
    if not curve or not curve.get("t_s"):
        return None
    ts = curve["t_s"]
    k = min(range(len(ts)), key=lambda i: abs(ts[i] - t_s))
    return curve["free_mean"][k]


def main(path):
    with open(path) as f:
        report = json.load(f)
    for env in report["environments"]:
        name = env["env"]
        planners = sorted(env["planners"], key=lambda p: ORDER.index(p["planner"])
                          if p["planner"] in ORDER else len(ORDER))
        print(f"### {name}\n")
        print("| planner | runs | queries localized (mean ± std) | seed | runs diverged | seed "
              "| queries < 1 m (mean) | vs rcp |")
        print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        rcp_bin0 = None
        for p in planners:
            bins = get(p, "reloc", "histogram", "bins")
            if p["planner"] == "rcp" and bins:
                rcp_bin0 = bins[0]["mean"]
        for p in planners:
            loc = get(p, "reloc", "localized")
            seed = SEED.get(name, {}).get(p["planner"])
            bins = get(p, "reloc", "histogram", "bins") or []
            bin0 = bins[0]["mean"] if bins else None
            ratio = (f"{bin0 / rcp_bin0:.2f}x" if bin0 is not None and rcp_bin0 else "-")
            ours = f"{loc['mean']:.1f} ± {loc['std']:.1f}" if loc and loc.get("n", 0) > 1 else (
                fmt(loc["mean"]) if loc else "-")
            seed_loc = f"{seed[0]} ± {seed[1]}" if seed else "-"
            seed_div = "-" if not seed or seed[2] is None else str(seed[2])
            print(f"| {p['planner']} | {p['runs_complete']}/{p['runs_listed']} | {ours} | "
                  f"{seed_loc} | {p['runs_diverged']} | {seed_div} | {fmt(bin0)} | {ratio} |")
        print()
        print("Re-localization error histogram (mean number of queries per bin over the seeds):\n")
        print("| planner | 0-1 m | 1-2 | 2-3 | 3-4 | 4-5 | 5-6 | 6-7 | >= 7 m |")
        print("| --- | " + " | ".join(["---:"] * 8) + " |")
        for p in planners:
            bins = get(p, "reloc", "histogram", "bins") or []
            if bins:
                print(f"| {p['planner']} | " + " | ".join(fmt(b["mean"]) for b in bins) + " |")
        print()
        print("| planner | ATE translation RMSE, median [m] | ATE rotation RMSE, median [deg] "
              "| runs in the ATE (diverged excluded) | coverage at 5 min | coverage at the end "
              "(mean ± std) |")
        print("| --- | ---: | ---: | ---: | ---: | ---: |")
        for p in planners:
            cov = get(p, "coverage", "final_free_area_fraction")
            c5 = coverage_at(p, 300.0)
            cov_s = (f"{100 * cov['mean']:.1f} ± {100 * (cov['std'] or 0):.1f} %"
                     if cov and cov.get("mean") is not None else "-")
            print(f"| {p['planner']} | {fmt(get(p, 'ate', 'translation_rmse_m', 'median'), 2)} | "
                  f"{fmt(get(p, 'ate', 'rotation_rmse_deg', 'median'), 1)} | "
                  f"{get(p, 'ate', 'runs') or 0} | "
                  f"{'-' if c5 is None else f'{100 * c5:.1f} %'} | {cov_s} |")
        print()
        fp_rows = [p for p in planners if get(p, "floorplan_localization", "runs")]
        if fp_rows:
            print("| planner | runs | floor-plan median error (mean over runs) [m] | "
                  "odometry median error [m] |")
            print("| --- | ---: | ---: | ---: |")
            for p in fp_rows:
                fl = p["floorplan_localization"]
                print(f"| {p['planner']} | {fl['runs']} | "
                      f"{fmt(get(fl, 'floorplan_translation_median_m', 'mean'), 3)} | "
                      f"{fmt(get(fl, 'odometry_translation_median_m', 'mean'), 2)} |")
            print()


if __name__ == "__main__":
    main(sys.argv[1])
