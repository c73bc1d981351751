#include "python_planner.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "fpx/explorer/mapping/voxel_map.hpp"
#include "fpx/geometry/se3.hpp"

namespace fpx::python {

namespace {

py::object attribute_or_none(const py::object& o, const char* name) {
  if (!py::hasattr(o, name)) return py::none();
  return py::object(o.attr(name));
}

Eigen::Vector3d vector3(const py::handle& v, const char* what) {
  const auto a = v.cast<std::vector<double>>();
  if (a.size() != 3 || !std::isfinite(a[0]) || !std::isfinite(a[1]) || !std::isfinite(a[2]))
    throw py::value_error(std::string(what) + " must be 3 finite numbers");
  return {a[0], a[1], a[2]};
}

py::array_t<double> rows3(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) a(i, k) = points[i][k];
  return out;
}

Eigen::Matrix4d matrix(const geometry::SE3& T) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = T.rotation_matrix();
  M.topRightCorner<3, 1>() = T.translation;
  return M;
}

// Detaches the handle when the call returns or throws.
struct Attach {
  Attach(ViewHandle& h, explorer::AgentView& view, std::optional<double> max_segment_m) : h(&h) {
    h.view = &view;
    h.max_segment_m = max_segment_m;
  }
  ~Attach() { h->view = nullptr; }
  ViewHandle* h;
};

}  // namespace

explorer::AgentView& ViewHandle::get() const {
  if (!view)
    throw std::runtime_error(
        "this fpx.AgentView is no longer valid: a view lives for one planner call");
  return *view;
}

PythonPlanner::PythonPlanner(py::object planner, double clearance_m)
    : planner_(std::move(planner)), clearance_m_(clearance_m) {
  next_ = attribute_or_none(planner_, "next");
  if (next_.is_none()) {
    if (!PyCallable_Check(planner_.ptr()))
      throw py::type_error(
          "planner must be a preset name, a callable view -> waypoint, or an "
          "object with next(view)");
    next_ = planner_;
  }
  think_ = attribute_or_none(planner_, "think");
  segment_clear_ = attribute_or_none(planner_, "segment_clear");
  apply_correction_ = attribute_or_none(planner_, "apply_correction");
  next_ahead_ = attribute_or_none(planner_, "next_ahead");
}

template <typename... Args>
py::object PythonPlanner::call(const py::object& f, explorer::AgentView& view,
                               std::optional<double> max_segment_m, Args&&... args) {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C stops the run
  auto handle = std::make_shared<ViewHandle>();
  Attach attach(*handle, view, max_segment_m);
  return f(py::cast(handle), std::forward<Args>(args)...);
}

void PythonPlanner::think(explorer::AgentView& view) {
  if (!think_.is_none()) call(think_, view, std::nullopt);
}

void PythonPlanner::queue(const py::object& returned, const explorer::Waypoint& agent) {
  const auto waypoint = [&](const py::handle& w) {
    const auto a = w.cast<std::vector<double>>();
    if ((a.size() != 3 && a.size() != 4) ||
        !std::all_of(a.begin(), a.end(), [](double v) { return std::isfinite(v); }))
      throw py::value_error("a planner's waypoint is (x, y, z) or (x, y, z, yaw), finite");
    const Eigen::Vector3d p(a[0], a[1], a[2]);
    const Eigen::Vector3d from = queued_.empty() ? agent.position : queued_.back().position;
    const Eigen::Vector2d d = (p - from).head<2>();
    const double yaw = a.size() == 4     ? a[3]
                       : d.norm() > 1e-9 ? std::atan2(d.y(), d.x())
                                         : (queued_.empty() ? agent.yaw : queued_.back().yaw);
    queued_.push_back({p, yaw});
  };
  if (returned.is_none()) return;
  // One waypoint is a flat sequence of numbers; a list of waypoints nests.
  const py::sequence seq = returned.cast<py::sequence>();
  if (seq.size() > 0 && py::isinstance<py::sequence>(seq[0]) && !py::isinstance<py::str>(seq[0])) {
    for (const auto& w : seq) waypoint(w);
  } else {
    waypoint(returned);
  }
}

