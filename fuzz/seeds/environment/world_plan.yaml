plan: empty.png
world: {plan: furnished.png, obstacle_height_m: 0.8, resolution_m: 0.05}
flight_bounds: {min: [0, 0, 0.3], max: [10, 8, 2.7]}
