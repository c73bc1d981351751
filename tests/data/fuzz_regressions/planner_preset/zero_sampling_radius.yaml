# RCP (Scperr
value: global_normalized
cost: time
gain: frontier
extension_range_m: 1.5
rewire_range_m: 1.6
rewire_neighbours: 20
sampling_radius_m:
  0
expansions_per_s: 20
