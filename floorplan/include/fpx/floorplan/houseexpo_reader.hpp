#pragma once
// HouseExpo JSON reader (Li et al., "HouseExpo", 2019; one JSON per house):
//   {"verts": [[x, y], ...],            polygon of the free space [m], clockwise
//    "bbox": {"min": [x, y], "max": [x, y]},
//    "room_category": {"Bedroom": [[xmin, ymin, xmax, ymax], ...], ...},
//    "id": "...", "room_num": n}
// verts becomes one free area (orientation normalised to counter-clockwise),
// room_category becomes labelled rooms. bbox, id and room_num are optional and
// only checked for type; id and room_num go into units_note.

#include <string>
#include <string_view>

#include "fpx/floorplan/vector_input.hpp"

namespace fpx::floorplan {

/// Reads a HouseExpo JSON file. Throws fpx::geometry::InputError(path, ...) on
/// malformed JSON, a missing "verts", fewer than 3 distinct vertices, or
/// non-numeric / non-finite numbers.
VectorInput read_houseexpo(const std::string& path);

/// As read_houseexpo, on JSON text in memory; `source` names it in errors.
VectorInput parse_houseexpo(std::string_view text, const std::string& source);

}  // namespace fpx::floorplan
