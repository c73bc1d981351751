#pragma once
// Private to the DXF reader: the group stream organised into sections,
// entities (with their VERTEX children) and block definitions.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dxf_tokens.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan::dxf {

struct Entity {
  std::string type;              ///< e.g. "LWPOLYLINE" (upper case as in the file)
  std::vector<Group> groups;     ///< the groups after the (0, type) group
  std::vector<Entity> vertices;  ///< VERTEX children of a POLYLINE
  int line = 0;                  ///< line of the (0, type) group

  /// First group with this code, if any.
  const Group* find(int code) const;
  /// First value with this code as a double, or `fallback` when absent.
  double number(int code, double fallback) const;
  /// First value with this code as an integer, or `fallback` when absent.
  long integer(int code, long fallback) const;
  /// First value with this code as text, or `fallback` when absent.
  std::string text(int code, const std::string& fallback) const;
};

struct Block {
  std::string name;
  geometry::Point2 base{0.0, 0.0};  ///< base point (drawing units)
  bool external = false;            ///< an xref: its geometry is in another file
  std::vector<Entity> entities;
};

struct Drawing {
  std::optional<int> insunits;          ///< header $INSUNITS, when present
  std::vector<Entity> entities;         ///< ENTITIES section
  std::map<std::string, Block> blocks;  ///< by upper-case name
  std::vector<std::string> warnings;
};

/// Upper-case ASCII copy (DXF names are case-insensitive).
std::string upper(std::string_view s);

/// Organises the groups; throws std::runtime_error when there is no ENTITIES
/// section or the section structure is broken.
Drawing build_drawing(const std::vector<Group>& groups);

}  // namespace fpx::floorplan::dxf
