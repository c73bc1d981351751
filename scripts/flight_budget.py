#!/usr/bin/env python3
"""Where a run's flight time goes before it reaches a coverage fraction.

usage: scripts/flight_budget.py [--fraction 0.9] [--min-landmarks 12] RUN_DIR...

Each RUN_DIR is one `fpx explore -o` output (gt.tum, coverage.csv, tracking.csv). Until
the first second at which free_area_fraction >= F (the run's end when it never gets
there), each step between two gt.tum poses (10 Hz, the true pose) counts as moving when
the speed is above --moving-speed (0.05 m/s), else as turning in place when the yaw
rate is above --turning-rate (0.05 rad/s), else as hovering; a stop is a step from
moving to not moving. A dip is a stretch of tracking.csv samples with fewer tracked
landmarks than --min-landmarks (12, the executor's tracking brake). Prints one markdown
row per run and the mean over the runs (bench/results/explore.md, "where fuel's time
goes").
"""
import argparse
import csv
import math
import os
import statistics
import sys

from time_to_coverage import coverage_rows, time_to


def yaw(qx, qy, qz, qw):
    return math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))


def read_tum(path):
    """(t, x, y, z, yaw) of each pose of a TUM file."""
    poses = []
    with open(path) as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            t, x, y, z, qx, qy, qz, qw = map(float, line.split()[:8])
            poses.append((t, x, y, z, yaw(qx, qy, qz, qw)))
    return poses


def steps(poses, end_s):
    """(t at its end, dt, distance, |yaw change|) of each step between two poses up to end_s."""
    for a, b in zip(poses, poses[1:]):
        if b[0] > end_s:
            break
        dt = b[0] - a[0]
        if dt > 0.0:
            yield b[0], dt, math.dist(a[1:4], b[1:4]), abs(math.remainder(b[4] - a[4], 2.0 * math.pi))


def motion(dt, step, turn, moving_speed, turning_rate):
    """A step's state: "moving" above moving_speed, else "turning" above turning_rate, else "hovering"."""
    if step / dt > moving_speed:
        return "moving"
    return "turning" if turn / dt > turning_rate else "hovering"


def budget(poses, end_s, moving_speed=0.05, turning_rate=0.05):
    """Seconds moving, turning in place and hovering before end_s, the stops, the mean speed."""
    seconds = {"moving": 0.0, "turning": 0.0, "hovering": 0.0}
    distance = 0.0
    stops = 0
    was_moving = False
    for _, dt, step, turn in steps(poses, end_s):
        state = motion(dt, step, turn, moving_speed, turning_rate)
        seconds[state] += dt
        is_moving = state == "moving"
        if is_moving:
            distance += step
        stops += was_moving and not is_moving
        was_moving = is_moving
    moving = seconds["moving"]
    return {"moving_s": moving, "turning_s": seconds["turning"], "hovering_s": seconds["hovering"],
            "stops": stops, "distance_m": distance,
            "mean_speed": distance / moving if moving > 0 else 0.0}


def dips(run_dir, end_s, min_landmarks):
    """Stretches of tracking.csv samples below min_landmarks before end_s, and their lengths."""
    lengths = []
    current = 0
    with open(os.path.join(run_dir, "tracking.csv"), newline="") as f:
        for r in csv.DictReader(f):
            if float(r["t"]) > end_s:
                break
            if int(r["tracked_landmarks"]) < min_landmarks:
                current += 1
            elif current:
                lengths.append(current)
                current = 0
    if current:
        lengths.append(current)
    return lengths


def run_row(run_dir, args):
    rows = coverage_rows(run_dir)
    t = time_to(rows, args.fraction)
    end, reached = (t, True) if t is not None else (rows[-1][0], False)
    b = budget(read_tum(os.path.join(run_dir, "gt.tum")), end, args.moving_speed,
               args.turning_rate)
    lengths = dips(run_dir, end, args.min_landmarks)
    b.update({"end_s": end, "reached": reached, "dips": len(lengths),
              "single_sample_dips": sum(1 for n in lengths if n == 1)})
    return b


COLUMNS = [("end_s", "until [s]", "{:.0f}"), ("distance_m", "flown [m]", "{:.0f}"),
           ("moving_s", "moving [s]", "{:.0f}"), ("mean_speed", "mean speed [m/s]", "{:.2f}"),
           ("turning_s", "turning in place [s]", "{:.0f}"), ("hovering_s", "hovering [s]", "{:.0f}"),
           ("stops", "stops", "{:.0f}"), ("dips", "dips", "{:.0f}"),
           ("single_sample_dips", "one-sample dips", "{:.0f}")]


def run_arguments(description):
    """The parser both budgets share: the run directories, the fraction, the motion thresholds."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("runs", nargs="+", help="fpx explore output directories")
    p.add_argument("--fraction", type=float, default=0.9, help="coverage fraction (0.9)")
    p.add_argument("--moving-speed", type=float, default=0.05, help="moving above [m/s] (0.05)")
    p.add_argument("--turning-rate", type=float, default=0.05, help="turning above [rad/s] (0.05)")
    return p


def main(argv):
    p = run_arguments(__doc__.split("\n")[0])
    p.add_argument("--min-landmarks", type=int, default=12, help="a dip's landmark limit (12)")
    args = p.parse_args(argv)
    try:
        rows = [(d, run_row(d, args)) for d in args.runs]
    except (OSError, KeyError, ValueError) as e:
        print(f"flight_budget.py: error: {e}", file=sys.stderr)
        return 2
    print("| run | " + " | ".join(title for _, title, _ in COLUMNS) + " |")
    print("|" + " --- |" * (len(COLUMNS) + 1))
    for d, r in rows:
        cells = [fmt.format(r[key]) for key, _, fmt in COLUMNS]
        if not r["reached"]:
            cells[0] += " (end)"
        print(f"| {os.path.basename(os.path.normpath(d))} | " + " | ".join(cells) + " |")
    mean = [fmt.format(statistics.mean(r[key] for _, r in rows)) for key, _, fmt in COLUMNS]
    print(f"| mean of {len(rows)} | " + " | ".join(mean) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
