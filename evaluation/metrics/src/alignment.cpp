#include "fpx/evaluation/metrics/alignment.hpp"

#include <stdexcept>
#include <string>

#include "fpx/geometry/umeyama.hpp"

namespace fpx::evaluation {

Alignment parse_alignment(std::string_view name) {
  if (name == "none") return Alignment::none;
  if (name == "se3") return Alignment::se3;
  if (name == "sim3") return Alignment::sim3;
  if (name == "posyaw") return Alignment::posyaw;
  throw std::invalid_argument("unknown alignment '" + std::string(name) +
                              "' (expected none, se3, sim3 or posyaw)");
}

const char* to_string(Alignment alignment) {
  switch (alignment) {
    case Alignment::none:
      return "none";
    case Alignment::se3:
      return "se3";
    case Alignment::sim3:
      return "sim3";
    case Alignment::posyaw:
      return "posyaw";
  }
  return "?";
}

geometry::Sim3 estimate_alignment(const geometry::Trajectory& gt, const geometry::Trajectory& est,
                                  Alignment alignment) {
  if (gt.size() != est.size())
    throw std::invalid_argument("alignment needs associated trajectories of equal length");
  return estimate_alignment(est.positions(), gt.positions(), alignment);
}

geometry::Sim3 estimate_alignment(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target,
                                  Alignment alignment) {
  switch (alignment) {
    case Alignment::none:
      return geometry::Sim3::identity();
    case Alignment::se3:
      return geometry::umeyama_alignment(source, target, false);
    case Alignment::sim3:
      return geometry::umeyama_alignment(source, target, true);
    case Alignment::posyaw:
      return geometry::position_yaw_alignment(source, target);
  }
  return geometry::Sim3::identity();
}

geometry::Trajectory transform(const geometry::Trajectory& trajectory, const geometry::Sim3& s) {
  geometry::Trajectory out;
  out.stamps = trajectory.stamps;
  out.poses.reserve(trajectory.size());
  for (const auto& pose : trajectory.poses) out.poses.push_back(s * pose);
  return out;
}

}  // namespace fpx::evaluation
