// fpx.read_trajectory, fpx.eval_ate, fpx.eval_reloc.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "bindings.hpp"
#include "fpx/evaluation/experiments/run_relocalization.hpp"
#include "fpx/evaluation/metrics/association.hpp"
#include "fpx/evaluation/metrics/ate.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/trajectory_io.hpp"
#include "fpx/geometry/umeyama.hpp"

namespace fpx::python {

namespace {

// A file (TUM) or a dict {"t", "position", "quaternion" (x, y, z, w)}.
geometry::Trajectory trajectory_from(const py::object& o, const char* what) {
  if (py::isinstance<py::str>(o)) return geometry::read_tum(o.cast<std::string>());
  if (!py::isinstance<py::dict>(o))
    throw py::type_error(std::string(what) +
                         " must be a TUM file or a dict with t, position, quaternion");
  const py::dict d = o.cast<py::dict>();
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const auto t = d["t"].cast<Array>();
  const auto p = d["position"].cast<Array>();
  const auto q = d["quaternion"].cast<Array>();
  const py::ssize_t n = t.ndim() == 1 ? t.shape(0) : -1;
  if (n < 0 || p.ndim() != 2 || p.shape(0) != n || p.shape(1) != 3 || q.ndim() != 2 ||
      q.shape(0) != n || q.shape(1) != 4)
    throw py::value_error(std::string(what) + ": t (N), position (N x 3), quaternion (N x 4)");
  const auto tt = t.unchecked<1>();
  const auto pp = p.unchecked<2>();
  const auto qq = q.unchecked<2>();
  geometry::Trajectory out;
  for (py::ssize_t i = 0; i < n; ++i) {
    const Eigen::Quaterniond rotation(qq(i, 3), qq(i, 0), qq(i, 1), qq(i, 2));
    if (!(rotation.norm() > 1e-9) || (i > 0 && !(tt(i) > tt(i - 1))))
      throw py::value_error(std::string(what) +
                            ": stamps must increase and quaternions must not be zero");
    out.push_back(tt(i), geometry::SE3(rotation, {pp(i, 0), pp(i, 1), pp(i, 2)}));
  }
  return out;
}

py::dict stats_dict(const evaluation::ErrorStatistics& s) {
  py::dict d;
  d["rmse"] = s.rmse;
  d["mean"] = s.mean;
  d["median"] = s.median;
  d["std"] = s.std;
  d["min"] = s.min;
  d["max"] = s.max;
  d["sse"] = s.sse;
  return d;
}

py::dict eval_ate(const py::object& gt_in, const py::object& est_in, const std::string& align,
                  double max_dt, double offset) {
  const geometry::Trajectory gt = trajectory_from(gt_in, "gt");
  const geometry::Trajectory est = trajectory_from(est_in, "est");
  evaluation::Alignment alignment;
  try {
    alignment = evaluation::parse_alignment(align);
  } catch (const std::invalid_argument&) {
    throw py::value_error("eval_ate(): align must be none, se3, sim3 or posyaw");
  }
  const auto pairs = evaluation::associate_by_time(gt, est, {.max_dt = max_dt, .offset = offset});
  if (pairs.empty())
    throw py::value_error("eval_ate(): no estimated pose lies within max_dt of a true one");
  const auto sync = evaluation::synchronize(gt, est, pairs);
  evaluation::AteResult r;
  try {
    r = evaluation::compute_ate(sync.a, sync.b, {alignment});
  } catch (const geometry::DegenerateAlignment& e) {
    throw py::value_error(std::string("eval_ate(): cannot align: ") + e.what());
  }
  py::dict d;
  d["pairs"] = r.pairs;
  d["scale"] = r.alignment.scale;
  d["translation_m"] = stats_dict(r.translation);
  d["rotation_deg"] = stats_dict(r.rotation_deg);
  d["translation_errors_m"] =
      py::array_t<double>(static_cast<py::ssize_t>(r.pairs), r.translation_errors.data());
  return d;
}

py::dict eval_reloc(const std::string& run_dir, const std::string& queries, double d_thresh_m,
                    std::size_t min_edges, double max_view_angle_deg, const std::string& align,
                    std::uint64_t seed, std::optional<std::string> out_dir) {
  evaluation::RelocalizationConfig config;
  config.d_thresh_m = d_thresh_m;
  config.min_edges = min_edges;
  config.max_view_angle_rad = max_view_angle_deg * std::numbers::pi / 180.0;
  config.seed = seed;
  try {
    config.alignment = evaluation::parse_alignment(align);
  } catch (const std::invalid_argument&) {
    throw py::value_error("eval_reloc(): align must be none, se3, sim3 or posyaw");
  }
  if (!(d_thresh_m > 0.0) || min_edges == 0)
    throw py::value_error("eval_reloc(): d_thresh_m and min_edges must be > 0");
  evaluation::RunRelocalization run;
  {
    py::gil_scoped_release release;
    run = evaluation::evaluate_run_relocalization(run_dir, queries, config);
  }
  if (out_dir) evaluation::write_run_relocalization(*out_dir, run);
  const auto& r = run.result;
  py::list per_query;
  for (const auto& q : r.queries) {
    py::dict e;
    e["id"] = q.id;
    e["localized"] = q.localized;
    e["keyframes"] = q.keyframes;
    e["edges"] = q.edges;
    e["error_m"] = q.localized ? py::object(py::float_(q.error_m)) : py::object(py::none());
    per_query.append(e);
  }
  py::dict d;
  d["name"] = run.name;
  d["queries"] = r.queries.size();
  d["localized"] = r.localized;
  d["map_keyframes"] = r.map_keyframes;
  d["map_landmarks"] = r.map_landmarks;
  d["histogram_1m"] = std::vector<std::size_t>(r.histogram.begin(), r.histogram.end());
  d["mean_error_m"] = r.mean_error_m;
  d["median_error_m"] = r.median_error_m;
  d["per_query"] = per_query;
  return d;
}

}  // namespace

void bind_eval(py::module_& m) {
  m.def(
      "read_trajectory",
      [](const std::string& path, const std::string& format) {
        geometry::TrajectoryFormat f;
        try {
          f = geometry::parse_trajectory_format(format);
        } catch (const std::invalid_argument&) {
          throw py::value_error("read_trajectory(): format must be tum, kitti or euroc");
        }
        return trajectory_dict(geometry::read_trajectory(path, f));
      },
      py::arg("path"), py::arg("format") = "tum",
      "Reads a TUM, KITTI or EuRoC trajectory: {t, position (N x 3), quaternion (N x 4, x y z "
      "w)}");
  m.def("eval_ate", &eval_ate, py::arg("gt"), py::arg("est"), py::arg("align") = "se3",
        py::arg("max_dt") = 0.02, py::arg("offset") = 0.0,
        "Absolute trajectory error (as `fpx eval ate`, evo_ape): gt and est are TUM files or "
        "trajectory dicts; associated by time within max_dt [s], aligned (none, se3, sim3, "
        "posyaw). Returns pairs, scale, translation_m and rotation_deg statistics.");
  m.def("eval_reloc", &eval_reloc, py::arg("run_dir"), py::arg("queries"),
        py::arg("d_thresh_m") = 5.0, py::arg("min_edges") = 3, py::arg("max_view_angle_deg") = 30.0,
        py::arg("align") = "posyaw", py::arg("seed") = 1, py::arg("out_dir") = py::none(),
        "The re-localization metric of a run's map (as `fpx eval reloc`): queries localized, "
        "error histogram in 1 m bins, per-query results; out_dir: also write reloc.json and "
        "queries.csv.");
}

}  // namespace fpx::python
