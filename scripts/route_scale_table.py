#!/usr/bin/env python3
"""Route time vs map size: `fpx route --method visibility` with two binaries
(the reference build and the current one) on the shared real maps and a
synthetic building (scripts/make_building.py), one markdown row per map with
free area, holes, viewpoints and CPU seconds (user + sys of the child) of each.

    scripts/route_scale_table.py --old OLD_FPX [--new build/bin/fpx] [--data ../shared/data]
                                 [--out /tmp/route_scale] [--cap 600]

A run that exceeds --cap seconds of wall time is stopped and shown as "> cap".
"""

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

# (label, map relative to the data dir or absolute, import options)
MAPS = [
    ("turtlebot3_world/map.yaml", []),
    ("aws_small_house/map.yaml", []),
    ("nav2_bringup/depot.yaml", []),
    ("ipa/lab_a.png", ["--resolution", "0.1"]),
    ("ipa/office_a.png", ["--resolution", "0.05"]),
    ("ipa/lab_b.png", ["--resolution", "0.05"]),
    ("BUILDING", []),
]


def timed(cmd, cap):
    """(cpu seconds, wall seconds, stdout) of cmd, or None when it ran past cap."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=cap)
    except subprocess.TimeoutExpired:
        return None
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)}\n{done.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, time.time() - t0, done.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", required=True)
    parser.add_argument("--new", default="build/bin/fpx")
    parser.add_argument("--data", default="../shared/data")
    parser.add_argument("--out", default="/tmp/route_scale")
    parser.add_argument("--cap", type=float, default=600.0)
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    here = Path(__file__).resolve().parent
    subprocess.run([sys.executable, str(here / "make_building.py"), str(out)], check=True,
                   capture_output=True)
    print("| map | import | free area m^2 | holes | viewpoints old / new | route CPU s old "
          "| route CPU s new | old / new |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for index, (name, options) in enumerate(MAPS):
        plan = str(out / "building_100m_seed1.yaml") if name == "BUILDING" else \
            str(Path(args.data) / "maps" / name)
        label = "synthetic building 100 m x 100 m, seed 1" if name == "BUILDING" else name
        info = json.loads(subprocess.run([args.new, "info", plan, *options, "--json"],
                                         capture_output=True, text=True, check=True).stdout)
        cells = []
        for tag, binary in (("old", args.old), ("new", args.new)):
            stem = out / f"{index}_{tag}"
            run = timed([binary, "route", plan, *options, "--method", "visibility",
                         "-o", f"{stem}.json"], args.cap)
            if run is None:
                cells.append((None, None))
                continue
            route = json.loads(Path(f"{stem}.json").read_text())
            cells.append((run[0], len(route["viewpoints"])))
        (old_s, old_v), (new_s, new_v) = cells
        ratio = f"{old_s / new_s:.1f}" if old_s and new_s else \
            (f"> {args.cap / new_s:.0f}" if new_s else "-")
        fmt = lambda s: f"{s:.1f}" if s is not None else f"> {args.cap:.0f} (wall)"
        vps = f"{old_v if old_v is not None else '-'} / {new_v if new_v is not None else '-'}"
        print(f"| {label} | {' '.join(options) or 'default'} | {info['reachable_area_m2']:.0f} "
              f"| {info['holes']} | {vps} | {fmt(old_s)} | {fmt(new_s)} | {ratio} |", flush=True)


if __name__ == "__main__":
    main()
