// Fuzzes a bare image import: floorplan::probe_image_size and load_map_image on the file.
#include "checks.hpp"
#include "fpx/floorplan/image_probe.hpp"
#include "fpx/floorplan/ros_map.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_image(std::string_view input) {
  const std::string path = scratch().write("image", input);
  if (const auto size = floorplan::probe_image_size(path))
    check(size->width <= (1ull << 40) && size->height <= (1ull << 40), "absurd probed size");
  floorplan::MapMetadata metadata;  // what `fpx import --resolution 0.05` uses
  metadata.resolution_m = 0.05;
  expect_success_or_input_error([&] {
    check_usable(floorplan::load_map_image(path, metadata, floorplan::ImageLimits{kMaxPixels}));
  });
}

}  // namespace fpx::fuzz
