#include "fpx/explorer/planning/fuel_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fpx/explorer/planning/fuel_tour.hpp"

namespace fpx::explorer {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The share of the clearance an escape step out of a wall's clearance keeps
// (the tree planners' share, there from the obstacle memory only).
constexpr double kEscapeClearanceShare = 0.75;
// Farther than this from the end of the last leg handed out, the agent did not fly it [m].
constexpr double kOffRouteM = 0.5;
// A flight height held above the floor moves once it is this far off [m].
constexpr double kHeightDeadbandM = 0.1;

Eigen::Vector3d at_height(const Eigen::Vector2d& p, double z) { return {p.x(), p.y(), z}; }

double heading(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

// usable_viewpoints of `c` from `agent` over the path grid's distance field.
std::vector<std::size_t> usable_viewpoints(const PathGrid& grid, const DistanceField& field,
                                           const FrontierCluster& c, const Eigen::Vector3d& agent,
                                           double min_distance_m) {
  std::vector<Waypoint> candidates;
  std::vector<bool> reachable;
  for (const FuelViewpoint& v : c.viewpoints) {
    candidates.push_back(v.pose);
    reachable.push_back(std::isfinite(grid.distance(field, v.pose.position.head<2>())));
  }
  return usable_viewpoints(candidates, reachable, agent, min_distance_m);
}

}  // namespace

FuelPlanner::FuelPlanner(const FuelConfig& config, const KinematicsConfig& mav)
    : config_(config), mav_(mav), clusters_(config) {
  config_.validate();
  mav_.validate();
  turns_left_ = config_.fallback_turns;
}

void FuelPlanner::note_position(const Waypoint& agent) {
  if (!flight_z_) flight_z_ = agent.position.z();
  changed_.extend(agent.position.head<2>());
}

void FuelPlanner::think(AgentView& view) { note_position(view.estimate()); }

void FuelPlanner::update_frontier(AgentView& view) {
  // A map built again after a correction may differ anywhere it knows.
  if (view.map_rebuilds() != map_rebuilds_) mark_known_map_changed(view);
  map_rebuilds_ = view.map_rebuilds();
  if (changed_.isEmpty()) return;
  // Scans since the last update reached the map's range from the agent's path.
  const double reach = view.map().config().max_range_m + view.map().config().resolution_m;
  const Eigen::AlignedBox2d region(changed_.min().array() - reach, changed_.max().array() + reach);
  mapped_.extend(region);
  const FrontierUpdateStats s = clusters_.update(view.map(), region, *flight_z_);
  stats_.nodes_added += s.added;
  stats_.gain_evaluations += s.added + s.dropped;
  changed_.setEmpty();
  changed_.extend(view.estimate().position.head<2>());
}

void FuelPlanner::hold_height(AgentView& view, const Waypoint& agent) {
  const std::optional<double> floor = floor_height(view.obstacles(), agent.position);
  if (!floor) return;
  if (!height_above_floor_) height_above_floor_ = *flight_z_ - *floor;  // the start's
  const double wanted = *floor + *height_above_floor_;
  if (std::abs(wanted - *flight_z_) < kHeightDeadbandM) return;
  flight_z_ = wanted;
  mark_known_map_changed(view);  // the frontier slice moved: every cluster is examined again
}

void FuelPlanner::mark_known_map_changed(const AgentView& view) {
  const Eigen::AlignedBox3d known = view.map().known_bounds();
  if (known.isEmpty()) return;
  changed_.extend(known.min().head<2>());
  changed_.extend(known.max().head<2>());
}

void FuelPlanner::finish_target() {
  // The target's view was taken: a cluster that survives it is an artefact
  // of the map from that viewpoint, and its neighbourhood is not grown again.
  if (const FrontierCluster* c = clusters_.find(target_->cluster)) {
    clusters_.add_visited(c->mean);
    for (std::size_t k = 0; k < c->viewpoints.size(); ++k)
      if ((c->viewpoints[k].pose.position - target_->viewpoint.position).norm() < 1e-9) {
        clusters_.remove_viewpoint(target_->cluster, k);
        break;
      }
  }
  target_.reset();
}

Waypoint FuelPlanner::next(AgentView& view, std::optional<double> max_segment_m) {
  const Waypoint agent = view.estimate();
  // Every move is checked here: the executor checks only those it turns to face.
  const Waypoint move = next_move(view, agent, max_segment_m);
  if ((move.position - agent.position).norm() < 1e-9 ||
      segment_clear(view, agent.position, move.position))
    return move;
  ++stats_.backtracks;
  return {agent.position, agent.yaw + std::numbers::pi / 2.0};  // look elsewhere, plan again
}

Waypoint FuelPlanner::next_move(AgentView& view, const Waypoint& agent,
                                std::optional<double> max_segment_m) {
  note_position(agent);
  if (config_.hold_height_above_floor) hold_height(view, agent);
  update_frontier(view);
  // A path braked on the way (or an escape step refused) lost the legs it
  // took: the route goes on only from where its last handed-out leg ends,
  // and a route handed out in full was not flown.
  const bool off_route = handed_out_ && (agent.position - *handed_out_).norm() > kOffRouteM;
  if (off_route) route_.clear();
  if (target_ && !clusters_.find(target_->cluster)) {
    route_.clear();  // the target cluster is gone (seen, or changed): plan again
    target_.reset();
  } else if (route_.empty() && target_ && !target_->route_refused && !off_route) {
    finish_target();  // the route was flown
  }
  if (route_.empty()) {
    const std::optional<Target> refused = target_;
    target_.reset();
    escape_target_.reset();
    if (!plan(view, agent)) return fallback(view, agent);
    // Planned to the same viewpoint again: it keeps its count of refusals.
    if (refused && refused->cluster == target_->cluster &&
        (refused->viewpoint.position - target_->viewpoint.position).norm() < 1e-9)
      target_->refusals = refused->refusals;
  }
  return pop_leg(agent, max_segment_m);
}

Waypoint FuelPlanner::pop_leg(const Waypoint& agent, std::optional<double> max_segment_m) {
  const Waypoint leg = route_.front();
  const double length = (leg.position - agent.position).head<2>().norm();
  if (max_segment_m && length > *max_segment_m) {
    // A shorter step along the leg; the leg itself stays queued.
    const Eigen::Vector3d p =
        agent.position + (*max_segment_m / length) * (leg.position - agent.position);
    return hand_out({p, heading(agent.position, leg.position)});
  }
  route_.pop_front();
  return hand_out(leg);
}

Waypoint FuelPlanner::hand_out(const Waypoint& move) {
  ++stats_.segments;
  handed_out_ = move.position;
  return move;
}

void FuelPlanner::fill_pair_lengths(const PathGrid& grid,
                                    const std::vector<const FrontierCluster*>& nodes,
                                    const std::vector<Waypoint>& views) {
  // Forget the pairs of clusters that are gone.
  std::erase_if(pair_lengths_, [&](const auto& entry) {
    return !clusters_.find(entry.first.first) || !clusters_.find(entry.first.second);
  });
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    std::optional<DistanceField> field;  // from i's viewpoint, once, when a pair needs it
    for (std::size_t j = i + 1; j < nodes.size(); ++j) {
      const bool swap = nodes[i]->id > nodes[j]->id;
      const Eigen::Vector2d pa = views[swap ? j : i].position.head<2>();
      const Eigen::Vector2d pb = views[swap ? i : j].position.head<2>();
      PairLength& cached = pair_lengths_[{std::min(nodes[i]->id, nodes[j]->id),
                                          std::max(nodes[i]->id, nodes[j]->id)}];
      if (cached.length_m > 0.0 && (cached.a - pa).norm() < 1e-9 && (cached.b - pb).norm() < 1e-9)
        continue;
      double length = (pb - pa).norm();
      if (!grid.line_of_sight(pa, pb)) {
        if (!field) field = grid.distances_from(views[i].position.head<2>());
        length = grid.distance(*field, views[j].position.head<2>());
      }
      cached = {pa, pb, std::max(length, 1e-6)};
    }
  }
}

