#include "fpx/explorer/planning/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "fpx/explorer/mapping/segment_check.hpp"
#include "fpx/explorer/planning/frontier_route.hpp"
#include "fpx/explorer/planning/planner_validate.hpp"
#include "fpx/explorer/sim/pose_graph.hpp"
#include "fpx/geometry/portable_random.hpp"

namespace fpx::explorer {

namespace {

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Fixed rules of the planner (not tuned per preset).
constexpr double kSlopeAllowanceM = 0.1;        // height change any edge may have [m]
constexpr double kEscapeClearanceShare = 0.75;  // an escape step keeps this share of the clearance
constexpr double kReverseClearanceShare = 0.5;  // a reversal keeps this share of the clearance
constexpr double kMinEdgeM = 0.2;               // shorter samples add no node [m]
constexpr double kMinCroppedEdgeM = 0.3;        // an edge is halved down to this [m]
constexpr double kLegReachedM = 0.1;            // a global-route leg this near is done [m]
constexpr double kRootMovedM = 0.5;             // a root this far from the agent drops the tree [m]
constexpr double kReverseStepM = 0.5;           // path poses nearer than this are skipped [m]
constexpr double kQuarterTurnRad = 0.5 * std::numbers::pi;  // a back-tracking turn [rad]

}  // namespace

bool uses_uncertainty(const PlannerConfig& config) {
  return config.cost.kind == CostKind::kUncertainty ||
         config.cost.kind == CostKind::kTourUncertainty ||
         config.value.kind == ValueKind::kUncertaintyNormalized;
}

bool reads_reference(const PlannerConfig& config) {
  return config.cost.kind == CostKind::kDrift || config.cost.kind == CostKind::kTourDistance;
}

Planner::Planner(const PlannerConfig& config, std::uint64_t seed,
                 std::shared_ptr<const ReferencePose> reference,
                 std::optional<coverage::TourFollower> tour, const ObstacleMemory* obstacles,
                 const UncertaintyModel* uncertainty)
    : config_(config),
      rng_(seed),
      reference_(std::move(reference)),
      obstacles_(obstacles),
      tour_(std::move(tour)),
      uncertainty_(uncertainty),
      rotations_left_(config.back_tracker.turns),
      tan_max_slope_(std::tan(config.tree.max_slope_rad)) {
  if (reads_reference(config) && !reference_)
    throw std::invalid_argument("planner " + config.name + ": a drift cost needs a reference pose");
  if (has_tour_term() && !tour_)
    throw std::invalid_argument("planner " + config.name +
                                ": a tour cost needs the floor-plan tour");
  if (uses_uncertainty(config) && !uncertainty_)
    throw std::invalid_argument("planner " + config.name +
                                ": an uncertainty cost or value needs the uncertainty model");
  try {
    validate(config);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("planner " + config.name + ": " + e.what());
  }
}

double Planner::edge_cost(const Waypoint& from, const Waypoint& to) const {
  // The time the executor takes (ExploreConfig): flight at v_max plus the
  // turns in place. A move longer than straight_move_max_m turns only while
  // the move lies outside the look-ahead cone, before and after the flight:
  // t = d / v_max + (max(0, |h - yaw_from| - cone) + max(0, |yaw_to - h| - cone)) / yaw_rate,
  // h the heading of the move; a shorter one t = d / v_max + |yaw_to - yaw_from| / yaw_rate.
  // (The sum over-counts a short move, whose yaw turns during the flight; it
  // measured better than the maximum: rcp 94.6 vs 91.9 % of the maze, seeds 1-5.)
  const Eigen::Vector3d d = to.position - from.position;
  double turn = std::abs(wrap(to.yaw - from.yaw));
  double rotation = turn;  // the whole rotation of the move [rad]
  if (d.head<2>().norm() > config_.executor_model.straight_move_max_m) {
    const double h = std::atan2(d.y(), d.x());
    const double cone = config_.executor_model.turn_free_half_angle_rad;
    rotation = std::abs(wrap(h - from.yaw)) + std::abs(wrap(to.yaw - h));
    turn = std::max(0.0, std::abs(wrap(h - from.yaw)) - cone) +
           std::max(0.0, std::abs(wrap(to.yaw - h)) - cone);
  }
  const double t = d.norm() / config_.cost.v_max + turn / config_.cost.yaw_rate_max;
  const double lambda = config_.cost.drift_lambda;
  // Tour costs add the distance to the tour target per node (compute_values);
  // their edges keep a small share of the time so that costs stay positive.
  const double time_share = has_tour_term() ? 0.1 : 1.0;
  if (uses_uncertainty(config_)) {
    // uap: c = (1 - lambda) c_time + lambda du^2 / q, the uncertainty the edge
    // is predicted to add in seconds of well-tracked flight.
    const double q = uncertainty_->reference_variance_per_s(config_.cost.v_max);
    const double du2 = uncertainty_->edge_variance(from.position, to.position, rotation);
    return (1.0 - lambda) * time_share * t + lambda * du2 / q;
  }
  if (config_.cost.kind == CostKind::kTime || !reference_) return t;
  // c = (1 - lambda) c_time + lambda c_pose_err, c_pose_err = |x_est - x_ref| + beta theta^2
  // (eq. 3.4-3.5 of the seed thesis), the agent's error now: its estimate and
  // the reference at the same instant (the last expand() or next()).
  if (!estimate_now_) return (1.0 - lambda) * t;
  const Waypoint ref = reference_->now();
  const double theta = std::abs(wrap(estimate_now_->yaw - ref.yaw));
  const double position = (estimate_now_->position - ref.position).norm();
  const double pose_error = position + config_.cost.drift_beta * theta * theta;
  return (1.0 - lambda) * time_share * t + lambda * pose_error;
}

bool Planner::free_segment(const VoxelMap& map, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) const {
  return segment_keeps_clearance(map, obstacles_, a, b, config_.tree.clearance_m);
}

bool Planner::edge_free(const VoxelMap& map, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) const {
  // No steeper than the camera sees (0.1 m of height change always allowed).
  // Only the tree's edges and shortcuts: the checks of a chosen move keep
  // free_segment, so that an estimate that moved the root a little in height
  // does not drop the tree.
  const Eigen::Vector3d d = b - a;
  return std::abs(d.z()) <= max_rise_m(d) + kSlopeAllowanceM && free_segment(map, a, b);
}

bool Planner::escape_clear(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return !obstacles_ || obstacles_->clear(a, b, kEscapeClearanceShare * config_.tree.clearance_m);
}

void Planner::apply_correction(const geometry::SE3& C) {
  for (PlannerNode& n : nodes_) {
    n.position = C * n.position;
    n.yaw = wrap(n.yaw + yaw_of(C.rotation_matrix()));
  }
  for (Waypoint& w : executed_) {
    w.position = C * w.position;
    w.yaw = wrap(w.yaw + yaw_of(C.rotation_matrix()));
  }
  for (Waypoint& w : route_) {
    w.position = C * w.position;
    w.yaw = wrap(w.yaw + yaw_of(C.rotation_matrix()));
  }
  if (estimate_now_) {
    estimate_now_->position = C * estimate_now_->position;
    estimate_now_->yaw = wrap(estimate_now_->yaw + yaw_of(C.rotation_matrix()));
  }
  // A loop closed: the uncertainty and what is worth a try changed; one while
  // places were being tried counts as their success.
  if (!tried_.empty()) ++stats_.revisit_closures;
  tried_.clear();
}

void Planner::evaluate_gain(const VoxelMap& map, int node) {
  if (!gain_ || gain_map_ != &map) {
    gain_ = std::make_unique<ViewGainEvaluator>(map, config_.gain);
    gain_map_ = &map;
  }
  PlannerNode& n = nodes_[static_cast<std::size_t>(node)];
  const ViewGain g = gain_->evaluate(n.position);
  n.gain = g.gain_m3;
  n.yaw = g.yaw_rad;
  n.gain_valid = true;
  if (config_.value.kind == ValueKind::kUncertaintyNormalized) set_revisit(n, exploration_weight());
  ++stats_.gain_evaluations;
  stats_.voxels_traced += g.visited;
}

void Planner::update_path_sums(int node) {
  // Depth-first from `node`: path_cost and path_gain from the root.
  std::vector<int> stack{node};
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    PlannerNode& n = nodes_[static_cast<std::size_t>(k)];
    if (n.parent >= 0) {
      const PlannerNode& p = nodes_[static_cast<std::size_t>(n.parent)];
      n.path_cost = p.path_cost + n.edge_cost;
      n.path_gain = p.path_gain + node_gain(n);
    } else {
      n.path_cost = 0.0;
      n.path_gain = 0.0;
    }
    for (int c : n.children) stack.push_back(c);
  }
}

