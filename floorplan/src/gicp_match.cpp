#include "gicp_match.hpp"

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>

#include <cmath>

#include "single_thread_kdtree.hpp"

namespace fpx::floorplan::detail {

namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr layered(const std::vector<Eigen::Vector2d>& points, double dz) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(2 * points.size());
  for (const double z : {-0.5 * dz, 0.5 * dz})
    for (const auto& p : points)
      cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                     static_cast<float>(z)));
  return cloud;
}

// PCL reports "not enough correspondences" and the like with PCL_ERROR on stderr;
// fpx reports its own outcome (GicpResult::converged), so PCL stays quiet meanwhile.
class QuietPcl {
 public:
  QuietPcl() : saved_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(saved_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL saved_;
};

}  // namespace

GicpResult gicp_align(const std::vector<Eigen::Vector2d>& source,
                      const std::vector<Eigen::Vector2d>& target, double layer_spacing_m,
                      double max_correspondence_m, int max_iterations) {
  // Centre both clouds on the source centroid: float coordinates of a large
  // building lose millimetres otherwise.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : source) centre += p;
  centre /= static_cast<double>(source.size());
  std::vector<Eigen::Vector2d> s = source, t = target;
  for (auto& p : s) p -= centre;
  for (auto& p : t) p -= centre;

  const QuietPcl quiet;
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
  gicp.setSearchMethodTarget(std::make_shared<SingleThreadKdTree>());
  gicp.setSearchMethodSource(std::make_shared<SingleThreadKdTree>());
  gicp.setInputSource(layered(s, layer_spacing_m));
  gicp.setInputTarget(layered(t, layer_spacing_m));
  gicp.setMaxCorrespondenceDistance(max_correspondence_m);
  gicp.setCorrespondenceRandomness(10);
  // One iteration per align() call (the covariances and the target tree are
  // kept between calls): PCL's optimizer can return NaN (no correspondences
  // left in reach), and its next correspondence search would abort on it;
  // stepping lets us stop at the last finite transform instead.
  gicp.setMaximumIterations(1);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  Eigen::Matrix4f guess = Eigen::Matrix4f::Identity();
  GicpResult out;
  for (int k = 0; k < max_iterations; ++k) {
    gicp.align(aligned, guess);
    const Eigen::Matrix4f next = gicp.getFinalTransformation();
    if (!next.allFinite()) {
      out.converged = false;
      return out;
    }
    const float step = (next - guess).cwiseAbs().maxCoeff();
    guess = next;
    out.converged = true;
    if (step < 1e-6f) break;
  }
  out.fitness = gicp.getFitnessScore();
  const Eigen::Matrix4d M = guess.cast<double>();
  // Planar part: yaw from the rotation's x axis, x and y of the translation;
  // then undo the centring: p_t = R (p_s - c) + t + c.
  const double yaw = std::atan2(M(1, 0), M(0, 0));
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  const Eigen::Vector2d t2 = M.block<2, 1>(0, 3) + centre - R * centre;
  out.T.block<2, 2>(0, 0) = R;
  out.T.block<2, 1>(0, 2) = t2;
  return out;
}

}  // namespace fpx::floorplan::detail
