#pragma once
// Private to the DXF reader: the boundary paths of a HATCH entity as closed
// loops in the hatch's object coordinates.

#include <vector>

#include "dxf_curves.hpp"
#include "dxf_model.hpp"

namespace fpx::floorplan::dxf {

struct HatchLoop {
  std::vector<Point2> points;  ///< a closed ring (the closing edge is implicit)
  long flags = 0;              ///< group 92: 1 external, 2 polyline, 16 outermost
  bool gap = false;            ///< its edges did not meet end to end (closed by a chord)
};

/// The loops a HATCH fills by even-odd parity (the others, e.g. text boxes an
/// ignore-style hatch runs through, are left out): all loops for the normal style
/// (group 75 = 0), external and outermost loops for the outer style (1), external
/// loops only for the ignore style (2); all loops when the flags select none.
/// Polyline paths (with bulges) and edge paths (lines, circular and elliptic arcs,
/// splines) are discretized with `rule`. Clockwise arc and ellipse edges store
/// their angles as 360 - angle, as AutoCAD writes them. Throws std::runtime_error
/// naming the line when the boundary data is malformed.
std::vector<HatchLoop> read_hatch_loops(const Entity& e, const ChordRule& rule);

}  // namespace fpx::floorplan::dxf
