#pragma once
// Runs the fpx binary and captures its exit status, stdout and stderr.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fpx::test {

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `fpx <args>` (args already shell-quoted) in `workdir`.
inline CommandResult run_fpx(const std::string& args, const std::filesystem::path& workdir) {
  const auto out = workdir / ".stdout", err = workdir / ".stderr";
  const std::string command = "cd '" + workdir.string() + "' && '" FPX_BINARY "' " + args + " >'" +
                              out.string() + "' 2>'" + err.string() + "'";
  const int raw = std::system(command.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// The bad-input contract: exit status 2 and exactly one line
/// "fpx: error: <file>: <what>" whose text contains `what`.
inline void expect_one_line_error(const CommandResult& r, const std::string& what,
                                  const std::string& context = {}) {
  EXPECT_EQ(r.status, 2) << context << ": " << r.err;
  EXPECT_TRUE(std::regex_match(r.err, std::regex("fpx: error: [^:]+: .+\n")))
      << context << ": " << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << context << ": " << r.err;
}

/// A fresh, empty temporary directory removed at scope exit.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("fpx_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& content) const {
    std::ofstream(path_ / name, std::ios::binary) << content;
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace fpx::test
