# DAFP-TSP: dap-tsp with the floor-plan localization as the reference pose
# (the floor-plan tour for the time term, the plan again for the pose error).
# Not an oracle.
name: dafp-tsp
reference: floor_plan
tree: rrt_star
value: global_normalized
cost: tour_distance
gain: frontier
drift_lambda: 0.5
drift_beta: 1.0
expansions_per_s: 20
