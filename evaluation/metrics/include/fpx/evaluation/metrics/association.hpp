#pragma once
// Pairing the poses of two trajectories before they are compared.

#include <cstddef>
#include <utility>
#include <vector>

#include "fpx/geometry/trajectory.hpp"

namespace fpx::evaluation {

/// (index into the first trajectory, index into the second), ascending in time.
using Association = std::vector<std::pair<std::size_t, std::size_t>>;

struct TimeAssociationConfig {
  double max_dt = 0.02;  ///< [s] largest accepted |t_a - (t_b + offset)| (strict)
  double offset = 0.0;   ///< [s] added to the second trajectory's stamps
};

/// TUM associate.py: every pair with |t_a - (t_b + offset)| < max_dt is a
/// candidate; candidates are taken greedily by increasing difference (ties by
/// t_a, then t_b), each pose used at most once; the result is sorted by t_a.
Association associate_by_time(const geometry::Trajectory& a, const geometry::Trajectory& b,
                              const TimeAssociationConfig& config = {});

/// Pairs pose i with pose i (KITTI). Throws std::invalid_argument when the
/// trajectories differ in length.
Association associate_by_index(const geometry::Trajectory& a, const geometry::Trajectory& b);

/// The two sub-trajectories of associated poses, equal in length.
struct SynchronizedPair {
  geometry::Trajectory a;
  geometry::Trajectory b;
};
SynchronizedPair synchronize(const geometry::Trajectory& a, const geometry::Trajectory& b,
                             const Association& association);

}  // namespace fpx::evaluation
