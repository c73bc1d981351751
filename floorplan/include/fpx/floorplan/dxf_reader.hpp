#pragma once
// ASCII DXF reader: walls and solid areas of a building's plan from the
// ENTITIES section (and from BLOCKS referenced by INSERT) into a VectorInput in
// metres.
//
// Entities read as walls (VectorInput::walls):
//   LINE; LWPOLYLINE (closed flag 70&1, bulges 42); POLYLINE/VERTEX/SEQEND (2D
//   and 3D polylines, closed flag, bulges; polygon and polyface meshes are
//   skipped); ARC; CIRCLE; ELLIPSE; SPLINE (rational B-splines from degree,
//   knots, control points and weights; from fit points and end tangents when
//   there are no control points), all discretized within chord_tolerance_m.
// Entities read as filled areas: HATCH (polyline boundary paths with bulges;
//   edge paths of lines, circular and elliptic arcs and splines; the loops the
//   hatch style fills, by even-odd parity, so islands are holes) and SOLID/TRACE.
//   Their boundary loops are walls; on layers chosen as walls (see
//   DxfLayerPolicy) their fill is also a solid (VectorInput::solids).
// INSERT and MINSERT expand blocks (insertion point, base point, x/y scale,
//   rotation, rows and columns, extrusion, nested blocks; entities on layer 0
//   take the INSERT's layer). POINT on `start_layer` gives the start.
// Everything else (TEXT, MTEXT, DIMENSION, LEADER, IMAGE, VIEWPORT, MLINE, 3DFACE,
// ...) is ignored and counted per type in VectorInput::warnings, as are INSERTs
// of undefined or external blocks, paper-space entities (group 67 = 1) and
// curves beyond max_coordinate_m. Curves are projected to the XY plane (object
// coordinate systems via the arbitrary-axis algorithm); Z is dropped. Binary DXF
// is not supported.
//
// Layers: see DxfLayerPolicy. The layers kept, and why, are the first warning.

#include <string>
#include <string_view>
#include <vector>

#include "fpx/floorplan/vector_input.hpp"

namespace fpx::floorplan {

/// Which layers hold the walls when DxfConfig::layers is empty.
enum class DxfLayerPolicy {
  /// The wall-like layers by the AIA/NCS CAD layer guidelines when the drawing has
  /// any (A-WALL*, I-WALL*, S-WALL*, A-GLAZ*, A-COLS*, A-COLM*, S-COLS*, S-COLM*;
  /// not A-DOOR*, A-FURN*, annotation such as A-ANNO-TEXT or A-WALL-IDEN, nor
  /// demolition AD-* / *-DEMO); else layers whose names have wall words (WALL, WAND,
  /// MAUER, MUR, GLAS, WINDOW, COLUMN, STUETZE, ...) and no annotation, door or
  /// furniture words (TEXT, DIM, ANNO, DOOR, FURN, GRID, ...); else every layer.
  /// Doors are left out, so a door's gap in the walls stays open; furniture is left
  /// out (movable, not part of the building). Hatches and SOLIDs are solids only on
  /// layers chosen as walls, not when every layer is kept (a hatch there may be a
  /// floor finish).
  kAuto,
  /// Every layer; hatches and SOLIDs are outlines only.
  kAll,
};

struct DxfConfig {
  /// Layers to keep (case-insensitive, as in AutoCAD); when not empty they always win
  /// over `layer_policy`, and hatches on them are solids.
  std::vector<std::string> layers;
  /// How the wall layers are found when `layers` is empty. [-]
  DxfLayerPolicy layer_policy = DxfLayerPolicy::kAuto;
  /// Metres per drawing unit; > 0 overrides both `units` and the header's $INSUNITS. [m/unit]
  double unit_scale = 0.0;
  /// Drawing unit name overriding $INSUNITS: "m", "cm", "mm", "in", "ft" (also "dm", "km",
  /// "yd", "um"); empty = use $INSUNITS. [-]
  std::string units;
  /// Metres per unit when the drawing says nothing ($INSUNITS absent or 0). [m/unit]
  double unitless_scale = 1.0;
  /// Largest distance between a true arc, circle, ellipse or spline and its chords, in
  /// output metres. [m]
  double chord_tolerance_m = 0.01;
  /// Upper bound on the chords of one arc, whatever the tolerance. [-]
  int max_segments_per_arc = 4096;
  /// A POINT entity on this layer (case-insensitive) gives the start; empty disables. [-]
  std::string start_layer = "fpx_start";
  /// Deepest allowed INSERT nesting (a cycle of blocks is reported as an error). [-]
  int max_block_depth = 16;
  /// Curves with a point farther than this from the drawing's origin, in metres, are
  /// skipped and counted (stray entities far from the building). [m]
  double max_coordinate_m = 1e8;
};

/// Reads an ASCII DXF file. Throws fpx::geometry::InputError(path, ...) when the
/// file cannot be read, is not a DXF, has malformed group codes or values,
/// non-finite numbers, a cycle of blocks, or no wall entity on the wall layers.
/// A malformed HATCH or SPLINE is skipped and counted instead.
VectorInput read_dxf(const std::string& path, const DxfConfig& config = {});

/// As read_dxf, on DXF text already in memory; `source` names it in errors.
VectorInput parse_dxf(std::string_view text, const std::string& source,
                      const DxfConfig& config = {});

/// Metres per drawing unit for a header $INSUNITS code (0 = unitless -> 0.0);
/// throws std::out_of_range for codes the DXF reference does not define.
double dxf_insunits_to_metres(int code);
/// Human name of an $INSUNITS code ("mm", "ft", ...).
std::string dxf_insunits_name(int code);

}  // namespace fpx::floorplan
