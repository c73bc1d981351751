#pragma once
// The fuzz targets, one per reader (fuzz/<name>_fuzz.cpp): each is fed one
// arbitrary input, returns when the reader succeeded with a usable result or
// threw geometry::InputError, and lets anything else escape.

#include <string_view>

#include "fuzz_target.hpp"

namespace fpx::fuzz {

void run_ros_map(std::string_view input);
void run_image(std::string_view input);
void run_houseexpo(std::string_view input);
void run_dxf(std::string_view input);
void run_geojson(std::string_view input);
void run_plan_json(std::string_view input);
void run_environment(std::string_view input);
void run_planner_preset(std::string_view input);
void run_fidelity(std::string_view input);
void run_mesh_ply(std::string_view input);
void run_mesh_obj(std::string_view input);
void run_tum(std::string_view input);
void run_kitti(std::string_view input);
void run_euroc(std::string_view input);
void run_tsplib(std::string_view input);
void run_tsplib_tour(std::string_view input);
void run_sweep_manifest(std::string_view input);

}  // namespace fpx::fuzz
