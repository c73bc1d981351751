// Fuzzes floorplan::read_obj: a Wavefront OBJ mesh file.
#include "checks.hpp"
#include "fpx/floorplan/mesh_reader.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_mesh_obj(std::string_view input) {
  const std::string path = scratch().write("mesh.obj", input);
  expect_success_or_input_error(
      [&] { check_usable(floorplan::read_obj(path, geometry::TextureClass::kTextured)); });
}

}  // namespace fpx::fuzz
