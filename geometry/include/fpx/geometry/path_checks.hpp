#pragma once
// File-system queries that answer false instead of throwing: a path that is
// too long, unreadable or otherwise unusable is simply not a file here, and the
// reader reports it in its own one-line error.

#include <filesystem>

namespace fpx::geometry {

/// True when `path` names a regular file (following links); false on any error.
inline bool is_file(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

/// True when `path` names a directory (following links); false on any error.
inline bool is_dir(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec);
}

/// True when something exists at `path`; false on any error.
inline bool path_exists(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

}  // namespace fpx::geometry