double Planner::exploration_weight() const {
  if (!uncertainty_) return 1.0;
  return std::sqrt(uncertainty_->variance_now()) > config_.uncertainty.active_sigma_m
             ? config_.uncertainty.active_exploration_share
             : 1.0;
}

double Planner::revisit_success() const {
  return (static_cast<double>(stats_.revisit_closures) + 1.0) /
         (static_cast<double>(stats_.revisit_moves) + 2.0);
}

double Planner::node_gain(const PlannerNode& n) const {
  if (config_.value.kind != ValueKind::kUncertaintyNormalized) return n.gain;
  return exploration_weight() * n.gain + n.revisit_m3;
}

void Planner::set_revisit(PlannerNode& n, double exploration_weight) const {
  const Revisit r = uncertainty_->revisit(n.position, tried_);
  n.revisit_m3 = config_.uncertainty.revisit_weight_m2 * revisit_success() * r.removed_m;
  if (n.revisit_m3 > exploration_weight * n.gain) n.yaw = r.yaw_rad;  // face the old landmarks
}

void Planner::refresh_revisits() {
  if (config_.value.kind != ValueKind::kUncertaintyNormalized || nodes_.empty()) return;
  const double w = exploration_weight();
  for (std::size_t k = 1; k < nodes_.size(); ++k) set_revisit(nodes_[k], w);
  update_path_sums(0);
}

