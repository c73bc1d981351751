# The maze environment (the seed's chapter 4.2.1): 40 m x 40 m x 3 m, well
# textured, long straight corridors 2.3 m wide with many loops.
name: maze
plan: ../plans/maze.dxf
wall_height_m: 3.0
wall_texture: textured
floor_texture: sparse
ceiling_texture: sparse
start:
  position: [1.25, 1.25, 1.0]
  yaw_deg: 90
flight_bounds:
  min: [0.0, 0.0, 0.5]
  max: [40.0, 40.0, 2.5]
