name: box
plan: plan.json
wall_height_m: 3
wall_texture: untextured
texture_zones:
  - min: [0, 0]
    max: [1, 1]
    texture: sparse
start: {position: [1, 1, 1], yaw_deg: -45.5}
world:
  mesh: world.ply
