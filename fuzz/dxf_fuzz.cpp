// Fuzzes floorplan::parse_dxf: ASCII DXF text from memory, default configuration.
#include "checks.hpp"
#include "fpx/floorplan/dxf_reader.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_dxf(std::string_view input) {
  expect_success_or_input_error([&] { check_usable(floorplan::parse_dxf(input, "fuzz.dxf")); });
}

}  // namespace fpx::fuzz