void Planner::set_tree(std::vector<PlannerNode> nodes) {
  nodes_ = std::move(nodes);
  if (!nodes_.empty()) update_path_sums(0);
}

void Planner::reset_root(const Waypoint& agent) {
  nodes_.clear();
  PlannerNode root;
  root.position = agent.position;
  root.yaw = agent.yaw;
  nodes_.push_back(root);
}

void Planner::expand(const VoxelMap& map, const Waypoint& agent, int expansions) {
  estimate_now_ = agent;
  if (nodes_.empty()) reset_root(agent);
  const double r = config_.tree.sampling_radius_m;
  for (int e = 0; e < expansions; ++e) {
    if (static_cast<int>(nodes_.size()) >= config_.tree.max_nodes) break;
    ++stats_.expansions;
    // Semilocal sample: uniform in a box of half-width r around the agent.
    // One draw per statement (argument order is unspecified); z, y, x as GCC drew them.
    const double u_z = geometry::uniform01(rng_);
    const double u_y = geometry::uniform01(rng_);
    const double u_x = geometry::uniform01(rng_);
    const Eigen::Vector3d sample(
        agent.position.x() + r * (2.0 * u_x - 1.0), agent.position.y() + r * (2.0 * u_y - 1.0),
        config_.tree.min_height_m + (config_.tree.max_height_m - config_.tree.min_height_m) * u_z);
    // Nearest node, then step at most extension_range towards the sample.
    int nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < nodes_.size(); ++k) {
      const double d = (nodes_[k].position - sample).squaredNorm();
      if (d < best) {
        best = d;
        nearest = static_cast<int>(k);
      }
    }
    const Eigen::Vector3d from = nodes_[static_cast<std::size_t>(nearest)].position;
    Eigen::Vector3d to = sample;
    // No steeper than max_slope: |dz| <= tan(max_slope) |dxy|.
    const double dz_max = max_rise_m(to - from);
    to.z() = from.z() + std::clamp(to.z() - from.z(), -dz_max, dz_max);
    const double length = (to - from).norm();
    if (length < kMinEdgeM) continue;
    if (length > config_.tree.extension_range_m)
      to = from + config_.tree.extension_range_m / length * (to - from);
    // Crop to what is free, halving down to 0.3 m.
    bool ok = edge_free(map, from, to);
    while (!ok && (to - from).norm() > 2.0 * kMinCroppedEdgeM) {
      to = from + 0.5 * (to - from);
      ok = edge_free(map, from, to);
    }
    if (!ok) continue;

    PlannerNode n;
    n.position = to;
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back(n);
    evaluate_gain(map, id);
    // Parent: the nearest (RRT) or the cheapest among the neighbours (RRT*).
    auto edge = [&](int a, int b) {
      const PlannerNode& p = nodes_[static_cast<std::size_t>(a)];
      const PlannerNode& q = nodes_[static_cast<std::size_t>(b)];
      return edge_cost({p.position, p.yaw}, {q.position, q.yaw});
    };
    int parent = nearest;
    std::vector<int> near;
    if (config_.tree.kind == TreeKind::kRrtStar) {
      std::vector<std::pair<double, int>> by_distance;
      for (int k = 0; k < id; ++k) {
        const double d = (nodes_[static_cast<std::size_t>(k)].position - to).norm();
        if (d <= config_.tree.rewire_range_m) by_distance.push_back({d, k});
      }
      std::sort(by_distance.begin(), by_distance.end());
      if (static_cast<int>(by_distance.size()) > config_.tree.rewire_neighbours)
        by_distance.resize(static_cast<std::size_t>(config_.tree.rewire_neighbours));
      double best_cost = nodes_[static_cast<std::size_t>(nearest)].path_cost + edge(nearest, id);
      for (const auto& [d, k] : by_distance) {
        near.push_back(k);
        if (k == nearest) continue;
        const double c = nodes_[static_cast<std::size_t>(k)].path_cost + edge(k, id);
        if (c < best_cost && edge_free(map, nodes_[static_cast<std::size_t>(k)].position, to)) {
          best_cost = c;
          parent = k;
        }
      }
    }
    PlannerNode& added = nodes_[static_cast<std::size_t>(id)];
    added.parent = parent;
    added.edge_cost = edge(parent, id);
    nodes_[static_cast<std::size_t>(parent)].children.push_back(id);
    update_path_sums(id);
    ++stats_.nodes_added;
    // Rewire: neighbours that get cheaper through the new node take it as parent.
    for (int k : near) {
      if (k == parent || k == 0) continue;
      PlannerNode& q = nodes_[static_cast<std::size_t>(k)];
      const double via = nodes_[static_cast<std::size_t>(id)].path_cost + edge(id, k);
      if (via + 1e-12 >= q.path_cost) continue;
      if (!edge_free(map, to, q.position)) continue;
      // No cycles: the new node must not descend from q.
      bool descendant = false;
      for (int a = id; a >= 0; a = nodes_[static_cast<std::size_t>(a)].parent)
        if (a == k) descendant = true;
      if (descendant) continue;
      auto& siblings = nodes_[static_cast<std::size_t>(q.parent)].children;
      siblings.erase(std::remove(siblings.begin(), siblings.end(), k), siblings.end());
      q.parent = id;
      q.edge_cost = edge(id, k);
      nodes_[static_cast<std::size_t>(id)].children.push_back(k);
      update_path_sums(k);
      ++stats_.rewirings;
    }
  }
}

