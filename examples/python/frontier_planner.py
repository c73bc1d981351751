"""A frontier planner written in Python, for fpx.explore.

Frontier exploration (Yamauchi 1997) with a gain-per-time choice: every frontier
cell of the agent's own map within a radius is worth the frontier cells near it
(its cluster) per second it costs to reach,

    u = n_cluster / (max(L - standoff, 0) / v + |wrap(heading - yaw)| / omega + t0),

and the best cell that a clear straight segment reaches is flown to, stopping a
stand-off short of it and facing it; a cell once chosen is not chosen again. When
no cell is reachable in a straight line, the global step's route (a path through
the agent's map to the nearest view that still sees unknown space) is flown leg by
leg; with none, a quarter turn in place. It sees only what fpx.AgentView offers:
the agent's estimate, its OctoMap and its SLAM state, never the true world.

It is the twin of the C++ fpx.FrontierCellPlanner: the same decisions from the same
view (the tests and bench/python_planner_bench.py check that both fly the same run).

    PYTHONPATH=build/python python3 examples/python/frontier_planner.py maze 600
"""

import math
import sys

import numpy as np


class FrontierPlanner:
    """The best reachable frontier cell by gain per second, else the global route."""

    name = "python-frontier"

    def __init__(self, radius_m=12.0, clearance_m=0.4, standoff_m=1.0, min_move_m=0.3,
                 visited_radius_m=1.0, max_checks=30, cluster_radius_m=1.5, speed_mps=1.0,
                 yaw_rate_radps=1.57, move_overhead_s=1.0, route_search_radius_m=60.0,
                 route_min_gain_m3=0.005, route_leg_m=1.5, turn_rad=math.pi / 2):
        self.radius_m = radius_m
        self.clearance_m = clearance_m
        self.standoff_m = standoff_m
        self.min_move_m = min_move_m
        self.visited_radius_m = visited_radius_m
        self.max_checks = max_checks
        self.cluster_radius_m = cluster_radius_m
        self.speed_mps = speed_mps
        self.yaw_rate_radps = yaw_rate_radps
        self.move_overhead_s = move_overhead_s
        self.route = dict(clearance_m=clearance_m, search_radius_m=route_search_radius_m,
                          min_gain_m3=route_min_gain_m3, leg_m=route_leg_m)
        self.turn_rad = turn_rad
        self.visited = np.zeros((0, 2))  # chosen cells [m], agent frame

    def near_visited(self, cell):
        dx = self.visited[:, 0] - cell[0]
        dy = self.visited[:, 1] - cell[1]
        return bool(np.any(dx * dx + dy * dy < self.visited_radius_m * self.visited_radius_m))

    def utilities(self, cells, x, y, yaw):
        # The cluster of each cell: the cells within cluster_radius_m (itself included).
        ex = cells[:, 0][:, None] - cells[:, 0][None, :]
        ey = cells[:, 1][:, None] - cells[:, 1][None, :]
        cluster = (ex * ex + ey * ey < self.cluster_radius_m ** 2).sum(axis=1)
        u = np.empty(len(cells))
        for i, (cx, cy, _) in enumerate(cells):
            dx, dy = cx - x, cy - y
            length = math.sqrt(dx * dx + dy * dy)
            turn = abs(math.remainder(math.atan2(dy, dx) - yaw, 2.0 * math.pi))
            seconds = (max(length - self.standoff_m, 0.0) / self.speed_mps
                       + turn / self.yaw_rate_radps + self.move_overhead_s)
            u[i] = cluster[i] / seconds
        return u

    def best_cell(self, view):
        x, y, z = view.position
        cells = view.frontier_cells(self.radius_m)
        u = self.utilities(cells, x, y, view.yaw)
        checked = 0
        for i in np.argsort(-u, kind="stable"):  # best first, ties in grid order
            dx, dy = cells[i, 0] - x, cells[i, 1] - y
            length = math.sqrt(dx * dx + dy * dy)
            move = length - self.standoff_m
            if move < self.min_move_m or self.near_visited(cells[i]):
                continue
            if checked >= self.max_checks:
                break
            checked += 1
            limit = view.max_segment_m  # the executor's limit while tracking is poor
            if limit is not None and limit < move:
                move = limit
            f = move / length
            target = (x + f * dx, y + f * dy, z)
            if view.segment_clear((x, y, z), target, self.clearance_m):
                self.visited = np.vstack([self.visited, cells[i, :2]])
                return (*target, math.atan2(dy, dx))
        return None

    def next(self, view):
        move = self.best_cell(view)
        if move is not None:
            return move
        route = view.route_to_frontier(**self.route)
        if route:
            return route  # flown leg by leg
        x, y, z = view.position
        return (x, y, z, view.yaw + self.turn_rad)

    def next_ahead(self, view):
        # Continuous flight (fpx.explore(..., continuous_flight=True)): the
        # next move from where the flight in progress ends, view.position.
        return self.next(view)

    def segment_clear(self, view, a, b):
        return view.segment_clear(a, b, self.clearance_m)


def main():
    import fpx

    env = sys.argv[1] if len(sys.argv) > 1 else "maze"
    duration_s = float(sys.argv[2]) if len(sys.argv) > 2 else 600.0
    run = fpx.explore(env, planner=FrontierPlanner(), duration_s=duration_s, seed=1,
                      continuous_flight=True)
    s = run["summary"]
    print(f"{s['planner']}: {s['simulated_s']:.0f} s simulated, {s['distance_m']:.1f} m flown, "
          f"coverage {100 * s['free_area_fraction']:.1f} %, {s['collisions']} collisions, "
          f"{run['timing']['decisions']} decisions")


if __name__ == "__main__":
    main()
