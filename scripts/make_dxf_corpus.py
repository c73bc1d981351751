#!/usr/bin/env python3
"""Writes the DXF test corpus tests/data/dxf/*.dxf (ASCII DXF, R2000 style).

Each drawing exercises one thing a real CAD plan does: AIA/NCS layers with
doors, furniture, text and dimensions; nested and mirrored blocks; walls drawn
only as hatches; splines; walls drawn twice; entities to ignore; and broken
geometry (self-intersections, zero lengths, huge and non-finite numbers,
unclosed hatch loops, block cycles, truncated files). The expected free areas
are derived in tests/floorplan/dxf_corpus_test.cpp, independently of this script.

Usage: scripts/make_dxf_corpus.py [OUT_DIR]   (default tests/data/dxf)
"""

import math
import os
import sys


def num(x):
    """Shortest text that reads back as the same double."""
    if isinstance(x, int):
        return str(x)
    return repr(float(x))


class Dxf:
    """Collects (code, value) pairs; entities go to the block being defined, if any."""

    def __init__(self, insunits=6, comment=None):
        self.insunits = insunits
        self.comment = comment
        self.blocks = []  # (name, base, flags, pairs)
        self.entities = []
        self._target = self.entities

    # ---- structure ----
    def block(self, name, base=(0.0, 0.0), flags=0):
        pairs = []
        self.blocks.append((name, base, flags, pairs))
        self._target = pairs
        return self

    def end_block(self):
        self._target = self.entities
        return self

    def add(self, *pairs):
        self._target.extend(pairs)

    def text(self):
        out = []
        if self.comment:
            for line in self.comment.strip().splitlines():
                out += [(999, line)]
        out += [(0, "SECTION"), (2, "HEADER"), (9, "$ACADVER"), (1, "AC1015")]
        if self.insunits is not None:
            out += [(9, "$INSUNITS"), (70, self.insunits)]
        out += [(0, "ENDSEC")]
        if self.blocks:
            out += [(0, "SECTION"), (2, "BLOCKS")]
            for name, base, flags, pairs in self.blocks:
                out += [(0, "BLOCK"), (8, "0"), (2, name), (70, flags),
                        (10, base[0]), (20, base[1]), (30, 0.0), (3, name)]
                out += pairs
                out += [(0, "ENDBLK"), (8, "0")]
            out += [(0, "ENDSEC")]
        out += [(0, "SECTION"), (2, "ENTITIES")] + self.entities
        out += [(0, "ENDSEC"), (0, "EOF")]
        return "".join("%3d\n%s\n" % (c, v if isinstance(v, str) else num(v)) for c, v in out)

    # ---- entities ----
    def line(self, layer, a, b):
        self.add((0, "LINE"), (8, layer), (10, a[0]), (20, a[1]), (30, 0.0),
                 (11, b[0]), (21, b[1]), (31, 0.0))

    def lines(self, layer, points, closed=False):
        pts = list(points) + ([points[0]] if closed else [])
        for a, b in zip(pts, pts[1:]):
            self.line(layer, a, b)

    def lwpolyline(self, layer, points, closed=True, bulges=None):
        self.add((0, "LWPOLYLINE"), (8, layer), (100, "AcDbPolyline"),
                 (90, len(points)), (70, 1 if closed else 0))
        for i, p in enumerate(points):
            self.add((10, p[0]), (20, p[1]))
            if bulges and bulges[i]:
                self.add((42, bulges[i]))

    def rect(self, layer, x0, y0, x1, y1):
        self.lwpolyline(layer, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)])

    def arc(self, layer, c, r, a0, a1):
        self.add((0, "ARC"), (8, layer), (10, c[0]), (20, c[1]), (30, 0.0), (40, r),
                 (50, a0), (51, a1))

    def circle(self, layer, c, r):
        self.add((0, "CIRCLE"), (8, layer), (10, c[0]), (20, c[1]), (30, 0.0), (40, r))

    def point(self, layer, p):
        self.add((0, "POINT"), (8, layer), (10, p[0]), (20, p[1]), (30, 0.0))

    def text_entity(self, layer, p, s, kind="TEXT"):
        if kind == "TEXT":
            self.add((0, "TEXT"), (8, layer), (10, p[0]), (20, p[1]), (30, 0.0), (40, 250.0), (1, s))
        else:
            self.add((0, "MTEXT"), (8, layer), (10, p[0]), (20, p[1]), (30, 0.0), (40, 250.0),
                     (41, 3000.0), (1, s))

    def dimension(self, layer, a, b, y):
        self.add((0, "DIMENSION"), (8, layer), (2, "*D1"), (10, b[0]), (20, y), (30, 0.0),
                 (11, (a[0] + b[0]) / 2), (21, y), (31, 0.0), (70, 32), (13, a[0]), (23, a[1]),
                 (14, b[0]), (24, b[1]))

    def insert(self, layer, name, at, scale=(1.0, 1.0), rotation=0.0, extrusion=None,
               array=None):
        pairs = [(0, "INSERT"), (8, layer), (2, name), (10, at[0]), (20, at[1]), (30, 0.0),
                 (41, scale[0]), (42, scale[1]), (50, rotation)]
        if array:
            columns, rows, col_spacing, row_spacing = array
            pairs += [(70, columns), (71, rows), (44, col_spacing), (45, row_spacing)]
        if extrusion:
            pairs += [(210, extrusion[0]), (220, extrusion[1]), (230, extrusion[2])]
        self.add(*pairs)

    def spline(self, layer, degree, knots=(), control=(), weights=(), fit=(), closed=False,
               tangents=None):
        flags = (1 if closed else 0) | (4 if weights else 0) | 8
        self.add((0, "SPLINE"), (8, layer), (100, "AcDbSpline"), (210, 0.0), (220, 0.0),
                 (230, 1.0), (70, flags), (71, degree), (72, len(knots)), (73, len(control)),
                 (74, len(fit)))
        if tangents:
            self.add((12, tangents[0][0]), (22, tangents[0][1]), (32, 0.0),
                     (13, tangents[1][0]), (23, tangents[1][1]), (33, 0.0))
        for k in knots:
            self.add((40, k))
        for w in weights:
            self.add((41, w))
        for p in control:
            self.add((10, p[0]), (20, p[1]), (30, 0.0))
        for p in fit:
            self.add((11, p[0]), (21, p[1]), (31, 0.0))

    def solid(self, layer, p0, p1, p2, p3):
        self.add((0, "SOLID"), (8, layer), (10, p0[0]), (20, p0[1]), (30, 0.0),
                 (11, p1[0]), (21, p1[1]), (31, 0.0), (12, p2[0]), (22, p2[1]), (32, 0.0),
                 (13, p3[0]), (23, p3[1]), (33, 0.0))

    def hatch(self, layer, paths, style=0, pattern="SOLID", seeds=()):
        """paths: list of (flags, kind, data); kind 'poly' (points, bulges) or 'edges'."""
        self.add((0, "HATCH"), (8, layer), (100, "AcDbHatch"), (10, 0.0), (20, 0.0), (30, 0.0),
                 (210, 0.0), (220, 0.0), (230, 1.0), (2, pattern),
                 (70, 1 if pattern == "SOLID" else 0), (71, 0), (91, len(paths)))
        for flags, kind, data in paths:
            if kind == "poly":
                points, bulges = data
                self.add((92, flags | 2), (72, 1 if bulges else 0), (73, 1), (93, len(points)))
                for i, p in enumerate(points):
                    self.add((10, p[0]), (20, p[1]))
                    if bulges:
                        self.add((42, bulges[i]))
            else:
                self.add((92, flags), (93, len(data)))
                for edge in data:
                    self.add(*edge)
            self.add((97, 0))
        self.add((75, style), (76, 1))
        if pattern != "SOLID":
            self.add((52, 45.0), (41, 1.0), (77, 0), (78, 1), (53, 45.0), (43, 0.0), (44, 0.0),
                     (45, -0.1), (46, 0.1), (79, 0))
        self.add((98, len(seeds)))
        for s in seeds:
            self.add((10, s[0]), (20, s[1]))


