#pragma once
// Private to the DXF reader: which layers hold walls. Names following the
// AIA/NCS CAD layer guidelines are read by their fields; other names by words.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "fpx/floorplan/dxf_reader.hpp"

namespace fpx::floorplan::dxf {

enum class LayerClass { kWall, kGlazing, kColumn, kDoor, kFurniture, kAnnotation, kOther };

/// The class of a layer named by the AIA/NCS guidelines: a discipline designator
/// (one letter, or a letter and a modifier), a four-character major group and
/// optional minor groups and status, separated by '-' ("A-WALL", "A-GLAZ-CURT",
/// "S-COLS", "A-ANNO-TEXT"). Walls: A/I/S-WALL; glazing: A/I-GLAZ; columns:
/// A/S-COLS, A/S-COLM; a demolition modifier (AD-) or status (-DEMO) and the
/// annotation minors (IDEN, TEXT, DIMS, NOTE, ANNO, SYMB, NPLT) are not walls.
/// nullopt when the name does not follow the guidelines.
std::optional<LayerClass> ncs_class(std::string_view name);

/// Wall-like by words for names outside the guidelines: WALL, WAND, WAENDE,
/// MAUER, MUR, MURO, PARED, GLAS, GLAZ, WINDOW, FENSTER, FENETRE, COLUMN,
/// STUETZE, STUTZE, PILLAR, PFEILER, POTEAU, PILIER; unless the name also has
/// TEXT, TXT, DIM, BEMASS, ANNO, NOTE, FURN, MOEBEL, MOBEL, DOOR, TUER, PORTE,
/// PUERTA, SYMB, TAG, IDEN, GRID, AXIS, ACHS, DEMO, ABBRUCH, TITLE, BORDER, VPORT,
/// VIEWPORT, DEFPOINTS, LEGEND, ROOM or RAUM.
bool wall_like_by_name(std::string_view name);

struct LayerUse {
  std::string name;       ///< as written in the file (first seen)
  long entities = 0;      ///< entities on it, blocks expanded
  bool geometry = false;  ///< it has curves, hatches or solids
};

struct LayerChoice {
  bool keep_all = false;
  std::set<std::string> kept;  ///< upper-case names, when not keep_all
  /// The layers were chosen as walls (by the user, the standard or names): hatches
  /// and SOLIDs on them are solid areas. When every layer is kept they are not (a
  /// hatch there may well be a floor finish).
  bool fills_are_solids = false;
  std::string note;  ///< what was kept and why, for VectorInput::warnings

  bool keeps(const std::string& layer) const;
};

/// Explicit config.layers win; else config.layer_policy decides.
LayerChoice choose_layers(const std::map<std::string, LayerUse>& layers, const DxfConfig& config);

}  // namespace fpx::floorplan::dxf
