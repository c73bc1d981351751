#!/usr/bin/env python3
"""Markdown tables of a sweep report (fpx report's summary.json) next to the
seed thesis' chapter 6 figures, for docs/results.md.

usage: scripts/results_md.py REPORT_DIR/summary.json [OTHER_REPORT_DIR/summary.json]
With two reports (e.g. the ideal and the realistic fidelity grid) every
cell shows "first / second". Prints, per environment: queries localized (mean +- std over seeds) and runs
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
ORDER = ["rcp", "aep", "rh-nbvp", "frontier", "dap", "dap-tsp", "dafp", "dafp-tsp", "uap", "uap-tsp",
         "fuel"]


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


def planners_of(env):
    return sorted(env["planners"], key=lambda p: ORDER.index(p["planner"])
                  if p["planner"] in ORDER else len(ORDER))


def pair(cells):
    """One cell per report: 'a' or 'a / b'."""
    return " / ".join(cells)


def localized_cell(p):
    loc = get(p, "reloc", "localized")
    if not loc:
        return "-"
    if loc.get("n", 0) > 1:
        return f"{loc['mean']:.1f} ± {loc['std']:.1f}"
    return fmt(loc["mean"])


def bin0_of(p):
    bins = get(p, "reloc", "histogram", "bins") or []
    return bins[0]["mean"] if bins else None


def coverage_cell(p):
    cov = get(p, "coverage", "final_free_area_fraction")
    if not cov or cov.get("mean") is None:
        return "-"
    return f"{100 * cov['mean']:.1f} ± {100 * (cov['std'] or 0):.1f} %"


def main(paths):
    reports = []
    for path in paths:
        with open(path) as f:
            reports.append(json.load(f))
    envs = {e["env"]: e for e in reports[0]["environments"]}
    for env0 in reports[0]["environments"]:
        name = env0["env"]
        per = []  # per report: planner name -> planner entry
        for r in reports:
            e = next((x for x in r["environments"] if x["env"] == name), {"planners": []})
            per.append({p["planner"]: p for p in e["planners"]})
        planners = [p["planner"] for p in planners_of(envs[name])]
        rows = lambda name_: [d.get(name_) for d in per]  # noqa: E731
        print(f"### {name}\n")
        print("| planner | runs | queries localized (mean ± std) | seed | runs diverged | seed "
              "| queries < 1 m (mean) | vs rcp |")
        print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        rcp0 = [bin0_of(d["rcp"]) if "rcp" in d else None for d in per]
        for pl in planners:
            ps = rows(pl)
            seed = SEED.get(name, {}).get(pl)
            seed_loc = f"{seed[0]} ± {seed[1]}" if seed else "-"
            seed_div = "-" if not seed or seed[2] is None else str(seed[2])
            runs = pair(f"{p['runs_complete']}/{p['runs_listed']}" if p else "-" for p in ps)
            loc = pair(localized_cell(p) if p else "-" for p in ps)
            div = pair(str(p["runs_diverged"]) if p else "-" for p in ps)
            b0 = pair(fmt(bin0_of(p)) if p else "-" for p in ps)
            ratio = pair(f"{bin0_of(p) / r0:.2f}x" if p and bin0_of(p) is not None and r0 else "-"
                         for p, r0 in zip(ps, rcp0))
            print(f"| {pl} | {runs} | {loc} | {seed_loc} | {div} | {seed_div} | {b0} | {ratio} |")
        print()
        for label, d in zip(LABELS[:len(per)], per):
            print(f"Re-localization error histogram{label} (mean number of queries per bin over "
                  "the seeds):\n")
            print("| planner | 0-1 m | 1-2 | 2-3 | 3-4 | 4-5 | 5-6 | 6-7 | >= 7 m |")
            print("| --- | " + " | ".join(["---:"] * 8) + " |")
            for pl in planners:
                bins = get(d.get(pl), "reloc", "histogram", "bins") or []
                if bins:
                    print(f"| {pl} | " + " | ".join(fmt(b["mean"]) for b in bins) + " |")
            print()
        print("| planner | ATE translation RMSE, median [m] | ATE rotation RMSE, median [deg] "
              "| runs in the ATE (diverged excluded) | coverage at 5 min | coverage at the end "
              "(mean ± std) |")
        print("| --- | ---: | ---: | ---: | ---: | ---: |")
        for pl in planners:
            ps = rows(pl)
            ate_t = pair(fmt(get(p, "ate", "translation_rmse_m", "median"), 2) for p in ps)
            ate_r = pair(fmt(get(p, "ate", "rotation_rmse_deg", "median"), 1) for p in ps)
            n = pair(str(get(p, "ate", "runs") or 0) for p in ps)
            c5 = pair("-" if coverage_at(p, 300.0) is None else f"{100 * coverage_at(p, 300.0):.1f} %"
                      for p in ps)
            cov = pair(coverage_cell(p) if p else "-" for p in ps)
            print(f"| {pl} | {ate_t} | {ate_r} | {n} | {c5} | {cov} |")
        print()
        fp = [pl for pl in planners if any(get(d.get(pl), "floorplan_localization", "runs")
                                           for d in per)]
        if fp:
            print("| planner | runs | floor-plan median error (mean over runs) [m] | "
                  "odometry median error [m] |")
            print("| --- | ---: | ---: | ---: |")
            for pl in fp:
                fls = [get(d.get(pl), "floorplan_localization") or {} for d in per]
                print(f"| {pl} | {pair(str(fl.get('runs', '-')) for fl in fls)} | "
                      + pair(fmt(get(fl, "floorplan_translation_median_m", "mean"), 3) for fl in fls)
                      + " | "
                      + pair(fmt(get(fl, "odometry_translation_median_m", "mean"), 2) for fl in fls)
                      + " |")
            print()


LABELS = ["", ""]

if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    if len(sys.argv) == 3:  # label the per-report tables by their fidelity
        for i, path in enumerate(sys.argv[1:]):
            with open(path) as f:
                LABELS[i] = f", {json.load(f).get('fidelity', 'ideal')}"
    main(sys.argv[1:])
