#!/usr/bin/env python3
"""Writes a synthetic building as a ROS map (PGM + YAML) for the route benchmarks:

    scripts/make_building.py OUT_DIR [--size 100] [--seed 1]

A SIZE x SIZE m floor (default 100 m: 10,000 m^2) at 0.1 m/px: rows of rooms
two deep (4 m wide, 5 m deep) along 2 m corridors, one 1 m door per room onto
its corridor, 0.1 m partitions, 0.2 m outer walls, and seeded random clutter
(0 to 3 boxes of 0.3-1.2 m per room, kept 1.2 m clear of the door). With the
defaults: 7 corridors, about 340 rooms. Pixels are 0 (occupied) or 254 (free).
Standard library only; the same seed writes the same bytes.
"""
import argparse
import random
from pathlib import Path

RES = 0.1          # [m/px]
OUTER = 0.2        # outer wall [m]
WALL = 0.1         # partitions [m]
ROOM_W, ROOM_D = 4.0, 5.0   # room width along the corridor, depth [m]
CORRIDOR = 2.0     # [m]
DOOR = 1.0         # [m]


class Canvas:
    def __init__(self, size_m):
        self.n = int(round(size_m / RES))
        self.px = [bytearray([254] * self.n) for _ in range(self.n)]

    def box(self, x0, y0, x1, y1, value=0):
        """Fills [x0, x1) x [y0, y1) in metres (y up) with value."""
        c0, c1 = max(0, int(round(x0 / RES))), min(self.n, int(round(x1 / RES)))
        r0, r1 = max(0, int(round(y0 / RES))), min(self.n, int(round(y1 / RES)))
        for r in range(r0, r1):
            row = self.px[self.n - 1 - r]
            row[c0:c1] = bytes([value]) * (c1 - c0)

    def pgm(self):
        return b"P5\n%d %d\n255\n" % (self.n, self.n) + b"".join(bytes(r) for r in self.px)


def clutter(canvas, rng, x0, y0, x1, y1, door_x, door_y):
    for _ in range(rng.randint(0, 3)):
        w, h = rng.uniform(0.3, 1.2), rng.uniform(0.3, 1.2)
        x = rng.uniform(x0 + 0.1, x1 - 0.1 - w)
        y = rng.uniform(y0 + 0.1, y1 - 0.1 - h)
        cx, cy = min(max(door_x, x), x + w), min(max(door_y, y), y + h)
        if (cx - door_x) ** 2 + (cy - door_y) ** 2 < 1.2 ** 2:
            continue
        canvas.box(x, y, x + w, y + h)


def building(size_m, seed):
    rng = random.Random(seed)
    c = Canvas(size_m)
    inner = size_m - 2 * OUTER
    c.box(0, 0, size_m, OUTER)
    c.box(0, size_m - OUTER, size_m, size_m)
    c.box(0, 0, OUTER, size_m)
    c.box(size_m - OUTER, 0, size_m, size_m)
    period = 2 * ROOM_D + CORRIDOR + 2 * WALL
    rooms = 0
    y = OUTER
    while y + period <= OUTER + inner + 1e-9:
        # Room row below the corridor, corridor, room row above.
        lower, corridor_lo = (y, y + ROOM_D), y + ROOM_D + WALL
        corridor_hi = corridor_lo + CORRIDOR
        upper = (corridor_hi + WALL, corridor_hi + WALL + ROOM_D)
        c.box(OUTER, lower[1], size_m - OUTER, corridor_lo)
        c.box(OUTER, corridor_hi, size_m - OUTER, upper[0])
        c.box(OUTER, upper[1], size_m - OUTER, upper[1] + WALL)
        x = OUTER + CORRIDOR  # a cross corridor at the west end joins all corridors
        c.box(x - WALL, lower[0], x, corridor_lo)
        c.box(x - WALL, corridor_hi, x, upper[1])
        while x + ROOM_W <= size_m - OUTER + 1e-9:
            for (r0, r1), wall_y in ((lower, lower[1]), (upper, upper[0] - WALL)):
                c.box(x + ROOM_W, r0, x + ROOM_W + WALL, r1)
                door_x = x + rng.uniform(0.3, ROOM_W - DOOR - 0.3)
                c.box(door_x, wall_y, door_x + DOOR, wall_y + WALL, 254)
                door_y = wall_y if wall_y == lower[1] else wall_y + WALL
                clutter(c, rng, x, r0, x + ROOM_W, r1, door_x + DOOR / 2, door_y)
                rooms += 1
            x += ROOM_W + WALL
        y = upper[1] + WALL
    # The cross corridor: open the corridor walls' west ends into it.
    c.box(OUTER, OUTER, OUTER + CORRIDOR - WALL, y, 254)
    return c, rooms


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir")
    parser.add_argument("--size", type=float, default=100.0, help="side of the square floor [m]")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    out = Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    canvas, rooms = building(args.size, args.seed)
    stem = f"building_{int(args.size)}m_seed{args.seed}"
    (out / f"{stem}.pgm").write_bytes(canvas.pgm())
    (out / f"{stem}.yaml").write_text(
        f"image: {stem}.pgm\nresolution: {RES}\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    print(f"{out / stem}.yaml: {rooms} rooms")


if __name__ == "__main__":
    main()
