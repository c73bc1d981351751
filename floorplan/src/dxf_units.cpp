// $INSUNITS codes of the DXF reference (header variable, group 70) in metres.

#include <array>
#include <stdexcept>
#include <string>

#include "fpx/floorplan/dxf_reader.hpp"

namespace fpx::floorplan {
namespace {

struct UnitEntry {
  const char* name;
  double metres;  // metres per unit; 0 for "unitless"
};

// Index = $INSUNITS code. US survey units are defined as 1200/3937 m per foot.
constexpr std::array<UnitEntry, 25> kInsUnits{{
    {"unitless", 0.0},
    {"in", 0.0254},
    {"ft", 0.3048},
    {"mi", 1609.344},
    {"mm", 1e-3},
    {"cm", 1e-2},
    {"m", 1.0},
    {"km", 1e3},
    {"microinch", 2.54e-8},
    {"mil", 2.54e-5},
    {"yd", 0.9144},
    {"angstrom", 1e-10},
    {"nm", 1e-9},
    {"um", 1e-6},
    {"dm", 1e-1},
    {"dam", 1e1},
    {"hm", 1e2},
    {"Gm", 1e9},
    {"au", 1.495978707e11},
    {"ly", 9.4607304725808e15},
    {"pc", 3.0856775814913673e16},
    {"US survey ft", 1200.0 / 3937.0},
    {"US survey in", 100.0 / 3937.0},
    {"US survey yd", 3600.0 / 3937.0},
    {"US survey mi", 6336000.0 / 3937.0},
}};

}  // namespace

double dxf_insunits_to_metres(int code) {
  if (code < 0 || code >= static_cast<int>(kInsUnits.size()))
    throw std::out_of_range("$INSUNITS code " + std::to_string(code) + " is not defined");
  return kInsUnits[static_cast<std::size_t>(code)].metres;
}

std::string dxf_insunits_name(int code) {
  if (code < 0 || code >= static_cast<int>(kInsUnits.size())) return "undefined";
  return kInsUnits[static_cast<std::size_t>(code)].name;
}

}  // namespace fpx::floorplan
