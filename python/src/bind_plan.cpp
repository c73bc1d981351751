// fpx.import_plan, fpx.Plan, fpx.route, fpx.coverage.
#include <cmath>
#include <numbers>
#include <random>

#include "bindings.hpp"
#include "fpx/coverage/coverage_exact.hpp"
#include "fpx/coverage/coverage_sampling.hpp"
#include "fpx/coverage/coverage_trajectory.hpp"
#include "fpx/coverage/route.hpp"
#include "fpx/floorplan/import_settings.hpp"
#include "fpx/floorplan/plan_json.hpp"
#include "fpx/floorplan/plan_svg.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::python {

namespace {

constexpr double kRadian = std::numbers::pi / 180.0;

py::dict plan_info(const floorplan::Plan& plan) {
  const floorplan::PlanSummary s = floorplan::summarize(plan);
  py::dict d;
  d["format"] = plan.source.format;
  d["path"] = plan.source.path;
  d["resolution_m"] = plan.source.resolution_m;
  d["notes"] = plan.source.notes;
  d["free_area_m2"] = s.free_area_m2;
  d["reachable_area_m2"] = s.reachable_area_m2;
  d["other_regions_area_m2"] = s.other_regions_area_m2;
  d["wall_length_m"] = s.wall_length_m;
  d["bbox_min"] = py::make_tuple(s.bbox.min().x(), s.bbox.min().y());
  d["bbox_max"] = py::make_tuple(s.bbox.max().x(), s.bbox.max().y());
  d["polygons"] = s.polygons;
  d["holes"] = s.holes;
  d["vertices"] = s.vertices;
  d["other_regions"] = plan.other_regions.size();
  d["obstacles"] = s.obstacles;
  d["rooms"] = plan.rooms.size();
  return d;
}

void set_import_option(floorplan::ImportSettings& s, const std::string& k, py::handle value);

floorplan::Plan import_plan(const std::string& path, const py::kwargs& options) {
  floorplan::ImportSettings s;
  s.input = path;
  for (const auto& [key, value] : options) {
    const std::string k = py::str(key);
    try {
      set_import_option(s, k, value);
    } catch (const py::cast_error&) {
      throw py::type_error("import_plan(): option '" + k + "' has the wrong type");
    }
  }
  return s.import();
}

void set_import_option(floorplan::ImportSettings& s, const std::string& k, py::handle value) {
  {
    if (k == "format")
      s.format = value.cast<std::string>();
    else if (k == "resolution")
      s.resolution = value.cast<double>();
    else if (k == "origin")
      s.origin = value.cast<std::vector<double>>();
    else if (k == "start")
      s.start = value.cast<std::vector<double>>();
    else if (k == "negate")
      s.negate = value.cast<bool>();
    else if (k == "occupied_thresh")
      s.occupied_thresh = value.cast<double>();
    else if (k == "free_thresh")
      s.free_thresh = value.cast<double>();
    else if (k == "mode")
      s.mode = value.cast<std::string>();
    else if (k == "unknown")
      s.unknown = value.cast<std::string>();
    else if (k == "occupied_min")
      s.occupied_min = value.cast<int>();
    else if (k == "simplify")
      s.simplify = value.cast<double>();
    else if (k == "min_passage_width")
      s.min_passage_width = value.cast<double>();
    else if (k == "max_pixels")
      s.max_pixels = value.cast<std::uint64_t>();
    else if (k == "layers")
      s.layers = value.cast<std::vector<std::string>>();
    else if (k == "units")
      s.units = value.cast<std::string>();
    else if (k == "dxf_layers")
      s.dxf_layers = value.cast<std::string>();
    else if (k == "dangling_wall_thickness")
      s.dangling_wall_thickness = value.cast<double>();
    else if (k == "min_region_width")
      s.min_region_width = value.cast<double>();
    else if (k == "roles")
      s.roles = value.cast<std::vector<std::string>>();
    else if (k == "level")
      s.level = py::str(value);
    else
      throw py::type_error(
          "import_plan() got an unknown option '" + k +
          "'; valid: format, resolution, origin, start, negate, occupied_thresh, free_thresh, "
          "mode, unknown, occupied_min, simplify, min_passage_width, max_pixels, layers, units, "
          "dxf_layers, dangling_wall_thickness, min_region_width, roles, level");
  }
}

py::dict route(const floorplan::Plan& plan, const std::string& method, double range_m,
               double fov_deg, double max_incidence_deg, double robot_radius_m,
               std::optional<std::pair<double, double>> start, std::uint64_t seed,
               std::size_t samples) {
  if (method != "visibility" && method != "seed")
    throw py::value_error("route(): method must be 'visibility' or 'seed', not '" + method + "'");
  std::optional<geometry::Point2> requested;
  if (start) requested = geometry::Point2(start->first, start->second);
  const coverage::RouteStart s = coverage::resolve_route_start(plan, requested, robot_radius_m);
  if (!s.point) throw geometry::InputError(plan.source.path, s.problem);
  coverage::RouteConfig config;
  config.sensor.range_m = range_m;
  config.sensor.fov_rad = std::min(fov_deg, 360.0) * kRadian;
  config.sensor.max_incidence_rad = max_incidence_deg * kRadian;
  config.robot_radius_m = robot_radius_m;
  config.samples = samples;
  config.tsp.seed = seed;
  coverage::RouteResult r;
  {
    py::gil_scoped_release release;
    if (method == "seed") {
      std::mt19937_64 rng(seed);
      r = coverage::plan_seed_route(plan, *s.point, config, rng);
    } else {
      r = coverage::plan_visibility_route(plan, s, config);  // reuses the start's erosion
    }
  }
  py::array_t<double> viewpoints({static_cast<py::ssize_t>(r.viewpoints.size()), py::ssize_t{3}});
  auto v = viewpoints.mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.viewpoints.size(); ++i) {
    v(i, 0) = r.viewpoints[i].position.x();
    v(i, 1) = r.viewpoints[i].position.y();
    v(i, 2) = r.viewpoints[i].heading_rad;
  }
  py::dict d;
  d["method"] = coverage::to_string(r.method);
  d["start"] = py::make_tuple(r.start.x(), r.start.y());
  d["path"] = points_array(r.path);
  d["length_m"] = r.length_m;
  d["viewpoints"] = viewpoints;
  d["turn_at_viewpoints"] = r.turn_at_viewpoints;
  d["wall_length_m"] = r.wall_length_m;
  d["coverable_wall_fraction"] = r.coverable_wall_fraction;
  d["route_wall_fraction"] = r.route_wall_fraction;
  d["tsp_length_m"] = r.tsp_length_m;
  return d;
}

