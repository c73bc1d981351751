#!/usr/bin/env python3
"""Writes the office environment's two raster maps into assets/plans/:

  office_empty.png / .yaml      the floor plan: walls and doors only
  office_furnished.png / .yaml  the same building with desks, cabinets and
                                meeting tables drawn in (what the MAV flies in)

A 30 m x 20 m office at 0.05 m/px: a 2 m corridor along its length, four
rooms on each side (8 rooms), each with a 1 m door onto the corridor.
Furniture stands against the walls and in the rooms and keeps 1.2 m clear on
the room side of every door. Pixels are 0 (occupied) or 255 (free); the map
YAMLs make every pixel below 250 occupied. Standard library only (the PNG is
written with zlib and struct). Deterministic: it writes the same bytes every
time.
"""
import os
import struct
import sys
import zlib

RES = 0.05            # [m/px]
MARGIN = 0.5          # occupied border around the building [m]
WIDTH, HEIGHT = 30.0, 20.0   # building outer size [m]
OUTER = 0.2           # outer wall thickness [m]
INNER = 0.1           # partition thickness [m]
CORRIDOR = (9.0, 11.0)       # corridor y range, inside faces of its walls [m]
ROOM_X = [0.0, 7.5, 15.0, 22.5, 30.0]   # room partitions (outer faces at the ends) [m]
DOOR = 1.0            # door width [m]
DOOR_OFFSET = 1.5     # door's near edge from the room's west partition [m]


class Canvas:
    """Pixel grid in building metres: x east, y north, origin at the building's SW corner."""

    def __init__(self):
        self.w = int(round((WIDTH + 2 * MARGIN) / RES))
        self.h = int(round((HEIGHT + 2 * MARGIN) / RES))
        self.px = [bytearray([0] * self.w) for _ in range(self.h)]

    def fill(self, x0, y0, x1, y1, value):
        """Sets every pixel whose centre lies in [x0, x1] x [y0, y1] [m]."""
        c0 = int(round((x0 + MARGIN) / RES))
        c1 = int(round((x1 + MARGIN) / RES))
        r0 = int(round((y0 + MARGIN) / RES))
        r1 = int(round((y1 + MARGIN) / RES))
        for r in range(max(r0, 0), min(r1, self.h)):
            row = self.px[self.h - 1 - r]  # PNG rows run top-down
            for c in range(max(c0, 0), min(c1, self.w)):
                row[c] = value


def draw_building(canvas):
    free, wall = 255, 0
    canvas.fill(OUTER, OUTER, WIDTH - OUTER, HEIGHT - OUTER, free)
    lo, hi = CORRIDOR
    # Corridor walls (the room side of the corridor), with one door per room.
    canvas.fill(0.0, lo - INNER, WIDTH, lo, wall)
    canvas.fill(0.0, hi, WIDTH, hi + INNER, wall)
    for x in ROOM_X[1:-1]:
        canvas.fill(x - INNER / 2, 0.0, x + INNER / 2, lo, wall)
        canvas.fill(x - INNER / 2, hi, x + INNER / 2, HEIGHT, wall)
    for x in ROOM_X[:-1]:
        d0 = x + DOOR_OFFSET
        canvas.fill(d0, lo - INNER, d0 + DOOR, lo, free)
        canvas.fill(d0, hi, d0 + DOOR, hi + INNER, free)


def room_furniture(x0, x1, y_wall, y_door, south):
    """Boxes (x0, y0, x1, y1) for one room between partitions x0 and x1, from
    its outer wall face y_wall to its corridor wall face y_door."""
    s = 1.0 if south else -1.0   # +1: the room extends north from y_wall

    def box(ax, ay, bx, by):
        return (min(ax, bx), min(ay, by), max(ax, bx), max(ay, by))

    west = x0 + (OUTER if x0 == 0.0 else INNER / 2)
    east = x1 - (OUTER if x1 == WIDTH else INNER / 2)
    out = [
        # Two desks (1.6 m x 0.8 m) against the outer wall.
        box(west + 0.6, y_wall, west + 2.2, y_wall + s * 0.8),
        box(west + 3.6, y_wall, west + 5.2, y_wall + s * 0.8),
        # A cabinet (0.5 m x 1.2 m) against the east partition, mid-room.
        box(east - 0.5, y_wall + s * 2.5, east, y_wall + s * 3.7),
        # A cabinet against the corridor wall, east of the door (1.2 m clear).
        box(x0 + DOOR_OFFSET + DOOR + 1.2, y_door, x0 + DOOR_OFFSET + DOOR + 2.4, y_door - s * 0.5),
    ]
    if int(x0 / 7.5) % 2 == 0:
        # A meeting table (2.4 m x 1.2 m) in the middle of every other room.
        cx, cy = 0.5 * (west + east), 0.5 * (y_wall + y_door)
        out.append((cx - 1.2, cy - 0.6, cx + 1.2, cy + 0.6))
    return out


def furniture():
    lo, hi = CORRIDOR
    boxes = []
    for x0, x1 in zip(ROOM_X[:-1], ROOM_X[1:]):
        boxes += room_furniture(x0, x1, OUTER, lo - INNER, True)
        boxes += room_furniture(x0, x1, HEIGHT - OUTER, hi + INNER, False)
    return boxes


def png(rows, width, height):
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + bytes(r) for r in rows)  # filter type 0 on every row
    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)  # 8-bit grayscale
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def map_yaml(image, what):
    # p = (255 - pixel) / 255; p > 0.02 (pixel < 250) is occupied.
    return (f"# {what} (written by scripts/make_office.py)\n"
            f"image: {image}\nresolution: {RES}\norigin: [{-MARGIN}, {-MARGIN}, 0.0]\n"
            "negate: 0\noccupied_thresh: 0.02\nfree_thresh: 0.0197\n")


def write(folder, name, canvas, what):
    with open(os.path.join(folder, name + ".png"), "wb") as f:
        f.write(png(canvas.px, canvas.w, canvas.h))
    with open(os.path.join(folder, name + ".yaml"), "w") as f:
        f.write(map_yaml(name + ".png", what))


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "assets", "plans")
    empty = Canvas()
    draw_building(empty)
    write(folder, "office_empty", empty, "The office floor plan: walls and doors")
    furnished = Canvas()
    draw_building(furnished)
    for x0, y0, x1, y1 in furniture():
        furnished.fill(x0, y0, x1, y1, 0)
    write(folder, "office_furnished", furnished, "The office as furnished: desks, cabinets, tables")


if __name__ == "__main__":
    main()
