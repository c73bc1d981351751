#include "fpx/explorer/sim/scan_archive.hpp"

#include <cmath>
#include <stdexcept>

namespace fpx::explorer {

void MapReintegrationConfig::validate() const {
  if (!(min_shift_m > 0.0))
    throw std::invalid_argument("map reintegration: min_shift_m must be > 0");
  if (!(min_interval_s >= 0.0))
    throw std::invalid_argument("map reintegration: min_interval_s must be >= 0");
}

namespace {

std::uint16_t to_mm(float z) {
  if (!(z >= 0.0f)) return ArchivedScan::kDropoutMm;  // kDropout (negative) or NaN
  const float mm = std::round(z * 1000.0f);
  return mm >= float(ArchivedScan::kDropoutMm) ? std::uint16_t(ArchivedScan::kDropoutMm - 1)
                                               : static_cast<std::uint16_t>(mm);
}

// T_W_C = T_W_K T_K_C.
geometry::SE3 corrected(std::span<const Keyframe> keyframes, const ArchivedScan& scan) {
  return keyframes[scan.keyframe].T_W_B * scan.T_K_C;
}

}  // namespace

render::DepthImage ArchivedScan::image() const {
  render::DepthImage out;
  out.width = width;
  out.height = height;
  out.depth.reserve(depth_mm.size());
  for (const std::uint16_t mm : depth_mm)
    out.depth.push_back(mm == kDropoutMm ? render::kDropout : float(mm) * 1e-3f);
  return out;
}

void ScanArchive::add(const Keyframe& keyframe, const geometry::SE3& T_O_C,
                      const geometry::SE3& T_W_C_used, const render::DepthImage& image) {
  auto scan = std::make_shared<ArchivedScan>();
  scan->index = next_index_++;
  scan->keyframe = keyframe.id;
  scan->T_K_C = keyframe.T_O_B.inverse() * T_O_C;  // T_O_K^-1 T_O_C
  scan->width = image.width;
  scan->height = image.height;
  scan->depth_mm.reserve(image.depth.size());
  for (const float z : image.depth) scan->depth_mm.push_back(to_mm(z));
  kept_.push_back({std::move(scan), T_W_C_used.translation});
}

double ScanArchive::max_shift(std::span<const Keyframe> keyframes) const {
  double worst = 0.0;
  for (const Kept& k : kept_)
    worst = std::max(worst, (corrected(keyframes, *k.scan).translation - k.integrated_at).norm());
  return worst;
}

std::size_t ScanArchive::settled(std::uint32_t first_movable) const {
  std::size_t n = 0;  // keyframe ids grow with the scans: the settled ones lead
  while (n < kept_.size() && kept_[n].scan->keyframe < first_movable) ++n;
  return n;
}

bool ScanArchive::has_settled(std::size_t n, std::uint32_t first_movable) const {
  return n == 0 || (n <= kept_.size() && kept_[n - 1].scan->keyframe < first_movable);
}

std::vector<PlacedScan> ScanArchive::take_settled(std::span<const Keyframe> keyframes,
                                                  std::uint32_t first_movable) {
  std::vector<PlacedScan> out;
  for (std::size_t n = settled(first_movable); n > 0; --n) {
    out.push_back({kept_.front().scan, corrected(keyframes, *kept_.front().scan)});
    kept_.pop_front();
  }
  return out;
}

std::vector<PlacedScan> ScanArchive::place(std::span<const Keyframe> keyframes) {
  std::vector<PlacedScan> out;
  out.reserve(kept_.size());
  for (Kept& k : kept_) {
    out.push_back({k.scan, corrected(keyframes, *k.scan)});
    k.integrated_at = out.back().T_W_C.translation;
  }
  return out;
}

std::size_t ScanArchive::memory_bytes() const {
  std::size_t bytes = 0;
  for (const Kept& k : kept_) bytes += sizeof(ArchivedScan) + k.scan->depth_mm.size() * 2;
  return bytes;
}

}  // namespace fpx::explorer