// `trajectory`: a file (route.json, TUM) or an N x 4 array (t [s], x, y [m], yaw [rad]).
coverage::Trajectory coverage_trajectory(const py::object& trajectory, double speed_mps,
                                         double yaw_rate_degps) {
  if (py::isinstance<py::str>(trajectory))
    return coverage::read_coverage_trajectory(trajectory.cast<std::string>(),
                                              {speed_mps, yaw_rate_degps * kRadian});
  const auto a = trajectory.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  if (a.ndim() != 2 || a.shape(1) != 4)
    throw py::value_error("coverage(): trajectory must be a file or an N x 4 array (t, x, y, yaw)");
  coverage::Trajectory t;
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    if (i > 0 && !(r(i, 0) > r(i - 1, 0)))
      throw py::value_error("coverage(): trajectory stamps must increase");
    t.poses.push_back({r(i, 0), {r(i, 1), r(i, 2)}, r(i, 3)});
  }
  return t;
}

py::dict coverage_report(const floorplan::Plan& plan, const py::object& trajectory, double range_m,
                         double fov_deg, double step_m, double step_deg, double speed_mps,
                         double yaw_rate_degps) {
  if (!(range_m > 0.0) || !std::isfinite(range_m))
    throw py::value_error("coverage(): range_m must be a finite number > 0");
  if (!(fov_deg > 0.0) || fov_deg > 360.0)
    throw py::value_error("coverage(): fov_deg must lie in (0, 360]");
  if (!(step_m > 0.0) || !(step_deg > 0.0))
    throw py::value_error("coverage(): step_m and step_deg must be > 0");
  if (!(speed_mps > 0.0) || !(yaw_rate_degps > 0.0))
    throw py::value_error("coverage(): speed_mps and yaw_rate_degps must be > 0");
  const coverage::Trajectory t = coverage_trajectory(trajectory, speed_mps, yaw_rate_degps);
  if (t.poses.empty()) throw py::value_error("coverage(): the trajectory has no pose");
  coverage::CoverageConfig config;
  config.sensor.range_m = range_m;
  config.sensor.fov_rad = fov_deg >= 360.0 ? 2.0 * std::numbers::pi : fov_deg * kRadian;
  coverage::CoverageResult r;
  {
    py::gil_scoped_release release;
    r = coverage::compute_coverage(
        plan, coverage::sample_trajectory(t, {step_m, step_deg * kRadian}), config);
  }
  py::list seen;
  for (const auto& p : r.seen) seen.append(polygon_dict(p));
  py::dict d;
  d["free_area_m2"] = r.free_area_m2;
  d["seen_area_m2"] = r.seen_area_m2;
  d["area_fraction"] = r.area_fraction;
  d["wall_length_m"] = r.wall_length_m;
  d["seen_wall_length_m"] = r.seen_wall_length_m;
  d["wall_fraction"] = r.wall_fraction;
  d["path_length_m"] = r.path_length_m;
  d["duration_s"] = r.duration_s;
  d["poses_outside"] = r.poses_outside;
  d["samples"] = r.samples.size();
  d["seen"] = seen;
  return d;
}

}  // namespace