double FuelPlanner::pair_length(const FrontierCluster& a, const FrontierCluster& b) const {
  const auto it = pair_lengths_.find({std::min(a.id, b.id), std::max(a.id, b.id)});
  return it == pair_lengths_.end() ? kInf : it->second.length_m;
}

bool FuelPlanner::plan(AgentView& view, const Waypoint& agent) {
  ++stats_.global_searches;
  const std::vector<FrontierCluster>& all = clusters_.clusters();
  if (all.empty()) return false;
  const double z = *flight_z_;
  // The grid spans all the agent can have mapped: a path to a viewpoint may
  // have to leave the box around the agent and the viewpoints (a maze's detour).
  Eigen::AlignedBox2d bounds = mapped_;
  bounds.extend(agent.position.head<2>());
  for (const FrontierCluster& c : all)
    for (const FuelViewpoint& v : c.viewpoints) bounds.extend(v.pose.position.head<2>());
  bounds = Eigen::AlignedBox2d(bounds.min().array() - config_.grid_margin_m,
                               bounds.max().array() + config_.grid_margin_m);
  const PathGrid grid(view.map(), &view.obstacles(), bounds, z,
                      {config_.clearance_m + config_.path_margin_m, config_.vertical_clearance_m});
  // An agent its map puts inside a wall's clearance starts with a step out.
  std::optional<Eigen::Vector2d> escape;
  Eigen::Vector2d start = agent.position.head<2>();
  if (!grid.passable(start)) {
    escape = grid.nearest_passable(start, 1.0);
    // Checked here: a step this short is flown without the executor's check.
    if (!escape || !view.segment_clear(agent.position, at_height(*escape, z),
                                       kEscapeClearanceShare * config_.clearance_m))
      return false;
    start = *escape;
  }
  const DistanceField field = grid.distances_from(start);
  // The tour's nodes: clusters with a reachable viewpoint.
  std::vector<const FrontierCluster*> nodes;
  std::vector<std::vector<std::size_t>> node_usable;  // usable_viewpoints, best first
  std::vector<Waypoint> node_view;
  std::vector<double> from_agent;
  const auto time = [&](double length, double yaw_a, double yaw_b) {
    return time_lower_bound(length, yaw_a, yaw_b, mav_.v_max, mav_.yaw_rate_max);
  };
  const Eigen::Vector3d direction = view.flight_direction();
  const auto time_from = [&](double length, const Waypoint& to) {
    return time_from_agent(length, agent, to, direction, config_.direction_weight_s_per_rad,
                           mav_.v_max, mav_.yaw_rate_max);
  };
  for (const FrontierCluster& c : all) {
    std::vector<std::size_t> usable =
        usable_viewpoints(grid, field, c, agent.position, config_.min_viewpoint_distance_m);
    if (usable.empty()) continue;
    const Waypoint& v = c.viewpoints[usable.front()].pose;
    nodes.push_back(&c);
    node_usable.push_back(std::move(usable));
    node_view.push_back(v);
    from_agent.push_back(time_from(grid.distance(field, v.position.head<2>()), v));
  }
  if (nodes.empty()) return false;
  fill_pair_lengths(grid, nodes, node_view);
  const std::vector<std::size_t> tour = solve_global_tour(
      from_agent,
      [&](std::size_t i, std::size_t j) {
        // Both are reachable from the agent, so from each other: a missing
        // length (a stale cache entry) is only ever the straight line.
        double length = pair_length(*nodes[i], *nodes[j]);
        if (!std::isfinite(length))
          length = (node_view[i].position - node_view[j].position).head<2>().norm();
        return time(length, node_view[i].yaw, node_view[j].yaw);
      },
      config_.tsp_iterations);
  // Local refinement over the first clusters' usable viewpoints.
  const std::size_t refined =
      std::min(tour.size(), static_cast<std::size_t>(config_.refined_clusters));
  std::vector<std::vector<Waypoint>> layers(refined);
  for (std::size_t k = 0; k < refined; ++k)
    for (const std::size_t v : node_usable[tour[k]])
      layers[k].push_back(nodes[tour[k]]->viewpoints[v].pose);
  const std::optional<Waypoint> then =
      tour.size() > refined ? std::optional(node_view[tour[refined]]) : std::nullopt;
  const std::vector<std::size_t> chosen =
      refine_viewpoints(agent, layers, then, [&](const Waypoint& a, const Waypoint& b) {
        if ((a.position - agent.position).norm() < 1e-9)
          return time_from(grid.distance(field, b.position.head<2>()), b);
        return time(grid.path_length(a.position.head<2>(), b.position.head<2>()), a.yaw, b.yaw);
      });
  const Waypoint goal = layers[0][chosen[0]];
  std::vector<Eigen::Vector2d> cells = grid.path(field, goal.position.head<2>());
  if (cells.empty()) return false;
  cells.back() = goal.position.head<2>();
  std::vector<Waypoint> flight = legs(view, grid, agent, escape, cells, goal.yaw);
  ++stats_.global_routes;
  turns_left_ = config_.fallback_turns;
  target_ = Target{nodes[tour[0]]->id, goal, 0};
  if (escape) escape_target_ = flight.front().position;
  route_.assign(flight.begin(), flight.end());
  return true;
}

