// Fuzzes floorplan::plan_from_json (fpx plan JSON); an accepted plan must write and read back.
#include <optional>

#include "checks.hpp"
#include "fpx/floorplan/plan_json.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_plan_json(std::string_view input) {
  std::optional<floorplan::Plan> plan;
  expect_success_or_input_error(
      [&] { plan = floorplan::plan_from_json(std::string(input), "fuzz.json"); });
  if (!plan) return;
  check_usable(*plan);
  const std::string written = floorplan::plan_to_json(*plan);
  try {
    check(floorplan::plan_to_json(floorplan::plan_from_json(written, "written.json")) == written,
          "the written plan reads back different");
  } catch (const geometry::InputError& e) {
    check(false, std::string("the written plan does not read back: ") + e.what());
  }
}

}  // namespace fpx::fuzz
