# RCP (Schmid et al. 2020): persistent RRT*, re-rooted and rewired, time cost,
# global normalized gain (max over the subtree of sum(gain) / sum(cost)).
name: rcp
tree: rrt_star
value: global_normalized
cost: time
gain: frontier
extension_range_m: 1.5
rewire_range_m: 1.6
rewire_neighbours: 20
sampling_radius_m: 5.0
expansions_per_s: 20
