#pragma once
// Writes a whole file or nothing: the content goes to "<path>.tmp.<pid>" next
// to the target and is renamed over it, so a failure never leaves a
// half-written output.

#include <functional>
#include <ostream>
#include <string>

namespace fpx::geometry {

/// Writes `content` to `path` atomically. Throws InputError(path, ...) on failure.
void write_file_atomically(const std::string& path, const std::string& content);

/// Streams into a temporary file through `writer`, then renames it to `path`.
/// If `writer` throws, the temporary is removed and the exception propagates.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& writer);

}  // namespace fpx::geometry
