#include "fpx/floorplan/image_probe.hpp"

#include <array>
#include <cctype>
#include <cstdlib>
#include <fstream>

namespace fpx::floorplan {

namespace {

constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint32_t big_endian32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}
std::int32_t little_endian32(const unsigned char* p) {
  return std::int32_t(std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) |
                      (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24));
}

// Next whitespace-separated token of a netpbm header, skipping '#' comments.
std::optional<std::uint64_t> netpbm_number(std::istream& in) {
  int c = in.get();
  while (c != EOF) {
    if (c == '#') {
      while (c != EOF && c != '\n') c = in.get();
    } else if (std::isspace(c)) {
      c = in.get();
    } else {
      break;
    }
  }
  if (c == EOF || !std::isdigit(c)) return std::nullopt;
  std::uint64_t value = 0;
  while (c != EOF && std::isdigit(c)) {
    value = value * 10 + std::uint64_t(c - '0');
    if (value > (1ull << 40)) return std::nullopt;
    c = in.get();
  }
  return value;
}

}  // namespace

bool png_chunks_fit(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return true;  // the decoder reports it
  const auto size = std::uint64_t(in.tellg());
  std::array<unsigned char, 8> head{};
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(head.data()), head.size()) ||
      !std::equal(kPng, kPng + 8, head.begin()))
    return true;
  for (std::uint64_t pos = 8; pos + 8 <= size;) {  // chunks: length, type, data, CRC
    in.seekg(std::streamoff(pos));
    if (!in.read(reinterpret_cast<char*>(head.data()), head.size())) return true;
    const std::uint64_t end = pos + 12 + big_endian32(head.data());
    if (end > size) return false;
    if (std::equal(head.begin() + 4, head.end(), "IEND")) return true;
    pos = end;
  }
  return true;
}

namespace {

// The format from the first bytes of a file: the signatures OpenCV's decoders
// check, so that the decoder OpenCV chooses is the one named.
std::optional<ImageFormat> format_of(const unsigned char* h, std::size_t got) {
  if (got >= 8 && std::equal(kPng, kPng + 8, h)) return ImageFormat::kPng;
  if (got >= 3 && h[0] == 'P' && h[1] >= '1' && h[1] <= '6' && std::isspace(h[2]))
    return ImageFormat::kNetpbm;
  if (got >= 2 && h[0] == 'B' && h[1] == 'M') return ImageFormat::kBmp;
  if (got >= 3 && h[0] == 0xFF && h[1] == 0xD8 && h[2] == 0xFF) return ImageFormat::kJpeg;
  if (got >= 4 && ((h[0] == 'I' && h[1] == 'I' && h[2] == 42 && h[3] == 0) ||
                   (h[0] == 'M' && h[1] == 'M' && h[2] == 0 && h[3] == 42)))
    return ImageFormat::kTiff;
  return std::nullopt;
}

}  // namespace

std::optional<ImageFormat> sniff_image_format(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::array<unsigned char, 8> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  return format_of(header.data(), std::size_t(in.gcount()));
}

std::optional<ImageSize> probe_image_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::array<unsigned char, 26> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  const auto got = std::size_t(in.gcount());
  const auto format = format_of(header.data(), got);
  if (format == ImageFormat::kPng && got >= 24)
    return ImageSize{big_endian32(&header[16]), big_endian32(&header[20])};
  if (format == ImageFormat::kBmp && got >= 26) {
    const std::int32_t w = little_endian32(&header[18]), h = little_endian32(&header[22]);
    return ImageSize{std::uint64_t(std::abs(std::int64_t(w))),
                     std::uint64_t(std::abs(std::int64_t(h)))};
  }
  if (format == ImageFormat::kNetpbm) {
    in.clear();
    in.seekg(2);
    const auto w = netpbm_number(in);
    const auto h = netpbm_number(in);
    if (w && h) return ImageSize{*w, *h};
  }
  return std::nullopt;
}

}  // namespace fpx::floorplan