void Planner::compute_values() {
  const std::size_t n = nodes_.size();
  for (std::size_t k = 0; k < n; ++k) {
    PlannerNode& q = nodes_[k];
    double cost = q.path_cost;
    if (has_tour_term() && tour_ && !tour_->done())
      cost += (1.0 - config_.cost.drift_lambda) * tour_->distance_to_target(q.position.head<2>()) /
              config_.cost.v_max;
    switch (config_.value.kind) {
      case ValueKind::kGlobalNormalized:
      case ValueKind::kUncertaintyNormalized:
        q.value = k > 0 && cost > 0.0 ? q.path_gain / cost : 0.0;
        break;
      case ValueKind::kLinear:
        q.value = q.gain - config_.value.cost_weight * cost;
        break;
      case ValueKind::kExponentialDiscount:
        q.value = q.gain * std::exp(-config_.value.discount_lambda * cost);
        break;
      case ValueKind::kNearestFrontier:
        q.value = q.gain >= config_.value.min_gain_m3 ? 1.0 / (1.0 + cost) : 0.0;
        break;
    }
  }
  if (subtree_valued()) {
    // A node's value is the best normalized gain in its subtree: children
    // always have larger indices than... not after rewiring, so iterate to a
    // fixed point from the leaves (post-order by explicit traversal).
    std::vector<int> order;
    std::vector<int> stack{0};
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      order.push_back(k);
      for (int c : nodes_[static_cast<std::size_t>(k)].children) stack.push_back(c);
    }
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      PlannerNode& q = nodes_[static_cast<std::size_t>(*it)];
      for (int c : q.children)
        q.value = std::max(q.value, nodes_[static_cast<std::size_t>(c)].value);
    }
  }
}

