"""scripts/drift_budget.py against a hand-built run whose white drift variance is known."""
import argparse
import os
import sys
import tempfile
import unittest
from collections import Counter

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import drift_budget as db  # noqa: E402
from test_flight_budget import write_run  # noqa: E402  (the same hand-built flight)

# The command line's defaults: DriftConfig's s_pd, s_pr and k.
DEFAULTS = argparse.Namespace(fraction=0.9, s_pd=0.01, s_pr=0.005, gain=20.0,
                              moving_speed=0.05, turning_rate=0.05)


class DriftBudget(unittest.TestCase):
    def test_variance_by_motion_and_landmarks_until_the_fraction(self):
        with tempfile.TemporaryDirectory() as root:
            # 20 landmarks (f = 2) until 20 s, then 1 (f = 21) while flying 20-25 s.
            landmarks = [20] * 301
            landmarks[201:] = [1] * 100
            write_run(root, landmarks)
            variance, seconds = Counter(), Counter()
            db.add_run(root, DEFAULTS, variance, seconds)
            # Until 25 s: 10 m at f 2, 2 rad turned in place at f 2, 6 s hovering,
            # 2.5 m at f 21: var = (s_pd^2 d + s_pr^2 theta) f^2.
            self.assertAlmostEqual(variance[("moving", "12-29")], 0.01**2 * 10 * 4, places=9)
            self.assertAlmostEqual(variance[("turning", "12-29")],
                                   0.005**2 * 2 * 4, places=9)
            self.assertAlmostEqual(variance[("moving", "0-1")], 0.01**2 * 2.5 * 441, places=9)
            self.assertEqual(sum(v for k, v in variance.items() if k[0] == "hovering"), 0.0)
            self.assertAlmostEqual(seconds[("moving", "12-29")], 10.0, places=6)
            self.assertAlmostEqual(seconds[("moving", "0-1")], 5.0, places=6)
            self.assertAlmostEqual(seconds[("turning", "12-29")], 4.0, places=6)
            self.assertAlmostEqual(seconds[("hovering", "12-29")], 6.0, places=6)
            self.assertAlmostEqual(sum(seconds.values()), 25.0, places=6)

    def test_bands_cover_every_count(self):
        self.assertEqual([db.band(n) for n in (0, 1, 2, 5, 6, 11, 12, 29, 30, 500)],
                         ["0-1", "0-1", "2-5", "2-5", "6-11", "6-11", "12-29", "12-29", "30+",
                          "30+"])


if __name__ == "__main__":
    unittest.main()
