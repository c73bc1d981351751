#pragma once
// Typed reads of environment YAML fields; every failure is an InputError
// naming the file and the key.

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <set>
#include <string>

#include "fpx/floorplan/environment.hpp"

namespace fpx::floorplan {

/// The YAML document of a file; malformed YAML is an InputError naming the file and line.
YAML::Node load_yaml_file(const std::string& path);

struct Fields {
  const std::string& file;

  void only(const YAML::Node& node, const std::set<std::string>& valid,
            const std::string& where) const;
  double number(const YAML::Node& node, const std::string& key) const;
  Eigen::Vector2d xy(const YAML::Node& node, const std::string& key) const;
  Eigen::Vector3d xyz(const YAML::Node& node, const std::string& key) const;
  geometry::TextureClass texture(const YAML::Node& node, const std::string& key) const;
  Eigen::AlignedBox2d box(const YAML::Node& node, const std::string& key) const;
};

/// The `world:` section of an environment YAML; paths resolved against `file`.
WorldSource read_world_section(const YAML::Node& node, const Fields& fields);

}  // namespace fpx::floorplan
