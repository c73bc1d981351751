// Fuzzes floorplan::read_ply: an ASCII PLY mesh file.
#include "checks.hpp"
#include "fpx/floorplan/mesh_reader.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_mesh_ply(std::string_view input) {
  const std::string path = scratch().write("mesh.ply", input);
  expect_success_or_input_error(
      [&] { check_usable(floorplan::read_ply(path, geometry::TextureClass::kTextured)); });
}

}  // namespace fpx::fuzz
