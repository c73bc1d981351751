#pragma once
// Locating the shared real test data (../shared/data). Tests that need it call
// FPX_REQUIRE_DATA(sub) and are skipped, visibly, when it is absent.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fpx::test {

/// FPX_DATA_DIR from the environment, else the CMake option baked in at build time.
inline std::filesystem::path data_dir() {
  if (const char* env = std::getenv("FPX_DATA_DIR"); env && *env) return env;
  return FPX_DATA_DIR;
}

}  // namespace fpx::test

#define FPX_REQUIRE_DATA(sub)                                                             \
  do {                                                                                    \
    if (!std::filesystem::exists(::fpx::test::data_dir() / (sub)))                        \
      GTEST_SKIP() << "shared test data not found: " << (::fpx::test::data_dir() / (sub)) \
                   << " (set FPX_DATA_DIR)";                                              \
  } while (0)
