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

/// The image formats fpx decodes (through OpenCV). Only these reach the
/// decoder: OpenCV picks a decoder by content, and some of the others it has
/// (GDCM's DICOM reader, found by fuzzing) abort the process on bad input.
enum class ImageFormat { kPng, kNetpbm, kBmp, kJpeg, kTiff };

/// The format from the file's signature; nullopt for anything else.
std::optional<ImageFormat> sniff_image_format(const std::string& path);

/// Width and height from a PNG, Netpbm (P1-P6) or BMP header; nullopt for
/// other formats (JPEG and TIFF are checked after decoding).
std::optional<ImageSize> probe_image_size(const std::string& path);

/// False when `path` is a PNG with a chunk longer than the rest of the file
/// (libpng allocates a chunk's claimed length before it finds the file short).
bool png_chunks_fit(const std::string& path);

}  // namespace fpx::floorplan
