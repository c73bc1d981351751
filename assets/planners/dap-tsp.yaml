# DAP-TSP (the seed's chapter 3): as dap, with the time term replaced by the
# distance from the node to the next unvisited vertex of the floor-plan tour
# (the visibility route's viewpoints for the 90 deg camera, tour follower
# with 1.5 m reach and 10 m re-targeting). ORACLE: it reads the true pose.
name: dap-tsp
reference: true_pose
oracle: true
tree: rrt_star
value: global_normalized
cost: tour_distance
gain: frontier
drift_lambda: 0.5
drift_beta: 1.0
expansions_per_s: 20