int Planner::best_child() const {
  if (nodes_.empty() || nodes_[0].children.empty()) return -1;
  if (subtree_valued()) {
    // Subsequent best: the root child with the best subtree value.
    int best = -1;
    double value = -std::numeric_limits<double>::infinity();
    for (int c : nodes_[0].children)
      if (nodes_[static_cast<std::size_t>(c)].value > value) {
        value = nodes_[static_cast<std::size_t>(c)].value;
        best = c;
      }
    return best;
  }
  // Best node anywhere, then the root child on its branch.
  int target = -1;
  double value = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < nodes_.size(); ++k)
    if (nodes_[k].value > value) {
      value = nodes_[k].value;
      target = static_cast<int>(k);
    }
  if (target < 0) return -1;
  while (nodes_[static_cast<std::size_t>(target)].parent != 0)
    target = nodes_[static_cast<std::size_t>(target)].parent;
  return target;
}

void Planner::reroot(int new_root) {
  // Keep the subtree of new_root, renumbered with new_root as 0 (RRT*: the
  // rest of the tree is dropped; its views are behind the agent).
  std::vector<int> old_to_new(nodes_.size(), -1);
  std::vector<PlannerNode> kept;
  std::vector<int> stack{new_root};
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    old_to_new[static_cast<std::size_t>(k)] = static_cast<int>(kept.size());
    kept.push_back(nodes_[static_cast<std::size_t>(k)]);
    const auto& children = nodes_[static_cast<std::size_t>(k)].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  for (PlannerNode& q : kept) {
    q.parent = q.parent >= 0 ? old_to_new[static_cast<std::size_t>(q.parent)] : -1;
    for (int& c : q.children) c = old_to_new[static_cast<std::size_t>(c)];
  }
  kept[0].parent = -1;
  kept[0].edge_cost = 0.0;
  nodes_ = std::move(kept);
  update_path_sums(0);
}

Waypoint Planner::route_leg(const Waypoint& leg) {
  if (route_.empty()) reset_root(leg);  // the last leg: a fresh tree at the goal
  return leg;
}

