# UAP, the uncertainty-aware planner: rcp's persistent RRT* with a cost that
# predicts the drift an edge adds from the VIO model and the landmarks the
# agent has mapped along it, and a value that weighs views able to close a
# loop (the uncertainty a closure would remove, in nats) against the
# exploration gain; past active_sigma_m it closes loops actively. It reads no
# truth and no floor plan (explorer/README.md, "uap").
name: uap
tree: rrt_star
value: uncertainty_normalized
cost: uncertainty
gain: frontier
drift_lambda: 0.8
extension_range_m: 1.5
rewire_range_m: 1.6
rewire_neighbours: 20
sampling_radius_m: 5.0
expansions_per_s: 20
