# UAP-TSP: uap with dap-tsp's tour term, the distance from a node to the next
# unvisited vertex of the floor-plan tour, in place of the time. It reads the
# plan (the tour), not the truth, nor a floor-plan pose.
name: uap-tsp
tree: rrt_star
value: uncertainty_normalized
cost: tour_uncertainty
gain: frontier
drift_lambda: 0.8
expansions_per_s: 20