std::vector<Waypoint> FuelPlanner::legs(AgentView& view, const PathGrid& grid,
                                        const Waypoint& agent,
                                        const std::optional<Eigen::Vector2d>& escape,
                                        const std::vector<Eigen::Vector2d>& cells,
                                        double goal_yaw) const {
  const double z = grid.z();
  std::vector<Waypoint> out;
  if (escape)
    out.push_back({at_height(*escape, z), heading(agent.position, at_height(*escape, z))});
  std::size_t from = 0;
  while (from + 1 < cells.size()) {
    // Legs start where the agent will be; each is merged while it stays
    // straight on the grid, short enough and clear to the segment check.
    const Eigen::Vector3d previous = out.empty() ? agent.position : out.back().position;
    std::size_t to = from + 1;
    while (to + 1 < cells.size() && (cells[to + 1] - cells[from]).norm() <= config_.max_leg_m &&
           grid.line_of_sight(cells[from], cells[to + 1]) &&
           view.segment_clear(previous, at_height(cells[to + 1], z), config_.clearance_m))
      ++to;
    out.push_back({at_height(cells[to], z), 0.0});
    from = to;
  }
  if (out.empty()) out.push_back({at_height(cells.back(), z), goal_yaw});
  // Each waypoint faces the leg after it; the last one the view.
  for (std::size_t k = 0; k + 1 < out.size(); ++k)
    out[k].yaw = heading(out[k].position, out[k + 1].position);
  out.back().yaw = goal_yaw;
  return out;
}

