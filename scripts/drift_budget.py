#!/usr/bin/env python3
"""Where a run's white VIO drift comes from, by motion and by tracked landmarks.

usage: scripts/drift_budget.py [--fraction 0.9] RUN_DIR...

Each RUN_DIR is one `fpx explore -o` output (gt.tum, coverage.csv, tracking.csv). Until the
first second at which free_area_fraction >= F (the run's end when it never gets there), each
step between two gt.tum poses (the true pose, 10 Hz) adds the horizontal variance of the
odometry model's white noise (explorer/sim odometry.hpp, DriftConfig):

    sigma_xy^2 = (s_pd^2 d + s_pr^2 theta) f^2,   f = 1 + k / max(1, n)

with d and theta the step's distance and yaw change and n the landmarks tracked then
(tracking.csv). The defaults are DriftConfig's (s_pd 0.01 m/sqrt(m), s_pr 0.005 m/sqrt(rad),
k 20); the profile's white_noise_scale multiplies every term alike and leaves the shares as
they are. Prints the share of the summed variance and the seconds per run for each motion
state (moving, turning (in place), hovering: flight_budget.py's rules) and landmark band,
over all runs given. Only the horizontal position term is summed: the yaw term grows with the
same f^2. The gyro bias and the scale error are not counted.
"""
import bisect
import csv
import os
import sys
from collections import Counter

from flight_budget import motion, read_tum, run_arguments, steps
from time_to_coverage import coverage_rows, time_to

BANDS = [(0, 1, "0-1"), (2, 5, "2-5"), (6, 11, "6-11"), (12, 29, "12-29"), (30, 10**9, "30+")]


def band(n):
    return next(label for lo, hi, label in BANDS if lo <= n <= hi)


def read_tracking(run_dir):
    """(t, tracked landmarks) of tracking.csv."""
    with open(os.path.join(run_dir, "tracking.csv"), newline="") as f:
        return [(float(r["t"]), int(r["tracked_landmarks"])) for r in csv.DictReader(f)]


def add_run(run_dir, args, variance, seconds):
    rows = coverage_rows(run_dir)
    t = time_to(rows, args.fraction)
    end = t if t is not None else rows[-1][0]
    tracking = read_tracking(run_dir)
    stamps = [t for t, _ in tracking]
    for t_end, dt, d, theta in steps(read_tum(os.path.join(run_dir, "gt.tum")), end):
        k = bisect.bisect_right(stamps, t_end) - 1
        n = tracking[k][1] if k >= 0 else 0
        f = 1.0 + args.gain / max(1, n)
        key = (motion(dt, d, theta, args.moving_speed, args.turning_rate), band(n))
        variance[key] += (args.s_pd ** 2 * d + args.s_pr ** 2 * theta) * f * f
        seconds[key] += dt


def main(argv):
    p = run_arguments(__doc__.split("\n")[0])
    p.add_argument("--s-pd", type=float, default=0.01, help="s_pd [m/sqrt(m)] (0.01)")
    p.add_argument("--s-pr", type=float, default=0.005, help="s_pr [m/sqrt(rad)] (0.005)")
    p.add_argument("--gain", type=float, default=20.0, help="k, few_landmarks_gain (20)")
    args = p.parse_args(argv)
    variance, seconds = Counter(), Counter()
    try:
        for d in args.runs:
            add_run(d, args, variance, seconds)
    except (OSError, KeyError, ValueError) as e:
        print(f"drift_budget.py: error: {e}", file=sys.stderr)
        return 2
    total = sum(variance.values())
    if total <= 0.0:
        print("drift_budget.py: error: no motion before the coverage fraction", file=sys.stderr)
        return 2
    print(f"{len(args.runs)} runs, until {args.fraction:.0%} of the free area (or the end)\n")
    print("| motion | landmarks tracked | share of the white drift variance | seconds per run |")
    print("| --- | --- | ---: | ---: |")
    for state in ("moving", "turning", "hovering"):
        for _, _, label in BANDS:
            key = (state, label)
            if seconds[key] > 0.0:
                print(f"| {state} | {label} | {100.0 * variance[key] / total:.1f} % | "
                      f"{seconds[key] / len(args.runs):.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
