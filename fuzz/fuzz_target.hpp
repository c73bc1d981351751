#pragma once
// What every fuzz target shares: the contract (fpx readers may throw
// geometry::InputError, nothing else), checks that a returned result is usable,
// and a per-process scratch directory for readers that only take a path.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::fuzz {

/// Image readers refuse more pixels than this under fuzzing (the limit is the
/// reader's own option). 512 x 512: a decode takes about a millisecond under
/// ASan, so a target reaches 10^6 executions; tiny inputs that declare larger
/// images still exercise the limit check, and the default's 200 Mpx would
/// exceed the fuzzer's RSS limit.
inline constexpr std::uint64_t kMaxPixels = 512 * 512;

/// A reader returned something unusable; not caught by the harness (a crash).
class UnusableResult : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Throws UnusableResult(what) unless `ok`.
void check(bool ok, const std::string& what);
void check_finite(const geometry::Point2& p, const std::string& what);
void check_finite(const geometry::Ring& ring, const std::string& what);
void check_finite(const geometry::PolygonWithHoles& polygon, const std::string& what);

/// Runs `read` on `input`: returns normally when it succeeds or throws
/// geometry::InputError (the expected rejection); any other exception escapes.
template <typename Read>
void expect_success_or_input_error(Read&& read) {
  try {
    read();
  } catch (const geometry::InputError&) {
  }
}

/// A directory of this process (mkdtemp under $TMPDIR), removed on destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Writes `bytes` to path()/name (replacing it) and returns the file's path.
  std::string write(const std::string& name, std::string_view bytes) const;

 private:
  std::filesystem::path path_;
};

/// The scratch directory of this process, created on first use.
const ScratchDir& scratch();

/// One fuzz target: a name (its directory under tests/data/fuzz_regressions/,
/// the executable fuzz_<name>) and the function fed one input.
struct Target {
  const char* name;
  void (*run)(std::string_view input);
};

/// Every target (targets.cpp).
std::span<const Target> targets();

}  // namespace fpx::fuzz