explorer::Waypoint PythonPlanner::next(explorer::AgentView& view,
                                       std::optional<double> max_segment_m) {
  const explorer::Waypoint agent = view.estimate();
  if (queued_.empty()) queue(call(next_, view, max_segment_m), agent);
  if (queued_.empty()) return agent;  // None: hover
  const explorer::Waypoint w = queued_.front();
  queued_.pop_front();
  ++stats_.segments;
  return w;
}

std::optional<explorer::Waypoint> PythonPlanner::next_ahead(explorer::AgentView& view) {
  if (next_ahead_.is_none() || !queued_.empty()) return std::nullopt;
  queue(call(next_ahead_, view, std::nullopt), view.estimate());
  if (queued_.empty()) return std::nullopt;  // None: stop there first
  const explorer::Waypoint w = queued_.front();
  queued_.pop_front();
  ++stats_.segments;
  return w;
}

std::vector<explorer::Waypoint> PythonPlanner::legs_ahead(explorer::AgentView& view,
                                                          const explorer::Waypoint& from,
                                                          std::size_t max_legs) {
  std::vector<explorer::Waypoint> out;
  Eigen::Vector3d previous = from.position;
  while (!queued_.empty() && out.size() < max_legs) {
    const explorer::Waypoint leg = queued_.front();
    if (!segment_clear(view, previous, leg.position)) {
      queued_.clear();  // planned past a blocked leg: next() plans again at its end
      break;
    }
    queued_.pop_front();
    ++stats_.segments;
    out.push_back(leg);
    previous = leg.position;
  }
  return out;
}

bool PythonPlanner::segment_clear(explorer::AgentView& view, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b) {
  if (segment_clear_.is_none()) return view.segment_clear(a, b, clearance_m_);
  const bool clear = call(segment_clear_, view, std::nullopt, py::cast(Eigen::Vector3d(a)),
                          py::cast(Eigen::Vector3d(b)))
                         .cast<bool>();
  if (!clear) queued_.clear();  // the rest of the list was planned past a blocked move
  return clear;
}

void PythonPlanner::apply_correction(const geometry::SE3& C) {
  explorer::apply_correction(C, queued_);
  if (!apply_correction_.is_none()) apply_correction_(matrix(C));
}

