#include "fuzz_target.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <system_error>
#include <vector>

namespace fpx::fuzz {

void check(bool ok, const std::string& what) {
  if (!ok) throw UnusableResult("fuzz: unusable result: " + what);
}

void check_finite(const geometry::Point2& p, const std::string& what) {
  check(p.allFinite(), what + ": non-finite coordinate");
}

void check_finite(const geometry::Ring& ring, const std::string& what) {
  for (const auto& p : ring.points) check_finite(p, what);
}

void check_finite(const geometry::PolygonWithHoles& polygon, const std::string& what) {
  check_finite(polygon.outer, what + " outer");
  for (const auto& h : polygon.holes) check_finite(h, what + " hole");
}

ScratchDir::ScratchDir() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern =
      (std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / "fpx-fuzz-XXXXXX").string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (!mkdtemp(buffer.data()))
    throw std::system_error(errno, std::generic_category(), "mkdtemp " + pattern);
  path_ = buffer.data();
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string ScratchDir::write(const std::string& name, std::string_view bytes) const {
  const std::string file = (path_ / name).string();
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("fuzz: cannot write " + file);
  return file;
}

const ScratchDir& scratch() {
  static const ScratchDir dir;  // one per process, reused by every input
  return dir;
}

}  // namespace fpx::fuzz
