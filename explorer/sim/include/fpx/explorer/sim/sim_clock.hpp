#pragma once
// Simulated time: an integer tick counter times a fixed step. It never reads
// the wall clock, so a run is the same on any machine and thread count.

#include <cstdint>

namespace fpx::explorer {

struct SimClock {
  double dt = 0.05;       ///< fixed step [s]
  std::int64_t tick = 0;  ///< ticks elapsed since the start [-]

  /// Simulated time of the current tick [s]: tick * dt (no accumulated sum).
  double time() const { return static_cast<double>(tick) * dt; }
  void advance() { ++tick; }
};

}  // namespace fpx::explorer