Waypoint Planner::next(const VoxelMap& map, const Waypoint& agent,
                       std::optional<double> max_segment_m) {
  escape_target_.reset();
  estimate_now_ = agent;
  executed_.push_back(agent);
  // On a global route: its next leg, while the map and the obstacle memory
  // still let it through.
  while (!route_.empty()) {
    const Waypoint leg = route_.back();
    route_.pop_back();
    if ((leg.position - agent.position).norm() < kLegReachedM) continue;
    if (!free_segment(map, agent.position, leg.position)) {
      route_.clear();
      break;
    }
    return route_leg(leg);
  }
  if (tour_) tour_->update(agent.position.head<2>());  // tour follower: reached / re-target
  // A tree rooted where the agent no longer is (the estimate moved, or a
  // move ended off its target) starts afresh. A move that leaves no tree
  // roots a fresh one at its target, so the expansions during the flight
  // grow it where they will be used (rooted at the first pose of the flight
  // instead, it was dropped on arrival, and the agent turned in place to
  // grow another: rh-nbvp once per segment, a reversal at every step).
  if (!nodes_.empty() && (nodes_[0].position - agent.position).norm() > kRootMovedM) nodes_.clear();
  if (nodes_.empty()) reset_root(agent);
  nodes_[0].position = agent.position;  // the agent is where its estimate says
  nodes_[0].yaw = agent.yaw;
  // Updater: gains near the agent changed with the last scans; costs of the
  // root's edges with the root's move.
  for (std::size_t k = 1; k < nodes_.size(); ++k)
    if ((nodes_[k].position - agent.position).norm() <= config_.tree.update_radius_m)
      evaluate_gain(map, static_cast<int>(k));
  refresh_revisits();  // u_now moved: every node's revisit value
  for (int c : nodes_[0].children) {
    PlannerNode& q = nodes_[static_cast<std::size_t>(c)];
    q.edge_cost = edge_cost(agent, {q.position, q.yaw});
  }
  update_path_sums(0);
  compute_values();
  const int child = best_child();
  const bool worth = child >= 0 && nodes_[static_cast<std::size_t>(child)].value > 0.0 && [&] {
    double best_gain = 0.0;
    for (const auto& q : nodes_) best_gain = std::max(best_gain, node_gain(q));
    return best_gain >= config_.value.tree_min_gain_m3;
  }();
  if (!worth ||
      !free_segment(map, agent.position, nodes_[static_cast<std::size_t>(child)].position))
    return back_track(map, agent);
  rotations_left_ = config_.back_tracker.turns;
  ++stats_.segments;
  if (config_.tree.kind != TreeKind::kRrtStar) {
    const PlannerNode target = nodes_[static_cast<std::size_t>(child)];
    reset_root({target.position, target.yaw});  // RH-NBVP rebuilds from the next pose
    return {target.position, target.yaw};
  }
  // Shortcut (RRT*): fly straight to the deepest node of the chosen branch
  // that is within max_segment_m and reachable in a straight free line, and
  // keep its subtree; the rest-to-rest profile makes one long segment much
  // faster than several short ones.
  const int step = shortcut(map, agent, child, max_segment_m.value_or(config_.tree.max_segment_m));
  const PlannerNode target = nodes_[static_cast<std::size_t>(step)];
  // uap: a move for a closure is tried once until a loop closes.
  if (target.revisit_m3 > exploration_weight() * target.gain) {
    tried_.push_back(target.position.head<2>());
    ++stats_.revisit_moves;
  }
  reroot(step);
  return {target.position, target.yaw};
}

