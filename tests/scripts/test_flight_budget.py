"""scripts/flight_budget.py against a hand-built run whose budget is known."""
import argparse
import math
import os
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import flight_budget as fb  # noqa: E402


def pose(t):
    """10 s along x at 1 m/s, 4 s turning in place at 0.5 rad/s, 6 s hovering, 10 s at 0.5 m/s."""
    if t <= 10:
        return (t, 0.0, 0.0)
    if t <= 14:
        return (10.0, 0.0, 0.5 * (t - 10))
    if t <= 20:
        return (10.0, 0.0, 2.0)
    return (10.0 + 0.5 * (t - 20), 0.0, 2.0)


def write_run(root, landmarks, coverage_at_90=25):
    with open(os.path.join(root, "gt.tum"), "w") as f:
        f.write("# t tx ty tz qx qy qz qw\n")
        for k in range(301):
            t = k / 10
            x, y, yaw = pose(t)
            f.write(f"{t:.1f} {x:.6f} {y:.6f} 1.0 0 0 {math.sin(yaw / 2):.9f} "
                    f"{math.cos(yaw / 2):.9f}\n")
    with open(os.path.join(root, "coverage.csv"), "w") as f:
        f.write("t_s,free_area_fraction,wall_length_fraction\n")
        for t in range(31):
            f.write(f"{t},{0.9 if t >= coverage_at_90 else 0.5},0\n")
    with open(os.path.join(root, "tracking.csv"), "w") as f:
        f.write("t,tracked_landmarks,position_error_m\n")
        for k, n in enumerate(landmarks):
            f.write(f"{k / 10:.1f},{n},0\n")


# The command line's defaults.
DEFAULTS = argparse.Namespace(fraction=0.9, min_landmarks=12, moving_speed=0.05, turning_rate=0.05)


class FlightBudget(unittest.TestCase):
    def test_moving_turning_hovering_and_stops_until_the_fraction(self):
        with tempfile.TemporaryDirectory() as root:
            # Dips below 12: one sample, then three, then one still open at 25 s.
            landmarks = [20] * 251
            landmarks[30] = 5
            landmarks[100:103] = [11, 0, 11]
            landmarks[250] = 3
            write_run(root, landmarks)
            r = fb.run_row(root, DEFAULTS)
            # Until 25 s: 10 s + 5 s moving (12.5 m), 4 s turning, 6 s hovering, one stop.
            self.assertTrue(r["reached"])
            self.assertEqual(r["end_s"], 25.0)
            self.assertAlmostEqual(r["moving_s"], 15.0, places=6)
            self.assertAlmostEqual(r["turning_s"], 4.0, places=6)
            self.assertAlmostEqual(r["hovering_s"], 6.0, places=6)
            self.assertAlmostEqual(r["distance_m"], 12.5, places=6)
            self.assertAlmostEqual(r["mean_speed"], 12.5 / 15.0, places=6)
            self.assertEqual(r["stops"], 1)
            self.assertEqual(r["dips"], 3)
            self.assertEqual(r["single_sample_dips"], 2)

    def test_a_run_that_never_reaches_is_counted_to_its_end(self):
        with tempfile.TemporaryDirectory() as root:
            write_run(root, [20] * 301, coverage_at_90=99)
            r = fb.run_row(root, DEFAULTS)
            self.assertFalse(r["reached"])
            self.assertEqual(r["end_s"], 30.0)
            self.assertAlmostEqual(r["moving_s"], 20.0, places=6)
            self.assertEqual(r["dips"], 0)


if __name__ == "__main__":
    unittest.main()
