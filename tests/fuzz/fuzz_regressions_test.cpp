// Replays the committed fuzz inputs through their fuzz targets (fuzz/<target>_fuzz.cpp):
// every crash the fuzzer found (tests/data/fuzz_regressions/<target>/) and every seed
// (fuzz/seeds/<target>/) must now be accepted with a usable result or be an InputError.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "targets.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(FPX_SOURCE_DIR) / "tests" / "data" / "fuzz_regressions";
const fs::path kSeeds = fs::path(FPX_SOURCE_DIR) / "fuzz" / "seeds";

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> target_names() {
  std::vector<std::string> names;
  for (const auto& t : fpx::fuzz::targets()) names.emplace_back(t.name);
  return names;
}

const fpx::fuzz::Target* find_target(const std::string& name) {
  for (const auto& t : fpx::fuzz::targets())
    if (name == t.name) return &t;
  return nullptr;
}

class FuzzInputs : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzInputs, AreAcceptedOrAnInputError) {
  const fpx::fuzz::Target* target = find_target(GetParam());
  ASSERT_NE(target, nullptr);
  for (const fs::path& dir : {kRegressions / GetParam(), kSeeds / GetParam()})
    for (const fs::path& file : files_in(dir)) {
      SCOPED_TRACE(file.string());
      EXPECT_NO_THROW(target->run(read_bytes(file)));
    }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzInputs, ::testing::ValuesIn(target_names()),
                         [](const auto& info) { return info.param; });

TEST(FuzzRegressions, EveryDirectoryNamesATarget) {
  for (const fs::path& root : {kRegressions, kSeeds}) {
    if (!fs::is_directory(root)) continue;
    for (const auto& entry : fs::directory_iterator(root))
      EXPECT_NE(find_target(entry.path().filename().string()), nullptr)
          << entry.path() << " is not a fuzz target (see fuzz/targets.cpp)";
  }
}

}  // namespace
