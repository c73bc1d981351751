# Nearest-frontier baseline: the cheapest reachable node whose frontier gain
# passes min_gain_m3.
name: frontier
tree: rrt_star
value: nearest_frontier
cost: time
gain: frontier
min_gain_m3: 0.01
# Followed while that nearest frontier exists.
tree_min_gain_m3: 0.01
expansions_per_s: 20
