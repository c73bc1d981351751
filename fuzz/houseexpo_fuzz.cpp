// Fuzzes floorplan::parse_houseexpo: HouseExpo JSON text from memory.
#include "checks.hpp"
#include "fpx/floorplan/houseexpo_reader.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_houseexpo(std::string_view input) {
  expect_success_or_input_error(
      [&] { check_usable(floorplan::parse_houseexpo(input, "fuzz.json")); });
}

}  // namespace fpx::fuzz
