"""scripts/seed_power.py against synthetic sweeps whose answer is known."""
import io
import json
import os
import random
import sys
import tempfile
import unittest
from contextlib import redirect_stdout

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import seed_power as sp  # noqa: E402


def write_run(sweep, env, planner, seed, under_1m, localized=50, coverage=0.9, done=True):
    d = os.path.join(sweep, "runs", env, planner, f"seed-{seed}")
    os.makedirs(os.path.join(d, "reloc"))
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"seed": seed, "free_area_fraction": coverage}, f)
    counts = [under_1m // 2, under_1m - under_1m // 2, 7, 1, 0]  # 7 and 1 beyond 1 m
    histogram = {"bin_edges_m": [0, 0.5, 1, 2, 3], "counts": counts}
    with open(os.path.join(d, "reloc", "reloc.json"), "w") as f:
        json.dump({"localized": localized, "histogram": histogram}, f)
    if done:
        open(os.path.join(d, "DONE"), "w").close()


class SeedPower(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.sweep = self.tmp.name
        with open(os.path.join(self.sweep, "manifest.json"), "w") as f:
            json.dump({"envs": ["maze"]}, f)

    def tearDown(self):
        self.tmp.cleanup()

    def test_queries_under_1m_are_the_bins_ending_at_1m(self):
        write_run(self.sweep, "maze", "a", 1, 9)
        d = os.path.join(self.sweep, "runs", "maze", "a", "seed-1")
        self.assertEqual(sp.metric_of(d, "queries_under_1m"), 9)
        self.assertEqual(sp.metric_of(d, "queries_localized"), 50)
        self.assertEqual(sp.metric_of(d, "final_coverage"), 0.9)

    def test_only_complete_runs_are_paired(self):
        write_run(self.sweep, "maze", "a", 1, 4)
        write_run(self.sweep, "maze", "a", 2, 6, done=False)
        self.assertEqual(sp.complete_runs(self.sweep, "maze", "a", "queries_under_1m"), {1: 4})

    def test_without_spread_every_grid_separates_the_assumed_ratio(self):
        # Every seed: 10 against 10. Scaled to 1.5x the pairs are all (15, 10): every
        # resample's ratio is 1.5, so every interval is [1.5, 1.5].
        pairs = [(10, 10)] * 8
        self.assertEqual(sp.power(pairs, 1.5, 5, 20, 100, random.Random(1)), 1.0)
        self.assertEqual(sp.power(pairs, 0.5, 5, 20, 100, random.Random(1)), 1.0)

    def test_the_scaling_keeps_the_spread_and_sets_the_ratio(self):
        rng = random.Random(3)
        pairs = [(rng.randint(0, 40), rng.randint(1, 40)) for _ in range(20)]
        observed = sp.ratio_of_means(pairs)
        scaled = [(a * 1.5 / observed, b) for a, b in pairs]
        self.assertAlmostEqual(sp.ratio_of_means(scaled), 1.5, places=12)

    def test_noise_alone_is_rarely_separable_and_more_seeds_help(self):
        # Planner and baseline drawn from one distribution: a ratio near 1.
        rng = random.Random(7)
        pairs = [(rng.randint(0, 40), rng.randint(0, 40)) for _ in range(40)]
        near_one = sp.power(pairs, 1.01, 20, 200, 200, random.Random(1))
        self.assertLess(near_one, 0.1)
        few = sp.power(pairs, 1.5, 10, 200, 200, random.Random(1))
        many = sp.power(pairs, 1.5, 80, 200, 200, random.Random(1))
        self.assertLess(few, many)
        self.assertGreater(many, 0.9)

    def test_the_table_names_each_environment(self):
        for seed in range(1, 6):
            write_run(self.sweep, "maze", "p", seed, 10 + seed)
            write_run(self.sweep, "maze", "rcp", seed, 10)
        out = io.StringIO()
        with redirect_stdout(out):
            sp.main([self.sweep, "--planner", "p", "--seeds", "5", "--trials", "10",
                     "--inner", "50"])
        lines = out.getvalue().splitlines()
        self.assertIn("| maze | 5 | 1.30x", lines[-1])


if __name__ == "__main__":
    unittest.main()
