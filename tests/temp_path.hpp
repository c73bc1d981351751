#pragma once
// Temporary paths of one test process: "<tmp>/fpx_<stem>_<pid><extension>", so
// that test processes running side by side (ctest -j, two build trees) never
// share one; the extension stays last for readers that go by it.

#include <unistd.h>

#include <filesystem>
#include <string>

namespace fpx::test {

inline std::filesystem::path temp_path(const std::string& name) {
  const std::filesystem::path n(name);
  return std::filesystem::temp_directory_path() /
         ("fpx_" + n.stem().string() + "_" + std::to_string(::getpid()) + n.extension().string());
}

}  // namespace fpx::test
