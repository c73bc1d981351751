#!/usr/bin/env python3
"""Writes assets/plans/maze.dxf: the 40 m x 40 m maze environment's floor plan.

A 16 x 16 grid of 2.5 m cells (corridors 2.3 m wide between 0.2 m walls).
A seeded random spanning tree that prefers to keep going straight gives long
corridors; removing a share of the remaining inner walls adds many loops.
Collinear wall pieces are merged into long closed rectangles (LWPOLYLINE).
Deterministic: the same seed writes the same bytes.
"""
import random
import sys

CELLS = 16          # per side
CELL_M = 2.5        # cell pitch [m]
WALL_M = 0.2        # wall thickness [m]
STRAIGHT_BIAS = 0.75
LOOP_SHARE = 0.12   # share of remaining inner walls removed to form loops
SEED = 7


def maze_walls(rng):
    # h[i][j]: wall on horizontal line j (y = j*CELL) above cell row j-1, spanning cell column i.
    h = [[True] * (CELLS + 1) for _ in range(CELLS)]
    v = [[True] * CELLS for _ in range(CELLS + 1)]  # v[i][j]: vertical line x = i*CELL, cell row j
    seen = [[False] * CELLS for _ in range(CELLS)]
    stack = [((0, 0), None)]
    seen[0][0] = True
    dirs = [(1, 0), (-1, 0), (0, 1), (0, -1)]
    while stack:
        (x, y), last = stack[-1]
        options = [d for d in dirs if 0 <= x + d[0] < CELLS and 0 <= y + d[1] < CELLS
                   and not seen[x + d[0]][y + d[1]]]
        if not options:
            stack.pop()
            continue
        if last in options and rng.random() < STRAIGHT_BIAS:
            d = last
        else:
            d = rng.choice(options)
        nx, ny = x + d[0], y + d[1]
        if d[0] == 1: v[x + 1][y] = False
        if d[0] == -1: v[x][y] = False
        if d[1] == 1: h[x][y + 1] = False
        if d[1] == -1: h[x][y] = False
        seen[nx][ny] = True
        stack.append(((nx, ny), d))
    inner = [('h', i, j) for i in range(CELLS) for j in range(1, CELLS) if h[i][j]] + \
            [('v', i, j) for i in range(1, CELLS) for j in range(CELLS) if v[i][j]]
    rng.shuffle(inner)
    for kind, i, j in inner[: int(LOOP_SHARE * len(inner))]:
        if kind == 'h': h[i][j] = False
        else: v[i][j] = False
    return h, v


def runs(flags):
    """Maximal runs of True in a list as (start, end) index pairs, end exclusive."""
    out, start = [], None
    for k, f in enumerate(flags + [False]):
        if f and start is None: start = k
        if not f and start is not None:
            out.append((start, k)); start = None
    return out


def rectangles(h, v):
    t = WALL_M / 2
    rects = []
    for j in range(CELLS + 1):
        for a, b in runs([h[i][j] for i in range(CELLS)]):
            rects.append((a * CELL_M - t, j * CELL_M - t, b * CELL_M + t, j * CELL_M + t))
    for i in range(CELLS + 1):
        for a, b in runs([v[i][j] for j in range(CELLS)]):
            rects.append((i * CELL_M - t, a * CELL_M - t, i * CELL_M + t, b * CELL_M + t))
    return rects


def dxf(rects, start):
    out = ["0", "SECTION", "2", "HEADER", "9", "$INSUNITS", "70", "6", "0", "ENDSEC",
           "0", "SECTION", "2", "ENTITIES"]
    for x0, y0, x1, y1 in rects:
        out += ["0", "LWPOLYLINE", "8", "walls", "90", "4", "70", "1"]
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
            out += ["10", f"{x:.3f}", "20", f"{y:.3f}"]
    out += ["0", "POINT", "8", "fpx_start", "10", f"{start[0]:.3f}", "20", f"{start[1]:.3f}", "30", "0.0"]
    out += ["0", "ENDSEC", "0", "EOF"]
    return "\n".join(out) + "\n"


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "assets/plans/maze.dxf"
    h, v = maze_walls(random.Random(SEED))
    text = dxf(rectangles(h, v), (CELL_M / 2, CELL_M / 2))
    with open(path, "w") as f:
        f.write("999\nfpx maze: 40 x 40 m, 2.5 m cells, 0.2 m walls (scripts/make_maze.py, seed %d)\n" % SEED)
        f.write(text)


if __name__ == "__main__":
    main()
