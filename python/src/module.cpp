// import fpx: floor plans, coverage routes, simulation, exploration with
// built-in or Python planners, and evaluation, from Python.
#include "bindings.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::python {

py::array_t<double> points_array(const std::vector<geometry::Point2>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    a(i, 0) = points[i].x();
    a(i, 1) = points[i].y();
  }
  return out;
}

py::dict polygon_dict(const geometry::PolygonWithHoles& polygon) {
  py::list holes;
  for (const auto& h : polygon.holes) holes.append(points_array(h.points));
  py::dict d;
  d["outer"] = points_array(polygon.outer.points);
  d["holes"] = holes;
  return d;
}

py::dict trajectory_dict(const geometry::Trajectory& trajectory) {
  const auto n = static_cast<py::ssize_t>(trajectory.size());
  py::array_t<double> t(n), p({n, py::ssize_t{3}}), q({n, py::ssize_t{4}});
  auto tt = t.mutable_unchecked<1>();
  auto pp = p.mutable_unchecked<2>();
  auto qq = q.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& pose = trajectory.poses[static_cast<std::size_t>(i)];
    tt(i) = trajectory.stamps[static_cast<std::size_t>(i)];
    for (int k = 0; k < 3; ++k) pp(i, k) = pose.translation[k];
    qq(i, 0) = pose.rotation.x();
    qq(i, 1) = pose.rotation.y();
    qq(i, 2) = pose.rotation.z();
    qq(i, 3) = pose.rotation.w();
  }
  py::dict d;
  d["t"] = t;
  d["position"] = p;
  d["quaternion"] = q;
  return d;
}

}  // namespace fpx::python

PYBIND11_MODULE(fpx, m) {
  namespace py = pybind11;
  m.doc() =
      "fpx: floor plans in, coverage routes and reference tours, exploration simulations of "
      "built-in and Python planners, and the evaluation of the maps they build.";
  // Bad input is fpx.InputError (a ValueError): "<file>: <what is wrong>", the
  // CLI's one line. The exception type lives as long as the interpreter
  // (pybind11's idiom for a custom translator).
  static py::exception<fpx::geometry::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const fpx::geometry::InputError& e) {
      input_error((e.file() + ": " + e.what()).c_str());
    }
  });
  fpx::python::bind_plan(m);
  fpx::python::bind_explore(m);
  fpx::python::bind_eval(m);
}
