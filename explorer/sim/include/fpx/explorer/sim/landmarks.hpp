#pragma once
// World landmarks (ground truth, simulator side): points sampled on the mesh
// surfaces with a density set by each triangle's texture class, and a uniform
// grid over them for frustum culling.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "fpx/geometry/triangle_mesh.hpp"

namespace fpx::explorer {

struct LandmarkConfig {
  double density_textured = 3.0;    ///< landmarks per m^2 on TextureClass::kTextured [1/m^2]
  double density_sparse = 0.3;      ///< landmarks per m^2 on TextureClass::kSparse [1/m^2]
  double density_untextured = 0.0;  ///< landmarks per m^2 on TextureClass::kUntextured [1/m^2]
  /// Fine texture: a second layer of `fine_density_factor` times the density,
  /// detectable only within `fine_max_range_m`. A real tracker finds features
  /// at the scale the image shows, so a wall 0.5 m in front of the camera
  /// still gives a full set; area density alone would leave 1-2 (and a
  /// spurious divergence at every close approach). 0 disables the layer [-].
  double fine_density_factor = 8.0;
  double fine_max_range_m = 1.5;  ///< [m]
};

/// Appearance: every landmark carries a word of a finite vocabulary per
/// texture class, the stand-in for a quantized descriptor (bag of words).
/// Words repeat in two ways: a random word collides with another place's by
/// chance, and textured surfaces carry a wallpaper, features on a lattice of
/// pitch pattern_cell_m whose presence and words repeat every
/// pattern_period_m along the surface, so two places offset by the period
/// look alike feature for feature (perceptual aliasing).
struct AppearanceConfig {
  bool enabled = false;                      ///< false: no words (identity matching)
  std::uint32_t vocabulary_textured = 4000;  ///< random words of textured surfaces [-]
  std::uint32_t vocabulary_sparse = 1000;    ///< ... of sparse and untextured ones [-]
  double wallpaper_density_per_m2 = 1.0;     ///< wallpaper features on textured surfaces [1/m^2]
  double pattern_period_m = 6.0;             ///< the wallpaper's period along a surface [m]
  double pattern_cell_m = 0.3;               ///< its lattice pitch [m]
  void validate() const;                     ///< std::invalid_argument naming the field
};

struct Landmark {
  std::uint32_t id = 0;                                ///< index in the landmark vector [-]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m], world frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< unit surface normal, towards free space
  /// Detectable up to this camera distance (fine texture); infinity: up to the camera range [m].
  double max_range = std::numeric_limits<double>::infinity();
  geometry::TextureClass texture = geometry::TextureClass::kTextured;  ///< of its triangle
  std::uint32_t word = 0;  ///< appearance word (AppearanceConfig), 0: none [-]
};

/// Area-weighted sampling: triangle t of area A_t and density rho_t gets
/// floor(A_t rho_t) landmarks plus one more with probability frac(A_t rho_t)
/// (a stratified count, exact in expectation), each uniform on the triangle
/// (barycentric square-root trick: p = (1 - sqrt(u)) a + sqrt(u) (1 - v) b + sqrt(u) v c). Ids are
/// 0..n-1 in triangle order. Degenerate triangles are skipped.
std::vector<Landmark> sample_landmarks(const geometry::TriangleMesh& mesh,
                                       const LandmarkConfig& config, std::mt19937_64& rng);

/// Gives every landmark a random word of its class's vocabulary
/// (AppearanceConfig; words of different classes never collide). Draws from
/// `rng`, a stream of its own: the positions stay those of a world without.
void assign_words(std::vector<Landmark>& landmarks, const AppearanceConfig& config,
                  std::mt19937_64& rng);

/// Appends the wallpaper of every textured triangle of `mesh` to `landmarks`
/// (ids continue): a feature at each lattice cell centre (tangent coordinates
/// along the wall and up, x and y on floors) whose cell, taken modulo the
/// period, is a feature cell (a hash below wallpaper_density pattern_cell^2),
/// with the word of that cell. No randomness: the pattern is the same everywhere.
void add_wallpaper(const geometry::TriangleMesh& mesh, const AppearanceConfig& config,
                   std::vector<Landmark>& landmarks);

/// The word a camera sees of a landmark with `word` from viewing-angle bin
/// `view_bin` (descriptors change with the viewpoint: a different bin gives
/// an unrelated word); a negative bin or word 0 gives `word` itself.
std::uint32_t observed_word(std::uint32_t word, int view_bin);

/// The viewing angle of a camera at `camera` on a landmark, in its tangent
/// plane: the signed angle between its normal and the direction to the
/// camera, about the surface's vertical (walls) or the y axis (floors) [rad].
double viewing_angle(const Landmark& landmark, const Eigen::Vector3d& camera);

/// Uniform grid of landmark indices (compressed rows: one offset per cell).
/// Cells are visited in a fixed order, so queries are deterministic.
class LandmarkGrid {
 public:
  /// Landmark ids must equal their index (as sample_landmarks makes them).
  /// `cell_size` [m] > 0. The grid covers the landmarks' bounding box; if that
  /// would need more than `max_cells` cells the cell size grows.
  explicit LandmarkGrid(std::vector<Landmark> landmarks, double cell_size = 1.0,
                        std::size_t max_cells = 4'000'000);

  /// Appends the indices of all landmarks in cells overlapping the box
  /// [lo, hi] (a superset of the landmarks inside the box) to `out`.
  void query_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                 std::vector<std::uint32_t>& out) const;
  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  double cell_size() const { return cell_size_; }

 private:
  std::vector<Landmark> landmarks_;  // a copy: the grid is a self-contained value
  double cell_size_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  std::vector<std::uint32_t> offsets_;  // size cells + 1
  std::vector<std::uint32_t> indices_;
};

}  // namespace fpx::explorer
