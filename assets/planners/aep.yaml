# AEP (Selin et al. 2019): RRT* kept across steps, yaw-optimized naive gain,
# exponential discount of the gain by the time cost.
name: aep
tree: rrt_star
value: exponential_discount
cost: time
gain: naive
discount_lambda: 0.25
expansions_per_s: 20
