#pragma once
// Private to the DXF reader: the model-space entities, blocks expanded, as
// curves and filled areas in metres on every layer (the layer choice comes after).

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dxf_layers.hpp"
#include "dxf_model.hpp"
#include "fpx/floorplan/dxf_reader.hpp"

namespace fpx::floorplan::dxf {

/// A HATCH or SOLID: its boundary loops, filled by even-odd parity.
struct FilledArea {
  std::string layer;
  std::string type;                   ///< "HATCH" or "SOLID"
  std::vector<geometry::Ring> loops;  ///< [m]
};

struct Collected {
  std::vector<Polyline> curves;                  ///< [m], every layer
  std::vector<FilledArea> fills;                 ///< [m], every layer
  std::map<std::string, LayerUse> layers;        ///< by upper-case name
  std::map<std::string, long> ignored;           ///< unsupported entity type -> count
  std::map<std::string, long> undefined_blocks;  ///< INSERTed but not defined -> count
  std::set<std::string> external_blocks;         ///< xrefs (geometry in another file)
  long degenerate = 0;                           ///< zero length or radius
  long off_plane = 0;                            ///< plane perpendicular to the floor
  long far_away = 0;      ///< a point beyond config.max_coordinate_m (or not finite)
  long paper_space = 0;   ///< layout sheets, not the building
  long bad_hatches = 0;   ///< malformed boundary data
  long hatch_gaps = 0;    ///< boundary loops whose edges do not meet
  long bad_splines = 0;   ///< invalid knots, weights or counts
  long extra_starts = 0;  ///< POINTs on the start layer after the first
  std::optional<geometry::Point2> start;
};

/// Expands the ENTITIES section; throws std::runtime_error for block cycles,
/// implausible MINSERT arrays or explosive expansion.
Collected collect(const Drawing& drawing, const DxfConfig& config, double metres_per_unit);

}  // namespace fpx::floorplan::dxf
