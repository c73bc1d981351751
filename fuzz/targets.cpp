#include "targets.hpp"

namespace fpx::fuzz {

std::span<const Target> targets() {
  static constexpr Target kTargets[] = {
      {"ros_map", &run_ros_map},
      {"image", &run_image},
      {"houseexpo", &run_houseexpo},
      {"dxf", &run_dxf},
      {"geojson", &run_geojson},
      {"plan_json", &run_plan_json},
      {"environment", &run_environment},
      {"planner_preset", &run_planner_preset},
      {"fidelity", &run_fidelity},
      {"mesh_ply", &run_mesh_ply},
      {"mesh_obj", &run_mesh_obj},
      {"tum", &run_tum},
      {"kitti", &run_kitti},
      {"euroc", &run_euroc},
      {"tsplib", &run_tsplib},
      {"tsplib_tour", &run_tsplib_tour},
      {"sweep_manifest", &run_sweep_manifest},
  };
  return kTargets;
}

}  // namespace fpx::fuzz
