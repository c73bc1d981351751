#include "fpx/explorer/landmarks.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "fpx/geometry/portable_random.hpp"

namespace fpx::explorer {

namespace {

// One layer: every triangle with its class density times `factor`.
void sample_layer(const geometry::TriangleMesh& mesh, const LandmarkConfig& config, double factor,
                  double max_range, std::mt19937_64& rng, std::vector<Landmark>& out) {
  using geometry::TextureClass;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const TextureClass tc = t < mesh.texture.size() ? mesh.texture[t] : TextureClass::kTextured;
    const double density = factor * (tc == TextureClass::kTextured ? config.density_textured
                                     : tc == TextureClass::kSparse ? config.density_sparse
                                                                   : config.density_untextured);
    if (!(density > 0.0)) continue;
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[std::size_t(tri(0))];
    const Eigen::Vector3d& b = mesh.vertices[std::size_t(tri(1))];
    const Eigen::Vector3d& c = mesh.vertices[std::size_t(tri(2))];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double area = 0.5 * cross.norm();
    if (!(area > 0.0)) continue;
    const Eigen::Vector3d normal = cross.normalized();
    const double expected = area * density;
    std::size_t count = static_cast<std::size_t>(std::floor(expected));
    if (geometry::uniform01(rng) < expected - std::floor(expected)) ++count;
    for (std::size_t i = 0; i < count; ++i) {
      const double su = std::sqrt(geometry::uniform01(rng));
      const double v = geometry::uniform01(rng);
      Landmark lm;
      lm.id = static_cast<std::uint32_t>(out.size());
      lm.position = (1.0 - su) * a + su * (1.0 - v) * b + su * v * c;
      lm.normal = normal;
      lm.max_range = max_range;
      out.push_back(lm);
    }
  }
}

}  // namespace

std::vector<Landmark> sample_landmarks(const geometry::TriangleMesh& mesh,
                                       const LandmarkConfig& config, std::mt19937_64& rng) {
  std::vector<Landmark> out;
  sample_layer(mesh, config, 1.0, std::numeric_limits<double>::infinity(), rng, out);
  if (config.fine_density_factor > 0.0)
    sample_layer(mesh, config, config.fine_density_factor, config.fine_max_range_m, rng, out);
  return out;
}

LandmarkGrid::LandmarkGrid(std::vector<Landmark> landmarks_in, double cell_size,
                           std::size_t max_cells)
    : landmarks_(std::move(landmarks_in)), cell_size_(cell_size) {
  const std::vector<Landmark>& landmarks = landmarks_;
  if (!(cell_size > 0.0)) throw std::invalid_argument("LandmarkGrid: cell_size must be > 0");
  if (landmarks.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("LandmarkGrid: too many landmarks");
  for (std::size_t i = 0; i < landmarks.size(); ++i)
    if (landmarks[i].id != i)
      throw std::invalid_argument("LandmarkGrid: landmark ids must equal their index");
  if (landmarks.empty()) {
    offsets_.assign(1, 0);
    return;
  }
  Eigen::Vector3d lo = landmarks.front().position, hi = lo;
  for (const Landmark& l : landmarks) {
    lo = lo.cwiseMin(l.position);
    hi = hi.cwiseMax(l.position);
  }
  origin_ = lo;
  auto dims_for = [&](double cs) {
    return Eigen::Vector3i(((hi - lo) / cs).array().floor().cast<int>() + 1);
  };
  dims_ = dims_for(cell_size_);
  while (double(dims_(0)) * dims_(1) * dims_(2) > double(max_cells)) {
    cell_size_ *= 2.0;
    dims_ = dims_for(cell_size_);
  }
  const std::size_t cells = std::size_t(dims_(0)) * std::size_t(dims_(1)) * std::size_t(dims_(2));
  auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3i c = ((p - origin_) / cell_size_).array().floor().cast<int>();
    const Eigen::Vector3i k = c.cwiseMax(0).cwiseMin(dims_ - Eigen::Vector3i::Ones());
    return (std::size_t(k(2)) * std::size_t(dims_(1)) + std::size_t(k(1))) * std::size_t(dims_(0)) +
           std::size_t(k(0));
  };
  // Counting sort into compressed rows; indices stay ascending within a cell.
  offsets_.assign(cells + 1, 0);
  for (const Landmark& l : landmarks) ++offsets_[cell_of(l.position) + 1];
  for (std::size_t i = 0; i < cells; ++i) offsets_[i + 1] += offsets_[i];
  indices_.resize(landmarks.size());
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t i = 0; i < landmarks.size(); ++i)
    indices_[fill[cell_of(landmarks[i].position)]++] = static_cast<std::uint32_t>(i);
}

void LandmarkGrid::query_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                             std::vector<std::uint32_t>& out) const {
  if (indices_.empty()) return;
  const Eigen::Vector3d a = (lo - origin_) / cell_size_;
  const Eigen::Vector3d b = (hi - origin_) / cell_size_;
  Eigen::Vector3i c0, c1;
  for (int k = 0; k < 3; ++k) {
    if (b(k) < 0.0 || a(k) >= double(dims_(k))) return;
    c0(k) = std::max(0, int(std::floor(a(k))));
    c1(k) = std::min(dims_(k) - 1, int(std::floor(b(k))));
  }
  for (int z = c0(2); z <= c1(2); ++z)
    for (int y = c0(1); y <= c1(1); ++y) {
      const std::size_t row =
          (std::size_t(z) * std::size_t(dims_(1)) + std::size_t(y)) * std::size_t(dims_(0));
      const std::uint32_t begin = offsets_[row + std::size_t(c0(0))];
      const std::uint32_t end = offsets_[row + std::size_t(c1(0)) + 1];
      out.insert(out.end(), indices_.begin() + begin, indices_.begin() + end);
    }
}

}  // namespace fpx::explorer