void bind_agent_view(py::module_& m) {
  using explorer::AgentView;
  py::class_<ViewHandle, std::shared_ptr<ViewHandle>>(
      m, "AgentView",
      "What a Python planner sees during one call: the agent's own estimate, map and SLAM "
      "state (agent frame). Valid for the call only.")
      .def_property_readonly(
          "time_s", [](const ViewHandle& h) { return h.get().time_s(); }, "Simulated time [s]")
      .def_property_readonly(
          "position",
          [](const ViewHandle& h) { return Eigen::Vector3d(h.get().estimate().position); },
          "Estimated position [m]")
      .def_property_readonly(
          "yaw", [](const ViewHandle& h) { return h.get().estimate().yaw; }, "Estimated yaw [rad]")
      .def_property_readonly(
          "pose", [](const ViewHandle& h) { return matrix(h.get().T_W_B()); },
          "The estimated body pose T_W_B (4 x 4)")
      .def_property_readonly(
          "flight_direction",
          [](const ViewHandle& h) { return Eigen::Vector3d(h.get().flight_direction()); },
          "The unit direction the MAV moves in at `position`: the last leg's in "
          "next_ahead (it flies on through the path's end), zero at rest")
      .def_property_readonly(
          "max_segment_m", [](const ViewHandle& h) { return h.max_segment_m; },
          "The executor asks for moves no longer than this while the VIO "
          "tracks few landmarks, else None [m]")
      .def_property_readonly(
          "tracked_landmarks", [](const ViewHandle& h) { return h.get().tracked_landmarks(); },
          "Landmarks the VIO tracks now")
      .def_property_readonly(
          "map_rebuilds", [](const ViewHandle& h) { return h.get().map_rebuilds(); },
          "How often the map was built again after loop closures (map_reintegration): "
          "what a planner derived from the map is stale when this changes")
      .def(
          "request_map_rebuild", [](const ViewHandle& h) { return h.get().request_map_rebuild(); },
          "Asks for the map to be built again from the kept depth images at their corrected "
          "poses (explore(map_reintegration=True) keeps them); False when there is nothing "
          "to rebuild")
      .def_property_readonly(
          "map_resolution", [](const ViewHandle& h) { return h.get().map().config().resolution_m; },
          "The OctoMap's voxel size [m]")
      .def(
          "map_state",
          [](const ViewHandle& h,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& p) {
            const explorer::VoxelMap& map = h.get().map();
            if (p.ndim() != 2 || p.shape(1) != 3)
              throw py::value_error("map_state(): points must be an N x 3 array");
            const auto r = p.unchecked<2>();
            py::array_t<std::uint8_t> out(r.shape(0));
            auto o = out.mutable_unchecked<1>();
            for (py::ssize_t i = 0; i < r.shape(0); ++i)
              o(i) = static_cast<std::uint8_t>(map.state({r(i, 0), r(i, 1), r(i, 2)}));
            return out;
          },
          py::arg("points"), "Voxel states of N x 3 points: 0 unknown, 1 free, 2 occupied")
      .def(
          "segment_free",
          [](const ViewHandle& h, const py::object& a, const py::object& b) {
            return h.get().map().segment_free(vector3(a, "a"), vector3(b, "b"));
          },
          py::arg("a"), py::arg("b"), "Whether every voxel on a -> b is known free")
      .def(
          "segment_clear",
          [](const ViewHandle& h, const py::object& a, const py::object& b, double clearance_m) {
            return h.get().segment_clear(vector3(a, "a"), vector3(b, "b"), clearance_m);
          },
          py::arg("a"), py::arg("b"), py::arg("clearance_m") = 0.4,
          "The built-in planners' move check: a -> b keeps the clearance in the map and from "
          "the recent obstacle points")
      .def(
          "frontier_cells",
          [](const ViewHandle& h, double radius_m) {
            return rows3(h.get().frontier_cells(radius_m));
          },
          py::arg("radius_m") = 8.0,
          "Free voxels with an unknown horizontal neighbour in the slice at the agent's height, "
          "within radius_m (N x 3, voxel centres, grid order)")
      .def(
          "mapped_landmarks",
          [](const ViewHandle& h) {
            const auto landmarks = h.get().mapped_landmarks();
            py::array_t<std::uint32_t> ids(static_cast<py::ssize_t>(landmarks.size()));
            std::vector<Eigen::Vector3d> p;
            p.reserve(landmarks.size());
            auto id = ids.mutable_unchecked<1>();
            for (std::size_t i = 0; i < landmarks.size(); ++i) {
              id(i) = landmarks[i].id;
              p.push_back(landmarks[i].p_W);
            }
            return py::make_tuple(ids, rows3(p));
          },
          "The SLAM map's landmarks: (ids, N x 3 estimated positions)")
      .def(
          "route_to_frontier",
          [](const ViewHandle& h, double clearance_m, double search_radius_m, double min_gain_m3,
             double leg_m) {
            if (!(clearance_m >= 0.0) || !(search_radius_m > 0.0) || !(leg_m > 0.0))
              throw py::value_error(
                  "route_to_frontier(): clearance_m >= 0, search_radius_m > 0, "
                  "leg_m > 0");
            explorer::FrontierRouteConfig config;
            config.clearance_m = clearance_m;
            config.search_radius_m = search_radius_m;
            config.min_gain_m3 = min_gain_m3;
            config.leg_m = leg_m;
            py::list out;
            for (const auto& w : h.get().route_to_frontier(config).waypoints)
              out.append(py::make_tuple(w.position.x(), w.position.y(), w.position.z(), w.yaw));
            return out;
          },
          py::arg("clearance_m") = 0.4, py::arg("search_radius_m") = 60.0,
          py::arg("min_gain_m3") = 0.005, py::arg("leg_m") = 1.5,
          "The built-in planners' global step: a path through the agent's map to the nearest "
          "view that still sees unknown space, as (x, y, z, yaw) legs; [] when there is none");
}

}  // namespace fpx::python
