#include "dxf_model.hpp"

#include <cctype>
#include <stdexcept>

namespace fpx::floorplan::dxf {

const Group* Entity::find(int code) const {
  for (const Group& g : groups)
    if (g.code == code) return &g;
  return nullptr;
}

double Entity::number(int code, double fallback) const {
  const Group* g = find(code);
  return g ? to_double(*g) : fallback;
}

long Entity::integer(int code, long fallback) const {
  const Group* g = find(code);
  return g ? to_int(*g) : fallback;
}

std::string Entity::text(int code, const std::string& fallback) const {
  const Group* g = find(code);
  return g ? g->value : fallback;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

namespace {

struct Section {
  std::string name;
  std::vector<Group> groups;  // between (2, name) and (0, ENDSEC)
};

std::vector<Section> split_sections(const std::vector<Group>& groups) {
  std::vector<Section> sections;
  std::size_t i = 0;
  while (i < groups.size()) {
    const Group& g = groups[i];
    if (g.code == 999) {  // comment
      ++i;
      continue;
    }
    if (g.code != 0)
      throw std::runtime_error("line " + std::to_string(g.line) +
                               ": expected (0, SECTION) or (0, EOF), found group " +
                               std::to_string(g.code));
    if (g.value == "EOF") break;
    if (g.value != "SECTION")
      throw std::runtime_error("line " + std::to_string(g.line) + ": expected SECTION, found '" +
                               g.value + "'");
    if (i + 1 >= groups.size() || groups[i + 1].code != 2)
      throw std::runtime_error("line " + std::to_string(g.line) + ": SECTION without a name");
    Section section{upper(groups[i + 1].value), {}};
    i += 2;
    while (i < groups.size() && !(groups[i].code == 0 && groups[i].value == "ENDSEC")) {
      if (groups[i].code == 0 && groups[i].value == "SECTION")
        throw std::runtime_error("line " + std::to_string(groups[i].line) + ": section " +
                                 section.name + " is not closed by ENDSEC");
      section.groups.push_back(groups[i]);
      ++i;
    }
    if (i >= groups.size() && section.name != "ENTITIES")
      throw std::runtime_error("section " + section.name + " is not closed by ENDSEC");
    ++i;  // ENDSEC (a truncated last ENTITIES section is tolerated)
    sections.push_back(std::move(section));
  }
  return sections;
}

// Splits a section body into entities at each code-0 group and attaches
// VERTEX children to their POLYLINE; ATTRIB records of an INSERT are dropped.
std::vector<Entity> split_entities(const std::vector<Group>& groups, std::size_t begin,
                                   std::size_t end, std::vector<std::string>& warnings) {
  std::vector<Entity> flat;
  for (std::size_t i = begin; i < end; ++i) {
    const Group& g = groups[i];
    if (g.code == 0) {
      flat.push_back(Entity{upper(g.value), {}, {}, g.line});
    } else if (g.code == 999) {
      continue;
    } else if (flat.empty()) {
      throw std::runtime_error("line " + std::to_string(g.line) + ": group " +
                               std::to_string(g.code) + " before the first entity");
    } else {
      flat.back().groups.push_back(g);
    }
  }
  std::vector<Entity> out;
  bool in_sequence = false;  // inside POLYLINE/INSERT ... SEQEND
  int orphan_vertices = 0;
  for (Entity& e : flat) {
    if (e.type == "SEQEND") {
      in_sequence = false;
    } else if (e.type == "VERTEX") {
      if (in_sequence && !out.empty() && out.back().type == "POLYLINE")
        out.back().vertices.push_back(std::move(e));
      else
        ++orphan_vertices;
    } else if (e.type == "ATTRIB") {
      continue;  // attribute values of an INSERT: text, not geometry
    } else {
      in_sequence = e.type == "POLYLINE" || e.type == "INSERT";
      out.push_back(std::move(e));
    }
  }
  if (orphan_vertices > 0)
    warnings.push_back(std::to_string(orphan_vertices) +
                       " VERTEX records outside a POLYLINE ignored");
  return out;
}

std::optional<int> header_insunits(const std::vector<Group>& groups) {
  for (std::size_t i = 0; i + 1 < groups.size(); ++i) {
    if (groups[i].code == 9 && upper(groups[i].value) == "$INSUNITS") {
      for (std::size_t j = i + 1; j < groups.size() && groups[j].code != 9; ++j)
        if (groups[j].code == 70) return static_cast<int>(to_int(groups[j]));
      throw std::runtime_error("line " + std::to_string(groups[i].line) +
                               ": $INSUNITS without a group-70 value");
    }
  }
  return std::nullopt;
}

void read_blocks(const std::vector<Group>& groups, Drawing& drawing) {
  const std::vector<Entity> all = split_entities(groups, 0, groups.size(), drawing.warnings);
  Block* current = nullptr;
  for (const Entity& e : all) {
    if (e.type == "BLOCK") {
      Block block;
      block.name = e.text(2, "");
      block.base = {e.number(10, 0.0), e.number(20, 0.0)};
      block.external = (e.integer(70, 0) & 4) != 0;
      const std::string key = upper(block.name);
      current = &(drawing.blocks[key] = std::move(block));
    } else if (e.type == "ENDBLK") {
      current = nullptr;
    } else if (current) {
      current->entities.push_back(e);
    } else {
      throw std::runtime_error("line " + std::to_string(e.line) + ": " + e.type +
                               " in BLOCKS outside a BLOCK ... ENDBLK");
    }
  }
}

}  // namespace

Drawing build_drawing(const std::vector<Group>& groups) {
  Drawing drawing;
  bool has_entities = false;
  for (const Section& section : split_sections(groups)) {
    if (section.name == "HEADER") {
      drawing.insunits = header_insunits(section.groups);
    } else if (section.name == "BLOCKS") {
      read_blocks(section.groups, drawing);
    } else if (section.name == "ENTITIES") {
      has_entities = true;
      std::vector<Entity> entities =
          split_entities(section.groups, 0, section.groups.size(), drawing.warnings);
      for (Entity& e : entities) drawing.entities.push_back(std::move(e));
    }
  }
  if (!has_entities) throw std::runtime_error("no ENTITIES section: not a DXF drawing");
  return drawing;
}

}  // namespace fpx::floorplan::dxf
