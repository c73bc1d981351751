#pragma once
// Reads an image's size from its header without decoding it, so that a
// pixel limit can be enforced before memory is committed.

#include <cstdint>
#include <optional>
#include <string>

namespace fpx::floorplan {

struct ImageSize {
  std::uint64_t width = 0;
  std::uint64_t height = 0;
};

/// Width and height from a PNG, PGM/PPM (P2/P5/P3/P6) or BMP header; nullopt
/// for other formats (those are checked after decoding).
std::optional<ImageSize> probe_image_size(const std::string& path);

/// False when `path` is a PNG with a chunk longer than the rest of the file
/// (libpng allocates a chunk's claimed length before it finds the file short).
bool png_chunks_fit(const std::string& path);

}  // namespace fpx::floorplan
