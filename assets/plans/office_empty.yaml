# The office floor plan: walls and doors (written by scripts/make_office.py)
image: office_empty.png
resolution: 0.05
origin: [-0.5, -0.5, 0.0]
negate: 0
occupied_thresh: 0.02
free_thresh: 0.0197
