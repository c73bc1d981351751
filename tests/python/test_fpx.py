"""The Python module fpx: import, route, coverage, explore with a built-in,
the C++ frontier and the example Python planner, simulate, evaluation.

Run by ctest (python_module) with PYTHONPATH=build/python; FPX_SOURCE_DIR is
the source tree, FPX_DATA_DIR the shared data (its tests skip without it).
"""

import json
import math
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np

import fpx

SOURCE = Path(os.environ.get("FPX_SOURCE_DIR", Path(__file__).resolve().parents[2]))
DATA = Path(os.environ.get("FPX_DATA_DIR", SOURCE.parent / "shared" / "data"))
sys.path.insert(0, str(SOURCE / "examples" / "python"))
from frontier_planner import FrontierPlanner  # noqa: E402

MAZE = str(SOURCE / "assets" / "plans" / "maze.dxf")


def shoelace(ring):
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


class ImportPlan(unittest.TestCase):
    def test_free_region_arrays_match_the_summary(self):
        plan = fpx.import_plan(MAZE)
        free = plan.free
        self.assertEqual(free["outer"].shape[1], 2)
        # Outer ring counter-clockwise, holes clockwise: the signed areas add up.
        area = shoelace(free["outer"]) + sum(shoelace(h) for h in free["holes"])
        info = plan.info()
        self.assertAlmostEqual(area, info["reachable_area_m2"], places=6)
        self.assertEqual(info["format"], "dxf")
        self.assertEqual(len(free["holes"]), info["holes"])
        self.assertIn("<svg", plan.to_svg())

    def test_plan_json_round_trip(self):
        plan = fpx.import_plan(MAZE)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "maze.json")
            plan.save(path)
            again = fpx.import_plan(path)
        self.assertAlmostEqual(again.info()["reachable_area_m2"],
                               plan.info()["reachable_area_m2"], places=6)

    def test_bad_input_is_an_input_error_naming_the_file(self):
        with tempfile.NamedTemporaryFile(suffix=".pgm") as f:
            f.write(b"P5\n10 10\n255\n\x00\x01")  # truncated
            f.flush()
            with self.assertRaises(fpx.InputError) as e:
                fpx.import_plan(f.name, resolution=0.05)
            self.assertTrue(str(e.exception).startswith(f.name + ": "), str(e.exception))
            self.assertIsInstance(e.exception, ValueError)

    def test_unknown_option_lists_the_valid_ones(self):
        with self.assertRaises(TypeError) as e:
            fpx.import_plan(MAZE, resolutoin=0.05)
        self.assertIn("resolution", str(e.exception))
        with self.assertRaises(TypeError) as e:
            fpx.import_plan(MAZE, resolution="fine")
        self.assertIn("'resolution' has the wrong type", str(e.exception))

    def test_wrld_floor_with_roles(self):
        path = DATA / "maps" / "wrld_indoor" / "westport-house-floor-2.geojson"
        if not path.exists():
            self.skipTest(f"shared data not found: {path}")
        plan = fpx.import_plan(str(path))
        info = plan.info()
        self.assertGreater(info["reachable_area_m2"], 1500.0)
        self.assertTrue(any("roles" in n for n in info["notes"]), info["notes"])
        self.assertGreater(len(plan.rooms), 0)


class RouteAndCoverage(unittest.TestCase):
    def test_visibility_route_sees_the_walls_it_claims(self):
        plan = fpx.import_plan(MAZE)
        r = fpx.route(plan, fov_deg=360.0, range_m=5.0)
        self.assertGreater(len(r["viewpoints"]), 1)
        path = r["path"]
        length = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
        self.assertAlmostEqual(length, r["length_m"], places=6)
        # The exact coverage of the route, flown, sees what the planner estimated.
        t = np.arange(len(path), dtype=float)
        yaw = np.zeros(len(path))
        cov = fpx.coverage(plan, np.column_stack([t, path, yaw]), fov_deg=360.0, range_m=5.0)
        self.assertGreater(cov["wall_fraction"], 0.95)
        self.assertAlmostEqual(cov["free_area_m2"], plan.info()["reachable_area_m2"], places=3)

    def test_unknown_method(self):
        with self.assertRaises(ValueError):
            fpx.route(fpx.import_plan(MAZE), method="spiral")