# ---- hatch edge helpers: lists of (code, value) pairs ----
def e_line(a, b):
    return [(72, 1), (10, a[0]), (20, a[1]), (11, b[0]), (21, b[1])]


def e_arc(c, r, a0, a1, ccw=True):
    """A counter-clockwise arc from a0 to a1 [deg]; ccw=False stores the clockwise arc
    from a0 to a1 as AutoCAD does: angles 360 - a0 and 360 - a1."""
    if not ccw:
        a0, a1 = 360.0 - a0, 360.0 - a1
    return [(72, 2), (10, c[0]), (20, c[1]), (40, r), (50, a0), (51, a1), (73, 1 if ccw else 0)]


def e_ellipse(c, major, ratio, a0, a1):
    return [(72, 3), (10, c[0]), (20, c[1]), (11, major[0]), (21, major[1]), (40, ratio),
            (50, a0), (51, a1), (73, 1)]


def e_spline(degree, knots, control, weights=()):
    pairs = [(72, 4), (94, degree), (73, 1 if weights else 0), (74, 0), (95, len(knots)),
             (96, len(control))]
    pairs += [(40, k) for k in knots]
    for i, p in enumerate(control):
        pairs += [(10, p[0]), (20, p[1])]
        if weights:
            pairs += [(42, weights[i])]
    return pairs


