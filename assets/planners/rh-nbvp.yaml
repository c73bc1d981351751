# RH-NBVP (Bircher et al. 2016): a local RRT rebuilt after every executed
# segment, exponential discount of the naive gain by the cost.
name: rh-nbvp
tree: rrt
value: exponential_discount
cost: time
gain: naive
discount_lambda: 0.5
expansions_per_s: 20
# The original has no global step: in a dead end it only turns and reverses.
global_frontier: false
# Nor AEP's g_zero: the tree is followed down to the smallest gain worth a move.
tree_min_gain_m3: 0.005
