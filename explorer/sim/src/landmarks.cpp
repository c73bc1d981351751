#include "fpx/explorer/sim/landmarks.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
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
      lm.texture = tc;
      out.push_back(lm);
    }
  }
}

// Tangent coordinates (u, v) of a surface point: along the wall and up for a
// vertical surface, (x, y) for a horizontal one; and the lattice point back.
struct Tangent {
  Eigen::Vector3d u_axis, v_axis;
  explicit Tangent(const Eigen::Vector3d& normal) {
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    if (std::abs(normal.z()) > 0.7) {
      u_axis = Eigen::Vector3d::UnitX();
      v_axis = Eigen::Vector3d::UnitY();
    } else {
      u_axis = up.cross(normal).normalized();
      v_axis = up;
    }
  }
};

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  std::uint64_t s = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL);
  return geometry::splitmix64(s);
}

}  // namespace

void AppearanceConfig::validate() const {
  if (vocabulary_textured < 1 || vocabulary_sparse < 1)
    throw std::invalid_argument("appearance: vocabularies must have at least one word");
  if (!(wallpaper_density_per_m2 >= 0.0) ||
      !(wallpaper_density_per_m2 * pattern_cell_m * pattern_cell_m <= 1.0))
    throw std::invalid_argument(
        "appearance: wallpaper_density_per_m2 must be in [0, 1 / pattern_cell_m^2]");
  if (!(pattern_cell_m > 0.0) || !(pattern_period_m >= pattern_cell_m))
    throw std::invalid_argument("appearance: need 0 < pattern_cell_m <= pattern_period_m");
}

namespace {

// Word ranges: random textured [1, V_t], then the wallpaper's, then sparse.
struct WordRanges {
  std::uint32_t period_cells, wallpaper_base, sparse_base;
  explicit WordRanges(const AppearanceConfig& c)
      : period_cells(std::max<std::uint32_t>(
            1, std::uint32_t(std::lround(c.pattern_period_m / c.pattern_cell_m)))),
        wallpaper_base(1 + c.vocabulary_textured),
        sparse_base(wallpaper_base + 4 * period_cells * period_cells) {}
};

}  // namespace

void assign_words(std::vector<Landmark>& landmarks, const AppearanceConfig& config,
                  std::mt19937_64& rng) {
  config.validate();
  if (!config.enabled) return;
  const WordRanges ranges(config);
  for (Landmark& lm : landmarks) {
    const double draw = geometry::uniform01(rng);
    lm.word = lm.texture == geometry::TextureClass::kTextured
                  ? 1 + std::uint32_t(draw * config.vocabulary_textured)
                  : ranges.sparse_base + std::uint32_t(draw * config.vocabulary_sparse);
  }
}

void add_wallpaper(const geometry::TriangleMesh& mesh, const AppearanceConfig& config,
                   std::vector<Landmark>& landmarks) {
  config.validate();
  if (!config.enabled || !(config.wallpaper_density_per_m2 > 0.0)) return;
  const WordRanges ranges(config);
  const double c = config.pattern_cell_m;
  const double share = config.wallpaper_density_per_m2 * c * c;  // feature cells [-]
  const auto p = static_cast<std::int64_t>(ranges.period_cells);
  const auto mod = [p](std::int64_t i) { return static_cast<std::uint32_t>(((i % p) + p) % p); };
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (t < mesh.texture.size() && mesh.texture[t] != geometry::TextureClass::kTextured) continue;
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[std::size_t(tri(0))];
    const Eigen::Vector3d& b = mesh.vertices[std::size_t(tri(1))];
    const Eigen::Vector3d& d = mesh.vertices[std::size_t(tri(2))];
    const Eigen::Vector3d cross = (b - a).cross(d - a);
    if (!(cross.norm() > 0.0)) continue;
    const Eigen::Vector3d normal = cross.normalized();
    const Tangent tan(normal);
    // The triangle in tangent coordinates, and the lattice cells over its box.
    const Eigen::Vector2d ta(a.dot(tan.u_axis), a.dot(tan.v_axis)),
        tb(b.dot(tan.u_axis), b.dot(tan.v_axis)), td(d.dot(tan.u_axis), d.dot(tan.v_axis));
    const Eigen::Vector2d lo = ta.cwiseMin(tb).cwiseMin(td), hi = ta.cwiseMax(tb).cwiseMax(td);
    const double facing = std::atan2(normal.y(), normal.x());
    const auto side = static_cast<std::uint32_t>(
        std::lround((facing + std::numbers::pi) / (0.5 * std::numbers::pi)) % 4);
    const double offset = normal.dot(a);  // the plane: n . p = offset
    for (auto iu = std::int64_t(std::floor(lo.x() / c)); (double(iu) + 0.5) * c <= hi.x(); ++iu)
      for (auto iv = std::int64_t(std::floor(lo.y() / c)); (double(iv) + 0.5) * c <= hi.y(); ++iv) {
        const Eigen::Vector2d q((double(iu) + 0.5) * c, (double(iv) + 0.5) * c);
        // Inside the triangle (barycentric signs, either orientation).
        const auto edge = [](const Eigen::Vector2d& x, const Eigen::Vector2d& y,
                             const Eigen::Vector2d& z) {
          return (y.x() - x.x()) * (z.y() - x.y()) - (y.y() - x.y()) * (z.x() - x.x());
        };
        const double e0 = edge(ta, tb, q), e1 = edge(tb, td, q), e2 = edge(td, ta, q);
        if (!((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0))) continue;
        const std::uint32_t cell =
            (side * ranges.period_cells + mod(iu)) * ranges.period_cells + mod(iv);
        // Whether the pattern has a feature in this cell: a fixed hash of the cell.
        std::uint64_t h = 0xC0FFEE0000000000ULL + cell;
        if (!(double(geometry::splitmix64(h) >> 11) * 0x1.0p-53 < share)) continue;
        Landmark lm;
        lm.id = static_cast<std::uint32_t>(landmarks.size());
        // The point of the plane at tangent coordinates q.
        lm.position = q.x() * tan.u_axis + q.y() * tan.v_axis +
                      (offset - normal.dot(q.x() * tan.u_axis + q.y() * tan.v_axis)) * normal;
        lm.normal = normal;
        lm.texture = geometry::TextureClass::kTextured;
        lm.word = ranges.wallpaper_base + cell;
        landmarks.push_back(lm);
      }
  }
}

std::uint32_t observed_word(std::uint32_t word, int view_bin) {
  if (view_bin < 0 || word == 0) return word;
  return static_cast<std::uint32_t>(mix(word, std::uint64_t(view_bin)) | 1u);
}

double viewing_angle(const Landmark& landmark, const Eigen::Vector3d& camera) {
  const Tangent t(landmark.normal);
  const Eigen::Vector3d d = camera - landmark.position;
  return std::atan2(d.dot(t.u_axis), d.dot(landmark.normal));
}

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
