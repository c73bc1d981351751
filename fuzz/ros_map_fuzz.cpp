// Fuzzes floorplan::load_ros_map: a map_server YAML, the line FPX_IMAGE, then the image file.
#include "checks.hpp"
#include "fpx/floorplan/ros_map.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_ros_map(std::string_view input) {
  constexpr std::string_view kSeparator = "\nFPX_IMAGE\n";
  const std::size_t cut = input.find(kSeparator);
  const std::string_view image =
      cut == std::string_view::npos ? std::string_view() : input.substr(cut + kSeparator.size());
  scratch().write("image", image);  // the seeds' YAMLs say `image: image`
  const std::string yaml = scratch().write("map.yaml", input.substr(0, cut));
  expect_success_or_input_error(
      [&] { check_usable(floorplan::load_ros_map(yaml, floorplan::ImageLimits{kMaxPixels})); });
}

}  // namespace fpx::fuzz
