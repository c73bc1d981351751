#pragma once
// The pieces of the Python module `fpx`: one bind_* per area, and the
// conversions they share. The module is an adapter: every computation is the
// C++ library's.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "fpx/geometry/polygon.hpp"
#include "fpx/geometry/trajectory.hpp"

namespace fpx::python {

namespace py = pybind11;

void bind_plan(py::module_& m);
void bind_explore(py::module_& m);
void bind_eval(py::module_& m);

/// An N x 2 array of points (a ring's vertices, a path) [m].
py::array_t<double> points_array(const std::vector<geometry::Point2>& points);
/// {"outer": N x 2, "holes": [M x 2, ...]}.
py::dict polygon_dict(const geometry::PolygonWithHoles& polygon);

/// The trajectory as {"t": N, "position": N x 3, "quaternion": N x 4 (x, y, z, w)}.
py::dict trajectory_dict(const geometry::Trajectory& trajectory);

}  // namespace fpx::python