void bind_plan(py::module_& m) {
  py::class_<floorplan::Plan>(m, "Plan",
                              "A floor plan: the free region reachable from the start (outer "
                              "ring and holes, metres), the other free regions, raised "
                              "obstacles and room labels.")
      .def_property_readonly(
          "free", [](const floorplan::Plan& p) { return polygon_dict(p.free); },
          "The reachable free region: {'outer': N x 2, 'holes': [M x 2, ...]} [m]")
      .def_property_readonly(
          "other_regions",
          [](const floorplan::Plan& p) {
            py::list l;
            for (const auto& r : p.other_regions) l.append(polygon_dict(r));
            return l;
          },
          "Free regions not connected to the start")
      .def_property_readonly(
          "rooms",
          [](const floorplan::Plan& p) {
            py::list l;
            for (const auto& r : p.rooms) {
              py::dict d;
              d["label"] = r.label;
              d["min"] = py::make_tuple(r.min.x(), r.min.y());
              d["max"] = py::make_tuple(r.max.x(), r.max.y());
              d["outline"] = points_array(r.outline.points);
              l.append(d);
            }
            return l;
          },
          "Room labels with their boxes and outlines [m]")
      .def_property_readonly(
          "start",
          [](const floorplan::Plan& p) -> py::object {
            if (!p.start) return py::none();
            return py::make_tuple(p.start->x(), p.start->y());
          },
          "The start point that picked the region, or None [m]")
      .def("info", &plan_info, "The summary `fpx info` prints, as a dict")
      .def(
          "to_json", [](const floorplan::Plan& p) { return floorplan::plan_to_json(p); },
          "The fpx plan JSON (what `fpx import` writes)")
      .def(
          "save",
          [](const floorplan::Plan& p, const std::string& path) {
            floorplan::write_plan_file(p, path);
          },
          py::arg("path"), "Writes the fpx plan JSON to `path` (atomically)")
      .def(
          "to_svg", [](const floorplan::Plan& p) { return floorplan::plan_to_svg(p); },
          "The plan drawn as SVG (free space, walls, rooms)")
      .def("__repr__", [](const floorplan::Plan& p) {
        const floorplan::PlanSummary s = floorplan::summarize(p);
        return "<fpx.Plan " + p.source.format + " " + std::to_string(s.reachable_area_m2) +
               " m^2 reachable, " + std::to_string(s.holes) + " holes>";
      });

  m.def("import_plan", &import_plan, py::arg("path"),
        "Imports a floor plan: ROS map YAML, image (give resolution=), HouseExpo JSON, DXF, "
        "GeoJSON (WRLD, IMDF, OSM indoor; level=, roles=[...]) or fpx plan JSON. Keyword options "
        "are those of `fpx import` (format, resolution, origin, start, negate, occupied_thresh, "
        "free_thresh, mode, unknown, occupied_min, simplify, min_passage_width, max_pixels, "
        "layers, units, dxf_layers, dangling_wall_thickness, min_region_width, roles, level). "
        "Raises fpx.InputError on bad input.");
  m.def("route", &route, py::arg("plan"), py::arg("method") = "visibility",
        py::arg("range_m") = 5.0, py::arg("fov_deg") = 360.0, py::arg("max_incidence_deg") = 90.0,
        py::arg("robot_radius_m") = 0.3, py::arg("start") = py::none(), py::arg("seed") = 1,
        py::arg("samples") = 300,
        "A reference route that sees every wall (method='visibility': art-gallery viewpoints "
        "in TSP order; 'seed': the seed's sampled grid tour). Returns a dict: path (N x 2), "
        "viewpoints (M x 3: x, y, heading), length_m, wall fractions.");
  m.def("coverage", &coverage_report, py::arg("plan"), py::arg("trajectory"),
        py::arg("range_m") = 5.0, py::arg("fov_deg") = 90.0, py::arg("step_m") = 0.25,
        py::arg("step_deg") = 10.0, py::arg("speed_mps") = 1.0, py::arg("yaw_rate_degps") = 90.0,
        "Exact coverage of a trajectory (a file: route.json or TUM; or an N x 4 array t, x, y, "
        "yaw) with a planar sensor: seen area and wall length, their fractions, the seen region.");
}

}  // namespace fpx::python
