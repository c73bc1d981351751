// The assets folder is found beside the running program (the build tree has the
// install layout: bin/<program> and share/fpx/assets), or where FPX_ASSETS_DIR says.

#include "fpx/floorplan/assets.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "fpx/floorplan/environment.hpp"

namespace fpx::floorplan {
namespace {

namespace fs = std::filesystem;

TEST(Assets, BesideTheProgram) {
  ::unsetenv("FPX_ASSETS_DIR");
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  EXPECT_EQ(assets_dir(), exe.parent_path().parent_path() / "share/fpx/assets");
  // The build tree's link reaches the sources' assets.
  EXPECT_TRUE(fs::equivalent(assets_dir(), fs::path(FPX_SOURCE_DIR) / "assets"));
  ASSERT_TRUE(builtin_environment_path("maze"));
  EXPECT_TRUE(fs::exists(*builtin_environment_path("maze")));
}

TEST(Assets, EnvironmentVariableWins) {
  ::setenv("FPX_ASSETS_DIR", "/nonexistent/assets", 1);
  EXPECT_EQ(assets_dir(), fs::path("/nonexistent/assets"));
  EXPECT_FALSE(builtin_environment_path("maze"));
  ::unsetenv("FPX_ASSETS_DIR");
}

}  // namespace
}  // namespace fpx::floorplan
