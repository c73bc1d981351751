#pragma once
// A planner written in Python behind explore()'s planner interface. The
// Python side gets an fpx.AgentView: the agent's estimate, its own OctoMap,
// frontier cells, mapped landmarks and the time, valid during the call only
// (nothing of the true world is reachable from it).
//
// The planner is a callable `planner(view) -> waypoint(s)` or an object with
// `next(view)` and optionally `think(view)` (once per simulated second),
// `segment_clear(view, a, b)` (the executor's check after looking along a
// move), `apply_correction(C)` (a loop closure moved the estimate: 4 x 4) and
// `next_ahead(view)` (continuous flight: the next move from the end of the
// path in flight, view.position being that end; None: stop there first).
// A waypoint is (x, y, z, yaw) in the agent's frame [m, rad], or (x, y, z)
// facing the move; a list of them is flown in order; None hovers a tick.

#include <deque>
#include <optional>

#include "bindings.hpp"
#include "fpx/explorer/planning/exploration_planner.hpp"

namespace fpx::python {

/// What Python holds during a planner call; detached afterwards.
struct ViewHandle {
  explorer::AgentView* view = nullptr;
  std::optional<double> max_segment_m;  ///< the executor's limit for this move [m]
  explorer::AgentView& get() const;     ///< throws RuntimeError once detached
};

class PythonPlanner final : public explorer::ExplorationPlanner {
 public:
  /// `clearance_m`: the default segment check's clearance [m].
  PythonPlanner(py::object planner, double clearance_m);

  void think(explorer::AgentView& view) override;
  explorer::Waypoint next(explorer::AgentView& view, std::optional<double> max_segment_m) override;
  bool segment_clear(explorer::AgentView& view, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b) override;
  std::optional<explorer::Waypoint> next_ahead(explorer::AgentView& view) override;
  std::vector<explorer::Waypoint> legs_ahead(explorer::AgentView& view,
                                             const explorer::Waypoint& from,
                                             std::size_t max_legs) override;
  void apply_correction(const geometry::SE3& C) override;
  explorer::PlannerStats stats() const override { return stats_; }

 private:
  // Calls `f(view, args...)` with a view valid for the call only.
  template <typename... Args>
  py::object call(const py::object& f, explorer::AgentView& view,
                  std::optional<double> max_segment_m, Args&&... args);
  void queue(const py::object& returned, const explorer::Waypoint& agent);

  py::object planner_;
  py::object next_, think_, segment_clear_, apply_correction_, next_ahead_;  // None when absent
  double clearance_m_;
  std::deque<explorer::Waypoint> queued_;
  explorer::PlannerStats stats_;
};

void bind_agent_view(py::module_& m);

}  // namespace fpx::python
