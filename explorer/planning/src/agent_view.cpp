#include <Eigen/Geometry>
#include <map>

#include "fpx/explorer/mapping/frontier_cells.hpp"
#include "fpx/explorer/mapping/segment_check.hpp"
#include "fpx/explorer/planning/exploration_planner.hpp"
#include "fpx/explorer/sim/pose_graph.hpp"
#include "fpx/explorer/sim/simulation.hpp"

namespace fpx::explorer {

double AgentView::time_s() const { return sim_->time(); }

geometry::SE3 AgentView::T_W_B() const {
  if (planned_)
    return geometry::SE3(
        Eigen::Quaterniond(Eigen::AngleAxisd(planned_->yaw, Eigen::Vector3d::UnitZ())),
        planned_->position);
  return sim_->estimate();
}

Waypoint AgentView::estimate() const {
  if (planned_) return *planned_;
  const geometry::SE3 T = sim_->estimate();
  return {T.translation, yaw_of(T.rotation_matrix())};
}

const geometry::SE3& AgentView::T_O_B() const { return sim_->odometry().odometry_pose(); }

const VoxelMap& AgentView::map() const { return sim_->map(); }

std::size_t AgentView::map_rebuilds() const { return sim_->map_rebuilds(); }

bool AgentView::request_map_rebuild() { return sim_->request_map_rebuild(); }

const ObstacleMemory& AgentView::obstacles() const { return sim_->obstacles(); }

std::size_t AgentView::tracked_landmarks() const { return sim_->odometry().tracked_landmarks(); }

std::vector<MappedLandmark> AgentView::mapped_landmarks() const {
  // Keyframes are in time order: the newest measurement of an id wins.
  std::map<std::uint32_t, MappedLandmark> by_id;
  for (const Keyframe& kf : sim_->odometry().keyframes())
    for (const LandmarkMeasurement& m : kf.measurements) {
      MappedLandmark& l = by_id[m.landmark_id];
      if (l.keyframes == 0) l.first_keyframe = kf.id;
      l.id = m.landmark_id;
      l.p_W = kf.T_W_B * m.p_B;
      l.last_keyframe = kf.id;
      ++l.keyframes;
    }
  std::vector<MappedLandmark> out;
  out.reserve(by_id.size());
  for (const auto& [id, l] : by_id) out.push_back(l);
  return out;
}

std::size_t AgentView::keyframe_count() const { return sim_->odometry().keyframes().size(); }

SlamSnapshot AgentView::slam_snapshot() const {
  const OdometrySimulator& odometry = sim_->odometry();
  SlamSnapshot s;
  s.keyframe_positions.reserve(odometry.keyframes().size());
  s.keyframe_times.reserve(odometry.keyframes().size());
  for (const Keyframe& kf : odometry.keyframes()) {
    s.keyframe_positions.push_back(kf.T_W_B.translation);
    s.keyframe_times.push_back(kf.time);
  }
  s.edges = odometry.odometry_edges();
  s.edges.insert(s.edges.end(), odometry.loop_edges().begin(), odometry.loop_edges().end());
  s.edges.insert(s.edges.end(), odometry.fix_edges().begin(), odometry.fix_edges().end());
  s.landmarks = mapped_landmarks();
  return s;
}

std::vector<Eigen::Vector3d> AgentView::frontier_cells(double radius_m) const {
  return explorer::frontier_cells(map(), estimate().position, radius_m);
}

bool AgentView::segment_clear(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              double clearance_m) const {
  return segment_keeps_clearance(map(), &obstacles(), a, b, clearance_m);
}

FrontierRoute AgentView::route_to_frontier(const FrontierRouteConfig& config,
                                           const ViewGainConfig& gain) const {
  const VoxelMap& m = map();
  const ViewGainEvaluator evaluator(m, gain);
  const double clearance_m = config.clearance_m;
  return explorer::route_to_frontier(m, evaluator, estimate(), config, &obstacles(),
                                     [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
                                       return segment_keeps_clearance(m, &obstacles(), a, b,
                                                                      clearance_m);
                                     });
}

}  // namespace fpx::explorer
