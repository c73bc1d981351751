# The warehouse environment (the seed's chapter 4.2.2): 20 m x 35 m x 9 m,
# sparsely textured, rows of 5.5 m shelves that a MAV can fly over.
name: warehouse
plan: ../plans/warehouse.dxf
wall_height_m: 9.0
wall_texture: sparse
floor_texture: sparse
ceiling_texture: untextured
# The shelves are stocked (boxes, labels): textured. With sparse shelves every
# run diverged within a minute (2-6 landmarks in view across the open aisles);
# the seed saw 0-3 of 5 runs diverge per planner. Walls and floor stay sparse.
obstacle_texture: textured
texture_zones:
  # A textured loading-dock wall at the south end gives some features.
  - {min: [0.0, -0.5], max: [20.0, 0.5], texture: textured}
obstacles:
  - {min: [3.5, 5.0], max: [4.7, 16.0], height_m: 5.5, label: shelf-1a}
  - {min: [3.5, 19.0], max: [4.7, 30.0], height_m: 5.5, label: shelf-1b}
  - {min: [7.9, 5.0], max: [9.1, 16.0], height_m: 5.5, label: shelf-2a}
  - {min: [7.9, 19.0], max: [9.1, 30.0], height_m: 5.5, label: shelf-2b}
  - {min: [12.3, 5.0], max: [13.5, 16.0], height_m: 5.5, label: shelf-3a}
  - {min: [12.3, 19.0], max: [13.5, 30.0], height_m: 5.5, label: shelf-3b}
  - {min: [16.7, 5.0], max: [17.9, 16.0], height_m: 5.5, label: shelf-4a}
  - {min: [16.7, 19.0], max: [17.9, 30.0], height_m: 5.5, label: shelf-4b}
start:
  position: [1.5, 1.5, 1.0]
  yaw_deg: 90
flight_bounds:
  min: [0.0, 0.0, 0.5]
  max: [20.0, 35.0, 8.5]
# The warehouse as built: walls and shelves slightly off the drawing, and
# fewer boxes than in the maze (its aisles are open floor).
world:
  as_built:
    wall_offset_sigma_m: 0.03
    # 0.1 deg about the start is 7 cm at the maze's far corner: a CAD plan
    # against its building; 0.3 deg (29 cm) is beyond any surveyed plan.
    rotation_sigma_deg: 0.1
    scale_sigma: 0.001
    clutter_density_per_m2: 0.01
    clutter_size_m: [0.4, 1.2]
    clutter_height_m: [0.5, 1.8]
    clutter_start_clearance_m: 1.5
    clutter_passage_m: 1.0
    missing_partition_probability: 0.0
