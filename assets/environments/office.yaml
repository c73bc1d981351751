# The office environment: 30 m x 20 m x 2.8 m, a 2 m corridor with four
# rooms on each side. The agent is given the empty floor plan; the world it
# flies through is the furnished map (desks, cabinets, meeting tables, 1 m
# tall). Both maps are written by scripts/make_office.py.
name: office
plan: ../plans/office_empty.yaml
wall_height_m: 2.8
wall_texture: textured
floor_texture: sparse
ceiling_texture: sparse
obstacle_texture: textured
start:
  position: [1.5, 10.0, 1.0]
  yaw_deg: 0
world:
  plan: ../plans/office_furnished.yaml
  obstacle_height_m: 1.0