int Planner::shortcut(const VoxelMap& map, const Waypoint& agent, int child,
                      double max_segment_m) const {
  // The branch from `child` to the best node: global normalized values are
  // subtree maxima, so follow the children that carry the same value; other
  // value computers: the best node anywhere, if it descends from `child`.
  std::vector<int> branch{child};
  if (subtree_valued()) {
    for (;;) {
      const PlannerNode& n = nodes_[static_cast<std::size_t>(branch.back())];
      const auto it = std::find_if(n.children.begin(), n.children.end(), [&](int c) {
        return nodes_[static_cast<std::size_t>(c)].value == n.value;
      });
      if (it == n.children.end()) break;
      branch.push_back(*it);
    }
  } else {
    int best = -1;
    double value = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < nodes_.size(); ++k)
      if (nodes_[k].value > value) {
        value = nodes_[k].value;
        best = static_cast<int>(k);
      }
    std::vector<int> up;
    for (int k = best; k > 0; k = nodes_[static_cast<std::size_t>(k)].parent) up.push_back(k);
    if (!up.empty() && up.back() == child) branch.assign(up.rbegin(), up.rend());
  }
  for (auto it = branch.rbegin(); it != branch.rend(); ++it) {
    const Eigen::Vector3d& p = nodes_[static_cast<std::size_t>(*it)].position;
    if (*it == child) return child;
    if ((p - agent.position).norm() <= max_segment_m && edge_free(map, agent.position, p))
      return *it;
  }
  return child;
}

Waypoint Planner::back_track(const VoxelMap& map, const Waypoint& agent) {
  // Turn in place (new views); then the global step to the nearest view that
  // still sees unknown space; with none, reverse along the flown path.
  ++stats_.backtracks;
  nodes_.clear();
  if (rotations_left_ > 0) {
    --rotations_left_;
    return {agent.position, wrap(agent.yaw + kQuarterTurnRad)};
  }
  if (!gain_ || gain_map_ != &map) {
    gain_ = std::make_unique<ViewGainEvaluator>(map, config_.gain);
    gain_map_ = &map;
  }
  executed_.pop_back();  // the current pose
  if (config_.back_tracker.global_frontier) {
    FrontierRouteConfig rc;
    rc.clearance_m = config_.tree.clearance_m;
    rc.search_radius_m = config_.back_tracker.global_search_radius_m;
    rc.min_gain_m3 = config_.value.min_gain_m3;
    rc.leg_m = config_.tree.extension_range_m;
    FrontierRoute route =
        route_to_frontier(map, *gain_, agent, rc, obstacles_,
                          [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
                            return free_segment(map, a, b);
                          });
    ++stats_.global_searches;
    stats_.gain_evaluations += route.gains_evaluated;
    // An agent its own map puts within the clearance of something (drift
    // moved a wall into it) can only leave by the escape step; it is checked
    // against what the camera saw lately, with three quarters of the clearance.
    const auto first_leg_ok = [&] {
      const Eigen::Vector3d& first = route.waypoints.front().position;
      if (free_segment(map, agent.position, first)) return true;
      if (!route.starts_with_escape || !escape_clear(agent.position, first)) return false;
      escape_target_ = first;
      return true;
    };
    if (!route.waypoints.empty() && first_leg_ok()) {
      ++stats_.global_routes;
      rotations_left_ = config_.back_tracker.turns;
      route_.assign(route.waypoints.rbegin(), route.waypoints.rend());
      const Waypoint leg = route_.back();
      route_.pop_back();
      return route_leg(leg);
    }
  }
  // Back along the own path, skipping poses closer than 0.5 m; one the
  // obstacle memory says cannot be reached straight (the path was recorded
  // with an estimate that has drifted since) is dropped after a turn.
  while (!executed_.empty() && (executed_.back().position - agent.position).norm() < kReverseStepM)
    executed_.pop_back();
  if (executed_.empty()) {
    rotations_left_ = config_.back_tracker.turns;
    return {agent.position, wrap(agent.yaw + kQuarterTurnRad)};
  }
  const Waypoint back = executed_.back();
  executed_.pop_back();
  if (obstacles_ && !obstacles_->clear(agent.position, back.position,
                                       kReverseClearanceShare * config_.tree.clearance_m))
    return {agent.position, wrap(agent.yaw + kQuarterTurnRad)};
  if ((back.position - agent.position).norm() > config_.tree.extension_range_m + kReverseStepM) {
    // Poses were dropped on the way: the rest of the path is not one straight
    // step away any more.
    executed_.clear();
    return {agent.position, wrap(agent.yaw + kQuarterTurnRad)};
  }
  reset_root(back);
  return back;
}

}  // namespace fpx::explorer
