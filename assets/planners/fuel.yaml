# FUEL (Zhou et al. 2021): an incremental frontier information structure
# (clusters with ring-sampled viewpoints, recomputed only where the map
# changed), a global TSP tour through one viewpoint per cluster with the time
# lower bound max(L / v_max, |dyaw| / yaw_rate) as cost, the local refinement
# of the first clusters' viewpoints, flown continuously (through the route's corners and on into
# the next route; explorer/README.md "Continuous flight").
# Keys: FuelConfig (explorer/planning/fuel_config.hpp); explorer/README.md.
name: fuel
planner: fuel
min_cluster_cells: 10
cluster_max_extent_m: 2.0
viewpoints_per_cluster: 5
refined_clusters: 3
max_leg_m: 4.0
# Stuck after its quarter turns, it asks for its map to be built again from
# its kept depth images at the poses the loop closures have corrected.
rebuild_map_when_stuck: true
# FUEL's min_candidate_dist: a cluster's viewpoint at least 0.75 m away.
min_viewpoint_distance_m: 0.75
# A well-tracked single leg is flown as a one-leg path, so that the next
# route is planned ahead of its end and flown on without a stop.
single_legs_as_paths: true
