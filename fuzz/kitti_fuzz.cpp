// Fuzzes geometry::parse_kitti: KITTI poses (3x4 matrices) as text from memory.
#include <sstream>

#include "checks.hpp"
#include "fpx/geometry/trajectory_io.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_kitti(std::string_view input) {
  std::istringstream in{std::string(input)};
  expect_success_or_input_error([&] { check_usable(geometry::parse_kitti(in, "fuzz.txt")); });
}

}  // namespace fpx::fuzz