class Explore(unittest.TestCase):
    def test_builtin_planner_matches_the_cli(self):
        fpx_binary = os.environ.get("FPX_BINARY")
        with tempfile.TemporaryDirectory() as d:
            run = fpx.explore("maze", planner="rcp", duration_s=60.0, seed=3,
                              out_dir=os.path.join(d, "py"))
            s = run["summary"]
            self.assertEqual(s["format"], "fpx-exploration")
            self.assertEqual(s["planner"], "rcp")
            curve = run["coverage"]["free_area_fraction"]
            self.assertEqual(len(curve), 61)
            self.assertTrue(np.all(np.diff(curve) >= 0.0))
            self.assertAlmostEqual(curve[-1], s["free_area_fraction"], places=12)
            on_disk = json.loads(Path(d, "py", "summary.json").read_text())
            self.assertEqual(on_disk["free_area_fraction"], s["free_area_fraction"])
            if fpx_binary:
                subprocess.run([fpx_binary, "explore", "--env", "maze", "--planner", "rcp",
                                "--duration", "60", "--seed", "3", "-o",
                                os.path.join(d, "cli")], check=True, capture_output=True)
                for name in ("est.tum", "gt.tum", "coverage.csv", "planner.json", "map.bt"):
                    self.assertEqual(Path(d, "py", name).read_bytes(),
                                     Path(d, "cli", name).read_bytes(), name)

    def test_map_reintegration_matches_the_cli_flag(self):
        fpx_binary = os.environ.get("FPX_BINARY")
        with tempfile.TemporaryDirectory() as d:
            run = fpx.explore("maze", planner="fuel", duration_s=120.0, seed=2,
                              map_reintegration=True, out_dir=os.path.join(d, "py"))
            self.assertGreaterEqual(run["summary"]["map_rebuilds"], 0)
            if fpx_binary:
                subprocess.run([fpx_binary, "explore", "--env", "maze", "--planner", "fuel",
                                "--duration", "120", "--seed", "2", "--map-reintegration",
                                "-o", os.path.join(d, "cli")], check=True, capture_output=True)
                for name in ("est.tum", "map.bt", "planner.json", "summary.json"):
                    if name == "summary.json":
                        cli = json.loads(Path(d, "cli", name).read_text())
                        self.assertEqual(cli["map_rebuilds"], run["summary"]["map_rebuilds"])
                        continue
                    self.assertEqual(Path(d, "py", name).read_bytes(),
                                     Path(d, "cli", name).read_bytes(), name)

    def test_a_map_rebuild_request_without_kept_scans_is_refused(self):
        class Asker(FrontierPlanner):
            def __init__(self):
                super().__init__()
                self.answers = []

            def next(self, view):
                self.answers.append(view.request_map_rebuild())
                return super().next(view)

        planner = Asker()
        run = fpx.explore("maze", planner=planner, duration_s=60.0, seed=2)
        self.assertGreater(len(planner.answers), 3)
        self.assertEqual(planner.answers, [False] * len(planner.answers))
        self.assertEqual(run["summary"]["map_rebuilds"], 0)

    def test_example_python_planner_explores_the_maze_in_ten_minutes(self):
        # Flying continuously, seeds 1-10 cover 54.5 % on average (48.0-62.5 %;
        # rcp 43.0 %), seed 1 59.9 %; stopping at every move's end 47.9 %.
        run = fpx.explore("maze", planner=FrontierPlanner(), duration_s=600.0, seed=1,
                          continuous_flight=True)
        s = run["summary"]
        self.assertEqual(s["planner"], "python-frontier")
        self.assertGreaterEqual(s["free_area_fraction"], 0.50)
        self.assertEqual(s["collisions"], 0)
        self.assertGreater(run["timing"]["decisions"], 10)
        # Flying continuously, its paths are extended on the way.
        self.assertGreater(run["executor"]["path_extensions"], 0)

    def test_continuous_flight_plans_ahead_from_the_end_of_the_flight(self):
        class Ahead(FrontierPlanner):
            def __init__(self):
                super().__init__()
                self.ahead = []
                self.directions = []
                self.at_rest = []
                self.planning_ahead = False

            def next_ahead(self, view):
                self.ahead.append((view.time_s, tuple(view.position)))
                self.directions.append(np.array(view.flight_direction))
                self.planning_ahead = True
                move = super().next_ahead(view)
                self.planning_ahead = False
                return move

            def next(self, view):
                if not self.planning_ahead:
                    self.at_rest.append(np.array(view.flight_direction))
                return super().next(view)

        stop = fpx.explore("maze", planner=FrontierPlanner(), duration_s=120.0, seed=2)
        planner = Ahead()
        flown = fpx.explore("maze", planner=planner, duration_s=120.0, seed=2,
                            continuous_flight=True)
        self.assertGreater(len(planner.ahead), 2)
        # Asked before the flight ends, from where it ends: not the estimate then
        # (a short path ends near it; on seed 2 four of seven asks are 0.4-2.5 m ahead).
        est = flown["estimate"]
        ahead_m = [np.linalg.norm(np.array(p) - est["position"][np.argmin(np.abs(est["t"] - t))])
                   for t, p in planner.ahead]
        self.assertGreaterEqual(sum(d > 1.0 for d in ahead_m), 2)
        # It flies on along the last leg there (a unit vector); at rest it does not move.
        for d in planner.directions:
            self.assertAlmostEqual(np.linalg.norm(d), 1.0, places=9)
        self.assertGreater(len(planner.at_rest), 0)
        for d in planner.at_rest:
            self.assertEqual(np.linalg.norm(d), 0.0)
        self.assertGreater(flown["summary"]["distance_m"], stop["summary"]["distance_m"])
        self.assertEqual(flown["summary"]["collisions"], 0)

    def test_python_twin_flies_the_cpp_planners_run(self):
        cpp = fpx.explore("maze", planner=fpx.FrontierCellPlanner(), duration_s=120.0, seed=2)
        py = fpx.explore("maze", planner=FrontierPlanner(), duration_s=120.0, seed=2)
        self.assertTrue(np.array_equal(cpp["estimate"]["position"], py["estimate"]["position"]))
        self.assertEqual(cpp["timing"]["decisions"], py["timing"]["decisions"])

    def test_a_callable_planner_and_the_view(self):
        seen = {}

        def spin(view):
            # The view answers from the agent's own knowledge only.
            seen["view"] = view
            seen["t"] = view.time_s
            states = view.map_state(np.array([view.position]))
            seen["state"] = int(states[0])
            ids, points = view.mapped_landmarks()
            seen["landmarks"] = (len(ids), points.shape)
            self.assertEqual(view.pose.shape, (4, 4))
            return (*view.position, view.yaw + 0.5)

        run = fpx.explore("maze", planner=spin, duration_s=20.0, seed=1)
        self.assertEqual(run["summary"]["planner"], "python")
        self.assertGreater(seen["t"], 0.0)
        self.assertEqual(seen["state"], 1)  # the agent's own voxel is known free
        self.assertEqual(seen["landmarks"][1], (seen["landmarks"][0], 3))
        with self.assertRaises(RuntimeError):
            seen["view"].position  # noqa: B018 - a view lives for one call
        names = " ".join(dir(seen["view"])).lower()
        self.assertNotIn("true", names)
        self.assertNotIn("truth", names)

    def test_planner_errors_reach_the_caller(self):
        def broken(view):
            raise KeyError("no plan")

        with self.assertRaises(KeyError):
            fpx.explore("maze", planner=broken, duration_s=5.0)
        with self.assertRaises(ValueError):
            fpx.explore("maze", planner=lambda v: (math.nan, 0.0, 1.0), duration_s=5.0)
        with self.assertRaises(TypeError):
            fpx.explore("maze", planner=42, duration_s=5.0)