def flat(*edges):
    """An edge list: each edge is a list of pairs; the hatch writer wants them grouped."""
    return [tuple(pair for pair in edge) for edge in edges]


R2 = math.sqrt(0.5)


# ---------------------------------------------------------------------------
# Good drawings
# ---------------------------------------------------------------------------

def storey(d, dx, layers=True):
    """One office storey in millimetres at x offset dx (30 m x 15 m): double-line
    outer walls 200 mm (a window of three glass panes in the south wall), two
    corridor walls 100 mm with a 900 mm door per office, four partitions 100 mm,
    a hatched 400 mm column per office, doors, desks, room names, dimensions,
    structural grid lines and a floor-finish hatch over the corridor."""
    W = "A-WALL"
    x0, x1 = dx, dx + 30000.0
    # Outer face and inner face of the outer walls; the south wall is open from
    # x = 4000 to 6000 for a window (jambs on A-WALL, panes on A-GLAZ).
    d.lines(W, [(x0 + 4000, 0), (x0, 0), (x0, 15000), (x1, 15000), (x1, 0), (x0 + 6000, 0)])
    d.lines(W, [(x0 + 4000, 200), (x0 + 200, 200), (x0 + 200, 14800), (x1 - 200, 14800),
                (x1 - 200, 200), (x0 + 6000, 200)])
    d.line(W, (x0 + 4000, 0), (x0 + 4000, 200))
    d.line(W, (x0 + 6000, 0), (x0 + 6000, 200))
    for y in (0, 100, 200):
        d.line("A-GLAZ", (x0 + 4000, y), (x0 + 6000, y))
    # Corridor walls y in [6000, 6100] and [8900, 9000], each with a 900 mm door
    # centred in each office (offices x in [200, 10000], [10100, 20000], [20100, 29800]).
    doors = [x0 + 5000, x0 + 15000, x0 + 25000]
    for ya, yb in ((6000, 6100), (8900, 9000)):
        xs = [x0 + 200] + [v for c in doors for v in (c - 450, c + 450)] + [x1 - 200]
        for a, b in zip(xs[0::2], xs[1::2]):
            d.lines(W, [(a, ya), (b, ya), (b, yb), (a, yb)], closed=True)
    # Partitions x in [10000, 10100] and [20000, 20100], south and north of the corridor.
    for px in (x0 + 10000, x0 + 20000):
        d.rect(W, px, 200, px + 100, 6000)
        d.rect(W, px, 9000, px + 100, 14800)
    # Columns 400 x 400 mm: outline and solid hatch on S-COLS.
    for cx in (x0 + 2000, x0 + 12000, x0 + 22000):
        for cy in (3000, 12000):
            pts = [(cx, cy), (cx + 400, cy), (cx + 400, cy + 400), (cx, cy + 400)]
            d.lwpolyline("S-COLS", pts)
            d.hatch("S-COLS", [(1, "poly", (pts, None))])
    if not layers:
        return
    # Doors: leaf open at 90 degrees and the swing arc (block on A-DOOR, layer 0 inside).
    for c in doors:
        d.insert("A-DOOR", "DOOR900", (c - 450, 6000), rotation=0.0)
        d.insert("A-DOOR", "DOOR900", (c + 450, 9000), rotation=180.0)
    # Desks (A-FURN): a MINSERT of two by two per office.
    for c in doors:
        d.insert("A-FURN", "DESK", (c - 3000, 1000), array=(2, 2, 3000.0, 2500.0))
        d.insert("A-FURN", "DESK", (c - 3000, 10500), array=(2, 2, 3000.0, 2000.0))
    for i, c in enumerate(doors):
        d.text_entity("A-ANNO-TEXT", (c, 3000), "Office %d.%d" % (dx // 40000 + 1, i + 1))
        d.text_entity("A-ANNO-TEXT", (c, 12000), "Office %d.%d" % (dx // 40000 + 1, i + 4),
                      kind="MTEXT")
    d.dimension("A-ANNO-DIMS", (x0, 0), (x1, 0), -1000)
    d.dimension("A-ANNO-DIMS", (x0, 0), (x0, 15000), -1000)
    # Structural grid: axis lines across the whole storey (would cut every room).
    for gx in (x0 + 5000, x0 + 15000, x0 + 25000):
        d.line("S-GRID", (gx, -2000), (gx, 17000))
    d.line("S-GRID", (x0 - 2000, 7500), (x1 + 2000, 7500))
    # Floor finish over the corridor: a pattern hatch on A-FLOR-PATT.
    d.hatch("A-FLOR-PATT", [(1, "poly", ([(x0 + 200, 6100), (x1 - 200, 6100),
                                           (x1 - 200, 8900), (x0 + 200, 8900)], None))],
            pattern="ANSI31")


def office_blocks(d):
    d.block("DOOR900")
    d.line("0", (0, 0), (0, -900))  # leaf, open into the room south of the hinge
    d.arc("0", (0, 0), 900.0, 270.0, 360.0)  # swing from the open leaf to the jamb
    d.end_block()
    d.block("DESK")
    d.rect("0", 0, 0, 1600, 800)
    d.end_block()


def aia_office(out):
    d = Dxf(insunits=4, comment="""
fpx DXF corpus: one office storey, millimetres, AIA/NCS layers. Walls on A-WALL,
window panes on A-GLAZ, hatched columns on S-COLS; doors (A-DOOR), desks (A-FURN),
text, dimensions, grid lines (S-GRID) and a corridor floor hatch must be ignored.""")
    office_blocks(d)
    storey(d, 0)
    d.point("fpx_start", (1000, 1000))
    write(out, "aia_office.dxf", d)


def office_tower(out):
    d = Dxf(insunits=4, comment="""
fpx DXF corpus: three office storeys side by side in model space (how architects lay
out a multi-storey building): storey 1 drawn directly, storey 2 as an INSERT of the
block STOREY, storey 3 as a mirrored INSERT (x scale -1).""")
    office_blocks(d)
    d.block("STOREY")
    storey(d, 0)
    d.end_block()
    storey(d, 0)
    d.insert("0", "STOREY", (40000, 0))
    d.insert("0", "STOREY", (110000, 0), scale=(-1.0, 1.0))
    write(out, "office_tower.dxf", d)


def nested_blocks(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: an 8 m x 5 m room at (10, 10) built from nested blocks (a unit wall
inside a side block, scaled, rotated, one side with extrusion (0, 0, -1)) and
columns from MINSERT arrays (one rotated and non-uniformly scaled).""")
    d.block("WALL1")
    d.line("0", (0, 0), (1, 0))
    d.end_block()
    d.block("SIDE", base=(-1.0, 0.0))  # a 4 m wall from (-1, 0), drawn 1 m left of its base
    d.insert("0", "WALL1", (-1.0, 0.0), scale=(4.0, 1.0))
    d.end_block()
    d.block("COL", base=(0.15, 0.15))  # a 0.3 m square column centred on its base
    d.rect("0", 0, 0, 0.3, 0.3)
    d.hatch("0", [(1, "poly", ([(0, 0), (0.3, 0), (0.3, 0.3), (0, 0.3)], None))])
    d.end_block()
    d.insert("A-WALL", "SIDE", (10, 10), scale=(2.0, 1.0))  # bottom: (10,10)-(18,10)
    d.insert("A-WALL", "SIDE", (18, 15), scale=(2.0, 1.0), rotation=180.0)  # top
    d.insert("A-WALL", "WALL1", (10, 10), scale=(5.0, 1.0), rotation=90.0)  # left
    # Right: OCS x is world -x for extrusion (0, 0, -1); OCS (-18, 10) is world (18, 10).
    d.insert("A-WALL", "WALL1", (-18, 10), scale=(5.0, 1.0), rotation=90.0,
             extrusion=(0.0, 0.0, -1.0))
    d.insert("S-COLS", "COL", (12, 12), array=(3, 2, 2.0, 1.0))  # 6 columns 0.3 x 0.3
    # Rotated 90 degrees and stretched 2 x 1: columns 0.3 x 0.6 at (17, 12), (17, 13.5).
    d.insert("S-COLS", "COL", (17, 12), scale=(2.0, 1.0), rotation=90.0, array=(2, 1, 1.5, 0.0))
    write(out, "nested_blocks.dxf", d)


def hatch_walls(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: walls drawn only as hatches (no outline lines). A 12 m x 8 m shell
0.5 m thick (polyline path with an island), a partition 0.2 m thick (edge path of
lines), columns: a circle (arc edge), an ellipse (ellipse edge), a D (line and a
clockwise arc edge), a quarter disc (line, spline edge, line).""")
    W = "A-WALL"
    d.hatch(W, [(1, "poly", ([(0, 0), (12, 0), (12, 8), (0, 8)], None)),
                (0, "poly", ([(0.5, 0.5), (11.5, 0.5), (11.5, 7.5), (0.5, 7.5)], None))])
    d.hatch(W, [(1, "edges", flat(e_line((6, 0.5), (6.2, 0.5)), e_line((6.2, 0.5), (6.2, 7.5)),
                                  e_line((6.2, 7.5), (6, 7.5)), e_line((6, 7.5), (6, 0.5))))])
    d.hatch(W, [(1, "edges", flat(e_arc((3, 4), 0.25, 0.0, 360.0)))])
    d.hatch(W, [(1, "edges", flat(e_ellipse((9, 4), (0.5, 0.0), 0.4, 0.0, 360.0)))])
    d.hatch(W, [(1, "edges", flat(e_line((8, 2), (8, 3)),
                                  e_arc((8, 2.5), 0.5, 90.0, 270.0, ccw=False)))])
    d.hatch(W, [(1, "edges", flat(e_line((2, 6), (3, 6)),
                                  e_spline(2, [0, 0, 0, 1, 1, 1], [(3, 6), (3, 7), (2, 7)],
                                           [1.0, R2, 1.0]),
                                  e_line((2, 7), (2, 6))))])
    write(out, "hatch_walls.dxf", d)


def hatch_styles(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: a 20 m x 20 m room (lines) holding three hatches of three nested
squares 10, 6 and 2 m (external, outermost, default loops), one per hatch style:
normal (odd parity), outer and ignore.""")
    d.lines("A-WALL", [(0, 0), (40, 0), (40, 20), (0, 20)], closed=True)
    for i, style in enumerate((0, 1, 2)):
        cx, cy = 6.5 + 13 * i, 10.0

        def square(h):
            return [(cx - h, cy - h), (cx + h, cy - h), (cx + h, cy + h), (cx - h, cy + h)]

        d.hatch("A-WALL", [(1, "poly", (square(5), None)), (16, "poly", (square(3), None)),
                           (0, "poly", (square(1), None))], style=style)
    write(out, "hatch_styles.dxf", d)


def splines(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: rooms closed by SPLINE walls. A quarter disc of radius 5 m (a
rational quadratic SPLINE from control points, knots and weights) and a 4 m x 3 m
room whose north wall is a SPLINE given by fit points only.""")
    W = "A-WALL"
    d.line(W, (0, 0), (5, 0))
    d.spline(W, 2, knots=[0, 0, 0, 1, 1, 1], control=[(5, 0), (5, 5), (0, 5)],
             weights=[1.0, R2, 1.0])
    d.line(W, (0, 5), (0, 0))
    d.lines(W, [(10, 3), (10, 0), (14, 0), (14, 3)])
    d.spline(W, 3, fit=[(14, 3), (13, 3), (11.5, 3), (10, 3)], tangents=((-1, 0), (-1, 0)))
    write(out, "splines.dxf", d)


def duplicate_walls(out):
    d = Dxf(insunits=4, comment="""
fpx DXF corpus: a 6 m x 4 m room in millimetres drawn several times over: as a closed
LWPOLYLINE, as LINEs, reversed, the north wall in overlapping pieces, plus zero-length
lines and a copy 1e-6 mm off; a double-line partition 100 mm wide splits it in two.""")
    W = "A-WALL"
    room = [(0, 0), (6000, 0), (6000, 4000), (0, 4000)]
    d.lwpolyline(W, room)
    d.lines(W, room, closed=True)
    d.lines(W, list(reversed(room)), closed=True)
    for a, b in ((0, 2500), (2000, 4500), (4000, 6000), (1000, 5000)):
        d.line(W, (a, 4000), (b, 4000))
    for p in room:
        d.line(W, p, p)
    d.lines(W, [(x + 1e-6, y) for x, y in room], closed=True)
    d.lines(W, [(3000, 0), (3000, 4000)])
    d.lines(W, [(3100, 0), (3100, 4000)])
    d.line(W, (3000, 0), (3100, 0))
    write(out, "duplicate_walls.dxf", d)


def ignored_entities(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: a 5 m x 5 m room on A-WALL among entities that are not walls: text,
dimensions, leaders, images, viewports, solids of ACIS, multilines, construction
lines, an external reference and INSERTs of blocks that are not defined.""")
    d.block("SITE_XREF", flags=4)
    d.end_block()
    d.rect("A-WALL", 0, 0, 5, 5)
    for i in range(3):
        d.text_entity("A-ANNO-TEXT", (1, 1 + i), "label %d" % i)
    for i in range(2):
        d.text_entity("A-ANNO-TEXT", (2, 1 + i), "note %d" % i, kind="MTEXT")
    d.dimension("A-ANNO-DIMS", (0, 0), (5, 0), -1)
    d.dimension("A-ANNO-DIMS", (0, 0), (0, 5), -1)
    d.add((0, "LEADER"), (8, "A-ANNO-NOTE"), (76, 2), (10, 1.0), (20, 1.0), (30, 0.0),
          (10, 2.0), (20, 2.0), (30, 0.0))
    d.add((0, "MULTILEADER"), (8, "A-ANNO-NOTE"), (10, 1.0), (20, 1.0), (30, 0.0))
    d.add((0, "IMAGE"), (8, "A-ANNO-IMAG"), (10, 0.0), (20, 0.0), (30, 0.0))
    d.add((0, "VIEWPORT"), (8, "0"), (67, 1), (10, 0.0), (20, 0.0), (30, 0.0))
    d.add((0, "VIEWPORT"), (8, "0"), (10, 0.0), (20, 0.0), (30, 0.0))
    d.add((0, "3DSOLID"), (8, "A-WALL"), (70, 1), (1, "ACIS data"))
    d.add((0, "REGION"), (8, "A-WALL"), (70, 1), (1, "ACIS data"))
    d.add((0, "MLINE"), (8, "A-WALL"), (2, "STANDARD"), (40, 1.0), (71, 1), (72, 2),
          (10, 0.0), (20, 0.0), (30, 0.0), (11, 0.0), (21, 0.0), (31, 0.0),
          (11, 5.0), (21, 0.0), (31, 0.0))
    d.add((0, "XLINE"), (8, "A-WALL"), (10, 0.0), (20, 2.5), (30, 0.0), (11, 1.0), (21, 0.0),
          (31, 0.0))
    d.add((0, "RAY"), (8, "A-WALL"), (10, 2.5), (20, 0.0), (30, 0.0), (11, 0.0), (21, 1.0),
          (31, 0.0))
    d.add((0, "3DFACE"), (8, "A-WALL"), (10, 1.0), (20, 1.0), (30, 0.0), (11, 2.0), (21, 1.0),
          (31, 0.0), (12, 2.0), (22, 2.0), (32, 0.0), (13, 1.0), (23, 2.0), (33, 0.0))
    d.add((0, "WIPEOUT"), (8, "A-ANNO-TEXT"), (10, 0.0), (20, 0.0), (30, 0.0))
    d.point("A-ANNO-SYMB", (2.5, 2.5))
    d.insert("A-WALL", "XREF_SITE", (0, 0))
    d.insert("A-WALL", "XREF_SITE", (10, 0))
    d.insert("A-WALL", "LOGO", (0, 10))
    d.insert("A-WALL", "SITE_XREF", (0, 0))
    write(out, "ignored_entities.dxf", d)


def pinched_faces(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: rooms whose faces are not simple polygons: a 10 m x 10 m room with
a diamond pillar (hatched, on S-COLS) touching the south wall at one vertex, and
two 2 m x 2 m rooms touching at one corner.""")
    d.rect("A-WALL", 0, 0, 10, 10)
    diamond = [(5, 0), (6, 1), (5, 2), (4, 1)]
    d.lwpolyline("S-COLS", diamond)
    d.hatch("S-COLS", [(1, "poly", (diamond, None))])
    d.rect("A-WALL", 20, 0, 22, 2)
    d.rect("A-WALL", 22, 2, 24, 4)
    write(out, "pinched_faces.dxf", d)


# ---------------------------------------------------------------------------
# Broken drawings
# ---------------------------------------------------------------------------

def overshoot(out):
    # The wall from (x, 3.5) ends at the crossing with the slanted wall as computed
    # in doubles; it overshoots the exact crossing by less than one ulp, leaving a
    # dangling stub whose ends round to one double.
    y0, y1, x = 0.9 + 0.01 * 1, 1.1 + 0.003 * 1, 3.0 + 0.1 * 1
    y = y0 + (y1 - y0) * (x / 10.0)
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: a 10 m x 4 m room split by a slanted wall; a partition ends on the
slanted wall at the crossing rounded to doubles, overshooting it by less than one
ulp (the stub that once crashed the import).""")
    d.rect("A-WALL", 0, 0, 10, 4)
    d.line("A-WALL", (0, y0), (10, y1))
    d.line("A-WALL", (x, 3.5), (x, y))
    write(out, "overshoot.dxf", d)


def self_intersecting(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: a bow-tie closed LWPOLYLINE (two triangles of 1 m^2) and a 5 m x 5 m
room holding a hatch whose boundary crosses itself (outline only, not solid).""")
    d.lwpolyline("A-WALL", [(10, 0), (12, 2), (12, 0), (10, 2)])
    d.rect("A-WALL", 0, 0, 5, 5)
    d.hatch("A-WALL", [(1, "poly", ([(1, 1), (3, 3), (3, 1), (1, 3)], None))])
    write(out, "self_intersecting.dxf", d)


def zero_length(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: a 4 m x 3 m room with zero-length lines, zero-radius arcs and
circles, a polyline of one repeated point, and three stubs 1e-13 m long dangling
from the walls.""")
    d.rect("A-WALL", 0, 0, 4, 3)
    for p in ((1, 1), (2, 2), (0, 0)):
        d.line("A-WALL", p, p)
    d.circle("A-WALL", (2, 1.5), 0.0)
    d.arc("A-WALL", (2, 1.5), 0.0, 0.0, 90.0)
    d.lwpolyline("A-WALL", [(1, 2), (1, 2), (1, 2)])
    d.line("A-WALL", (0, 1.5), (1e-13, 1.5))
    d.line("A-WALL", (4, 1.5), (4 - 1e-13, 1.5))
    d.line("A-WALL", (2, 3), (2, 3 - 1e-13))
    write(out, "zero_length.dxf", d)


def tiny_faces(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: a 10 m x 10 m room cut by three walls almost through one point, two
walls crossing at an angle of 1e-13 rad, and a wall doubled 1e-10 m apart.""")
    d.rect("A-WALL", 0, 0, 10, 10)
    d.line("A-WALL", (0, 0), (10, 10))
    d.line("A-WALL", (0, 10), (10, 0))
    d.line("A-WALL", (5 - 1e-12, 0), (5 + 1e-12, 10))
    d.line("A-WALL", (0, 2), (10, 2 + 1e-12))
    d.line("A-WALL", (0, 2 + 1e-12), (10, 2))
    d.line("A-WALL", (0, 8), (10, 8))
    d.line("A-WALL", (0, 8 + 1e-10), (10, 8 + 1e-10))
    write(out, "tiny_faces.dxf", d)


def huge_coordinates(out):
    d = Dxf(insunits=4, comment="""
fpx DXF corpus: a 6 m x 4 m room (millimetres) with stray entities far away: a line
at 1e12 mm, a circle at 1e20 mm and an INSERT scaled by 1e300.""")
    d.block("TINY")
    d.line("0", (0, 0), (1, 1))
    d.end_block()
    d.rect("A-WALL", 0, 0, 6000, 4000)
    d.line("A-WALL", (1e12, 1e12), (1e12 + 5000, 1e12))
    d.circle("A-WALL", (1e20, -1e20), 1000.0)
    d.insert("A-WALL", "TINY", (0, 0), scale=(1e300, 1e300))
    write(out, "huge_coordinates.dxf", d)


def unclosed_hatch(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: a 10 m x 10 m room; a 2 m x 2 m hatched column whose edge loop has a
0.5 m gap (closed by a chord); a hatch whose edge count exceeds its edges and one
with an implausible path count (both skipped).""")
    d.rect("A-WALL", 0, 0, 10, 10)
    d.hatch("A-WALL", [(1, "edges", flat(e_line((2, 2), (4, 2)), e_line((4, 2), (4, 4)),
                                         e_line((3.5, 4), (2, 4)), e_line((2, 4), (2, 2))))])
    d.add((0, "HATCH"), (8, "A-WALL"), (100, "AcDbHatch"), (10, 0.0), (20, 0.0), (30, 0.0),
          (2, "SOLID"), (70, 1), (71, 0), (91, 1), (92, 1), (93, 4),
          *e_line((6, 6), (8, 6)), *e_line((8, 6), (8, 8)))
    d.add((0, "HATCH"), (8, "A-WALL"), (100, "AcDbHatch"), (10, 0.0), (20, 0.0), (30, 0.0),
          (2, "SOLID"), (70, 1), (71, 0), (91, 1000000000), (92, 1))
    write(out, "unclosed_hatch.dxf", d)


def bad_splines(out):
    d = Dxf(insunits=6, comment="""
fpx DXF corpus: a 5 m x 5 m room and four invalid splines inside it (wrong knot
count, decreasing knots, a negative weight, degree 0): skipped and counted.""")
    d.rect("A-WALL", 0, 0, 5, 5)
    cps = [(1, 1), (2, 3), (3, 1), (4, 3)]
    d.spline("A-WALL", 3, knots=[0, 0, 0, 1, 1, 1], control=cps)
    d.spline("A-WALL", 3, knots=[0, 0, 0, 0, 1, 0.5, 1, 1], control=cps)
    d.spline("A-WALL", 3, knots=[0, 0, 0, 0, 1, 1, 1, 1], control=cps,
             weights=[1.0, -1.0, 1.0, 1.0])
    d.spline("A-WALL", 0, knots=[0, 0, 1, 1], control=cps[:2])
    write(out, "bad_splines.dxf", d)


def block_cycle(out):
    d = Dxf(insunits=6, comment="fpx DXF corpus: block A inserts B, B inserts A.")
    d.block("A")
    d.line("0", (0, 0), (1, 0))
    d.insert("0", "B", (1, 0))
    d.end_block()
    d.block("B")
    d.insert("0", "A", (1, 0))
    d.end_block()
    d.rect("A-WALL", 0, 0, 5, 5)
    d.insert("A-WALL", "A", (0, 0))
    write(out, "block_cycle.dxf", d)


def nan_values(out):
    d = Dxf(insunits=6, comment="fpx DXF corpus: a room with a NaN coordinate.")
    d.rect("A-WALL", 0, 0, 5, 5)
    d.add((0, "LINE"), (8, "A-WALL"), (10, "nan"), (20, 1.0), (11, 4.0), (21, 1.0))
    write(out, "nan_values.dxf", d)


def truncated(out):
    d = Dxf(insunits=6, comment="fpx DXF corpus: cut off inside a group (no value line).")
    d.rect("A-WALL", 0, 0, 5, 5)
    d.rect("A-WALL", 6, 0, 9, 5)
    text = d.text()
    cut = text.index(" 20\n", text.rindex("LWPOLYLINE")) + len(" 20\n")
    write_text(out, "truncated_mid_group.dxf", text[:cut])
    d = Dxf(insunits=6, comment="fpx DXF corpus: cut off after a complete entity (no ENDSEC, EOF).")
    d.rect("A-WALL", 0, 0, 5, 5)
    d.rect("A-WALL", 6, 0, 9, 5)
    text = d.text()
    write_text(out, "truncated_after_entity.dxf", text[: text.rindex("  0\nLWPOLYLINE")])


def no_room(out):
    d = Dxf(insunits=6, comment="fpx DXF corpus: walls that enclose nothing; a door and text.")
    d.lines("A-WALL", [(0, 0), (5, 0), (5, 5)])
    d.arc("A-DOOR", (0, 0), 1.0, 0.0, 90.0)
    d.text_entity("A-ANNO-TEXT", (1, 1), "no room here")
    write(out, "no_room.dxf", d)
    d = Dxf(insunits=6, comment="fpx DXF corpus: text and dimensions only, no curve at all.")
    d.text_entity("A-WALL-IDEN", (1, 1), "W1")
    d.dimension("A-ANNO-DIMS", (0, 0), (5, 0), -1)
    write(out, "no_walls.dxf", d)


def not_dxf(out):
    write_text(out, "not_a_dxf.dxf", "This is a floor plan, honestly.\n")
    write_text(out, "binary.dxf", "AutoCAD Binary DXF\r\n\x1a\x00")


def write_text(out, name, text):
    with open(os.path.join(out, name), "w", newline="\n") as f:
        f.write(text)


def write(out, name, d):
    write_text(out, name, d.text())


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "tests/data/dxf"
    os.makedirs(out, exist_ok=True)
    for make in (aia_office, office_tower, nested_blocks, hatch_walls, hatch_styles, splines,
                 duplicate_walls, ignored_entities, pinched_faces, overshoot, self_intersecting,
                 zero_length, tiny_faces, huge_coordinates, unclosed_hatch, bad_splines,
                 block_cycle, nan_values, truncated, no_room, not_dxf):
        make(out)


if __name__ == "__main__":
    main()
