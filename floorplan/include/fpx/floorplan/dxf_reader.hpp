#pragma once
// ASCII DXF reader: wall curves from the ENTITIES section (and from BLOCKS
// referenced by INSERT) into a VectorInput in metres.
//
// Supported entities: LINE, LWPOLYLINE (closed flag 70&1, bulges 42),
// POLYLINE/VERTEX/SEQEND (2D and 3D polylines, closed flag, bulges; meshes are
// skipped), ARC, CIRCLE, ELLIPSE, INSERT (insertion point, x/y scale, rotation,
// MINSERT rows/columns, nested blocks), POINT on `start_layer` (the start).
// Everything else (TEXT, HATCH, SPLINE, DIMENSION, ...) is ignored and listed in
// VectorInput::warnings. Curves are projected to the XY plane (object
// coordinate systems via the arbitrary-axis algorithm); Z is dropped.
// Paper-space entities (group 67 = 1) are skipped. Binary DXF is not supported.

#include <string>
#include <string_view>
#include <vector>

#include "fpx/floorplan/vector_input.hpp"

namespace fpx::floorplan {

struct DxfConfig {
  /// Layers to keep (case-insensitive, as in AutoCAD); empty keeps every layer.
  std::vector<std::string> layers;
  /// Metres per drawing unit; > 0 overrides both `units` and the header's $INSUNITS. [m/unit]
  double unit_scale = 0.0;
  /// Drawing unit name overriding $INSUNITS: "m", "cm", "mm", "in", "ft" (also "dm", "km",
  /// "yd", "um"); empty = use $INSUNITS. [-]
  std::string units;
  /// Metres per unit when the drawing says nothing ($INSUNITS absent or 0). [m/unit]
  double unitless_scale = 1.0;
  /// Largest distance between a true arc/circle/ellipse and its chords, in output metres. [m]
  double chord_tolerance_m = 0.01;
  /// Upper bound on the chords of one arc, whatever the tolerance. [-]
  int max_segments_per_arc = 4096;
  /// A POINT entity on this layer (case-insensitive) gives the start; empty disables. [-]
  std::string start_layer = "fpx_start";
  /// Deepest allowed INSERT nesting (a cycle of blocks is reported as an error). [-]
  int max_block_depth = 16;
};

/// Reads an ASCII DXF file. Throws fpx::geometry::InputError(path, ...) when the
/// file cannot be read, is not a DXF, has malformed group codes or values,
/// non-finite coordinates, or has no wall entity left after the layer filter.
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
