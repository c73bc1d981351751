# DAFP, the realistic drift-aware planner (the seed's chapter 3): dap with the
# true pose replaced by the floor-plan localization (the SLAM estimate
# corrected by matching the depth image against the plan's visible walls).
# Not an oracle: it reads the estimate, its depth images and the plan.
name: dafp
reference: floor_plan
tree: rrt_star
value: global_normalized
cost: drift
gain: frontier
drift_lambda: 0.5
drift_beta: 1.0
expansions_per_s: 20