class SimulateAndEvaluate(unittest.TestCase):
    def test_simulate_a_route_and_its_ate(self):
        plan = fpx.import_plan(MAZE)
        r = fpx.route(plan, fov_deg=360.0)
        with tempfile.TemporaryDirectory() as d:
            route_json = os.path.join(d, "route.json")
            Path(route_json).write_text(json.dumps({"path": r["path"][:6].tolist()}))
            sim = fpx.simulate("maze", route_json, seed=1, out_dir=os.path.join(d, "sim"))
            s = sim["summary"]
            self.assertEqual(s["format"], "fpx-simulation")
            ate = fpx.eval_ate(sim["truth"], sim["estimate"], align="none")
            self.assertEqual(ate["pairs"], len(sim["truth"]["t"]))
            self.assertAlmostEqual(ate["translation_m"]["rmse"], s["ate_online"]["rmse_m"],
                                   places=9)
            # The same from the written TUM files.
            ate_files = fpx.eval_ate(os.path.join(d, "sim", "gt.tum"),
                                     os.path.join(d, "sim", "est.tum"), align="none")
            self.assertAlmostEqual(ate_files["translation_m"]["rmse"],
                                   ate["translation_m"]["rmse"], places=4)

    def test_reloc_of_a_run_against_queries(self):
        fpx_binary = os.environ.get("FPX_BINARY")
        if not fpx_binary:
            self.skipTest("FPX_BINARY not set (the query set comes from fpx queries)")
        with tempfile.TemporaryDirectory() as d:
            run_dir = os.path.join(d, "run")
            fpx.explore("maze", planner="rcp", duration_s=120.0, seed=1, out_dir=run_dir)
            q = os.path.join(d, "queries")
            subprocess.run([fpx_binary, "queries", "--env", "maze", "--count", "3", "-o", q],
                           check=True, capture_output=True)
            r = fpx.eval_reloc(run_dir, q, out_dir=os.path.join(d, "reloc"))
            self.assertEqual(r["queries"], 3)
            self.assertEqual(sum(r["histogram_1m"]), r["localized"])
            on_disk = json.loads(Path(d, "reloc", "reloc.json").read_text())
            self.assertEqual(on_disk["localized"], r["localized"])


if __name__ == "__main__":
    unittest.main()
