# DAP, the drift-aware planner (the seed's chapter 3): RRT*, global normalized
# gain, cost c = (1 - lambda) c_time + lambda c_pose_err with c_pose_err =
# |x_est - x_true| + beta theta^2. ORACLE: it reads the true pose.
name: dap
reference: true_pose
oracle: true
tree: rrt_star
value: global_normalized
cost: drift
gain: frontier
drift_lambda: 0.5
drift_beta: 1.0
expansions_per_s: 20
