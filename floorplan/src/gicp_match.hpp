#pragma once
// PCL's GICP behind a PCL-free interface (PCL headers stay in gicp_match.cpp).

#include <Eigen/Core>
#include <vector>

namespace fpx::floorplan::detail {

struct GicpResult {
  bool converged = false;
  Eigen::Matrix3d T =
      Eigen::Matrix3d::Identity();  ///< planar source-to-target transform (homogeneous)
  double fitness = 0.0;             ///< PCL's fitness score [m^2]
};

/// Aligns two planar clouds with GICP. The points are extruded into two
/// thin layers so that each neighbourhood is a vertical wall patch (GICP's
/// plane model); the 6-DoF result is reduced to x, y, yaw.
GicpResult gicp_align(const std::vector<Eigen::Vector2d>& source,
                      const std::vector<Eigen::Vector2d>& target, double layer_spacing_m,
                      double max_correspondence_m, int max_iterations);

}  // namespace fpx::floorplan::detail