Waypoint FuelPlanner::fallback(AgentView& view, const Waypoint& agent) {
  if (turns_left_ <= 0) {
    if (config_.rebuild_map_when_stuck) view.request_map_rebuild();  // counted in map_rebuilds
    FrontierRouteConfig rc;
    rc.clearance_m = config_.clearance_m;
    rc.search_radius_m = config_.route_search_radius_m;
    rc.min_gain_m3 = config_.route_min_gain_m3;
    rc.leg_m = config_.route_leg_m;
    const FrontierRoute route = view.route_to_frontier(rc);
    const bool escape_ok = !route.starts_with_escape ||
                           view.segment_clear(agent.position, route.waypoints.front().position,
                                              kEscapeClearanceShare * config_.clearance_m);
    if (!route.waypoints.empty() && escape_ok) {
      ++stats_.global_routes;
      turns_left_ = config_.fallback_turns;
      route_.assign(route.waypoints.begin(), route.waypoints.end());
      if (route.starts_with_escape) escape_target_ = route_.front().position;
      return pop_leg(agent, std::nullopt);
    }
  }
  --turns_left_;
  ++stats_.backtracks;
  return {agent.position, agent.yaw + std::numbers::pi / 2.0};
}

bool FuelPlanner::segment_clear(AgentView& view, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b) {
  // A step out of a wall's clearance: through known free voxels, keeping
  // part of the clearance from the map and from the obstacle memory.
  if (escape_target_ && (b - *escape_target_).norm() < 1e-9) {
    if (view.segment_clear(a, b, kEscapeClearanceShare * config_.clearance_m)) return true;
    route_.clear();  // the route starts where the agent did not get to
    return false;
  }
  if (view.segment_clear(a, b, config_.clearance_m)) return true;
  // A refused leg: plan again; a viewpoint refused twice is removed.
  route_.clear();
  if (target_) target_->route_refused = true;
  if (target_ && ++target_->refusals >= 2) {
    if (const FrontierCluster* c = clusters_.find(target_->cluster))
      for (std::size_t k = 0; k < c->viewpoints.size(); ++k)
        if ((c->viewpoints[k].pose.position - target_->viewpoint.position).norm() < 1e-9) {
          clusters_.remove_viewpoint(target_->cluster, k);
          break;
        }
    target_.reset();
  }
  return false;
}

std::optional<Waypoint> FuelPlanner::next_ahead(AgentView& view) {
  if (!route_.empty()) return std::nullopt;  // the route goes on: its legs follow at rest
  update_frontier(view);
  if (target_ && clusters_.find(target_->cluster)) return std::nullopt;  // not seen yet
  return next(view, std::nullopt);
}

std::vector<Waypoint> FuelPlanner::legs_ahead(AgentView& view, const Waypoint& from,
                                              std::size_t max_legs) {
  std::vector<Waypoint> out;
  Eigen::Vector3d previous = from.position;
  while (!route_.empty() && out.size() < max_legs) {
    const Waypoint leg = route_.front();
    // A refused leg clears the route: it is planned again where the path ends.
    if (!segment_clear(view, previous, leg.position)) break;
    route_.pop_front();
    out.push_back(hand_out(leg));
    previous = leg.position;
  }
  return out;
}

void FuelPlanner::apply_correction(const geometry::SE3& C) {
  // The route and the agent's path are in the estimated frame; the clusters,
  // their viewpoints (the target's too) and the flight height are cells and
  // slices of the map, which a loop closure moves only when the map is built
  // again (update_frontier then looks at all of it).
  explorer::apply_correction(C, route_);
  if (escape_target_) escape_target_ = C * *escape_target_;
  if (handed_out_) handed_out_ = C * *handed_out_;
  if (!changed_.isEmpty()) {
    Eigen::AlignedBox2d moved;
    for (int corner = 0; corner < 4; ++corner) {
      const Eigen::Vector2d p =
          changed_.corner(static_cast<Eigen::AlignedBox2d::CornerType>(corner));
      moved.extend((C * Eigen::Vector3d(p.x(), p.y(), *flight_z_)).head<2>());
    }
    changed_ = moved;
  }
}

}  // namespace fpx::explorer
