// Fuzzes floorplan::parse_geojson: GeoJSON text from memory, default configuration.
#include "checks.hpp"
#include "fpx/floorplan/geojson_reader.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_geojson(std::string_view input) {
  expect_success_or_input_error(
      [&] { check_usable(floorplan::parse_geojson(input, "fuzz.geojson")); });
}

}  // namespace fpx::fuzz
