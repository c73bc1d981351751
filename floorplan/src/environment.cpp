#include "fpx/floorplan/environment.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>

#include "environment_fields.hpp"
#include "fpx/floorplan/assets.hpp"
#include "fpx/floorplan/ros_map.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {

using geometry::InputError;

bool is_environment_yaml(const std::string& yaml_path) {
  try {
    const YAML::Node doc = YAML::LoadFile(yaml_path);
    return doc.IsMap() && doc["plan"] && !doc["image"];
  } catch (const YAML::Exception&) {
    return false;  // the map_server reader reports the syntax error
  }
}

std::optional<std::string> builtin_environment_path(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name.find('.') != std::string::npos)
    return std::nullopt;
  const auto path = assets_dir() / "environments" / (name + ".yaml");
  if (!geometry::is_file(path)) return std::nullopt;
  return path.string();
}

namespace {

Environment environment_from(const YAML::Node& doc, const std::string& yaml_path) {
  const Fields f{yaml_path};
  if (!doc.IsMap()) throw InputError(yaml_path, "an environment YAML must be a mapping");
  f.only(doc,
         {"name", "plan", "wall_height_m", "wall_texture", "floor_texture", "ceiling_texture",
          "obstacle_texture", "texture_zones", "obstacles", "start", "flight_bounds", "world"},
         "");
  Environment env;
  env.name = doc["name"] ? doc["name"].as<std::string>()
                         : std::filesystem::path(yaml_path).stem().string();
  if (!doc["plan"]) throw InputError(yaml_path, "missing required key 'plan'");
  env.plan_path = resolve_image_path(yaml_path, doc["plan"].as<std::string>());
  if (doc["wall_height_m"])
    env.world.wall_height_m = f.number(doc["wall_height_m"], "wall_height_m");
  if (env.world.wall_height_m <= 0) throw InputError(yaml_path, "'wall_height_m' must be positive");
  if (doc["wall_texture"]) env.world.wall_texture = f.texture(doc["wall_texture"], "wall_texture");
  if (doc["floor_texture"])
    env.world.floor_texture = f.texture(doc["floor_texture"], "floor_texture");
  if (doc["ceiling_texture"])
    env.world.ceiling_texture = f.texture(doc["ceiling_texture"], "ceiling_texture");
  if (doc["obstacle_texture"])
    env.world.obstacle_texture = f.texture(doc["obstacle_texture"], "obstacle_texture");
  for (const auto& zone : doc["texture_zones"]) {
    f.only(zone, {"min", "max", "texture"}, "texture_zones: ");
    env.world.texture_zones.push_back(
        {f.box(zone, "texture_zones"), f.texture(zone["texture"], "texture")});
  }
  for (const auto& o : doc["obstacles"]) {
    f.only(o, {"min", "max", "height_m", "label"}, "obstacles: ");
    const Eigen::AlignedBox2d b = f.box(o, "obstacles");
    ObstacleFootprint obstacle;
    obstacle.footprint.points = {
        b.corner(Eigen::AlignedBox2d::BottomLeft), b.corner(Eigen::AlignedBox2d::BottomRight),
        b.corner(Eigen::AlignedBox2d::TopRight), b.corner(Eigen::AlignedBox2d::TopLeft)};
    if (!o["height_m"]) throw InputError(yaml_path, "obstacles: missing 'height_m'");
    obstacle.height_m = f.number(o["height_m"], "height_m");
    if (obstacle.height_m <= 0)
      throw InputError(yaml_path, "obstacles: 'height_m' must be positive");
    obstacle.label = o["label"] ? o["label"].as<std::string>() : "obstacle";
    env.obstacles.push_back(obstacle);
  }
  if (const YAML::Node s = doc["start"]) {
    f.only(s, {"position", "yaw_deg"}, "start: ");
    StartPose start;
    start.position = f.xyz(s["position"], "start.position");
    if (s["yaw_deg"]) start.yaw_rad = f.number(s["yaw_deg"], "start.yaw_deg") * M_PI / 180.0;
    env.start = start;
  }
  if (const YAML::Node b = doc["flight_bounds"]) {
    f.only(b, {"min", "max"}, "flight_bounds: ");
    const Eigen::Vector3d lo = f.xyz(b["min"], "flight_bounds.min"),
                          hi = f.xyz(b["max"], "flight_bounds.max");
    if ((hi.array() <= lo.array()).any())
      throw InputError(yaml_path, "flight_bounds: max must exceed min");
    env.flight_bounds = Eigen::AlignedBox3d(lo, hi);
  }
  if (const YAML::Node w = doc["world"]) env.true_world = read_world_section(w, f);
  env.yaml_path = yaml_path;
  return env;
}

}  // namespace

Environment read_environment(const std::string& yaml_path) {
  const YAML::Node doc = load_yaml_file(yaml_path);
  try {
    return environment_from(doc, yaml_path);
  } catch (const YAML::Exception& e) {  // a value of the wrong type (a list for a name, ...)
    throw InputError(yaml_path, e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
}

Eigen::AlignedBox3d flight_bounds(const Environment& environment, const Plan& plan) {
  if (environment.flight_bounds) return *environment.flight_bounds;
  const Eigen::AlignedBox2d b = geometry::bounding_box(plan.free);
  const double margin = 0.3;  // keep off the floor and the ceiling [m]
  return {Eigen::Vector3d(b.min().x(), b.min().y(), margin),
          Eigen::Vector3d(b.max().x(), b.max().y(), environment.world.wall_height_m - margin)};
}

namespace {

// Distance from p to the nearest boundary segment of the region [m].
double clearance(const std::vector<geometry::Segment2>& walls, const geometry::Point2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : walls) {
    const geometry::Point2 d = w.b - w.a;
    const double l2 = d.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((p - w.a).dot(d) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, (w.a + t * d - p).norm());
  }
  return best;
}

}  // namespace

StartPose start_pose(const Environment& environment, const Plan& plan) {
  if (environment.start) return *environment.start;
  StartPose start;
  if (plan.start) {
    start.position = {plan.start->x(), plan.start->y(), 1.0};
    return start;
  }
  // No start given: the free region's centroid when it is inside with 0.6 m
  // to spare, else the point of a 0.25 m lattice with the most clearance
  // (ties: the one nearest the centroid).
  const auto walls = geometry::boundary_segments(plan.free);
  const Eigen::AlignedBox2d box = geometry::bounding_box(plan.free);
  const geometry::Point2 centre = box.center();
  geometry::Point2 best = centre;
  if (!(geometry::contains(plan.free, centre) && clearance(walls, centre) >= 0.6)) {
    double best_clearance = -1.0, best_distance = 0.0;
    for (double y = box.min().y() + 0.125; y < box.max().y(); y += 0.25)
      for (double x = box.min().x() + 0.125; x < box.max().x(); x += 0.25) {
        const geometry::Point2 p(x, y);
        if (!geometry::contains(plan.free, p)) continue;
        const double c = clearance(walls, p), d = (p - centre).norm();
        if (c > best_clearance + 1e-9 ||
            (std::abs(c - best_clearance) <= 1e-9 && d < best_distance)) {
          best_clearance = c;
          best_distance = d;
          best = p;
        }
      }
  }
  start.position = {best.x(), best.y(), 1.0};
  return start;
}

}  // namespace fpx::floorplan
