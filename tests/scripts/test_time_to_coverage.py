"""scripts/time_to_coverage.py against hand-computed figures of synthetic runs."""
import argparse
import json
import os
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import time_to_coverage as ttc  # noqa: E402


def stalled_coverage(t):
    """1/800 per second, flat at 0.5 from 400 s to 600 s, then 1/800 again: 90 % at 920 s."""
    if t < 400:
        return t / 800
    if t < 600:
        return 0.5
    return 0.5 + (t - 600) / 800


def write_run(root, name, seed, coverage, seconds=1200, collisions=0):
    d = os.path.join(root, name)
    os.makedirs(d)
    with open(os.path.join(d, "coverage.csv"), "w") as f:
        f.write("t_s,free_area_fraction,wall_length_fraction\n")
        for t in range(seconds + 1):
            f.write(f"{t},{min(coverage(t), 1.0):.6f},0\n")
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"seed": seed, "collisions": collisions}, f)
    return d


class TimeToCoverage(unittest.TestCase):
    def test_the_first_second_at_the_fraction(self):
        rows = [(float(t), stalled_coverage(t)) for t in range(1200)]
        self.assertEqual(ttc.time_to(rows, 0.9), 920.0)
        self.assertIsNone(ttc.time_to(rows[:900], 0.9))

    def test_a_flat_stretch_is_a_stall_with_the_window_edges_where_the_rise_is_small(self):
        rows = [(float(t), stalled_coverage(t)) for t in range(1200)]
        # Windows [t, t + 120) with a rise under 0.005: starts 397 ... 483 (the slope
        # is 1/800 per second, so 4 s of it are 0.005): the union is [397, 603).
        self.assertEqual(ttc.stall_seconds(rows, 920.0), 206)
        straight = [(float(t), t / 800) for t in range(1200)]
        self.assertEqual(ttc.stall_seconds(straight, 720.0), 0)

    def test_the_paired_difference_matches_by_seed(self):
        with tempfile.TemporaryDirectory() as root:
            slow = [write_run(root, f"slow{s}", s, stalled_coverage) for s in (1, 2, 3)]
            fast = [write_run(root, f"fast{s}", s, lambda t, k=s: t / (800 - 10 * k))
                    for s in (3, 1, 2)]  # listed out of order: matched by seed
            args = argparse.Namespace(
                fraction=0.9, stall_window=120, stall_rise=0.005)
            runs = [ttc.run_figures(d, args) for d in fast]
            base = [ttc.run_figures(d, args) for d in slow]
            # fast seed k reaches 90 % at ceil(0.9 (800 - 10 k)): 711, 702, 693 s; slow at 920 s.
            self.assertEqual(sorted(r["time"] for r in runs), [693.0, 702.0, 711.0])
            self.assertEqual(ttc.paired(runs, base),
                             "-218 s (-227 ... -209 s), n = 3")
            # Ratio of means 702 / 920; every resample lies within 693 / 920 ... 711 / 920.
            cell = ttc.ratio(runs, base)
            self.assertTrue(cell.startswith("0.763x ("), cell)
            lo, hi = (float(x) for x in cell.split("(")[1].split(")")[0].split(" ... "))
            self.assertTrue(0.753 <= lo <= 0.763 <= hi <= 0.773, cell)
            self.assertTrue(cell.endswith("n = 3"), cell)

    def test_a_run_that_never_reaches_counts_at_its_end_and_is_named(self):
        with tempfile.TemporaryDirectory() as root:
            base = [write_run(root, f"b{s}", s, lambda t: t / 1000) for s in (1, 2)]
            short = write_run(root, "short", 1, lambda t: t / 1000, seconds=600)
            full = write_run(root, "full", 2, lambda t: t / 1000)
            args = argparse.Namespace(fraction=0.9, stall_window=120, stall_rise=0.005)
            runs = [ttc.run_figures(d, args) for d in (short, full)]
            self.assertIsNone(runs[0]["time"])
            self.assertEqual(runs[0]["end"], 600.0)
            # (600 + 900) / (900 + 900)
            cell = ttc.ratio(runs, [ttc.run_figures(d, args) for d in base])
            self.assertTrue(cell.startswith("0.833x ("), cell)
            self.assertTrue(cell.endswith("n = 2, 1 counted at their end"), cell)

    def test_the_paired_difference_names_the_seeds_it_leaves_out(self):
        with tempfile.TemporaryDirectory() as root:
            base = [write_run(root, f"b{s}", s, lambda t: t / 1000) for s in (1, 2, 3)]
            short = write_run(root, "short", 1, lambda t: t / 1000, seconds=600)
            fast = [write_run(root, f"f{s}", s, lambda t: t / 500) for s in (2, 3)]
            args = argparse.Namespace(fraction=0.9, stall_window=120, stall_rise=0.005)
            runs = [ttc.run_figures(d, args) for d in [short] + fast]
            # Seeds 2 and 3: 450 - 900 s each; seed 1 never reaches 90 %.
            self.assertEqual(ttc.paired(runs, [ttc.run_figures(d, args) for d in base]),
                             "-450 s (-450 ... -450 s), n = 2, "
                             "1 left out (a run short of the fraction)")


if __name__ == "__main__":
    unittest.main()
