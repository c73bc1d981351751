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
# The maze as built: walls a few centimetres off the drawing, the building
# slightly rotated and scaled against its plan, and some furniture-like boxes
# along the walls that the plan does not show.
world:
  as_built:
    wall_offset_sigma_m: 0.03
    # 0.1 deg about the start is 7 cm at the maze's far corner: a CAD plan
    # against its building; 0.3 deg (29 cm) is beyond any surveyed plan.
    rotation_sigma_deg: 0.1
    scale_sigma: 0.001
    clutter_density_per_m2: 0.02
    clutter_size_m: [0.4, 1.2]
    clutter_height_m: [0.5, 1.8]
    clutter_start_clearance_m: 1.5
    clutter_passage_m: 1.0
    missing_partition_probability: 0.0
