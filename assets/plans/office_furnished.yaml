# The office as furnished: desks, cabinets, tables (written by scripts/make_office.py)
image: office_furnished.png
resolution: 0.05
origin: [-0.5, -0.5, 0.0]
negate: 0
occupied_thresh: 0.02
free_thresh: 0.0197
